#include "modules/registry.h"

#include "core/errors.h"

namespace gfxlab {

std::vector<std::unique_ptr<Module>> all_modules() {
  std::vector<std::unique_ptr<Module>> modules;
  modules.push_back(make_dda_lines_module());
  modules.push_back(make_triangles_module());
  modules.push_back(make_barycentrics_module());
  modules.push_back(make_zbuffer_module());
  modules.push_back(make_shading_module());
  modules.push_back(make_texturing_module());
  modules.push_back(make_shadow_maps_module());
  modules.push_back(make_keyframing_module());
  return modules;
}

std::unique_ptr<Module> find_module(const std::string& name) {
  std::string known;
  for (auto& module : all_modules()) {
    const ModuleInfo& info = module->info();
    const bool by_number = !name.empty() && name.size() <= 3 &&
                           name.find_first_not_of("0123456789") == std::string::npos &&
                           std::stoi(name) == std::stoi(info.number);
    if (by_number || name == info.slug || name == info.folder()) return std::move(module);
    known += (known.empty() ? "" : ", ") + info.number + " (" + info.slug + ")";
  }
  throw UsageError("unknown module '" + name + "' (known: " + known + ")");
}

}  // namespace gfxlab
