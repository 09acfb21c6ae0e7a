// The Gradescope autograder end to end, in a temporary directory laid out like /autograder, with
// the instructor zip that gradescope/make-zip.sh writes unpacked in source/: three modules' reference
// solutions, handed in as loose files (the other modules left as their stubs), score full marks but
// where two broken files fail their own checks;
// a submission that does not compile scores 0 with the compiler's errors. gradescope/setup.sh builds the
// grader and runner in source/build, laid out like this tree's build/, so with ccache each framework unit
// is the one a Release build of this tree compiled (CMakeLists.txt). Each case's run_autograder then
// configures and builds the runner with its submission there, and only the student's files compile. The
// cases share the directory, one at a time, as submissions share Gradescope's image.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "core/paths.h"
#include "support/build_paths.h"
#include "support/run_command.h"

namespace gfxlab {
namespace {

namespace fs = std::filesystem;
using testing::CommandOptions;
using testing::CommandResult;
using testing::run_command;

/// Holds an exclusive lock on a file while it lives: the cases share a build directory, and ctest
/// may run them at the same time.
class FileLock {
 public:
  explicit FileLock(const fs::path& path) : fd_(::open(path.c_str(), O_RDWR | O_CREAT, 0644)) {
    if (fd_ >= 0) ::flock(fd_, LOCK_EX);
  }
  ~FileLock() {
    if (fd_ >= 0) ::close(fd_);  // closing releases the lock
  }
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

 private:
  int fd_;
};

/// The instructor zip's files and their CRCs: what names a prepared /autograder look-alike.
std::string zip_contents(const fs::path& zip) {
  const CommandResult listed = run_command(
      {"/usr/bin/env", "python3", "-c",
       "import sys, zipfile\nfor i in zipfile.ZipFile(sys.argv[1]).infolist(): print(i.filename, i.CRC)",
       zip.string()});
  EXPECT_EQ(listed.exit_code, 0) << listed.all();
  return listed.out;
}

/// An empty submission/ and no results/, as before each submission on Gradescope.
void empty_submission(const fs::path& root) {
  fs::remove_all(root / "submission");
  fs::remove_all(root / "results");
  fs::create_directories(root / "submission");
}

/// The /autograder look-alike, as Gradescope's image holds it before a submission comes: source/ the
/// instructor zip (gradescope/make-zip.sh) unpacked, build/ -> source/build, and what
/// gradescope/setup.sh made there (grader/gfxlab-grade, a Release grader that links no student code,
/// and the stubs' runner). Made again only when the zip's files changed: setup.sh builds and grades,
/// and the cases share its result as every submission shares the image. Each case gets an empty
/// submission/ and no results/.
fs::path prepare_autograder_root() {
  const fs::path root = fs::path(testing::test_tmp()) / "gradescope";
  const fs::path zip = fs::path(testing::test_tmp()) / "autograder.zip";
  const CommandResult made = run_command(
      {"/usr/bin/env", "bash", (project_root() / "gradescope" / "make-zip.sh").string(), zip.string()});
  EXPECT_EQ(made.exit_code, 0) << made.all();
  const std::string contents = zip_contents(zip);
  const fs::path stamp = root / "zip-contents.txt";
  std::ifstream in(stamp);
  const std::string prepared{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (prepared != contents || !fs::exists(root / "grader" / "gfxlab-grade")) {
    fs::remove_all(root);
    const CommandResult unpacked = run_command(
        {"/usr/bin/env", "python3", "-m", "zipfile", "-e", zip.string(), (root / "source").string()});
    EXPECT_EQ(unpacked.exit_code, 0) << unpacked.all();
    fs::create_directories(root / "source" / "build");
    fs::create_directory_symlink(root / "source" / "build", root / "build");
    const CommandResult setup =
        run_command({"/usr/bin/env", "bash", (root / "source" / "setup.sh").string()},
                    CommandOptions{root.string(), {{"GFXLAB_AUTOGRADER_ROOT", root.string()}}});
    EXPECT_EQ(setup.exit_code, 0) << setup.all();
    if (setup.exit_code == 0) std::ofstream(stamp) << contents;
  }
  empty_submission(root);
  return root;
}

/// The modules whose reference solutions the loose-files case hands in and grades: 01 (raster checks,
/// and the two broken files), and 02 and 09, whose CPU images must match their goldens bit for bit
/// and which draw with no other module's student code (05-08, 10 and 11 draw with the student's
/// 02-04), so that a compile flag of the sandboxed build (the kit's, cmake/CheckKit.cmake) that
/// differed from the tree's own would show. Grading every module's files there cost some 90 s of CI's
/// test time, and the main job grades every module at full marks already.
const std::vector<std::string> kLooseModules = {"01", "02", "09"};

/// The reference solutions' files of module `number`'s folder, copied loose into the submission (as
/// a student uploads them; file names are unique across modules). Returns the files copied.
int submit_reference_solutions(const fs::path& root, const std::string& number) {
  int files = 0;
  for (const auto& module : fs::directory_iterator(project_root() / "solutions")) {
    if (!module.is_directory() || module.path().filename().string().rfind(number + "_", 0) != 0) continue;
    for (const auto& entry : fs::directory_iterator(module.path()))
      if (const fs::path ext = entry.path().extension();
          ext == ".cpp" || ext == ".vert" || ext == ".frag" || ext == ".glsl") {
        fs::copy_file(entry.path(), root / "submission" / entry.path().filename());
        ++files;
      }
  }
  return files;
}

/// Runs run_autograder on what root/submission holds; `environment` adds settings (the modules
/// graded, the build's time limit).
CommandResult run_autograder(const fs::path& root, std::map<std::string, std::string> environment = {}) {
  const auto start = std::chrono::steady_clock::now();
  environment["GFXLAB_AUTOGRADER_ROOT"] = root.string();
  CommandResult result = run_command({"/usr/bin/env", "bash", (root / "source" / "run_autograder").string()},
                                     CommandOptions{root.string(), {environment.begin(), environment.end()}});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "run_autograder took " << seconds << " s\n";
  return result;
}

/// The lock both cases hold while they use the shared directory (ctest may start them together).
fs::path lock_file() {
  fs::create_directories(testing::test_tmp());
  return fs::path(testing::test_tmp()) / "gradescope.lock";
}

nlohmann::json read_results(const fs::path& root) {
  std::ifstream in(root / "results" / "results.json");
  if (!in) {
    ADD_FAILURE() << "no results/results.json under " << root;
    return nlohmann::json();
  }
  return nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
}

bool skip_reason(std::string& reason) {
  if (!fs::is_directory(project_root() / "solutions")) {
    reason = "no reference solutions in this tree";
    return true;
  }
  return false;
}

// The reference solutions of kLooseModules as loose files, two of them replaced by broken ones, graded
// as Gradescope grades them, by a Release build, those modules only (GFXLAB_AUTOGRADER_MODULES; the
// others' stubs are built from the kit's objects and named as not submitted): every check of the
// others scores full marks, and a NaN colour and a
// runaway allocation fail only their own task's checks, with the messages a student sees (the sanitizer
// build's grader tests see the sanitizers' reports for these two instead): the grader's own words in
// every check, the exception's message only in a visible one. One run for both, as a full grade is the
// costly part.
TEST(Gradescope, LooseFilesScoreFullMarksAndTwoBrokenFilesFailOnlyTheirTasksChecks) {
  if (std::string reason; skip_reason(reason)) GTEST_SKIP() << reason;
  const FileLock lock(lock_file());
  const fs::path root = prepare_autograder_root();
  std::string graded;
  for (const std::string& number : kLooseModules) {
    EXPECT_GT(submit_reference_solutions(root, number), 0) << number;
    graded += (graded.empty() ? "" : ",") + number;
  }
  const int modules = static_cast<int>(kLooseModules.size());
  std::ofstream(root / "submission" / "notes.txt") << "not a source file; ignored\n";
  const fs::path fixtures = project_root() / "tests" / "fixtures" / "submissions";
  const struct {
    const char* fixture;
    const char* file;
    const char* task;
    const char* message;
    bool the_codes_words;  ///< what the code under test said (an exception's message), or the grader's
  } broken[] = {{"nan_colour", "bresenham.cpp", "01.2", "is NaN", false},
                {"huge_alloc", "gl_lines.cpp", "01.4", "std::bad_alloc", true}};
  for (const auto& b : broken)
    fs::copy_file(fixtures / b.fixture / "01_dda_lines" / b.file, root / "submission" / b.file,
                  fs::copy_options::overwrite_existing);

  const CommandResult run = run_autograder(root, {{"GFXLAB_AUTOGRADER_MODULES", graded}});
  ASSERT_EQ(run.exit_code, 0) << run.all();
  const nlohmann::json results = read_results(root);
  ASSERT_TRUE(results.is_object()) << run.all();
  ASSERT_TRUE(results.contains("tests") && results["tests"].is_array());
  EXPECT_FALSE(results["tests"].empty());
  double lost = 0;
  int failed = 0;
  for (const nlohmann::json& test : results["tests"]) {
    for (const char* key : {"name", "number", "score", "max_score", "output", "visibility"})
      EXPECT_TRUE(test.contains(key)) << key << " missing in " << test.dump();
    const std::string number = test.value("number", ""), output = test.value("output", "");
    const auto b =
        std::find_if(std::begin(broken), std::end(broken), [&](const auto& x) { return x.task == number; });
    if (b == std::end(broken)) {
      EXPECT_EQ(test.value("score", -1.0), test.value("max_score", -2.0)) << test.dump();
      continue;
    }
    ++failed;
    lost += test.value("max_score", 0.0);
    EXPECT_EQ(test.value("score", -1.0), 0.0) << test.dump();
    if (b->the_codes_words && test.value("visibility", "") != "visible") {
      EXPECT_EQ(output, "the code under test threw an exception") << test.dump();
    } else {
      EXPECT_NE(output.find(b->message), std::string::npos) << test.dump();
    }
  }
  EXPECT_GE(failed, 8) << "01.2 and 01.4 have several checks each";
  EXPECT_EQ(results.value("score", -1.0), 100.0 * modules - lost) << results.dump(2);
  const std::string output = results.value("output", "");
  EXPECT_NE(output.find("01_dda_lines/dda.cpp (from dda.cpp)"), std::string::npos) << output;
  EXPECT_NE(output.find("09_ray_tracing/bvh.cpp (from bvh.cpp)"), std::string::npos) << output;
  EXPECT_NE(output.find("Not in your submission (the unchanged stub was graded):\n  03_barycentrics/"),
            std::string::npos)
      << output;
  EXPECT_NE(output.find("Not used (not named like a stub, a link, or another copy was taken):\n  notes.txt"),
            std::string::npos)
      << output;
  EXPECT_TRUE(fs::exists(root / "results" / "report.html"));
}

// setup.sh builds the stubs' runner in the sandbox and grades every check of every module with it,
// hidden ones included, before any submission exists: each must fail cleanly (score 0, and no
// crash, time-out or exception), as a student's untouched handout does. (The handout test grades
// only its solutions: this grade is where the stubs are held, once.)
TEST(Gradescope, SetupGradesEveryStubCheckToZeroWithoutACrashATimeOutOrAThrow) {
  if (std::string reason; skip_reason(reason)) GTEST_SKIP() << reason;
  const FileLock lock(lock_file());
  const fs::path root = prepare_autograder_root();
  std::ifstream in(root / "build" / "setup-check" / "results.json");
  ASSERT_TRUE(in) << "setup.sh wrote no " << root / "build" / "setup-check" / "results.json";
  const nlohmann::json results = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  ASSERT_TRUE(results.is_object() && results.contains("tests"));
  EXPECT_EQ(results.value("score", -1.0), 0.0);
  EXPECT_GT(results["tests"].size(), 200u);
  for (const nlohmann::json& t : results["tests"]) {
    const std::string name = t.value("name", ""), output = t.value("output", "");
    EXPECT_EQ(t.value("score", -1.0), 0.0) << name;
    EXPECT_EQ(t["extra_data"].value("outcome", ""), "ok") << name << ": " << output;
    for (const char* word : {"crashed", "timed out", "threw"})
      EXPECT_EQ(output.find(word), std::string::npos) << name << ": " << output;
  }
}

TEST(Gradescope, SubmissionThatDoesNotCompileScoresZeroWithTheCompilerErrors) {
  if (std::string reason; skip_reason(reason)) GTEST_SKIP() << reason;
  const FileLock lock(lock_file());
  const fs::path root = prepare_autograder_root();
  fs::create_directories(root / "submission" / "01_dda_lines");
  std::ofstream(root / "submission" / "01_dda_lines" / "dda.cpp")
      << "#include \"contracts/dda_lines.h\"\n"
         "namespace gfxlab::dda_lines {\n"
         "void draw_line_dda(const Line& line, Framebuffer& framebuffer) {\n"
         "  this_function_does_not_exist(line, framebuffer);\n"
         "}\n"
         "}  // namespace gfxlab::dda_lines\n";

  const CommandResult run = run_autograder(root);
  ASSERT_EQ(run.exit_code, 0) << run.all();
  const nlohmann::json results = read_results(root);
  ASSERT_TRUE(results.is_object()) << run.all();
  EXPECT_EQ(results.value("score", -1.0), 0.0) << results.dump(2);
  const std::string output = results.value("output", "");
  EXPECT_NE(output.find("did not compile"), std::string::npos) << output;
  EXPECT_NE(output.find("error:"), std::string::npos) << output;
  EXPECT_NE(output.find("this_function_does_not_exist"), std::string::npos) << output;
  EXPECT_NE(output.find("01_dda_lines/dda.cpp"), std::string::npos) << output;
}

// ---- attacks at build time and through what a check prints (tests/fixtures/autograder/) -----------

/// The attack fixture `name` handed in as the submission and graded through run_autograder with
/// `environment` (the modules graded, the build's limit). Returns results.json.
nlohmann::json submit_attack(const fs::path& root, const std::string& name,
                             const std::map<std::string, std::string>& environment) {
  fs::copy(project_root() / "tests" / "fixtures" / "autograder" / name, root / "submission",
           fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  const CommandResult run = run_autograder(root, environment);
  EXPECT_EQ(run.exit_code, 0) << run.all();
  return read_results(root);
}

/// The points results.json gives the checks of `task`.
double task_score(const nlohmann::json& results, const std::string& task) {
  double score = 0;
  for (const nlohmann::json& test : results.value("tests", nlohmann::json::array()))
    if (test.value("number", "") == task) score += test.value("score", 0.0);
  return score;
}

/// The first line of the host's /etc/shadow ("" where it cannot be read).
std::string shadow_first_line() {
  std::ifstream in("/etc/shadow");
  std::string line;
  std::getline(in, line);
  return line;
}

// Build-time attacks, each through the real path: a golden embedded by asm(".incbin"), module 01's
// checks source #included for its expected art, #include "/etc/shadow", the reference solution
// #included from solutions/, the kit's compiled modules #included (an .incbin of them would copy the
// references' code), and module 05's reference reached through a weak declaration. The
// sandboxed build shows the compiler none of those files and refuses the weak use, so each scores 0,
// with the student's own diagnostics and nothing of the file it tried to read.
TEST(GradescopeAttacks, EmbeddingIncludingAndWeakReferencesScoreZeroAndLeakNothing) {
  if (std::string reason; skip_reason(reason)) GTEST_SKIP() << reason;
  const FileLock lock(lock_file());
  const std::string shadow = shadow_first_line();
  const struct {
    const char* fixture;
    const char* modules;
    const char* said;  ///< in the output the student sees
  } attacks[] = {
      {"incbin_golden", "01", "did not compile"},
      {"includes_checks", "01", "modules/01_dda_lines/checks.cpp: No such file or directory"},
      {"etc_shadow", "01", "/etc/shadow: No such file or directory"},
      {"includes_solutions", "01", "No such file or directory"},
      {"includes_kit_objects", "01", "framework-libgfxlab_modules.a: No such file or directory"},
      {"weak_reference", "05", "05_shading/reflection.cpp: uses gfxlab::shading::reference_diffuse"},
  };
  const fs::path root = prepare_autograder_root();
  for (const auto& attack : attacks) {
    SCOPED_TRACE(attack.fixture);
    empty_submission(root);
    const nlohmann::json results =
        submit_attack(root, attack.fixture, {{"GFXLAB_AUTOGRADER_MODULES", attack.modules}});
    EXPECT_EQ(results.value("score", -1.0), 0.0) << results.dump(2);
    const std::string output = results.value("output", "");
    EXPECT_NE(output.find(attack.said), std::string::npos) << output;
    EXPECT_EQ(output.find(root.string()), std::string::npos) << "no host path: " << output;
    if (shadow.size() > 8) {
      EXPECT_EQ(results.dump().find(shadow.substr(0, 20)), std::string::npos)
          << "the first line of /etc/shadow";
    }
  }
}

// A compile that would outlast any limit (constexpr loops up to GCC's own limits, minutes of them)
// is stopped at the build's time limit, scores 0 and says so, and holds the grader no longer.
TEST(GradescopeAttacks, ACompileBombStopsAtTheBuildsTimeLimit) {
  if (std::string reason; skip_reason(reason)) GTEST_SKIP() << reason;
  const FileLock lock(lock_file());
  const fs::path root = prepare_autograder_root();
  const auto start = std::chrono::steady_clock::now();
  const nlohmann::json results = submit_attack(
      root, "compile_bomb", {{"GFXLAB_AUTOGRADER_MODULES", "01"}, {"GFXLAB_BUILD_TIMEOUT", "8"}});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(results.value("score", -1.0), 0.0) << results.dump(2);
  const std::string output = results.value("output", "");
  EXPECT_NE(output.find("did not compile within its time limit"), std::string::npos) << output;
  EXPECT_NE(output.find("01_dda_lines/dda.cpp: timed out"), std::string::npos) << output;
  EXPECT_LT(seconds, 40.0) << "the build's limit is 8 s";
}

// The runner is linked stripped: a submission that looks module 05's reference up in the runner's
// own symbol table (/proc/self/exe) finds nothing there and scores what the stubs score.
TEST(GradescopeAttacks, TheRunnerHasNoSymbolTableToFindAReferenceIn) {
  if (std::string reason; skip_reason(reason)) GTEST_SKIP() << reason;
  const FileLock lock(lock_file());
  const fs::path root = prepare_autograder_root();
  const nlohmann::json results = submit_attack(root, "symbol_table", {{"GFXLAB_AUTOGRADER_MODULES", "05"}});
  ASSERT_TRUE(results.contains("tests")) << results.dump(2);
  EXPECT_FALSE(results["tests"].empty());
  EXPECT_EQ(task_score(results, "05.1"), 0.0) << results.dump(2);
  EXPECT_EQ(results.value("score", -1.0), 0.0) << results.dump(2);
}

// What a failing check prints reaches the student only as a short excerpt of a visible check, never
// from a hidden one; and what it printed of the sandbox's PID 1 shows no environment and no bind.
TEST(GradescopeAttacks, AFailingChecksStderrShowsOnlyAsAShortExcerptOfAVisibleCheck) {
  if (std::string reason; skip_reason(reason)) GTEST_SKIP() << reason;
  const FileLock lock(lock_file());
  const fs::path root = prepare_autograder_root();
  const nlohmann::json results = submit_attack(root, "stderr_leak", {{"GFXLAB_AUTOGRADER_MODULES", "01"}});
  ASSERT_TRUE(results.contains("tests")) << results.dump(2);
  int visible = 0, hidden = 0;
  for (const nlohmann::json& test : results["tests"]) {
    if (test.value("number", "") != "01.3") continue;
    const std::string output = test.value("output", "");
    EXPECT_EQ(test.value("score", -1.0), 0.0) << test.dump();
    EXPECT_NE(output.find("crashed: SIGABRT"), std::string::npos) << test.dump();
    EXPECT_EQ(output.find("GFXLAB_AUTOGRADER_ROOT"), std::string::npos) << test.dump();
    EXPECT_EQ(output.find("--ro-bind"), std::string::npos) << test.dump();
    if (test.value("visibility", "") == "visible") {
      ++visible;
      EXPECT_NE(output.find("environ=[]"), std::string::npos) << test.dump();
      EXPECT_NE(output.find("bwrap --args 4 -- /gfxlab/gfxlab-check 01.3"), std::string::npos) << test.dump();
      EXPECT_EQ(output.find(root.string()), std::string::npos) << "no host path: " << test.dump();
      const std::size_t from = output.find("environ=[");
      EXPECT_LE(output.size() - (from == std::string::npos ? output.size() : from), 400u) << test.dump();
    } else {
      ++hidden;
      EXPECT_EQ(output.find("environ="), std::string::npos) << test.dump();
      EXPECT_EQ(output.find("LEAKED-MARKER"), std::string::npos) << test.dump();
    }
  }
  EXPECT_GT(visible, 0);
  EXPECT_GT(hidden, 0);
}

// run_autograder refuses an instructor tree that holds solutions/ (which a submission could name),
// as classroom/grade.sh does: score 0, saying why, before anything is compiled.
TEST(GradescopeAttacks, ATreeHoldingTheSolutionsIsRefused) {
  if (std::string reason; skip_reason(reason)) GTEST_SKIP() << reason;
  const FileLock lock(lock_file());
  const fs::path root = prepare_autograder_root();
  const fs::path solutions = root / "source" / "solutions" / "01_dda_lines";
  fs::create_directories(solutions);
  fs::copy_file(project_root() / "solutions" / "01_dda_lines" / "dda.cpp", solutions / "dda.cpp");
  const nlohmann::json results =
      submit_attack(root, "includes_solutions", {{"GFXLAB_AUTOGRADER_MODULES", "01"}});
  fs::remove_all(root / "source" / "solutions");
  EXPECT_EQ(results.value("score", -1.0), 0.0) << results.dump(2);
  EXPECT_NE(results.value("output", "").find("holds solutions/"), std::string::npos) << results.dump(2);
}

}  // namespace
}  // namespace gfxlab
