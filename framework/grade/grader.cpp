#include "grade/grader.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <fstream>
#include <iomanip>
#include <mutex>
#include <sstream>
#include <thread>

#include "core/errors.h"
#include "core/paths.h"
#include "grade/artifact_io.h"
#include "grade/sandbox.h"
#include "module/gl_session.h"
#include "module/implementation.h"
#include "modules/registry.h"

namespace gfxlab {

namespace {

namespace fs = std::filesystem;

/// A GL session created only when a check's produce() asks for one.
class LazyProduceContext final : public ProduceContext {
 public:
  GlSession& gl() override {
    if (!session_) session_ = std::make_unique<GlSession>();
    return *session_;
  }

 private:
  std::unique_ptr<GlSession> session_;
};

/// Goldens read once, before any child runs, so a child cannot change what it is judged against.
class GoldenStore final : public JudgeContext {
 public:
  void load(const std::string& relative) {
    if (images_.count(relative)) return;
    const fs::path path = project_root() / relative;
    std::ifstream in(path, std::ios::binary);
    if (!in) return;  // judge() reports the missing golden
    bytes_[relative] = std::string(std::istreambuf_iterator<char>(in), {});
    images_.emplace(relative, read_png(path));
  }
  const Image& golden(const std::string& relative) const override {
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

std::string read_small_file(const fs::path& path, std::size_t limit) {
  std::ifstream in(path, std::ios::binary);
  std::string text(limit, '\0');
  in.read(text.data(), static_cast<std::streamsize>(limit));
  text.resize(static_cast<std::size_t>(in.gcount()));
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text;
}

Verdict failed(const std::string& message) {
  Verdict v;
  v.output = message;
  v.error = 1;
  v.error_unit = "fraction of pixels wrong";
  return v;
}

/// Runs one check in a child and judges what it handed back.
CheckResult run_isolated(const Check& check, const GradeOptions& options, const GoldenStore& goldens,
                         bool sandboxed, int index) {
  CheckResult result;
  result.check = check;
  const fs::path dir =
      fs::temp_directory_path() / ("gfxlab-check-" + std::to_string(getpid()) + "-" + std::to_string(index));
  std::error_code ec;
  fs::remove_all(dir, ec);
  fs::create_directories(dir);
  ChildLimits limits;
  limits.timeout_seconds = check.timeout_seconds > 0 ? check.timeout_seconds : options.timeout_seconds;
  limits.address_space_bytes = options.address_space_bytes;
  const ChildOutcome outcome = run_child(
      {current_executable().string(), "__produce", check.name, dir.string()}, dir, limits, sandboxed);
  result.seconds = outcome.seconds;

  if (outcome.status == ChildOutcome::Status::Exited && outcome.exit_code == 0) {
    try {
      const Artifact artifact = read_artifact(dir);
      if (auto it = artifact.values.find("ms"); it != artifact.values.end()) result.render_ms = it->second;
      result.verdict = check.judge(artifact, goldens);
      result.verdict.score = std::clamp(result.verdict.score, 0.0, check.points);
      result.outcome = "ok";
    } catch (const std::exception& e) {
      result.verdict = failed(std::string("could not judge the result: ") + e.what());
      result.outcome = "bad result";
    }
  } else if (outcome.status == ChildOutcome::Status::Exited && outcome.exit_code == 3) {
    const std::string message = read_small_file(dir / "error.txt", 2000);
    result.outcome = "threw an exception";
    result.verdict = failed("the code under test threw an exception: " + message);
  } else {
    result.outcome = outcome.describe();
    std::string message = "the code under test " + outcome.describe();
    if (outcome.status == ChildOutcome::Status::TimedOut)
      message += " (an endless loop? the limit is " +
                 std::to_string(static_cast<int>(limits.timeout_seconds)) + " s)";
    result.verdict = failed(message);
  }
  fs::remove_all(dir, ec);
  return result;
}

std::string format_points(double v) {
  std::ostringstream s;
  s << std::setprecision(4) << v;
  return s.str();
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

std::vector<Check> select_checks(const GradeOptions& options) {
  std::vector<Check> selected;
  for (const auto& module : all_modules()) {
    const ModuleInfo& info = module->info();
    if (!options.modules.empty() &&
        std::find(options.modules.begin(), options.modules.end(), info.number) == options.modules.end())
      continue;
    for (Check& check : module->checks()) {
      if (options.backend != "both" && check.backend != options.backend) continue;
      const bool goldens_present =
          std::all_of(check.goldens.begin(), check.goldens.end(),
                      [](const std::string& g) { return fs::exists(project_root() / g); });
      if (check.visibility == Visibility::Hidden && !goldens_present) continue;  // the student handout
      selected.push_back(std::move(check));
    }
  }
  return selected;
}

GradeRun grade(const std::vector<Check>& checks, const GradeOptions& options, std::ostream& progress) {
  GradeRun run;
  const auto start = std::chrono::steady_clock::now();
#if defined(__SANITIZE_ADDRESS__)
  // No RLIMIT_AS under AddressSanitizer (it reserves terabytes of shadow): cap allocations instead,
  // so a runaway allocation still fails as std::bad_alloc in the child.
  const std::string asan = "allocator_may_return_null=1:max_allocation_size_mb=" +
                           std::to_string(options.address_space_bytes >> 20);
  const char* old = std::getenv("ASAN_OPTIONS");
  setenv("ASAN_OPTIONS", (old && *old ? std::string(old) + ":" + asan : asan).c_str(), 1);
#endif
  run.sandboxed = options.allow_sandbox && sandbox_available();
  if (!run.sandboxed) {
    run.notes.push_back(
        options.allow_sandbox
            ? "bubblewrap is not available here: checks run as plain child processes (limits still apply)"
            : "sandbox switched off: checks run as plain child processes (limits still apply)");
    progress << "note: " << run.notes.back() << "\n";
  }
  GoldenStore goldens;
  for (const Check& check : checks)
    for (const std::string& g : check.goldens) goldens.load(g);

  run.results.resize(checks.size());
  std::atomic<std::size_t> next{0};
  std::mutex print;
  std::size_t finished = 0;
  auto worker = [&] {
    for (std::size_t i = next++; i < checks.size(); i = next++) {
      CheckResult result = run_isolated(checks[i], options, goldens, run.sandboxed, static_cast<int>(i));
      std::lock_guard<std::mutex> lock(print);
      ++finished;
      const bool passed = result.verdict.score >= checks[i].points && checks[i].points > 0;
      progress << "[" << std::setw(3) << finished << "/" << checks.size() << "] " << std::left
               << std::setw(44) << checks[i].name << std::right << " " << (passed ? "pass" : "FAIL") << "  "
               << format_points(result.verdict.score) << "/" << format_points(checks[i].points) << "  ("
               << std::fixed << std::setprecision(2) << result.seconds << " s)" << std::defaultfloat;
      if (result.outcome != "ok") progress << "  " << result.outcome;
      progress << std::endl;
      run.results[i] = std::move(result);
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < std::max(1, options.jobs); ++j) threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();

  for (const std::string& g : goldens.restore_changed())
    run.notes.push_back("a check changed the golden " + g + "; it was restored and scores used the original");
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

int produce_check(const std::string& name, const fs::path& dir) {
  try {
    for (const auto& module : all_modules()) {
      for (const Check& check : module->checks()) {
        if (check.name != name) continue;
        LazyProduceContext context;
        write_artifact(dir, check.produce(context));
        return 0;
      }
    }
    throw UsageError("no check named '" + name + "'");
  } catch (const std::bad_alloc&) {
    std::ofstream(dir / "error.txt") << "std::bad_alloc: out of memory (the address-space limit is 2 GiB)";
  } catch (const std::exception& e) {
    std::ofstream(dir / "error.txt") << e.what();
  } catch (...) {
    std::ofstream(dir / "error.txt") << "an exception that is not a std::exception";
  }
  return 3;
}

CheckResult run_check_in_process(const Check& check) {
  CheckResult result;
  result.check = check;
  GoldenStore goldens;
  for (const std::string& g : check.goldens) goldens.load(g);
  LazyProduceContext context;
  const Artifact artifact = check.produce(context);
  if (auto it = artifact.values.find("ms"); it != artifact.values.end()) result.render_ms = it->second;
  result.verdict = check.judge(artifact, goldens);
  result.outcome = "ok";
  return result;
}

std::vector<fs::path> update_goldens(const GradeOptions& options) {
  if (!is_reference_build())
    throw UsageError(
        std::string("--update-golden needs a build of the reference solutions (this one is built with "
                    "GFXLAB_IMPL=") +
        student_implementation() + ")");
  std::vector<fs::path> written;
  GradeOptions all = options;
  for (const auto& module : all_modules()) {
    const std::string& number = module->info().number;
    if (!options.modules.empty() &&
        std::find(options.modules.begin(), options.modules.end(), number) == options.modules.end())
      continue;
    LazyProduceContext context;
    for (const Check& check : module->checks()) {
      if (check.goldens.size() != 1) continue;
      if (options.backend != "both" && check.backend != options.backend) continue;
      const Artifact artifact = check.produce(context);
      const auto it = artifact.images.find("actual");
      if (it == artifact.images.end()) continue;
      const fs::path path = project_root() / check.goldens.front();
      write_png(path, it->second);
      written.push_back(path);
    }
  }
  return written;
}

}  // namespace gfxlab
