#pragma once
// The list of modules. A new module adds its factory here and nowhere else: the CLI, the grader
// and the viewer find it through this list.

#include <memory>
#include <string>
#include <vector>

#include "module/module.h"

namespace gfxlab {

std::unique_ptr<Module> make_dda_lines_module();
/// Module 01's graded checks (framework/modules/dda_lines_checks.cpp).
std::vector<Check> dda_lines_checks();

std::unique_ptr<Module> make_triangles_module();
/// Module 02's graded checks (framework/modules/triangles_checks.cpp).
std::vector<Check> triangles_checks();
std::unique_ptr<Module> make_barycentrics_module();
/// Module 03's graded checks (framework/modules/barycentrics_checks.cpp).
std::vector<Check> barycentrics_checks();
std::unique_ptr<Module> make_zbuffer_module();
/// Module 04's graded checks (framework/modules/zbuffer_checks.cpp).
std::vector<Check> zbuffer_checks();
std::unique_ptr<Module> make_shading_module();
/// Module 05's graded checks (framework/modules/shading_checks.cpp).
std::vector<Check> shading_checks();
std::unique_ptr<Module> make_texturing_module();
/// Module 06's graded checks (framework/modules/texturing_checks.cpp).
std::vector<Check> texturing_checks();
std::unique_ptr<Module> make_shadow_maps_module();
/// Module 07's graded checks (framework/modules/shadow_maps_checks.cpp).
std::vector<Check> shadow_maps_checks();
std::unique_ptr<Module> make_keyframing_module();  ///< module 08 (checks: modules/keyframing_checks.h)

/// Every module, in number order.
std::vector<std::unique_ptr<Module>> all_modules();

/// The module named by number ("01", "1") or slug ("dda_lines"); throws UsageError listing the
/// known modules when there is none.
std::unique_ptr<Module> find_module(const std::string& name);

}  // namespace gfxlab
