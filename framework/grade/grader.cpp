#include "grade/grader.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <fstream>
#include <iomanip>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "core/errors.h"
#include "core/paths.h"
#include "grade/artifact_io.h"
#include "grade/sandbox.h"

namespace gfxlab {

namespace {

namespace fs = std::filesystem;

/// Goldens read once, before any child runs, so a child cannot change what it is judged against.
class GoldenStore {
 public:
  void load(const std::string& relative) {
    if (images_.count(relative)) return;
    const fs::path path = project_root() / relative;
    std::ifstream in(path, std::ios::binary);
    if (!in) return;  // judge() reports the missing golden
    bytes_[relative] = std::string(std::istreambuf_iterator<char>(in), {});
    images_.emplace(relative, read_png(path));
  }
  const Image& golden(const std::string& relative) const {
    auto it = images_.find(relative);
    if (it == images_.end())
      throw InputError(relative + ": golden image missing (looked in " +
                       (project_root() / relative).string() +
                       "; an instructor makes it with `gfxlab grade --update-golden`)");
    return it->second;
  }
  /// Puts back any golden whose file changed while checks ran; returns the ones it restored.
  std::vector<std::string> restore_changed() const {
    std::vector<std::string> restored;
    for (const auto& [relative, bytes] : bytes_) {
      const fs::path path = project_root() / relative;
      std::ifstream in(path, std::ios::binary);
      const std::string now = in ? std::string(std::istreambuf_iterator<char>(in), {}) : std::string();
      if (now == bytes) continue;
      std::ofstream(path, std::ios::binary) << bytes;
      restored.push_back(relative);
    }
    return restored;
  }

 private:
  std::map<std::string, Image> images_;
  std::map<std::string, std::string> bytes_;
};

/// One check's view of the goldens: its module's, by name.
class CheckGoldens final : public JudgeContext {
 public:
  CheckGoldens(const GoldenStore& store, std::string folder) : store_(store), folder_(std::move(folder)) {}
  const Image& golden(const std::string& name) const override {
    return store_.golden(golden_path(folder_, name));
  }

 private:
  const GoldenStore& store_;
  std::string folder_;
};

/// `v` with `digits` significant digits: "3", "2.5", "0.123".
std::string format_number(double v, int digits = 3) {
  std::ostringstream s;
  s << std::setprecision(digits) << v;
  return s.str();
}

/// The most a visible check's failure shows of what the code under test said (its stderr, an
/// exception's message): enough to see an assertion or a message, too little to carry a file out.
constexpr std::size_t kExcerptBytes = 400;

/// What the student sees of `said` (text the code under test chose): for a visible check its first
/// kExcerptBytes, control bytes shown as '?'; for a hidden one nothing (it would leak what the check
/// holds, or what the code read).
std::string excerpt(const Check& check, const std::string& said) {
  if (check.visibility != Visibility::Visible) return "";
  std::string shown = said.substr(0, kExcerptBytes);
  for (char& c : shown)
    if ((static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t') || c == 0x7f) c = '?';
  return shown;
}

Verdict failed(const std::string& message) {
  Verdict v;
  v.output = message;
  v.error = 1;
  v.error_unit = "fraction of pixels wrong";
  return v;
}

/// Where a sandboxed child sees the check runner: a path that names no host directory, so that the
/// sandbox's command lines (its PID 1's too) show none.
const char* const kRunnerInSandbox = "/gfxlab/gfxlab-check";

/// What every child may see: the check runner (at kRunnerInSandbox), the framework's shaders and the
/// student's directory (its GLSL); each check adds its own files. The child resolves them from the
/// same project root.
SandboxView base_view(const GradeOptions& options) {
  SandboxView view;
  view.placed[kRunnerInSandbox] = options.runner;
  view.read_only = {project_root() / "shaders"};
  if (!options.student_dir.empty()) view.read_only.push_back(options.student_dir);
  view.environment["GFXLAB_ROOT"] = project_root().string();
  for (const char* name : {"ASAN_OPTIONS", "UBSAN_OPTIONS", "LSAN_OPTIONS", "LP_NUM_THREADS"}) {
    const char* value = std::getenv(name);
    if (!value) continue;
    view.environment[name] = value;
    // A sanitizer's suppressions file (sanitizer builds' tests) must be readable in the sandbox too.
    const std::string text = value;
    if (const std::size_t at = text.find("suppressions="); at != std::string::npos) {
      const std::size_t start = at + std::string("suppressions=").size();
      view.read_only.push_back(text.substr(start, text.find(':', start) - start));
    }
  }
  return view;
}

/// Where a sandboxed child sees the file of what the grader made for its check (Check::given).
const char* const kGivenInSandbox = "/gfxlab/given";

/// The child's command line: the runner (where the sandbox shows it, when `sandboxed`), the check's
/// name, the file of what the grader made for it (`given`, or none when empty) and its inputs.
std::vector<std::string> runner_command(const GradeOptions& options, const Check& check, bool sandboxed,
                                        const fs::path& given) {
  std::vector<std::string> argv = {sandboxed ? kRunnerInSandbox : options.runner.string(), check.name};
  if (!given.empty())
    argv.push_back("--given=" + (sandboxed ? std::string(kGivenInSandbox) : given.string()));
  for (const auto& [name, value] : check.inputs) {
    std::ostringstream s;
    s.precision(17);
    s << name << "=" << value;
    argv.push_back(s.str());
  }
  return argv;
}

/// Runs one check in a child (slot `slot` of the running jobs) and judges what it sent.
CheckResult run_isolated(const Check& check, const GradeOptions& options, const GoldenStore& goldens,
                         const SandboxView* base, int slot) {
  CheckResult result;
  result.check = check;
  ChildLimits limits;
  limits.timeout_seconds = check.timeout_seconds > 0 ? check.timeout_seconds : options.timeout_seconds;
  limits.address_space_bytes = options.address_space_bytes;
  result.limit_seconds = limits.timeout_seconds;
  SandboxView view;
  if (base) {
    view = *base;
    for (const std::string& file : check.files) view.read_only.push_back(project_root() / file);
  }
  // Plain children (no sandbox) work in a scratch folder of their own.
  const fs::path scratch =
      fs::temp_directory_path() / ("gfxlab-check-" + std::to_string(getpid()) + "-" + std::to_string(slot));
  std::error_code ec;
  if (!base) fs::create_directories(scratch, ec);
  // What the grader makes for the check with the references, in a file the child reads.
  fs::path given;
  if (check.given) {
    try {
      given = fs::temp_directory_path() /
              ("gfxlab-given-" + std::to_string(getpid()) + "-" + std::to_string(slot) + ".bin");
      write_text_file(given, encode_artifact(check.name, check.given()));
      if (base) view.placed[kGivenInSandbox] = given;
    } catch (const std::exception& e) {
      if (!base) fs::remove_all(scratch, ec);
      result.outcome = "no input";
      result.verdict = failed(std::string("the grader could not make this check's input: ") + e.what());
      return result;
    }
  }
  const ChildOutcome outcome = run_child(runner_command(options, check, base != nullptr, given),
                                         base ? &view : nullptr, limits, slot, base ? "" : scratch.string());
  if (!base) fs::remove_all(scratch, ec);
  if (!given.empty()) fs::remove(given, ec);
  result.seconds = outcome.seconds;

  const bool exited = outcome.status == ChildOutcome::Status::Exited;
  if (exited && (outcome.exit_code == 0 || outcome.exit_code == 3)) {
    try {
      const ChildResult sent = decode_result(outcome.result, check.name);
      if (sent.is_error) {
        result.outcome = "threw an exception";
        const std::string said = excerpt(check, sent.error);
        result.verdict = failed("the code under test threw an exception" + (said.empty() ? "" : ": " + said));
      } else if (outcome.exit_code != 0) {
        throw InputError("the check runner sent a result but exited with status 3");
      } else {
        const Artifact& artifact = sent.artifact;
        if (auto it = artifact.values.find("ms"); it != artifact.values.end()) result.render_ms = it->second;
        result.verdict = check.judge(artifact, CheckGoldens(goldens, check.folder));
        result.verdict.score = std::clamp(result.verdict.score, 0.0, check.points);
        result.outcome = "ok";
      }
    } catch (const std::exception& e) {
      result.verdict = failed(std::string("could not judge the result: ") + e.what());
      result.outcome = "bad result";
    }
  } else {
    result.outcome = outcome.describe();
    std::string message = "the code under test " + outcome.describe();
    if (outcome.status == ChildOutcome::Status::TimedOut)
      message += " (an endless loop? the limit is " + format_number(limits.timeout_seconds) + " s)";
    if (outcome.status == ChildOutcome::Status::FailedToStart)
      message += ": the check runner " + options.runner.string() + " could not be run";
    result.verdict = failed(message);
  }
  if (const std::string said = excerpt(check, outcome.stderr_text); result.outcome != "ok" && !said.empty())
    result.verdict.output += "\nwhat it printed on stderr (the first " + std::to_string(kExcerptBytes) +
                             " bytes at most):\n" + said;
  if (result.near_limit())
    result.verdict.output += "\nnote: this check took " + format_number(result.seconds) + " s of its " +
                             format_number(limits.timeout_seconds) + " s limit";
  return result;
}

}  // namespace

double GradeRun::score() const {
  double total = 0;
  for (const CheckResult& r : results) total += r.verdict.score;
  return total;
}

double GradeRun::max_score() const {
  double total = 0;
  for (const CheckResult& r : results) total += r.check.points;
  return total;
}

bool CheckResult::near_limit() const {
  return limit_seconds > 0 && seconds >= 0.8 * limit_seconds;
}

std::vector<Check> select_checks(const ModuleList& modules, const GradeOptions& options) {
  const auto listed = [](const std::vector<std::string>& list, const std::string& item) {
    return list.empty() || std::find(list.begin(), list.end(), item) != list.end();
  };
  // A task's id begins with its module's number ("01.2"): a module none of whose tasks is asked for
  // makes no checks at all.
  const auto has_a_task_asked_for = [&](const ModuleEntry& module) {
    return options.tasks.empty() ||
           std::any_of(options.tasks.begin(), options.tasks.end(),
                       [&](const std::string& t) { return t.rfind(module.number + ".", 0) == 0; });
  };
  std::vector<Check> selected;
  std::set<std::string> tasks_found;
  for (const ModuleEntry& module : modules) {
    if (!listed(options.modules, module.number) || !has_a_task_asked_for(module)) continue;
    for (Check& check : module.checks()) {
      if (!listed(options.tasks, check.task)) continue;
      tasks_found.insert(check.task);
      if (options.backend != "both" && check.backend != options.backend) continue;
      if (options.skip_timed && check.timeout_seconds > 0) continue;
      const bool goldens_present = std::all_of(
          check.goldens.begin(), check.goldens.end(),
          [&](const std::string& g) { return fs::exists(project_root() / golden_path(module.folder, g)); });
      if (check.visibility == Visibility::Hidden && !goldens_present) continue;  // the student handout
      selected.push_back(std::move(check));
    }
  }
  for (const std::string& task : options.tasks)
    if (!tasks_found.count(task))
      throw UsageError("no task " + task +
                       " among the modules graded (a task is named as its TODO is: 01.2)");
  return selected;
}

GradeRun grade(const std::vector<Check>& checks, const GradeOptions& options, std::ostream& progress) {
  GradeRun run;
  const auto start = std::chrono::steady_clock::now();
#if defined(GFXLAB_SANITIZER_BUILD)
  // No RLIMIT_AS under AddressSanitizer (it reserves terabytes of shadow): cap allocations instead,
  // so a runaway allocation still fails as std::bad_alloc in the child. No leak check in the child:
  // LeakSanitizer stops the process's threads with ptrace, which the sandbox's unprivileged user in
  // its own namespaces may not do ("LeakSanitizer has encountered a fatal error"); the sanitizer
  // build's in-process tests still check the same code for leaks. A crash stays the signal it was
  // (handle_segv=0 ...), so the check says "crashed: SIGSEGV" as it does in a regular build.
  const std::string asan =
      "allocator_may_return_null=1:detect_leaks=0:handle_segv=0:handle_sigbus=0:handle_sigfpe=0:"
      "handle_sigill=0:handle_abort=0:max_allocation_size_mb=" +
      std::to_string(options.address_space_bytes >> 20);
  const char* old = std::getenv("ASAN_OPTIONS");
  setenv("ASAN_OPTIONS", (old && *old ? std::string(old) + ":" + asan : asan).c_str(), 1);
#endif
  const SandboxView base = base_view(options);
  std::string why;
  run.sandboxed =
      options.sandbox != SandboxMode::Off && sandbox_works(base, {kRunnerInSandbox, "--probe"}, why);
  if (!run.sandboxed && options.sandbox == SandboxMode::Required)
    throw SandboxUnavailable("cannot grade in a sandbox here: " + why +
                             ".\nWithout it a submission could read the expected results and change the "
                             "scores; rerun with --allow-unsandboxed only on a machine you trust the "
                             "submission with, and the results will say it ran unsandboxed.");
  if (!run.sandboxed) {
    run.notes.push_back(options.sandbox == SandboxMode::Off
                            ? "UNSANDBOXED: the sandbox was switched off (--no-sandbox): checks ran as plain "
                              "child processes (limits still applied; files, network and lingering processes "
                              "not contained)"
                            : "UNSANDBOXED: " + why +
                                  "; checks ran as plain child processes (--allow-unsandboxed; limits still "
                                  "applied; files, network and lingering processes not contained)");
    progress << "WARNING: " << run.notes.back() << "\n";
  }
  GoldenStore goldens;
  for (const Check& check : checks)
    for (const std::string& g : check.goldens) goldens.load(golden_path(check.folder, g));

  run.results.resize(checks.size());
  std::atomic<std::size_t> next{0};
  std::mutex print;
  std::size_t finished = 0;
  auto worker = [&](int slot) {
    for (std::size_t i = next++; i < checks.size(); i = next++) {
      CheckResult result = run_isolated(checks[i], options, goldens, run.sandboxed ? &base : nullptr, slot);
      std::lock_guard<std::mutex> lock(print);
      ++finished;
      const bool passed = result.verdict.score >= checks[i].points && checks[i].points > 0;
      progress << "[" << std::setw(3) << finished << "/" << checks.size() << "] " << std::left
               << std::setw(44) << checks[i].name << std::right << " " << (passed ? "pass" : "FAIL") << "  "
               << format_number(result.verdict.score, 4) << "/" << format_number(checks[i].points, 4) << "  ("
               << std::fixed << std::setprecision(2) << result.seconds << " s)" << std::defaultfloat;
      if (result.outcome != "ok") progress << "  " << result.outcome;
      if (result.near_limit()) progress << "  NEAR THE TIME LIMIT";
      progress << std::endl;
      run.results[i] = std::move(result);
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < std::max(1, options.jobs); ++j) threads.emplace_back(worker, j);
  for (std::thread& t : threads) t.join();

  for (const std::string& g : goldens.restore_changed())
    run.notes.push_back("a check changed the golden " + g + "; it was restored and scores used the original");
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

}  // namespace gfxlab
