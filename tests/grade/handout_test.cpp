// The student handout: built from scratch, its grader runs every stub check, each fails cleanly
// (no crash, no timeout), and the score is 0. The handout is built in tree/build, where this tree
// is built in build/: with ccache, each unit the two have alike is compiled once (CMakeLists.txt),
// while the configure, the links and the grading run afresh.
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "cli/handout.h"
#include "support/build_paths.h"
#include "support/run_command.h"

namespace gfxlab {
namespace {

namespace fs = std::filesystem;
using testing::run_command;

TEST(Handout, LeavesOutSolutionsHiddenGoldensAndTheGradersOwnTests) {
  const fs::path out = fs::path(testing::test_tmp()) / "handout-files";
  fs::remove_all(out);
  const auto files = write_handout(out);
  EXPECT_GT(files.size(), 50u);
  EXPECT_FALSE(fs::exists(out / "solutions"));
  EXPECT_FALSE(fs::exists(out / "tests/fixtures"));
  EXPECT_FALSE(fs::exists(out / "tests/grade"));
  EXPECT_FALSE(fs::exists(out / "data/golden/01_dda_lines/subpixel-gl.png")) << "a hidden check's golden";
  EXPECT_TRUE(fs::exists(out / "data/golden/01_dda_lines/star-gl.png"));
  EXPECT_TRUE(fs::exists(out / "assignments/01_dda_lines/dda.cpp"));
  EXPECT_TRUE(fs::exists(out / "assignments/01_dda_lines/README.md"));
  EXPECT_TRUE(fs::exists(out / "framework/contracts/dda_lines.h"));
  EXPECT_THROW(write_handout(out), std::exception) << "refuses to write into a non-empty directory";
}

TEST(Handout, BuildsFromScratchAndItsGraderFailsEveryStubCheckCleanly) {
  const fs::path tree = fs::path(testing::test_tmp()) / "handout-tree";
  const fs::path build = tree / "build";
  fs::remove_all(tree);
  ASSERT_EQ(run_command({testing::gfxlab_binary(), "handout", "--out", tree.string()}).exit_code, 0);
  const auto configure = run_command({testing::cmake_binary(), "-S", tree.string(), "-B", build.string(),
                                      "-DGFXLAB_BUILD_TESTS=OFF", "-DGFXLAB_BUILD_BENCHMARKS=OFF"});
  ASSERT_EQ(configure.exit_code, 0) << configure.all();
  EXPECT_NE(configure.out.find("student code from " + (tree / "assignments").string()), std::string::npos)
      << "without solutions/ the default is the stubs\n"
      << configure.out;
  const auto compile =
      run_command({testing::cmake_binary(), "--build", build.string(), "-j2", "--target", "gfxlab"});
  ASSERT_EQ(compile.exit_code, 0) << compile.all();

  const fs::path results = build / "grade";
  const auto graded = run_command(
      {(build / "gfxlab").string(), "grade", "--jobs", "2", "--timeout", "5", "--out", results.string()});
  ASSERT_EQ(graded.exit_code, 0) << graded.all();
  std::ifstream in(results / "results.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["score"].get<double>(), 0.0) << graded.out;
  ASSERT_GE(j["tests"].size(), 20u);
  for (const auto& t : j["tests"]) {
    const std::string output = t["output"];
    EXPECT_EQ(t["score"].get<double>(), 0.0) << t["name"];
    EXPECT_NE(t["visibility"], "hidden") << "hidden checks are not in the handout";
    EXPECT_EQ(output.find("crashed"), std::string::npos) << t["name"] << ": " << output;
    EXPECT_EQ(output.find("timed out"), std::string::npos) << t["name"] << ": " << output;
    EXPECT_EQ(output.find("threw"), std::string::npos) << t["name"] << ": " << output;
  }
}

}  // namespace
}  // namespace gfxlab
