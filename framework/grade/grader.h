#pragma once
// The autograder (`gfxlab-grade`): a binary that links no student code. It starts the check runner
// (`gfxlab-check`, the only binary with student code) once per check, in a sandbox that shows it only
// what that check needs, judges what each child sent in this process, and collects the results.
// Nothing a child prints or writes is trusted: scores come from judge(), run here on the artifact.

#include <filesystem>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "module_api/check.h"
#include "module_api/module_list.h"

namespace gfxlab {

/// Whether children run in the bubblewrap sandbox.
enum class SandboxMode {
  Required,  ///< refuse to grade where the sandbox cannot start (the default)
  Allowed,   ///< sandbox where it starts, plain child processes (loudly noted) where it cannot
  Off,       ///< plain child processes even where it starts (tests of the fallback)
};

/// `gfxlab grade` options.
struct GradeOptions {
  std::vector<std::string> modules;  ///< module numbers; empty: all
  /// Task ids ("01.2"), of any module; empty: every task of the modules. A test of the grader that
  /// needs one task's checks grades those, not its whole module.
  std::vector<std::string> tasks;
  std::string backend = "both";  ///< "cpu", "gl" or "both"
  double timeout_seconds = 10;   ///< default per-check limit (a check may set its own)
  /// Leave out the checks that set their own time limit: the scaling checks, whose workload is sized
  /// for that limit at a Release build's speed (a sanitizer build's grade; they are graded in Release).
  bool skip_timed = false;
  std::size_t address_space_bytes = std::size_t{2} << 30;
  int jobs = 1;
  SandboxMode sandbox = SandboxMode::Required;
  std::filesystem::path runner;       ///< the check runner (gfxlab-check) built with the student's code
  std::filesystem::path student_dir;  ///< its GLSL files (module 05 on), shown read-only to each child
};

/// The result of one check.
struct CheckResult {
  Check check;
  Verdict verdict;
  std::string outcome;       ///< "ok", or what went wrong with the child ("crashed: SIGSEGV ...")
  double seconds = 0;        ///< wall time of the child
  double limit_seconds = 0;  ///< its time limit
  double render_ms = 0;      ///< the render's own time, as the child measured it (not used for scoring)
  bool near_limit() const;   ///< it used 80% of its time limit or more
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

/// The checks of the selected `modules`, `tasks` and backend, in module and task order; hidden checks
/// whose goldens are absent (the student handout) are left out. Throws UsageError for a task that no
/// selected module has.
std::vector<Check> select_checks(const ModuleList& modules, const GradeOptions& options);

/// Thrown when the sandbox cannot start and options.sandbox is Required; the message says why and
/// what to do.
class SandboxUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Grades `checks`, printing progress lines ("[ 3/24] 01.1 ... pass") to `progress`.
GradeRun grade(const std::vector<Check>& checks, const GradeOptions& options, std::ostream& progress);

}  // namespace gfxlab
