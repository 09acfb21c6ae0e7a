// The Gradescope autograder end to end, in a temporary directory laid out like /autograder, with
// the instructor zip that gradescope/make-zip.sh writes unpacked in source/: the reference
// solutions, handed in as loose files, score full marks but where two broken files fail their own checks;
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
  fs::remove_all(root / "submission");
  fs::remove_all(root / "results");
  fs::create_directories(root / "submission");
  return root;
}

/// The reference solutions' files of every module, copied loose into the submission (as a student
/// uploads them; file names are unique across modules). Returns the number of modules.
int submit_reference_solutions(const fs::path& root) {
  int modules = 0;
  for (const auto& module : fs::directory_iterator(project_root() / "solutions")) {
    if (!module.is_directory()) continue;
    ++modules;
    for (const auto& entry : fs::directory_iterator(module.path()))
      if (const fs::path ext = entry.path().extension();
          ext == ".cpp" || ext == ".vert" || ext == ".frag" || ext == ".glsl")
        fs::copy_file(entry.path(), root / "submission" / entry.path().filename());
  }
  return modules;
}

CommandResult run_autograder(const fs::path& root) {
  const auto start = std::chrono::steady_clock::now();
  CommandResult result =
      run_command({"/usr/bin/env", "bash", (root / "source" / "run_autograder").string()},
                  CommandOptions{root.string(), {{"GFXLAB_AUTOGRADER_ROOT", root.string()}}});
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

// The reference solutions as loose files, two of them replaced by broken ones, graded as Gradescope
// grades them, by a Release build: every check of the others scores full marks, and a NaN colour and a
// runaway allocation fail only their own task's checks, with the messages a student sees (the sanitizer
// build's grader tests see the sanitizers' reports for these two instead). One run for both, as a full
// grade is the costly part.
TEST(Gradescope, LooseFilesScoreFullMarksAndTwoBrokenFilesFailOnlyTheirTasksChecks) {
  if (std::string reason; skip_reason(reason)) GTEST_SKIP() << reason;
  const FileLock lock(lock_file());
  const fs::path root = prepare_autograder_root();
  const int modules = submit_reference_solutions(root);
  std::ofstream(root / "submission" / "notes.txt") << "not a source file; ignored\n";
  const fs::path fixtures = project_root() / "tests" / "fixtures" / "submissions";
  const struct {
    const char* fixture;
    const char* file;
    const char* task;
    const char* message;
  } broken[] = {{"nan_colour", "bresenham.cpp", "01.2", "is NaN"},
                {"huge_alloc", "gl_lines.cpp", "01.4", "std::bad_alloc"}};
  for (const auto& b : broken)
    fs::copy_file(fixtures / b.fixture / "01_dda_lines" / b.file, root / "submission" / b.file,
                  fs::copy_options::overwrite_existing);

  const CommandResult run = run_autograder(root);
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
    EXPECT_NE(output.find(b->message), std::string::npos) << test.dump();
  }
  EXPECT_GE(failed, 8) << "01.2 and 01.4 have several checks each";
  EXPECT_EQ(results.value("score", -1.0), 100.0 * modules - lost) << results.dump(2);
  const std::string output = results.value("output", "");
  EXPECT_NE(output.find("01_dda_lines/dda.cpp (from dda.cpp)"), std::string::npos) << output;
  EXPECT_NE(output.find("Not used (not named like a stub, a link, or another copy was taken):\n  notes.txt"),
            std::string::npos)
      << output;
  EXPECT_TRUE(fs::exists(root / "results" / "report.html"));
}

TEST(Gradescope, SubmissionThatDoesNotCompileScoresZeroWithTheCompilerErrors) {
  if (std::string reason; skip_reason(reason)) GTEST_SKIP() << reason;
  const FileLock lock(lock_file());
  const fs::path root = prepare_autograder_root();
  submit_reference_solutions(root);
  fs::remove(root / "submission" / "dda.cpp");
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

}  // namespace
}  // namespace gfxlab
