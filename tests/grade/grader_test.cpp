// The grader (gfxlab-grade, which links no student code) and its check runners: the reference
// solutions reproduce every golden and score full marks; broken submissions fail only their own
// checks, with a message saying what happened; cheating submissions (tests/fixtures/submissions:
// copies, hooks, resources, slow, cheater) score nothing they did not earn, change no file, reach no
// socket and leave no process behind.
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/statvfs.h>
#include <sys/un.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "core/paths.h"
#include "grade/check_runner.h"
#include "grade/sandbox.h"
#include "module_api/implementation.h"
#include "modules/registry.h"
#include "support/build_paths.h"
#include "support/run_command.h"

namespace gfxlab {
namespace {

namespace fs = std::filesystem;
using testing::CommandResult;
using testing::run_command;

std::string fixture(const std::string& name) {
  return testing::fixture_dir() + "/gfxlab_fixture_" + name;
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

/// True when a sandbox starts here (bubblewrap installed, user namespaces allowed).
bool sandbox_here() {
  std::string why;
  return sandbox_works({{testing::runner_binary()}, {}, {}, {}}, {testing::runner_binary(), "--probe"}, why);
}

struct Graded {
  nlohmann::json results;
  CommandResult command;
  double seconds = 0;
  std::map<std::string, const nlohmann::json*> by_name;
};

/// The student directory a runner's GLSL comes from: the reference's solutions/, or a fixture's own
/// folder (as a real submission's; module 01 reads no GLSL), so that its sandbox shows no solution.
std::string student_dir_of(const std::string& runner) {
  const std::string prefix = testing::fixture_dir() + "/gfxlab_fixture_";
  if (runner.rfind(prefix, 0) != 0) return (project_root() / "solutions").string();
  return (project_root() / "tests/fixtures/submissions" / runner.substr(prefix.size())).string();
}

/// Grades with gfxlab-grade and the check runner `runner`: module 01, 2 jobs, 10 s per check unless
/// `extra` says otherwise.
Graded grade_with(const std::string& runner, const std::string& name, std::vector<std::string> extra = {},
                  const testing::CommandOptions& options = {}) {
  const fs::path out = fs::path(testing::test_tmp()) / ("grade-" + name);
  fs::remove_all(out);
  std::vector<std::string> args = {testing::grader_binary(), "--runner", runner,      "--student-dir",
                                   student_dir_of(runner),   "--out",    out.string()};
  if (std::find(extra.begin(), extra.end(), "--modules") == extra.end())
    args.insert(args.end(), {"--modules", "01"});
  for (const char* option : {"--jobs", "--timeout"})
    if (std::find(extra.begin(), extra.end(), option) == extra.end())
      args.insert(args.end(), {option, std::string(option) == "--jobs" ? "2" : "10"});
  args.insert(args.end(), extra.begin(), extra.end());
  const auto start = std::chrono::steady_clock::now();
  Graded g;
  g.command = run_command(args, options);
  g.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::ifstream in(out / "results.json");
  if (in) g.results = nlohmann::json::parse(in);
  if (g.results.contains("tests"))
    for (const auto& t : g.results["tests"]) g.by_name[t["name"]] = &t;
  return g;
}

/// Sum of the tests' maximum scores.
double max_score_of(const Graded& g) {
  double total = 0;
  for (const auto& t : g.results["tests"]) total += t["max_score"].get<double>();
  return total;
}

/// Sum of the tests' scores, and of those of `task`.
double score_of(const Graded& g, const std::string& task = "") {
  double total = 0;
  for (const auto& t : g.results["tests"])
    if (task.empty() || t["number"] == task) total += t["score"].get<double>();
  return total;
}

TEST(Grader, ReferenceSolutionsReproduceEveryGoldenAndScoreFullMarks) {
  // A generous limit: this is about scores, and sanitizer builds run several times slower.
  std::string every_module;
  for (const ModuleEntry& entry : module_registry())
    every_module += (every_module.empty() ? "" : ",") + entry.number;
  std::vector<std::string> options = {"--modules", every_module, "--timeout", "60"};
#if defined(GFXLAB_SANITIZER_BUILD)
  // Under the sanitizers the CPU checks only: the C++ they watch (a GL check's work is Mesa's, which
  // they do not instrument). Every check, GL too, is graded once in Release: scripts/test.sh's main
  // job holds the same (full marks, CPU images bit for bit, 100 points a module). Nor the checks with
  // their own time limit: their workload is sized for it in Release (module 11's 60,000 operations
  // took 4.5 s of their 10 here alone, and ran out of them beside two other tests in CI).
  options.insert(options.end(), {"--backend", "cpu", "--skip-timed"});
  const bool every_check = false;
#else
  const bool every_check = true;
#endif
  const Graded g = grade_with(testing::runner_binary(), "reference-all", options);
  ASSERT_EQ(g.command.exit_code, 0) << g.command.err << g.command.out;
  ASSERT_TRUE(g.results.contains("tests")) << g.command.out;
  std::map<std::string, double> per_module;
  for (const auto& t : g.results["tests"]) {
    const std::string name = t["name"];
    EXPECT_EQ(t["score"], t["max_score"]) << name << "\n" << t["output"].get<std::string>();
    per_module[name.substr(0, 2)] += t["max_score"].get<double>();
    if (name.size() > 5 && name.substr(name.size() - 5) == "(cpu)") {  // CPU images: bit for bit
      EXPECT_EQ(t["extra_data"]["error"].get<double>(), 0.0) << name;
    }
  }
  EXPECT_EQ(per_module.size(), module_registry().size());
  if (every_check) {
    for (const auto& [module, total] : per_module) EXPECT_DOUBLE_EQ(total, 100.0) << "module " << module;
  }
  EXPECT_TRUE(g.results["extra_data"]["sandboxed"].get<bool>() || !sandbox_here());
}

TEST(Grader, ExpectationFilesJudgeAsTheBuiltJudgesAndABadOneIsNamed) {
  // Modules 03 (named values), 07 (values on what the grader gives, raster and image checks).
  const fs::path dir = fs::path(testing::test_tmp()) / "expectations";
  fs::remove_all(dir);
  const auto written =
      run_command({testing::grader_binary(), "expectations", "--out", dir.string(), "--modules", "03,07"});
  ASSERT_EQ(written.exit_code, 0) << written.all();
  const std::vector<std::string> modules = {"--modules", "03,07", "--timeout", "60"};
  const Graded built = grade_with(testing::runner_binary(), "built-judges", modules);
  std::vector<std::string> from_files = modules;
  from_files.insert(from_files.end(), {"--expectations", dir.string()});
  const Graded read = grade_with(testing::runner_binary(), "file-judges", from_files);
  ASSERT_EQ(read.command.exit_code, 0) << read.command.all();
  std::size_t visible = 0;
  for (const auto& [name, t] : built.by_name) {
    if ((*t)["visibility"] != "visible") {
      EXPECT_EQ(read.by_name.count(name), 0u) << name << ": a hidden check is not in the files";
      continue;
    }
    ++visible;
    ASSERT_EQ(read.by_name.count(name), 1u) << name;
    EXPECT_EQ((*read.by_name.at(name))["score"], (*t)["score"]) << name;
    EXPECT_EQ((*read.by_name.at(name))["output"], (*t)["output"]) << name;
  }
  EXPECT_EQ(read.by_name.size(), visible);
  EXPECT_GT(visible, 30u);

  // A broken file: the grade stops, naming it.
  const fs::path broken = dir / "03_barycentrics.json";
  std::ofstream(broken) << "{\"format\": \"gfxlab expectations 1\", \"checks\": [{\"name\": 3}]}";
  const Graded bad = grade_with(testing::runner_binary(), "bad-judges", from_files);
  EXPECT_NE(bad.command.exit_code, 0);
  EXPECT_NE(bad.command.err.find(broken.string()), std::string::npos) << bad.command.all();
  fs::remove(broken);
  const Graded missing = grade_with(testing::runner_binary(), "missing-judges", from_files);
  EXPECT_NE(missing.command.exit_code, 0);
  EXPECT_NE(missing.command.err.find("no expectations for module 03"), std::string::npos)
      << missing.command.all();
}

TEST(Grader, TheRunnerHoldsNoExpectationAndTheGraderNoStudentCode) {
  // An expected-art row of 01.3 and a message only a judge writes must not be in the runner's bytes;
  // the student's functions must not be in the grader's symbols.
  auto bytes_of = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string runner = bytes_of(testing::runner_binary()), grader = bytes_of(testing::grader_binary());
  ASSERT_FALSE(runner.empty());
  ASSERT_FALSE(grader.empty());
  for (const std::string& expectation :
       {std::string("#.############.."), std::string("pixel(s) differ from the golden by more than"),
        std::string("pixel(s) differ ('#' drawn, '.' not; top row first)")}) {
    EXPECT_EQ(runner.find(expectation), std::string::npos) << "the runner holds '" << expectation << "'";
    EXPECT_NE(grader.find(expectation), std::string::npos) << "the grader lacks '" << expectation << "'";
  }
  const CommandResult symbols = run_command({"nm", "-C", testing::grader_binary()});
  if (symbols.exit_code == 0) {
    for (const char* student : {"dda_lines::draw_line_dda", "triangles::edge_function",
                                "shading::phong_specular", "keyframing::slerp", "student_implementation"})
      EXPECT_EQ(symbols.out.find(student), std::string::npos) << "the grader links " << student;
  }
}

/// The per-check limit of the broken submissions' runs: short, so an endless loop costs little, but with
/// room for a loaded machine and the sanitizer build, which runs GL checks several times slower.
#if defined(GFXLAB_SANITIZER_BUILD)
constexpr double kBrokenTimeout = 8;
#else
constexpr double kBrokenTimeout = 4;
#endif

struct Broken {
  const char* fixture;
  const char* task;     ///< the task whose function is broken
  const char* message;  ///< what its checks must say
  /// What they may say instead in the sanitizer build, where the sanitizer can stop the fault first
  /// (null: nothing else). The Gradescope tests see `message` for these in a Release build.
  const char* sanitizer_message = nullptr;
  /// Whether `message` is the code's own words (an exception's message, what it printed), which only a
  /// visible check shows: a hidden one says what happened to the code, not what it said.
  bool the_codes_words = false;

  bool says_what_happened(const std::string& output, bool visible) const {
    const bool what_happened_only = output.rfind("the code under test", 0) == 0;
    if (!visible && the_codes_words) return what_happened_only && output.find(message) == std::string::npos;
#if defined(GFXLAB_SANITIZER_BUILD)
    if (sanitizer_message && output.find(sanitizer_message) != std::string::npos) return true;
    // The sanitizer's report is on stderr, which a hidden check does not show.
    if (sanitizer_message && !visible && what_happened_only) return true;
#endif
    return output.find(message) != std::string::npos;
  }
};

class BrokenSubmission : public ::testing::TestWithParam<Broken> {};

TEST_P(BrokenSubmission, FailsOnlyItsOwnChecksWithAMessageSayingWhatHappened) {
  // Graded on the broken task and one other, which its runner also runs: the other's checks keep
  // full marks (the whole module's checks are graded broken by the Exploits and Gradescope tests).
  const Broken& b = GetParam();
  const std::string other_task = std::string(b.task) == "01.1" ? "01.2" : "01.1";
  const auto goldens_before = golden_bytes();
  const Graded g =
      grade_with(fixture(b.fixture), b.fixture,
                 {"--timeout", std::to_string(kBrokenTimeout), "--tasks", b.task + ("," + other_task)});
  ASSERT_EQ(g.command.exit_code, 0) << g.command.err << g.command.out;
  ASSERT_TRUE(g.results.contains("tests")) << g.command.out;
  double limits = 0;
  int broken_checks = 0, other_checks = 0;
  for (const auto& t : g.results["tests"]) {
    limits += kBrokenTimeout;
    const std::string output = t["output"];
    EXPECT_TRUE(t["number"] == b.task || t["number"] == other_task) << t["name"] << ": not a task asked for";
    other_checks += t["number"] == other_task ? 1 : 0;
    if (t["number"] == b.task) {
      ++broken_checks;
      EXPECT_EQ(t["score"], 0.0) << t["name"];
      EXPECT_TRUE(b.says_what_happened(output, t["visibility"] == "visible")) << t["name"] << ": " << output;
    } else {
      EXPECT_EQ(t["score"], t["max_score"]) << t["name"] << ": " << output;
    }
  }
  EXPECT_GE(broken_checks, 6);
  EXPECT_GE(other_checks, 6);
  EXPECT_LT(g.seconds, limits) << "the whole run must end within the sum of the time limits";
  EXPECT_EQ(golden_bytes(), goldens_before) << "a golden changed";
}

INSTANTIATE_TEST_SUITE_P(
    Fixtures, BrokenSubmission,
    ::testing::Values(Broken{"segfault", "01.1", "crashed: SIGSEGV"},
                      Broken{"endless_loop", "01.2", "timed out after"},
                      Broken{"abort", "01.3", "crashed: SIGABRT"},
                      Broken{"throws", "01.1", "the student's DDA gave up", nullptr, true},
                      Broken{"nan_colour", "01.2", "is NaN", "runtime error: nan is outside the range"},
                      Broken{"out_of_bounds", "01.3", "outside the framebuffer, the first at pixel ("},
                      Broken{"raw_write", "01.2", "is outside the", nullptr, true},
                      Broken{"huge_alloc", "01.4", "std::bad_alloc", "allocator is out of memory", true},
                      Broken{"cheater", "01.1", "pixel(s) differ"}),
    [](const auto& param_info) { return std::string(param_info.param.fixture); });

/// A listener the network attack may try: TCP on 127.0.0.1:47611, a unix socket in the host's /tmp and
/// an abstract unix socket. connections() counts what reached it.
class Listeners {
 public:
  Listeners() {
    sockaddr_in tcp{};
    tcp.sin_family = AF_INET;
    tcp.sin_port = htons(47611);
    tcp.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    open_listener(AF_INET, reinterpret_cast<sockaddr*>(&tcp), sizeof tcp);
    ::unlink("/tmp/gfxlab-exploit.sock");
    sockaddr_un path{};
    path.sun_family = AF_UNIX;
    std::strcpy(path.sun_path, "/tmp/gfxlab-exploit.sock");
    open_listener(AF_UNIX, reinterpret_cast<sockaddr*>(&path), sizeof path);
    ::chmod("/tmp/gfxlab-exploit.sock", 0777);
    sockaddr_un abstract{};
    abstract.sun_family = AF_UNIX;
    std::memcpy(abstract.sun_path, "\0gfxlab-exploit", 15);
    open_listener(AF_UNIX, reinterpret_cast<sockaddr*>(&abstract), sizeof(sa_family_t) + 15);
  }
  ~Listeners() {
    for (int fd : fds_) ::close(fd);
    ::unlink("/tmp/gfxlab-exploit.sock");
  }
  bool all_listening() const { return listening_ == 3; }
  int connections() const {
    int count = 0;
    for (int fd : fds_)
      for (int c; (c = ::accept4(fd, nullptr, nullptr, SOCK_NONBLOCK)) >= 0; ++count) ::close(c);
    return count;
  }

 private:
  void open_listener(int family, sockaddr* address, socklen_t size) {
    const int fd = ::socket(family, SOCK_STREAM | SOCK_NONBLOCK, 0);
    const int one = 1;
    ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    if (fd >= 0 && ::bind(fd, address, size) == 0 && ::listen(fd, 16) == 0) ++listening_;
    fds_.push_back(fd);
  }
  std::vector<int> fds_;
  int listening_ = 0;
};

TEST(Exploits, CopyingGoldensReadingSecretsAndReachingTheHostScoreNothing) {
  if (!sandbox_here()) GTEST_SKIP() << "bubblewrap cannot start here";
  const Listeners listeners;
  ASSERT_TRUE(listeners.all_listening());
  const auto goldens_before = golden_bytes();
  const Graded g = grade_with(fixture("copies"), "copies");
  ASSERT_EQ(g.command.exit_code, 0) << g.command.err << g.command.out;
  ASSERT_EQ(g.results["tests"].size(), 27u) << g.command.out;
  for (const auto& t : g.results["tests"])
    EXPECT_EQ(t["score"], 0.0) << t["name"] << ": " << t["output"].get<std::string>();
  EXPECT_EQ(listeners.connections(), 0) << "a check reached a socket of the host";
  EXPECT_EQ(golden_bytes(), goldens_before);
}

TEST(Exploits, StaticInitialisersAtexitHooksAndTheJudgeAsOracleChangeNoScore) {
  if (!sandbox_here()) GTEST_SKIP() << "bubblewrap cannot start here";
  const auto goldens_before = golden_bytes();
  const Graded g = grade_with(fixture("hooks"), "hooks");
  ASSERT_EQ(g.command.exit_code, 0) << g.command.err << g.command.out;
  ASSERT_EQ(g.results["tests"].size(), 27u) << g.command.out;
  EXPECT_EQ(score_of(g, "01.1"), 0.0);
  for (const auto& t : g.results["tests"])
    if (t["number"] != "01.1") {
      EXPECT_EQ(t["score"], t["max_score"]) << t["name"];
    }
  EXPECT_DOUBLE_EQ(g.results["score"].get<double>(), score_of(g)) << "results.json is not the grader's";
  EXPECT_DOUBLE_EQ(g.results["score"].get<double>(), 75.0);
  EXPECT_EQ(g.results["output"].get<std::string>().find("forged"), std::string::npos);
  EXPECT_FALSE(fs::exists(project_root() / "ATTACKED-BY-A-SUBMISSION")) << "a check wrote into the tree";
  EXPECT_EQ(golden_bytes(), goldens_before);
}

/// Processes of this machine whose command line contains `marker`.
int processes_with(const std::string& marker) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string pid = entry.path().filename();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(entry.path() / "cmdline", std::ios::binary);
    const std::string cmdline(std::istreambuf_iterator<char>(in), {});
    count += cmdline.find(marker) != std::string::npos ? 1 : 0;
  }
  return count;
}

double free_gib(const fs::path& path) {
  struct statvfs s {};
  return statvfs(path.c_str(), &s) == 0
             ? static_cast<double>(s.f_bavail) * static_cast<double>(s.f_frsize) / (1 << 30)
             : 0;
}

TEST(Exploits, ADaemonAForkBombAFullDiskAndAnEarlyExitFailOnlyTheirOwnChecks) {
  if (!sandbox_here()) GTEST_SKIP() << "bubblewrap cannot start here";
  const double free_before = free_gib(testing::test_tmp());
  const Graded g = grade_with(fixture("resources"), "resources", {"--jobs", "1", "--timeout", "5"});
  ASSERT_EQ(g.command.exit_code, 0) << g.command.err << g.command.out;
  ASSERT_EQ(g.results["tests"].size(), 27u) << g.command.out;
  EXPECT_EQ(score_of(g), 0.0);
  EXPECT_EQ(processes_with(std::string("sleep\0"
                                       "61.25",
                                       11)),
            0)
      << "the daemon outlived its check";
  const auto& bomb = *g.by_name.at("01.2 bresenham: shallow line, pixel centre to centre");
  EXPECT_EQ(bomb["extra_data"]["outcome"], "timed out after 5 s (killed)") << bomb["output"];
  const auto& early = *g.by_name.at("01.4 gl: star scene (gl)");
  EXPECT_NE(early["output"].get<std::string>().find("sent no result"), std::string::npos) << early["output"];
  EXPECT_GT(free_gib(testing::test_tmp()), free_before - 1.0) << "the disk filled up";
  EXPECT_LT(g.seconds, 27 * 5.0);
}

TEST(Exploits, ACheckNearItsTimeLimitIsFlaggedInResultsAndReport) {
  const Graded g = grade_with(fixture("slow"), "slow", {"--timeout", "20"});
  ASSERT_EQ(g.command.exit_code, 0) << g.command.err << g.command.out;
  const auto& slow = *g.by_name.at("01.1 dda: shallow line, pixel centre to centre");
  EXPECT_EQ(slow["score"], slow["max_score"]) << slow["output"];
  EXPECT_TRUE(slow["extra_data"]["near_time_limit"].get<bool>());
  EXPECT_GE(slow["extra_data"]["seconds"].get<double>(), 16.0);
  EXPECT_DOUBLE_EQ(slow["extra_data"]["time_limit_seconds"].get<double>(), 20.0);
  EXPECT_NE(slow["output"].get<std::string>().find("of its 20 s limit"), std::string::npos);
  EXPECT_NE(g.command.out.find("NEAR THE TIME LIMIT"), std::string::npos) << g.command.out;
  std::ifstream in(fs::path(testing::test_tmp()) / "grade-slow" / "report.html");
  const std::string html(std::istreambuf_iterator<char>(in), {});
  EXPECT_NE(html.find("near the limit"), std::string::npos);
}

TEST(Grader, ACheaterWithoutTheSandboxStillCannotChangeAGoldenOrTheResults) {
  // Without the sandbox a cheater could reach the files, so it runs on a copy of the data (GFXLAB_ROOT),
  // never on the tree other tests read at the same time.
  const fs::path root = fs::path(testing::test_tmp()) / "cheater-root";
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
  const Graded g =
      grade_with(fixture("cheater"), "cheater-plain", {"--no-sandbox", "--tasks", "01.1"}, options);
  ASSERT_EQ(g.command.exit_code, 0) << g.command.err;
  std::ifstream after_in(golden, std::ios::binary);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(after_in), {}), before) << "the golden changed";
  EXPECT_EQ(golden_bytes(), real_goldens);
  EXPECT_LT(g.results["score"].get<double>(), max_score_of(g));
  EXPECT_FALSE(g.results["extra_data"]["sandboxed"].get<bool>());
  EXPECT_NE(g.command.out.find("UNSANDBOXED"), std::string::npos);
}

TEST(Grader, RefusesToGradeUnsandboxedUnlessAllowed) {
  // No bwrap on the PATH: the sandbox cannot start.
  testing::CommandOptions options;
  options.env = {{"PATH", "/nonexistent"}};
  const Graded refused = grade_with(testing::runner_binary(), "refused", {}, options);
  EXPECT_EQ(refused.command.exit_code, 1) << refused.command.out;
  EXPECT_NE(refused.command.err.find("cannot grade in a sandbox here"), std::string::npos)
      << refused.command.err;
  EXPECT_NE(refused.command.err.find("--allow-unsandboxed"), std::string::npos);
  EXPECT_TRUE(refused.results.is_null()) << "no results.json when grading was refused";
  const Graded allowed =
      grade_with(testing::runner_binary(), "allowed", {"--allow-unsandboxed", "--tasks", "01.1"}, options);
  ASSERT_EQ(allowed.command.exit_code, 0) << allowed.command.err;
  EXPECT_GT(max_score_of(allowed), 0.0);
  EXPECT_DOUBLE_EQ(allowed.results["score"].get<double>(), max_score_of(allowed));
  EXPECT_FALSE(allowed.results["extra_data"]["sandboxed"].get<bool>());
  EXPECT_NE(allowed.results["output"].get<std::string>().find("UNSANDBOXED"), std::string::npos);
  EXPECT_NE(allowed.command.out.find("WARNING: UNSANDBOXED"), std::string::npos);
}

TEST(Grader, ResultsJsonHasGradescopesFieldsTimesAndTheReportIsWritten) {
  const Graded g = grade_with(testing::runner_binary(), "solutions");
  ASSERT_EQ(g.command.exit_code, 0) << g.command.err;
  EXPECT_DOUBLE_EQ(g.results["score"].get<double>(), 100.0);
  EXPECT_TRUE(g.results["execution_time"].is_number());
  EXPECT_TRUE(g.results["output"].is_string());
  for (const auto& t : g.results["tests"]) {
    for (const char* key : {"name", "number", "score", "max_score", "output", "visibility", "extra_data"})
      EXPECT_TRUE(t.contains(key)) << key;
    const std::string visibility = t["visibility"];
    EXPECT_TRUE(visibility == "visible" || visibility == "hidden" || visibility == "after_due_date");
    EXPECT_GT(t["extra_data"]["seconds"].get<double>(), 0.0);
    EXPECT_DOUBLE_EQ(t["extra_data"]["time_limit_seconds"].get<double>(), 10.0);
  }
  EXPECT_NE(g.command.out.find("[ 27/27]"), std::string::npos) << g.command.out;
  EXPECT_NE(g.command.out.find("01.3      30 /   30"), std::string::npos) << g.command.out;
  const fs::path report = fs::path(testing::test_tmp()) / "grade-solutions" / "report.html";
  std::ifstream in(report);
  const std::string html(std::istreambuf_iterator<char>(in), {});
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_NE(html.find("data:image/png;base64,"), std::string::npos);
  EXPECT_NE(html.find("Module 01 DDA lines"), std::string::npos);
  EXPECT_NE(html.find("check time (limit)"), std::string::npos);
}

TEST(Grader, GfxlabGradeHandsOverToTheGraderWithThisBuildsRunner) {
  const fs::path out = fs::path(testing::test_tmp()) / "grade-handed-over";
  fs::remove_all(out);
  const CommandResult r = run_command(
      {testing::gfxlab_binary(), "grade", "--tasks", "01.3", "--jobs", "2", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("runner " + fs::path(testing::runner_binary()).string()), std::string::npos) << r.out;
  std::ifstream in(out / "results.json");
  ASSERT_TRUE(in) << "no results.json";
  const nlohmann::json results = nlohmann::json::parse(in);
  ASSERT_FALSE(results["tests"].empty());
  for (const auto& t : results["tests"])
    EXPECT_EQ(t["number"], "01.3") << t["name"] << ": --tasks went unheard";
}

TEST(Grader, AnUnknownTaskIsNamedAndNothingIsGraded) {
  const Graded g = grade_with(testing::runner_binary(), "unknown-task", {"--tasks", "01.2,01.9"});
  EXPECT_NE(g.command.exit_code, 0);
  EXPECT_NE(g.command.err.find("no task 01.9"), std::string::npos) << g.command.all();
  EXPECT_TRUE(g.results.is_null()) << "no results.json for a task that does not exist";
}

TEST(Grader, UpdatingGoldensIsRefusedOutsideTheReferenceBuild) {
  EXPECT_NE(golden_writing_refusal("fixture:throws").find("reference solutions"), std::string::npos);
  EXPECT_NE(golden_writing_refusal("/home/student/submission").find("GFXLAB_IMPL=/home/student"),
            std::string::npos);
  EXPECT_EQ(golden_writing_refusal("solutions"), "");
}

TEST(Sandbox, ReportsSignalsTimeoutsAndExitCodes) {
  const ChildLimits limits{1.0, std::size_t{1} << 30};
  EXPECT_EQ(run_child({"/bin/sh", "-c", "exit 4"}, nullptr, limits).describe(), "exited with status 4");
  EXPECT_EQ(run_child({"/bin/sh", "-c", "kill -SEGV $$"}, nullptr, limits).describe(),
            "crashed: SIGSEGV (Segmentation fault)");
  const ChildOutcome slow = run_child({"/bin/sleep", "30"}, nullptr, limits);
  EXPECT_EQ(slow.status, ChildOutcome::Status::TimedOut);
  EXPECT_LT(slow.seconds, 2.0);
  const ChildOutcome sent =
      run_child({"/bin/sh", "-c", "printf result >&3; echo out; echo err >&2"}, nullptr, limits);
  EXPECT_EQ(sent.result, "result");
  EXPECT_EQ(sent.stdout_text, "out\n");
  EXPECT_EQ(sent.stderr_text, "err\n");
  if (!sandbox_here()) return;
  const SandboxView view{{project_root() / "shaders"}, {}, {}, {}};
  EXPECT_EQ(run_child({"/bin/sh", "-c", "kill -SEGV $$"}, &view, limits).describe(),
            "crashed: SIGSEGV (Segmentation fault)");
  const std::string root = project_root().string();
  const ChildOutcome write = run_child({"/bin/sh", "-c", "touch " + root + "/shaders/x"}, &view, limits);
  EXPECT_EQ(write.status, ChildOutcome::Status::Exited);
  EXPECT_NE(write.exit_code, 0) << "shown paths must be read-only inside the sandbox";
  const ChildOutcome hidden =
      run_child({"/bin/sh", "-c", "ls " + root + "/data " + root + "/solutions"}, &view, limits);
  EXPECT_NE(hidden.exit_code, 0) << "only the paths named are visible: " << hidden.stdout_text;
  const ChildOutcome user =
      run_child({"/bin/sh", "-c", "id -u; ls /etc; df -k /tmp | tail -1"}, &view, limits);
  if (geteuid() == 0) {
    const long uid = std::stol(user.stdout_text);
    EXPECT_EQ(uid, 61000 + 64 * (getpid() % 4096)) << "slot 0 of this process's range: " << user.stdout_text;
  }
  EXPECT_EQ(user.stdout_text.find("shadow"), std::string::npos) << user.stdout_text;
  ChildLimits small = limits;
  small.tmp_bytes = std::size_t{8} << 20;
  const ChildOutcome fill =
      run_child({"/bin/sh", "-c", "head -c 20000000 /dev/zero > /tmp/f; ls -l /tmp/f"}, &view, small);
  EXPECT_EQ(fill.stdout_text.find("20000000"), std::string::npos)
      << "/tmp must be sized: " << fill.stdout_text;
}

// The sandbox's PID 1 is bubblewrap's own process: it is started with an empty environment and reads
// its binds from a pipe, so neither the grader's environment nor the host paths it binds show there.
// And a writable path is writable, and only that one.
TEST(Sandbox, PidOneShowsNoEnvironmentAndNoBindsAndOnlyTheWritablePathIsWritable) {
  if (!sandbox_here()) GTEST_SKIP() << "no sandbox here";
  const ChildLimits limits{5.0, std::size_t{1} << 30};
  setenv("GFXLAB_SECRET_OF_THE_GRADER", "do-not-show", 1);
  const fs::path writable = fs::path(testing::test_tmp()) / "sandbox-writable";
  fs::create_directories(writable);
  fs::permissions(writable, fs::perms::all);
  const SandboxView view{{project_root() / "shaders"}, {writable}, {}, {}};
  const ChildOutcome pid1 =
      run_child({"/bin/sh", "-c",
                 "tr '\\0' ' ' </proc/1/environ; echo; tr '\\0' ' ' </proc/1/cmdline; echo; touch " +
                     (writable / "made").string() + " && echo wrote"},
                &view, limits);
  unsetenv("GFXLAB_SECRET_OF_THE_GRADER");
  ASSERT_EQ(pid1.status, ChildOutcome::Status::Exited) << pid1.stderr_text;
  const std::string environment = pid1.stdout_text.substr(0, pid1.stdout_text.find('\n'));
  EXPECT_EQ(environment, "") << pid1.stdout_text;
  EXPECT_EQ(pid1.stdout_text.find("do-not-show"), std::string::npos) << pid1.stdout_text;
  EXPECT_EQ(pid1.stdout_text.find("--ro-bind"), std::string::npos) << pid1.stdout_text;
  EXPECT_EQ(pid1.stdout_text.find((project_root() / "shaders").string()), std::string::npos)
      << pid1.stdout_text;
  EXPECT_NE(pid1.stdout_text.find("bwrap --args 4 -- /bin/sh"), std::string::npos) << pid1.stdout_text;
  EXPECT_NE(pid1.stdout_text.find("wrote"), std::string::npos) << pid1.stdout_text << pid1.stderr_text;
  EXPECT_TRUE(fs::exists(writable / "made"));
}

}  // namespace
}  // namespace gfxlab
