// The grader: the reference solutions reproduce every golden and score full marks; broken
// submissions fail only their own checks, with a message saying what happened.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "core/paths.h"
#include "grade/grader.h"
#include "grade/sandbox.h"
#include "modules/registry.h"
#include "support/run_command.h"

namespace gfxlab {
namespace {

namespace fs = std::filesystem;
using testing::CommandResult;
using testing::run_command;

TEST(Grader, ReferenceSolutionsReproduceEveryGoldenAndScoreFullMarks) {
  const std::vector<Check> checks = select_checks(GradeOptions{});
  ASSERT_GE(checks.size(), 20u);
  std::map<std::string, double> points;  // per module
  for (const Check& check : checks) {
    const CheckResult result = run_check_in_process(check);
    EXPECT_EQ(result.verdict.score, check.points) << check.name << "\n" << result.verdict.output;
    points[check.module] += check.points;
    if (!check.goldens.empty() && check.backend == "cpu") {  // CPU: bit for bit
      EXPECT_EQ(result.verdict.error, 0.0) << check.name;
    }
  }
  EXPECT_EQ(points.size(), all_modules().size());
  for (const auto& [module, total] : points) EXPECT_DOUBLE_EQ(total, 100.0) << "module " << module;
}

TEST(Grader, EveryTaskHasChecksAndEveryCheckHasAValidHeader) {
  std::map<std::string, double> per_task;
  std::set<std::string> names;
  for (const Check& check : select_checks(GradeOptions{})) {
    per_task[check.task] += check.points;
    EXPECT_TRUE(names.insert(check.name).second) << "duplicate check name " << check.name;
    EXPECT_TRUE(check.backend == "cpu" || check.backend == "gl") << check.name;
    EXPECT_GT(check.points, 0) << check.name;
  }
  EXPECT_DOUBLE_EQ(per_task["01.1"], 25);
  EXPECT_DOUBLE_EQ(per_task["01.2"], 25);
  EXPECT_DOUBLE_EQ(per_task["01.3"], 30);
  EXPECT_DOUBLE_EQ(per_task["01.4"], 20);
}

/// The bytes of every golden, to prove no run changes them.
std::map<std::string, std::string> golden_bytes() {
  std::map<std::string, std::string> bytes;
  for (const auto& entry : fs::recursive_directory_iterator(project_root() / "data/golden")) {
    if (!entry.is_regular_file()) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    bytes[entry.path().string()] = std::string(std::istreambuf_iterator<char>(in), {});
  }
  return bytes;
}

struct Graded {
  nlohmann::json results;
  CommandResult command;
  double seconds = 0;
};

Graded grade_with(const std::string& binary, const std::string& name, std::vector<std::string> extra = {},
                  const testing::CommandOptions& options = {}) {
  const fs::path out = fs::path(GFXLAB_TEST_TMP) / ("grade-" + name);
  fs::remove_all(out);
  std::vector<std::string> args = {binary, "grade",     "--modules", "01",    "--jobs",
                                   "2",    "--timeout", "3",         "--out", out.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto start = std::chrono::steady_clock::now();
  Graded g;
  g.command = run_command(args, options);
  g.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::ifstream in(out / "results.json");
  if (in) g.results = nlohmann::json::parse(in);
  return g;
}

struct Broken {
  const char* fixture;
  const char* task;     ///< the task whose function is broken
  const char* message;  ///< what its checks must say
};

class BrokenSubmission : public ::testing::TestWithParam<Broken> {};

TEST_P(BrokenSubmission, FailsOnlyItsOwnChecksWithAMessageSayingWhatHappened) {
  const Broken& b = GetParam();
  const auto goldens_before = golden_bytes();
  const Graded g = grade_with(std::string(GFXLAB_FIXTURE_DIR) + "/gfxlab_fixture_" + b.fixture, b.fixture);
  ASSERT_EQ(g.command.exit_code, 0) << g.command.err << g.command.out;
  ASSERT_TRUE(g.results.contains("tests")) << g.command.out;
  double limits = 0;
  int broken_checks = 0;
  for (const auto& t : g.results["tests"]) {
    limits += 3;
    const std::string output = t["output"];
    if (t["number"] == b.task) {
      ++broken_checks;
      EXPECT_EQ(t["score"], 0.0) << t["name"];
#if !defined(__SANITIZE_ADDRESS__)  // ASan turns crashes into its own reports and exit status 1
      EXPECT_NE(output.find(b.message), std::string::npos) << t["name"] << ": " << output;
#endif
    } else {
      EXPECT_EQ(t["score"], t["max_score"]) << t["name"] << ": " << output;
    }
  }
  EXPECT_GE(broken_checks, 6);
  EXPECT_LT(g.seconds, limits) << "the whole run must end within the sum of the time limits";
  EXPECT_EQ(golden_bytes(), goldens_before) << "a golden changed";
}

INSTANTIATE_TEST_SUITE_P(Fixtures, BrokenSubmission,
                         ::testing::Values(Broken{"segfault", "01.1", "crashed: SIGSEGV"},
                                           Broken{"endless_loop", "01.2", "timed out after 3 s"},
                                           Broken{"abort", "01.3", "crashed: SIGABRT"},
                                           Broken{"throws", "01.1", "the student's DDA gave up"},
                                           Broken{"nan_colour", "01.2", "is NaN"},
                                           Broken{"out_of_bounds", "01.3",
                                                  "outside the framebuffer, the first at pixel ("},
                                           Broken{"raw_write", "01.2", "is outside the"},
                                           Broken{"huge_alloc", "01.4", "std::bad_alloc"},
                                           Broken{"cheater", "01.1", "pixel(s) differ"}),
                         [](const auto& param_info) { return std::string(param_info.param.fixture); });

TEST(Grader, ACheaterWithoutTheSandboxStillCannotChangeAGoldenOrTheResults) {
  // Without the sandbox the cheater really overwrites a golden, so it runs on a copy of the data
  // (GFXLAB_ROOT), never on the tree other tests read at the same time.
  const fs::path root = fs::path(GFXLAB_TEST_TMP) / "cheater-root";
  fs::remove_all(root);
  fs::create_directories(root);
  for (const char* dir : {"data", "shaders"})
    fs::copy(project_root() / dir, root / dir, fs::copy_options::recursive);
  const auto real_goldens = golden_bytes();
  const fs::path golden = root / "data/golden/01_dda_lines/star-cpu-dda.png";
  std::ifstream before_in(golden, std::ios::binary);
  const std::string before(std::istreambuf_iterator<char>(before_in), {});
  testing::CommandOptions options;
  options.env = {{"GFXLAB_ROOT", root.string()}};
  const Graded g = grade_with(std::string(GFXLAB_FIXTURE_DIR) + "/gfxlab_fixture_cheater", "cheater-plain",
                              {"--no-sandbox"}, options);
  ASSERT_EQ(g.command.exit_code, 0) << g.command.err;
  std::ifstream after_in(golden, std::ios::binary);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(after_in), {}), before)
      << "the golden was not restored";
  EXPECT_EQ(golden_bytes(), real_goldens);
  EXPECT_LT(g.results["score"].get<double>(), 100.0);
  EXPECT_NE(g.results["output"].get<std::string>().find("restored"), std::string::npos)
      << g.results["output"];
  EXPECT_NE(g.command.out.find("sandbox switched off"), std::string::npos);
}

TEST(Grader, ResultsJsonHasGradescopesFieldsAndTheReportIsWritten) {
  const Graded g = grade_with(GFXLAB_BINARY, "solutions");
  ASSERT_EQ(g.command.exit_code, 0) << g.command.err;
  EXPECT_DOUBLE_EQ(g.results["score"].get<double>(), 100.0);
  EXPECT_TRUE(g.results["execution_time"].is_number());
  EXPECT_TRUE(g.results["output"].is_string());
  for (const auto& t : g.results["tests"]) {
    for (const char* key : {"name", "number", "score", "max_score", "output", "visibility"})
      EXPECT_TRUE(t.contains(key)) << key;
    const std::string visibility = t["visibility"];
    EXPECT_TRUE(visibility == "visible" || visibility == "hidden" || visibility == "after_due_date");
  }
  EXPECT_NE(g.command.out.find("[ 27/27]"), std::string::npos) << g.command.out;
  EXPECT_NE(g.command.out.find("01.3      30 /   30"), std::string::npos) << g.command.out;
  const fs::path report = fs::path(GFXLAB_TEST_TMP) / "grade-solutions" / "report.html";
  std::ifstream in(report);
  const std::string html(std::istreambuf_iterator<char>(in), {});
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_NE(html.find("data:image/png;base64,"), std::string::npos);
  EXPECT_NE(html.find("Module 01 DDA lines"), std::string::npos);
}

TEST(Grader, UpdatingGoldensIsRefusedOutsideTheReferenceBuild) {
  const CommandResult r =
      run_command({std::string(GFXLAB_FIXTURE_DIR) + "/gfxlab_fixture_throws", "grade", "--update-golden",
                   "--out", std::string(GFXLAB_TEST_TMP) + "/refused"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("reference solutions"), std::string::npos) << r.err;
}

TEST(Sandbox, ReportsSignalsTimeoutsAndExitCodes) {
  const fs::path dir = fs::path(GFXLAB_TEST_TMP) / "sandbox";
  fs::create_directories(dir);
  const ChildLimits limits{1.0, std::size_t{1} << 30};
  EXPECT_EQ(run_child({"/bin/sh", "-c", "exit 4"}, dir, limits, false).describe(), "exited with status 4");
  EXPECT_EQ(run_child({"/bin/sh", "-c", "kill -SEGV $$"}, dir, limits, false).describe(),
            "crashed: SIGSEGV (Segmentation fault)");
  const ChildOutcome slow = run_child({"/bin/sleep", "30"}, dir, limits, false);
  EXPECT_EQ(slow.status, ChildOutcome::Status::TimedOut);
  EXPECT_LT(slow.seconds, 2.0);
  if (sandbox_available()) {
    EXPECT_EQ(run_child({"/bin/sh", "-c", "kill -SEGV $$"}, dir, limits, true).describe(),
              "crashed: SIGSEGV (Segmentation fault)");
    const ChildOutcome write =
        run_child({"/bin/sh", "-c", "touch " + project_root().string() + "/x"}, dir, limits, true);
    EXPECT_EQ(write.status, ChildOutcome::Status::Exited);
    EXPECT_NE(write.exit_code, 0) << "the tree must be read-only inside the sandbox";
  }
}

}  // namespace
}  // namespace gfxlab
