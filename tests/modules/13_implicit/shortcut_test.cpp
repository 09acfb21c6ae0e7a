// Shortcuts module 13's grader must not pay for (tests/fixtures/submissions/implicit_shortcuts): the
// march as a fixed-step search of 0.01 units refined by bisection (right to 1e-9 on these scenes,
// and honest about its steps), and marching cubes deciding an ambiguous face by the cube's own
// configuration, as the classic 15-case table does (face_contour itself keeps the decider). Graded
// like a submission, the search loses every check that counts the march's evaluations (and the
// step-limit check: it has no step limit), the table every check whose meshes hold ambiguous
// faces read two ways: the configurations, the face-sharing pairs. Every other check scores.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "core/paths.h"
#include "support/build_paths.h"
#include "support/run_command.h"

namespace gfxlab {
namespace {

namespace fs = std::filesystem;

TEST(ImplicitShortcuts, AFixedStepSearchAndTheClassicTableLoseTheirChecksAndNothingElse) {
  const fs::path out = fs::path(testing::test_tmp()) / "grade-implicit-shortcuts";
  fs::remove_all(out);
  const std::string runner = testing::fixture_dir() + "/gfxlab_fixture_implicit_shortcuts";
  const testing::CommandResult graded =
      testing::run_command({testing::grader_binary(), "--runner", runner, "--student-dir",
                            (project_root() / "tests/fixtures/submissions/implicit_shortcuts").string(),
                            "--modules", "13", "--jobs", "2", "--backend", "cpu", "--out", out.string()});
  ASSERT_EQ(graded.exit_code, 0) << graded.all();
  std::ifstream in(out / "results.json");
  ASSERT_TRUE(in) << graded.all();
  const nlohmann::json results = nlohmann::json::parse(in);
  const std::map<std::string, std::string> must_fail = {
      // sphere_tracing.cpp: a fixed-step search, its evaluations counted.
      {"13.3 sphere tracing: the CSG scene, 40 rays (t, status, evaluations)", "evaluations"},
      {"13.3 sphere tracing: the CSG scene, other rays", "evaluations"},
      {"13.3 the evaluations counted: a sphere tracer's, no more (a fixed-step search fails)", "evaluations"},
      {"13.3 grazing rays reach the step limit and stop there", "evaluations"},
      // marching_cubes.cpp: the classic table's cracks.
      {"13.4 every cube configuration (256): closed, consistently wound",
       "edges in one triangle only (cracks) = "},
      {"13.4 every pair of cubes sharing a face (4096): no crack", "edges in one triangle only (cracks) = "},
      {"13.4 every pair of cubes sharing a face, other magnitudes", "edges in one triangle only (cracks) = "},
  };
  int failed = 0;
  for (const nlohmann::json& t : results["tests"]) {
    const std::string name = t["name"], output = t["output"];
    const auto expected = must_fail.find(name);
    if (expected == must_fail.end()) {
      EXPECT_EQ(t["score"], t["max_score"]) << name << ": " << output;
      continue;
    }
    ++failed;
    EXPECT_EQ(t["score"].get<double>(), 0.0) << name << ": " << output;
    EXPECT_NE(output.find(expected->second), std::string::npos) << name << ": " << output;
  }
  EXPECT_EQ(failed, static_cast<int>(must_fail.size())) << results.dump(2);
}

}  // namespace
}  // namespace gfxlab
