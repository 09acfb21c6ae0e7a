#pragma once
// The autograder: runs each check's produce() in its own child process (sandboxed where bubblewrap
// works), judges the artifacts in this process, and collects the results.

#include <filesystem>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "module/check.h"

namespace gfxlab {

/// `gfxlab grade` options.
struct GradeOptions {
  std::vector<std::string> modules;  ///< module numbers; empty: all
  std::string backend = "both";      ///< "cpu", "gl" or "both"
  double timeout_seconds = 10;       ///< default per-check limit (a check may set its own)
  std::size_t address_space_bytes = std::size_t{2} << 30;
  int jobs = 1;
  bool allow_sandbox = true;  ///< false: plain child processes even where bubblewrap works
};

/// The result of one check.
struct CheckResult {
  Check check;
  Verdict verdict;
  std::string outcome;   ///< "ok", or what went wrong with the child ("crashed: SIGSEGV ...")
  double seconds = 0;    ///< wall time of the child
  double render_ms = 0;  ///< the render's own time, as the child measured it (not used for scoring)
};

/// A whole grading run.
struct GradeRun {
  std::vector<CheckResult> results;
  double seconds = 0;
  bool sandboxed = false;
  std::vector<std::string> notes;  ///< said once: sandbox fallback, restored goldens, skipped hidden checks
  double score() const;
  double max_score() const;
};

/// The checks of the selected modules and backend, in module and task order; hidden checks whose
/// goldens are absent (the student handout) are left out.
std::vector<Check> select_checks(const GradeOptions& options);

/// Grades `checks`, printing progress lines ("[ 3/24] 01.1 ... pass") to `progress`.
GradeRun grade(const std::vector<Check>& checks, const GradeOptions& options, std::ostream& progress);

/// The child's side: runs the check named `name` and writes its artifact into `dir`. Returns the
/// process exit status (0, or 3 after writing the exception's message to dir/error.txt).
int produce_check(const std::string& name, const std::filesystem::path& dir);

/// Runs every check's produce() and judge() in this process (no isolation): for tests of the
/// reference solutions and for writing goldens.
CheckResult run_check_in_process(const Check& check);

/// Renders every image check's expected image from the linked (reference) code and writes it as its
/// golden. Throws UsageError unless this binary was built with GFXLAB_IMPL=solutions.
std::vector<std::filesystem::path> update_goldens(const GradeOptions& options);

}  // namespace gfxlab
