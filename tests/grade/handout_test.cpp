// The student handout: built from scratch with the solutions, its grader (no reference: it judges
// from the expectation files) gives every visible check full marks. The handout is built in
// tree/build, where this tree is built in build/: with ccache, each unit the two have alike is
// compiled once (CMakeLists.txt), while the configure, the links and the grading run afresh.
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "cli/handout.h"
#include "core/errors.h"
#include "core/paths.h"
#include "modules/registry.h"
#include "support/build_paths.h"
#include "support/run_command.h"

namespace gfxlab {
namespace {

namespace fs = std::filesystem;
using testing::run_command;

/// The lines of `file`.
std::vector<std::string> lines_of(const fs::path& file) {
  std::vector<std::string> lines;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(line);
  return lines;
}

std::string text_of(const fs::path& file) {
  std::ifstream in(file);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(Handout, LeavesOutSolutionsReferencesHiddenExpectationsAndTheSuites) {
  const fs::path out = fs::path(testing::test_tmp()) / "handout-files";
  const fs::path programs = fs::path(testing::gfxlab_binary()).parent_path();
  fs::remove_all(out);
  const auto files = write_handout(out, programs);
  EXPECT_GT(files.size(), 50u);
  for (const char* gone : {"solutions", "tests", "bench", "scripts/test.sh", "scripts/mutation-score.py",
                           "gradescope", "framework/modules/05_shading/mutants.json"})
    EXPECT_FALSE(fs::exists(out / gone)) << gone;
  EXPECT_FALSE(fs::exists(out / "data/golden/01_dda_lines/subpixel-gl.png")) << "a hidden check's golden";
  EXPECT_TRUE(fs::exists(out / "data/golden/01_dda_lines/star-gl.png"));
  EXPECT_TRUE(fs::exists(out / "assignments/01_dda_lines/dda.cpp"));
  EXPECT_TRUE(fs::exists(out / "assignments/01_dda_lines/README.md"));
  EXPECT_TRUE(fs::exists(out / "framework/contracts/dda_lines.h"));

  // No reference's source: every file the references' library compiles here is absent there.
  const auto references = lines_of(programs / "references.txt");
  EXPECT_GE(references.size(), 15u);
  for (const std::string& file : references) {
    EXPECT_TRUE(fs::exists(project_root() / file)) << file;
    EXPECT_FALSE(fs::exists(out / file)) << file;
  }
  // The checks' grader side is gone: 06's bilinear reference and 01's expected art are in the
  // instructor's checks.cpp and not in the handout's.
  const std::string texturing = "framework/modules/06_texturing/checks.cpp",
                    lines = "framework/modules/01_dda_lines/checks.cpp";
  for (const auto& [file, secret] : {std::pair{texturing, std::string("const auto bilinear")},
                                     std::pair{lines, std::string(".....##.")}}) {
    EXPECT_NE(text_of(project_root() / file).find(secret), std::string::npos) << file;
    EXPECT_EQ(text_of(out / file).find(secret), std::string::npos) << file;
  }
  for (const auto& entry : fs::directory_iterator(out / "framework/modules")) {
    const std::string checks = text_of(entry.path() / "checks.cpp");
    if (checks.empty()) continue;
    EXPECT_EQ(checks.find("#if !defined(GFXLAB_CHECK_RUNNER)"), std::string::npos) << entry.path();
    EXPECT_NE(checks.find("GFXLAB_EXPECTS(/* the grader's: data/expected/ */)"), std::string::npos)
        << entry.path();
  }
  // The visible checks' expectations, and no other check's.
  std::size_t checks = 0;
  for (const ModuleEntry& module : module_registry()) {
    const fs::path file = out / "data/expected" / (module.folder + ".json");
    ASSERT_TRUE(fs::exists(file)) << file;
    const nlohmann::json j = nlohmann::json::parse(text_of(file));
    for (const auto& c : j["checks"]) {
      EXPECT_EQ(c["visibility"], "visible") << c["name"];
      ++checks;
    }
  }
  EXPECT_GT(checks, 150u);
  EXPECT_TRUE(fs::exists(out / "data/expected/07_shadow_maps/1.given")) << "07.1's given matrix";
  EXPECT_THROW(write_handout(out, programs), std::exception) << "refuses to write into a non-empty directory";
}

TEST(Handout, KeepsTheRunnersSideOfAChecksSource) {
  const std::string source = R"src(// GFXLAB_EXPECTS(in a comment)
#if defined(GFXLAB_CHECK_RUNNER)
int produce_side;
#else
int judge_side;
#endif
#if !defined(GFXLAB_CHECK_RUNNER)
int reference_helper;
#if defined(SOMETHING)
int nested;
#endif
#endif
#if defined(SOMETHING_ELSE)
int kept_as_is;
#endif
auto art = GFXLAB_EXPECTS(R"(
  .#(.
)");
auto values = GFXLAB_EXPECTS([] { return f(")", '(', g(1, 2)); }());
auto runs = GFXLAB_RUNS([] { return 1; });
)src";
  const std::string side = runner_side_source(source);
  EXPECT_NE(side.find("int produce_side;"), std::string::npos) << side;
  EXPECT_NE(side.find("#if defined(SOMETHING_ELSE)\nint kept_as_is;\n#endif"), std::string::npos) << side;
  EXPECT_NE(side.find("// GFXLAB_EXPECTS(in a comment)"), std::string::npos) << side;
  EXPECT_NE(side.find("GFXLAB_RUNS([] { return 1; })"), std::string::npos) << side;
  for (const char* gone :
       {"judge_side", "reference_helper", "nested", ".#(.", "g(1, 2)", "GFXLAB_CHECK_RUNNER"})
    EXPECT_EQ(side.find(gone), std::string::npos) << gone << "\n" << side;
  EXPECT_THROW(runner_side_source("#if defined(GFXLAB_CHECK_RUNNER)\nint a;\n"), InputError);
  EXPECT_THROW(runner_side_source("auto a = GFXLAB_EXPECTS((1);\n"), InputError);
  EXPECT_THROW(runner_side_source("#ifdef GFXLAB_CHECK_RUNNER\n#endif\n"), InputError);
}

/// Builds the configured handout in `build` and grades it (`timeout` seconds a check) into `out`:
/// its results.json, or null JSON (with the failure recorded) when the build or the grade fails.
nlohmann::json build_and_grade(const fs::path& build, const std::string& timeout, const fs::path& out) {
  const auto compile =
      run_command({testing::cmake_binary(), "--build", build.string(), "-j2", "--target", "gfxlab"});
  EXPECT_EQ(compile.exit_code, 0) << compile.all();
  if (compile.exit_code != 0) return {};
  const auto graded = run_command(
      {(build / "gfxlab").string(), "grade", "--jobs", "2", "--timeout", timeout, "--out", out.string()});
  EXPECT_EQ(graded.exit_code, 0) << graded.all();
  std::ifstream in(out / "results.json");
  return in ? nlohmann::json::parse(in) : nlohmann::json();
}

TEST(Handout, BuildsFromScratchWithItsSolutionsAndItsGraderPassesEveryVisibleCheckFromItsExpectations) {
  const fs::path tree = fs::path(testing::test_tmp()) / "handout-tree";
  const fs::path build = tree / "build";
  fs::remove_all(tree);
  ASSERT_EQ(run_command({testing::gfxlab_binary(), "handout", "--out", tree.string()}).exit_code, 0);
  // Configured as the README tells a student (the handout has no test suites to build): the stubs
  // by default. (Every stub check failing cleanly is held once, by the Gradescope setup's grade of
  // every check of the stubs: gradescope_test.cpp.)
  const auto configure = run_command({testing::cmake_binary(), "-S", tree.string(), "-B", build.string()});
  ASSERT_EQ(configure.exit_code, 0) << configure.all();
  EXPECT_NE(configure.out.find("no references here (the student handout)"), std::string::npos)
      << configure.out;
  EXPECT_NE(configure.out.find("student code from " + (tree / "assignments").string()), std::string::npos)
      << "without solutions/ the default is the stubs\n"
      << configure.out;

  // The same tree built with the solutions: its grader, which holds no reference and judges from
  // data/expected/, gives every visible check full marks, and lists no hidden check. The solutions
  // are copied into the tree, at the place they have in this one, so that ccache reuses build/'s
  // objects of them: outside the tree (base_dir) their paths were hashed whole, and each compiled again.
  const fs::path solutions = tree / "solutions";
  fs::copy(project_root() / "solutions", solutions, fs::copy_options::recursive);
  const auto reconfigure = run_command({testing::cmake_binary(), "-S", tree.string(), "-B", build.string(),
                                        "-DGFXLAB_IMPL=" + solutions.string()});
  ASSERT_EQ(reconfigure.exit_code, 0) << reconfigure.all();
  const nlohmann::json s = build_and_grade(build, "60", build / "grade-solutions");
  ASSERT_GE(s["tests"].size(), 20u);
  EXPECT_GT(s["score"].get<double>(), 0.0);
  for (const auto& t : s["tests"]) {
    EXPECT_EQ(t["score"], t["max_score"]) << t["name"] << ": " << t["output"].get<std::string>();
    EXPECT_NE(t["visibility"], "hidden") << "hidden checks are not in the handout";
  }
}

}  // namespace
}  // namespace gfxlab
