// The HTML grade report in a real browser (headless Chromium): every inlined image decodes, the plot
// has its points, and a screenshot of the page is not blank. Skipped where Chromium is not installed.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <regex>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "image/image.h"
#include "support/build_paths.h"
#include "support/run_command.h"

namespace gfxlab {
namespace {

namespace fs = std::filesystem;
using testing::CommandResult;
using testing::run_command;

const char* const kChromium = "/usr/bin/chromium";

/// A fresh, empty directory under the test's temporary folder.
fs::path fresh_dir(const std::string& prefix) {
  fs::create_directories(testing::test_tmp());
  std::string pattern = (fs::path(testing::test_tmp()) / (prefix + "XXXXXX")).string();
  if (mkdtemp(pattern.data()) == nullptr) return {};
  return pattern;
}

/// Runs headless Chromium on `url` with `extra` flags (and a fresh profile), at most two minutes.
CommandResult run_chromium(const std::string& url, const std::vector<std::string>& extra) {
  const fs::path profile = fresh_dir("chromium-profile-");
  std::vector<std::string> args;
  if (fs::exists("/usr/bin/timeout")) args = {"/usr/bin/timeout", "120"};
  args.insert(args.end(), {kChromium, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
                           "--disable-background-networking", "--disable-component-update", "--disable-sync",
                           "--user-data-dir=" + profile.string()});
  args.insert(args.end(), extra.begin(), extra.end());
  args.push_back(url);
  CommandResult result = run_command(args);
  std::error_code ignored;
  fs::remove_all(profile, ignored);
  return result;
}

/// The integer value of attribute `name` on the <body> tag in `dom`, or -1 when absent.
long body_attribute(const std::string& dom, const std::string& name) {
  std::smatch body;
  if (!std::regex_search(dom, body, std::regex("<body[^>]*>"))) return -1;
  const std::string tag = body.str();
  std::smatch value;
  if (!std::regex_search(tag, value, std::regex(name + "=\"([0-9]+)\""))) return -1;
  return std::stol(value[1].str());
}

TEST(ReportBrowser, ImagesLoadPlotHasPointsAndScreenshotIsNotBlank) {
  if (!fs::exists(kChromium))
    GTEST_SKIP() << kChromium << " is missing: run scripts/install-deps.sh to install chromium "
                 << "(CI installs it)";
  const fs::path dir = fs::path(testing::test_tmp()) / "browser";
  std::error_code ignored;
  fs::remove_all(dir, ignored);
  const CommandResult grade = run_command(
      {testing::gfxlab_binary(), "grade", "--modules", "01", "--jobs", "2", "--out", dir.string()});
  ASSERT_EQ(grade.exit_code, 0) << grade.all();
  const fs::path report = dir / "report.html";
  ASSERT_TRUE(fs::exists(report)) << grade.all();
  const std::string url = "file://" + fs::absolute(report).string();

  const CommandResult dom = run_chromium(url, {"--dump-dom", "--virtual-time-budget=5000"});
  ASSERT_EQ(dom.exit_code, 0) << dom.err;
  const long total = body_attribute(dom.out, "data-images-total");
  const long loaded = body_attribute(dom.out, "data-images-loaded");
  const long points = body_attribute(dom.out, "data-plot-points");
  EXPECT_GT(total, 0) << "no images (or the load script did not run)\n" << dom.out.substr(0, 2000);
  EXPECT_EQ(loaded, total) << "some inlined images did not decode";
  EXPECT_GT(points, 0) << "the plot has no points";

  const fs::path shot = dir / "shot.png";
  const CommandResult screenshot =
      run_chromium(url, {"--screenshot=" + shot.string(), "--window-size=1200,2000"});
  ASSERT_EQ(screenshot.exit_code, 0) << screenshot.err;
  ASSERT_TRUE(fs::exists(shot)) << screenshot.all();
  const Image image = read_png(shot);
  ASSERT_EQ(image.width(), 1200);
  ASSERT_EQ(image.height(), 2000);
  std::set<std::tuple<int, int, int>> colours;
  std::size_t non_white = 0;
  for (const Color& c : image.pixels()) {
    const int r = quantize_channel(c.r), g = quantize_channel(c.g), b = quantize_channel(c.b);
    colours.insert({r, g, b});
    if (r < 240 || g < 240 || b < 240) ++non_white;
  }
  const double fraction = static_cast<double>(non_white) / static_cast<double>(image.pixels().size());
  EXPECT_GE(colours.size(), 3u) << "the screenshot is (nearly) one colour";
  EXPECT_GT(fraction, 0.02) << "the screenshot is almost all white";
  EXPECT_LT(fraction, 0.98) << "the screenshot is almost all one dark colour";
}

}  // namespace
}  // namespace gfxlab
