#pragma once
// Every module's graded checks, as one table: the grader (`gfxlab-grade`) and the check runner
// (`gfxlab-check`) both read it, each in its own compilation of the checks (module/check.h), so
// neither needs the Module objects to find a check. A new module adds its line here and in registry.h.

#include <string>
#include <vector>

#include "module/check.h"

namespace gfxlab {

/// One module's checks: its number, folder and title (the same as its ModuleInfo's; a test holds
/// them equal), and the function that builds its checks in task order.
struct ModuleChecks {
  std::string number;  ///< "01"
  std::string folder;  ///< "01_dda_lines"
  std::string title;   ///< "DDA lines"
  std::vector<Check> (*checks)();
};

/// Every module's checks, in number order.
const std::vector<ModuleChecks>& all_module_checks();

/// The module numbers of a comma-separated list of names ("1,dda_lines,08" -> "01", "01", "08");
/// empty items are skipped; throws UsageError for an unknown module.
std::vector<std::string> module_numbers(const std::string& comma_list);

/// The checks of module `number` ("01"), in task order; throws UsageError for an unknown number.
std::vector<Check> module_checks(const std::string& number);

/// The folder of module `number` ("01_dda_lines"); throws UsageError for an unknown number.
std::string module_folder(const std::string& number);

/// The number of the module named by number ("1", "01") or folder; throws UsageError naming the
/// known modules when there is none.
std::string module_number(const std::string& name);

std::vector<Check> dda_lines_checks();     ///< module 01 (modules/dda_lines_checks.cpp)
std::vector<Check> triangles_checks();     ///< module 02 (modules/triangles_checks.cpp)
std::vector<Check> barycentrics_checks();  ///< module 03 (modules/barycentrics_checks.cpp)
std::vector<Check> zbuffer_checks();       ///< module 04 (modules/zbuffer_checks.cpp)
std::vector<Check> shading_checks();       ///< module 05 (modules/shading_checks.cpp)
std::vector<Check> texturing_checks();     ///< module 06 (modules/texturing_checks.cpp)
std::vector<Check> shadow_maps_checks();   ///< module 07 (modules/shadow_maps_checks.cpp)
std::vector<Check> keyframing_checks();    ///< module 08 (modules/keyframing_checks.cpp)

}  // namespace gfxlab
