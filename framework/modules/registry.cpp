#include "modules/registry.h"

#include "core/errors.h"

namespace gfxlab {

const ModuleList& module_registry() {
  // A new module adds its line here (and its declarations in registry.h): its number, folder and
  // title are stated here only (ModuleName, handed to its factories: its Module, checks and truth).
  static const ModuleList table = {
      {"01", "01_dda_lines", "DDA lines", GFXLAB_RUNS(make_dda_lines_module),
       GFXLAB_CHECKS(dda_lines_checks)},
      {"02", "02_triangles", "Triangle rasterization", GFXLAB_RUNS(make_triangles_module),
       GFXLAB_CHECKS(triangles_checks), GFXLAB_TRUTH(make_triangles_truth)},
      {"03", "03_barycentrics", "Barycentric interpolation", GFXLAB_RUNS(make_barycentrics_module),
       GFXLAB_CHECKS(barycentrics_checks), GFXLAB_TRUTH(make_barycentrics_truth)},
      {"04", "04_zbuffer", "Z-buffer", GFXLAB_RUNS(make_zbuffer_module), GFXLAB_CHECKS(zbuffer_checks),
       GFXLAB_TRUTH(make_zbuffer_truth)},
      {"05", "05_shading", "Shading", GFXLAB_RUNS(make_shading_module), GFXLAB_CHECKS(shading_checks),
       GFXLAB_TRUTH(make_shading_truth)},
      {"06", "06_texturing", "Texturing", GFXLAB_RUNS(make_texturing_module), GFXLAB_CHECKS(texturing_checks),
       GFXLAB_TRUTH(make_texturing_truth)},
      // 07 lights with the student's 05 (its lighting.glsl): its Module is handed 05's name too.
      {"07", "07_shadow_maps", "Shadow maps", GFXLAB_RUNS([](const ModuleName& name) {
         return make_shadow_maps_module(name, find_entry(module_registry(), "05").name());
       }),
       GFXLAB_CHECKS(shadow_maps_checks), GFXLAB_TRUTH(make_shadow_maps_truth)},
      {"08", "08_keyframing", "Keyframing", GFXLAB_RUNS(make_keyframing_module),
       GFXLAB_CHECKS(keyframing_checks), GFXLAB_TRUTH(make_keyframing_truth)},
      {"09", "09_ray_tracing", "Ray tracing", GFXLAB_RUNS(make_ray_tracing_module),
       GFXLAB_CHECKS(ray_tracing_checks), GFXLAB_TRUTH(make_ray_tracing_truth)},
      {"10", "10_particles", "Particles and springs", GFXLAB_RUNS(make_particles_module),
       GFXLAB_CHECKS(particles_checks), GFXLAB_TRUTH(make_particles_truth)},
      {"11", "11_meshes", "Polygon meshes", GFXLAB_RUNS(make_meshes_module), GFXLAB_CHECKS(meshes_checks),
       GFXLAB_TRUTH(make_meshes_truth)},
      // 12 lights its patches with the student's 05 (its lighting.glsl and shade_point), as 07 does.
      {"12", "12_bezier", "Bezier curves and patches", GFXLAB_RUNS([](const ModuleName& name) {
         return make_bezier_module(name, find_entry(module_registry(), "05").name());
       }),
       GFXLAB_CHECKS(bezier_checks), GFXLAB_TRUTH(make_bezier_truth)},
      // 13 lights its surfaces with the student's 05 (its lighting.glsl and shade_point), as 07 does.
      {"13", "13_implicit", "Implicit surfaces", GFXLAB_RUNS([](const ModuleName& name) {
         return make_implicit_module(name, find_entry(module_registry(), "05").name());
       }),
       GFXLAB_CHECKS(implicit_checks), GFXLAB_TRUTH(make_implicit_truth)},
  };
  return table;
}

std::unique_ptr<Module> find_module(const std::string& name) {
  return find_entry(module_registry(), name).make();
}

std::vector<std::unique_ptr<Module>> all_modules() {
  std::vector<std::unique_ptr<Module>> modules;
  for (const ModuleEntry& entry : module_registry()) modules.push_back(entry.make());
  return modules;
}

std::unique_ptr<GroundTruth> find_truth(const std::string& name) {
  return find_entry(module_registry(), name).truth();
}

std::vector<Check> module_checks(const std::string& name) {
  return find_entry(module_registry(), name).checks();
}

}  // namespace gfxlab
