#pragma once
// The list of modules as each program is handed it (modules/registry.h builds it): every layer above
// the module API (grade/, viewer/, cli/) works from a ModuleList and never names a module itself.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "module_api/check.h"
#include "module_api/ground_truth.h"
#include "module_api/module.h"

// GFXLAB_TRUTH(...) keeps a registry line's truth factory only in the student tools' compilation of
// the registry (GFXLAB_WITH_TRUTH, framework/CMakeLists.txt): the check runner's and the grader's
// registries have none, so the runner links no reference (module_api/ground_truth.h).
#if defined(GFXLAB_WITH_TRUTH)
#define GFXLAB_TRUTH(...) __VA_ARGS__
#else
#define GFXLAB_TRUTH(...) \
  {}
#endif

// GFXLAB_CHECKS(...) keeps a registry line's checks except in the student handout's grader
// (GFXLAB_CHECKS_FROM_FILES): the handout holds no module's judges, and its grader reads the visible
// checks from the files the instructor's build wrote (grade/expectations.h).
#if defined(GFXLAB_CHECKS_FROM_FILES)
#define GFXLAB_CHECKS(...) \
  {}
#else
#define GFXLAB_CHECKS(...) __VA_ARGS__
#endif

namespace gfxlab {

/// Makes a module's Module object (its wiring calls student code), named as its registry line says.
using ModuleFactory = std::unique_ptr<Module> (*)(const ModuleName&);

/// Builds a module's checks in task order, handed its registry line's name (so a check names its
/// module's files, its scenes, without writing the folder again).
using ChecksFactory = std::function<std::vector<Check>(const ModuleName&)>;

/// One module: its number, folder and title (the same as its ModuleInfo's; a test holds them equal),
/// how to make it, the function that builds its checks in task order, and how to make its truth.
struct ModuleEntry {
  std::string number;  ///< "01"
  std::string folder;  ///< "01_dda_lines"
  std::string title;   ///< "DDA lines"
  /// Null in the grader's compilation of the registry, which links no student code (module_api/check.h).
  ModuleFactory factory = nullptr;
  /// Builds its checks; null in the handout grader's registry, whose checks are read from files
  /// (grade/expectations.h; GFXLAB_CHECKS above).
  ChecksFactory make_checks;
  /// Makes its ground truth, or null: null in the check runner's and the grader's registries, and
  /// for a module without one.
  GroundTruthFactory make_truth = nullptr;

  /// Its Module object, named from this line; throws UsageError where this registry has no factories
  /// (the grader's, which links no student code).
  std::unique_ptr<Module> make() const;
  /// Its number, slug and title.
  ModuleName name() const { return {number, slug(), title}; }

  /// Its checks in task order, each knowing its module's folder (Check::folder).
  std::vector<Check> checks() const;

  /// Its ground truth, or null where this registry has none (see make_truth).
  std::unique_ptr<GroundTruth> truth() const { return make_truth ? make_truth(name()) : nullptr; }
  /// "dda_lines": the folder without its number.
  std::string slug() const { return folder.substr(number.size() + 1); }
};

/// Every module, in number order.
using ModuleList = std::vector<ModuleEntry>;

/// The module named by number ("1", "01"), folder ("01_dda_lines") or slug ("dda_lines"); throws
/// UsageError naming the known modules when there is none.
const ModuleEntry& find_entry(const ModuleList& modules, const std::string& name);

/// The module numbers of a comma-separated list of names ("1,dda_lines,08" -> "01", "01", "08");
/// empty items are skipped; throws UsageError for an unknown module.
std::vector<std::string> module_numbers(const ModuleList& modules, const std::string& comma_list);

}  // namespace gfxlab
