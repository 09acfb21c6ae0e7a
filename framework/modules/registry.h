#pragma once
// The registry: every module, one line each (modules/registry.cpp). The programs hand this list to
// the layers above the module API (the grader, the check runner, the viewer, the CLI).
//
// registry.cpp is compiled three times (framework/CMakeLists.txt): the check runner's and the student
// tools' registry can make each Module, the grader's has no factories and links no student code
// (GFXLAB_RUNS, module_api/check.h); only the tools' has the truth factories (GFXLAB_TRUTH,
// module_api/module_list.h), so the check runner links no reference.

#include <memory>
#include <string>
#include <vector>

#include "module_api/module_list.h"

namespace gfxlab {

/// Every module, in number order.
const ModuleList& module_registry();

/// Module `name`'s Module object (by number, folder or slug, as find_entry); throws UsageError for an
/// unknown module. The check runner's side only.
std::unique_ptr<Module> find_module(const std::string& name);

/// Every module's Module object, in number order. The check runner's side only.
std::vector<std::unique_ptr<Module>> all_modules();

/// Module `name`'s ground truth, or null when it has none or this registry holds no truths (only the
/// student tools' registry does: module_list.h GFXLAB_TRUTH).
std::unique_ptr<GroundTruth> find_truth(const std::string& name);
/// The checks of module `name` (number, folder or slug), in task order.
std::vector<Check> module_checks(const std::string& name);

// What each module folder defines: modules/NN_x/module.cpp its factory, modules/NN_x/checks.cpp its
// checks, modules/NN_x/ground_truth.cpp its truth (modules 02 on), each handed its registry line's
// name. (09's checks and truth take none yet: its registry line hands them nothing.)
std::unique_ptr<Module> make_dda_lines_module(const ModuleName& name);
std::unique_ptr<Module> make_triangles_module(const ModuleName& name);
std::unique_ptr<Module> make_barycentrics_module(const ModuleName& name);
std::unique_ptr<Module> make_zbuffer_module(const ModuleName& name);
std::unique_ptr<Module> make_shading_module(const ModuleName& name);
std::unique_ptr<Module> make_texturing_module(const ModuleName& name);
/// 07 lights with the student's 05 (its lighting.glsl): handed 05's name beside its own.
std::unique_ptr<Module> make_shadow_maps_module(const ModuleName& name, const ModuleName& shading);
std::unique_ptr<Module> make_keyframing_module(const ModuleName& name);
std::unique_ptr<Module> make_ray_tracing_module(const ModuleName& name);
std::unique_ptr<Module> make_particles_module(const ModuleName& name);
std::unique_ptr<Module> make_meshes_module(const ModuleName& name);
/// 12 lights with the student's 05 (its lighting.glsl and shade_point): handed 05's name beside its own.
std::unique_ptr<Module> make_bezier_module(const ModuleName& name, const ModuleName& shading);
/// 13 lights with the student's 05 (its lighting.glsl and shade_point): handed 05's name beside its own.
std::unique_ptr<Module> make_implicit_module(const ModuleName& name, const ModuleName& shading);
std::vector<Check> dda_lines_checks(const ModuleName& name);
std::vector<Check> triangles_checks(const ModuleName& name);
std::vector<Check> barycentrics_checks(const ModuleName& name);
std::vector<Check> zbuffer_checks(const ModuleName& name);
std::vector<Check> shading_checks(const ModuleName& name);
std::vector<Check> texturing_checks(const ModuleName& name);
std::vector<Check> shadow_maps_checks(const ModuleName& name);
std::vector<Check> keyframing_checks(const ModuleName& name);
std::vector<Check> ray_tracing_checks(const ModuleName& name);
std::vector<Check> particles_checks(const ModuleName& name);
std::vector<Check> meshes_checks(const ModuleName& name);
std::vector<Check> bezier_checks(const ModuleName& name);
std::vector<Check> implicit_checks(const ModuleName& name);
std::unique_ptr<GroundTruth> make_triangles_truth(const ModuleName& name);
std::unique_ptr<GroundTruth> make_barycentrics_truth(const ModuleName& name);
std::unique_ptr<GroundTruth> make_zbuffer_truth(const ModuleName& name);
std::unique_ptr<GroundTruth> make_shading_truth(const ModuleName& name);
std::unique_ptr<GroundTruth> make_texturing_truth(const ModuleName& name);
std::unique_ptr<GroundTruth> make_shadow_maps_truth(const ModuleName& name);
std::unique_ptr<GroundTruth> make_keyframing_truth(const ModuleName& name);
std::unique_ptr<GroundTruth> make_ray_tracing_truth(const ModuleName& name);
std::unique_ptr<GroundTruth> make_particles_truth(const ModuleName& name);
std::unique_ptr<GroundTruth> make_meshes_truth(const ModuleName& name);
std::unique_ptr<GroundTruth> make_bezier_truth(const ModuleName& name);
std::unique_ptr<GroundTruth> make_implicit_truth(const ModuleName& name);

}  // namespace gfxlab
