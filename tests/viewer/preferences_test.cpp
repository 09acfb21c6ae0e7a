// The viewer remembers the UI scale between runs (viewer/preferences.h); a broken or odd file is
// ignored, never an error.
#include "viewer/preferences.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "support/build_paths.h"

namespace gfxlab {
namespace {

namespace fs = std::filesystem;

/// XDG_CONFIG_HOME pointed at an empty test directory while it lives.
class ConfigHome {
 public:
  ConfigHome() : dir_(fs::path(testing::test_tmp()) / "preferences") {
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    if (const char* old = std::getenv("XDG_CONFIG_HOME")) previous_ = old;
    setenv("XDG_CONFIG_HOME", dir_.c_str(), 1);
  }
  ~ConfigHome() {
    if (previous_)
      setenv("XDG_CONFIG_HOME", previous_->c_str(), 1);
    else
      unsetenv("XDG_CONFIG_HOME");
  }
  ConfigHome(const ConfigHome&) = delete;
  ConfigHome& operator=(const ConfigHome&) = delete;
  const fs::path& dir() const { return dir_; }

 private:
  fs::path dir_;
  std::optional<std::string> previous_;
};

TEST(ViewerPreferences, TheUiScaleIsRememberedAndABadFileIsIgnored) {
  const ConfigHome home;
  EXPECT_EQ(viewer::preferences_file(), home.dir() / "gfxlab" / "viewer.json");
  EXPECT_FALSE(viewer::remembered_ui_scale().has_value()) << "nothing saved yet";
  ASSERT_TRUE(viewer::remember_ui_scale(1.75f));
  ASSERT_TRUE(viewer::remembered_ui_scale().has_value());
  EXPECT_FLOAT_EQ(*viewer::remembered_ui_scale(), 1.75f);
  for (const char* text : {"{ not json", R"({"ui_scale": "big"})", R"({"ui_scale": 40})", "[]"}) {
    std::ofstream(viewer::preferences_file()) << text;
    EXPECT_FALSE(viewer::remembered_ui_scale().has_value()) << text;
  }
}

}  // namespace
}  // namespace gfxlab
