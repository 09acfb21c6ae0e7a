#pragma once
// Expectations as files: what the student handout's grader judges with.
//
// The instructor's grader computes every check's expectation (module_api/check.h Expectation), with
// the references where a value needs one. `gfxlab-grade expectations --out DIR` writes each *visible*
// check of each module to DIR/<folder>.json (its fields, its inputs and its expectation) and what the
// grader makes for it with the references (Check::given) to DIR/<folder>/<n>.given. The handout holds
// those files in data/expected/ and no reference: its grader reads its checks there, and judges them
// with the same judges (module_api/check_kinds.h judge_of) as the instructor's. Hidden and
// after-the-due-date checks are not written: they exist only on the instructor's side.

#include <filesystem>
#include <vector>

#include "module_api/check.h"
#include "module_api/module_list.h"

namespace gfxlab {

/// Where a handout holds the expectations, relative to its root (`gfxlab handout` writes them there).
inline constexpr const char* kExpectationsFolder = "data/expected";

/// The folder the handout's grader reads by default: kExpectationsFolder under the project root.
std::filesystem::path default_expectations_dir();

/// Writes the visible checks of every module in `modules` into `dir` (created); returns the files
/// written. Throws InputError for an expectation that cannot be written (a non-finite value).
std::vector<std::filesystem::path> write_expectations(const ModuleList& modules,
                                                      const std::filesystem::path& dir);

/// The checks of `module` as `dir` holds them, each with its judge (judge_of) and, where it has one,
/// its given input read from its file. Throws InputError naming the file for a missing or malformed one.
std::vector<Check> read_expectations(const ModuleEntry& module, const std::filesystem::path& dir);

/// `modules` with every entry's checks read from `dir` (read_expectations) instead of built here.
ModuleList with_expectations_from(ModuleList modules, const std::filesystem::path& dir);

}  // namespace gfxlab
