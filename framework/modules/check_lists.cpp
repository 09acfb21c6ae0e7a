#include "modules/check_lists.h"

#include <sstream>

#include "core/errors.h"

namespace gfxlab {

const std::vector<ModuleChecks>& all_module_checks() {
  static const std::vector<ModuleChecks> table = {
      {"01", "01_dda_lines", "DDA lines", dda_lines_checks},
      {"02", "02_triangles", "Triangle rasterization", triangles_checks},
      {"03", "03_barycentrics", "Barycentric interpolation", barycentrics_checks},
      {"04", "04_zbuffer", "Z-buffer", zbuffer_checks},
      {"05", "05_shading", "Shading", shading_checks},
      {"06", "06_texturing", "Texturing", texturing_checks},
      {"07", "07_shadow_maps", "Shadow maps", shadow_maps_checks},
      {"08", "08_keyframing", "Keyframing", keyframing_checks},
  };
  return table;
}

std::string module_number(const std::string& name) {
  std::string known;
  for (const ModuleChecks& m : all_module_checks()) {
    const bool by_number = !name.empty() && name.size() <= 3 &&
                           name.find_first_not_of("0123456789") == std::string::npos &&
                           std::stoi(name) == std::stoi(m.number);
    const std::string slug = m.folder.substr(m.number.size() + 1);
    if (by_number || name == m.folder || name == slug) return m.number;
    known += (known.empty() ? "" : ", ") + m.number + " (" + slug + ")";
  }
  throw UsageError("unknown module '" + name + "' (known: " + known + ")");
}

std::vector<std::string> module_numbers(const std::string& comma_list) {
  std::vector<std::string> numbers;
  std::stringstream list(comma_list);
  for (std::string item; std::getline(list, item, ',');)
    if (!item.empty()) numbers.push_back(module_number(item));
  return numbers;
}

std::vector<Check> module_checks(const std::string& number) {
  for (const ModuleChecks& m : all_module_checks())
    if (m.number == number) return m.checks();
  throw UsageError("unknown module number '" + number + "'");
}

std::string module_folder(const std::string& number) {
  for (const ModuleChecks& m : all_module_checks())
    if (m.number == number) return m.folder;
  throw UsageError("unknown module number '" + number + "'");
}

}  // namespace gfxlab
