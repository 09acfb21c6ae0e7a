#pragma once
// The list of modules. A new module adds its factory here, and its checks to modules/check_lists.h:
// the CLI, the check runner and the viewer find it through this list (the grader, which links no
// student code, through the check lists alone).

#include <memory>
#include <string>
#include <vector>

#include "module/module.h"

namespace gfxlab {

std::unique_ptr<Module> make_dda_lines_module();

std::unique_ptr<Module> make_triangles_module();
std::unique_ptr<Module> make_barycentrics_module();
std::unique_ptr<Module> make_zbuffer_module();
std::unique_ptr<Module> make_shading_module();
std::unique_ptr<Module> make_texturing_module();
std::unique_ptr<Module> make_shadow_maps_module();
std::unique_ptr<Module> make_keyframing_module();

/// Every module, in number order.
std::vector<std::unique_ptr<Module>> all_modules();

/// The module named by number ("01", "1") or slug ("dda_lines"); throws UsageError listing the
/// known modules when there is none.
std::unique_ptr<Module> find_module(const std::string& name);

}  // namespace gfxlab
