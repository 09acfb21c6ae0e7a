// gfxlab-grade: the autograder. It links no student code: it starts the check runner built with the
// student's code (gfxlab-check, beside it unless --runner names another) once per check in a sandbox,
// judges each artifact itself, and writes results.json (Gradescope's format) and report.html.
// `gfxlab grade` hands over to it; Gradescope's run_autograder and the GitHub Classroom workflow run it.
//
//   gfxlab-grade [options]            grade (the runner built with the student's code: --runner)
//   gfxlab-grade build --kit K ...    build a submission's runner in the sandbox (grade/runner_build.h)
//   gfxlab-grade expectations --out D [--modules ..]
//                                     write the visible checks' expectations (grade/expectations.h)
//
// The student handout's grader has no module's judges (GFXLAB_CHECKS_FROM_FILES): it reads its checks
// from data/expected/, which the instructor's `expectations` wrote; any grader reads them from a
// folder named with --expectations.
#include <algorithm>
#include <fstream>
#include <iostream>
#include <sstream>

#include <CLI/CLI.hpp>

#include "core/errors.h"
#include "core/paths.h"
#include "grade/expectations.h"
#include "grade/grader.h"
#include "grade/report.h"
#include "grade/runner_build.h"
#include "modules/registry.h"

namespace {

namespace fs = std::filesystem;

struct Options {
  std::string modules;
  std::string tasks;
  std::string backend = "both";
  std::string out_dir = "gfxlab-out/grade";
  std::string runner;
  std::string expectations;  ///< read the checks from this folder (grade/expectations.h)
  std::string student_dir = GFXLAB_DEFAULT_STUDENT_DIR;
  double timeout = 10;
  int jobs = 1;
  bool allow_unsandboxed = false;
  bool no_sandbox = false;
  bool skip_timed = false;
};

gfxlab::GradeOptions to_grade_options(const Options& o) {
  gfxlab::GradeOptions g;
  g.modules =
      gfxlab::module_numbers(gfxlab::module_registry(), o.modules);  // "1" -> "01"; unknown: UsageError
  std::stringstream tasks(o.tasks);
  for (std::string task; std::getline(tasks, task, ',');)
    if (!task.empty()) g.tasks.push_back(task);
  g.backend = o.backend;
  g.timeout_seconds = o.timeout;
  g.skip_timed = o.skip_timed;
  g.jobs = o.jobs;
  g.sandbox = o.no_sandbox          ? gfxlab::SandboxMode::Off
              : o.allow_unsandboxed ? gfxlab::SandboxMode::Allowed
                                    : gfxlab::SandboxMode::Required;
  g.runner =
      o.runner.empty() ? gfxlab::current_executable().parent_path() / "gfxlab-check" : fs::path(o.runner);
  if (!fs::is_regular_file(g.runner))
    throw gfxlab::UsageError("no check runner at " + fs::absolute(g.runner).string() +
                             " (build the gfxlab-check target, or name one with --runner)");
  // Real paths: the sandbox binds them at the same place, which a symlinked directory on the way
  // (a build directory that is a link) would not be.
  g.runner = fs::canonical(g.runner);
  g.student_dir = o.student_dir.empty() ? fs::path() : fs::weakly_canonical(fs::absolute(o.student_dir));
  return g;
}

/// The modules as this grader judges them: their checks built here, or read from the expectations
/// folder (--expectations, or data/expected/ in the handout's grader, which builds none).
gfxlab::ModuleList judged_modules(const Options& o) {
#if defined(GFXLAB_CHECKS_FROM_FILES)
  const fs::path dir = o.expectations.empty() ? gfxlab::default_expectations_dir() : fs::path(o.expectations);
#else
  const fs::path dir = o.expectations;
#endif
  if (dir.empty()) return gfxlab::module_registry();
  return gfxlab::with_expectations_from(gfxlab::module_registry(), dir);
}

int grade(const Options& o) {
  const gfxlab::GradeOptions options = to_grade_options(o);
  const std::vector<gfxlab::Check> checks = gfxlab::select_checks(judged_modules(o), options);
  std::cout << "grading " << checks.size() << " checks (runner " << options.runner.string() << ", backend "
            << o.backend << ", " << o.jobs << " job" << (o.jobs == 1 ? "" : "s") << ", " << o.timeout
            << " s per check)\n";
  const gfxlab::GradeRun run = gfxlab::grade(checks, options, std::cout);
  std::cout << "\n";
  gfxlab::print_summary(run, gfxlab::module_registry(), std::cout);
  const fs::path dir = o.out_dir;
  gfxlab::write_results_json(dir / "results.json", run, gfxlab::module_registry());
  gfxlab::write_report_html(dir / "report.html", run, gfxlab::module_registry());
  std::cout << "wrote " << (dir / "results.json").string() << " and " << (dir / "report.html").string()
            << "\n";
  return 0;
}

/// `gfxlab-grade build`: exit 0 with the runner built, 1 when the submission did not build (the reason
/// and the student's diagnostics on stdout and in --log), 2 when the kit is missing or wrong (the
/// instructor's error, not the submission's).
int build(const gfxlab::BuildOptions& options, const std::string& log_file) {
  std::cout << "building the check runner from " << options.student_dir.string() << " in the sandbox\n";
  gfxlab::BuildResult result;
  try {
    result = gfxlab::build_runner(options, std::cout);
  } catch (const gfxlab::InputError& e) {
    std::cerr << "gfxlab-grade build: " << e.what() << "\n";
    return 2;
  }
  std::cout << result.headline << "\n";
  if (!result.ok) std::cout << result.log;
  if (!log_file.empty()) std::ofstream(log_file) << result.log;
  if (result.ok) std::cout << "wrote " << result.runner.string() << "\n";
  return result.ok ? 0 : 1;
}

/// `gfxlab-grade expectations --out DIR [--modules 03,07]`.
int write_expectations(const std::string& dir, const std::string& module_list) {
  const std::vector<std::string> numbers = gfxlab::module_numbers(gfxlab::module_registry(), module_list);
  gfxlab::ModuleList modules;
  for (const gfxlab::ModuleEntry& entry : gfxlab::module_registry())
    if (numbers.empty() || std::find(numbers.begin(), numbers.end(), entry.number) != numbers.end())
      modules.push_back(entry);
  const auto files = gfxlab::write_expectations(modules, dir);
  std::cout << "wrote " << files.size() << " expectation files into " << dir << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"gfxlab-grade: the autograder (every check in its own sandboxed child process)"};
  Options o;
  app.add_option("--modules", o.modules, "comma-separated modules (default: all)");
  app.add_option("--tasks", o.tasks,
                 "comma-separated tasks, as their TODOs name them (default: all): 01.1,01.3");
  app.add_option("--backend", o.backend, "cpu, gl or both")
      ->check(CLI::IsMember({"cpu", "gl", "both"}))
      ->capture_default_str();
  app.add_option("--out,-o", o.out_dir, "directory for results.json and report.html")->capture_default_str();
  app.add_option("--timeout", o.timeout, "seconds per check (a check may set its own)")
      ->check(CLI::Range(0.1, 3600.0))
      ->capture_default_str();
  app.add_option("--jobs,-j", o.jobs, "checks run at once")->check(CLI::Range(1, 64))->capture_default_str();
  app.add_option("--runner", o.runner,
                 "the check runner built with the student's code (default: gfxlab-check "
                 "beside this binary)");
  app.add_option("--student-dir", o.student_dir, "the student's directory (GLSL read at run time)")
      ->capture_default_str();
  app.add_flag("--allow-unsandboxed", o.allow_unsandboxed,
               "where bubblewrap cannot start, grade with plain child processes (recorded in results.json)");
  app.add_flag("--no-sandbox", o.no_sandbox, "plain child processes even where bubblewrap works");
  app.add_flag("--skip-timed", o.skip_timed,
               "leave out the checks that set their own time limit (their workload is sized for a Release "
               "build: a sanitizer build's grade)");

  app.add_option(
      "--expectations", o.expectations,
      "judge the checks written in this folder (gfxlab-grade expectations) instead of building them");

  gfxlab::BuildOptions b;
  std::string build_log;
  CLI::App* build_app = app.add_subcommand("build", "build a submission's check runner in the sandbox");
  build_app->add_option("--kit", b.kit, "the build kit (the gfxlab-check-kit target; gradescope/setup.sh)")
      ->required();
  build_app->add_option("--student-dir", b.student_dir, "the submission, laid out like assignments/")
      ->required();
  build_app->add_option("--out", b.out_dir, "directory for gfxlab-check and its objects (emptied)")
      ->required();
  build_app->add_option("--timeout", b.timeout_seconds, "seconds for the whole build")
      ->check(CLI::Range(1.0, 7200.0))
      ->capture_default_str();
  build_app->add_option("--unit-timeout", b.unit_timeout_seconds, "seconds for one compile (or the link)")
      ->check(CLI::Range(1.0, 7200.0))
      ->capture_default_str();
  build_app->add_option("--jobs,-j", b.jobs, "compiles at once")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  build_app->add_option("--log", build_log, "also write the student's diagnostics to this file");
  std::string expectations_out;
  CLI::App* expectations_app = app.add_subcommand(
      "expectations", "write every visible check's expectation as files (the handout's grader)");
  expectations_app
      ->add_option("--out", expectations_out, "the folder to write into (data/expected/ of a handout)")
      ->required();
  std::string expectations_modules;
  expectations_app->add_option("--modules", expectations_modules, "comma-separated modules (default: all)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::ParseError& e) {
    std::cerr << "gfxlab-grade: " << e.what() << "\nrun 'gfxlab-grade --help' for usage\n";
    return 2;
  }
  try {
    if (build_app->parsed()) return build(b, build_log);
    if (expectations_app->parsed()) return write_expectations(expectations_out, expectations_modules);
    return grade(o);
  } catch (const gfxlab::UsageError& e) {
    std::cerr << "gfxlab-grade: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "gfxlab-grade: " << e.what() << "\n";
    return 1;
  }
}
