#include "viewer/preferences.h"

#include <cmath>
#include <cstdlib>
#include <fstream>

#include <nlohmann/json.hpp>

namespace gfxlab::viewer {

namespace fs = std::filesystem;

fs::path preferences_file() {
  if (const char* config = std::getenv("XDG_CONFIG_HOME"); config != nullptr && *config != '\0')
    return fs::path(config) / "gfxlab" / "viewer.json";
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0')
    return fs::path(home) / ".config" / "gfxlab" / "viewer.json";
  return {};
}

std::optional<float> remembered_ui_scale() {
  const fs::path file = preferences_file();
  if (file.empty()) return std::nullopt;
  std::ifstream in(file);
  if (!in) return std::nullopt;
  const nlohmann::json prefs = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!prefs.is_object() || !prefs.contains("ui_scale") || !prefs["ui_scale"].is_number())
    return std::nullopt;
  const float scale = prefs["ui_scale"].get<float>();
  if (!std::isfinite(scale) || scale < 0.5f || scale > 4.0f) return std::nullopt;
  return scale;
}

bool remember_ui_scale(float scale) {
  const fs::path file = preferences_file();
  if (file.empty()) return false;
  std::error_code ignored;
  fs::create_directories(file.parent_path(), ignored);
  std::ofstream out(file);
  out << nlohmann::json{{"ui_scale", scale}}.dump(2) << "\n";
  return static_cast<bool>(out);
}

}  // namespace gfxlab::viewer
