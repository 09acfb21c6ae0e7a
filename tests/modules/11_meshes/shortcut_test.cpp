// Shortcuts module 11's grader must not pay for (tests/fixtures/submissions/meshes_shortcuts): a
// weld that compares every corner with every vertex, a half-edge build that searches for each pair,
// a one-ring found by scanning every half-edge instead of walking the structure, a split that edits
// the face list and rebuilds the whole half-edge mesh, a collapse that finds b's half-edges by
// scanning the mesh, and a Loop step that searches every face for each edge's opposite vertices.
// Each is right on small inputs. Graded like a submission, the brute-force and scanning ones lose
// exactly the hidden big checks (at their time limit), the scanning one-ring the one_ring check (its
// ring has the right neighbours in the wrong order, so the pictures, which show the set, still
// pass), the rebuilding split every check that counts the records a split changes (and the fuzz
// runs, whose later faces it renumbers), the big simplification (the reference's, collapsing with
// the scanning collapse) its time limit too, and every other check scores.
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

TEST(MeshesShortcuts, BruteForceASkippedStructureAndARebuildLoseTheirChecksAndNothingElse) {
#if defined(GFXLAB_SANITIZER_BUILD)
  GTEST_SKIP() << "graded at full speed by gfxlab_full_size_tests (Release): under the sanitizers the "
                  "fixture's runner takes most of a minute";
#endif
  const fs::path out = fs::path(testing::test_tmp()) / "grade-meshes-shortcuts";
  fs::remove_all(out);
  const std::string runner = testing::fixture_dir() + "/gfxlab_fixture_meshes_shortcuts";
  const testing::CommandResult graded =
      testing::run_command({testing::grader_binary(), "--runner", runner, "--student-dir",
                            (project_root() / "tests/fixtures/submissions/meshes_shortcuts").string(),
                            "--modules", "11", "--jobs", "6", "--backend", "cpu", "--out", out.string()});
  ASSERT_EQ(graded.exit_code, 0) << graded.all();
  std::ifstream in(out / "results.json");
  ASSERT_TRUE(in) << graded.all();
  const nlohmann::json results = nlohmann::json::parse(in);
  const std::map<std::string, std::string> must_fail = {
      {"11.1 375,000 corners weld exactly in about linear time", "timed out"},
      {"11.1 375,000 jittered corners weld within a tolerance in about linear time", "timed out"},
      {"11.2 a 180,000-face grid with three holes builds in about linear time", "timed out"},
      {"11.3 one_ring: every vertex of an icosphere and of a grid with holes (shuffled numbering)", ""},
      {"11.4 split: an interior edge and a boundary edge (the midpoint, four or two faces)",
       "records changed within a local bound = 0, expected 1"},
      {"11.4 split then collapse of the new edge gives back the counts",
       "records changed within a local bound = 0, expected 1"},
      {"11.4 300 random operations on an icosphere, valid after each", ""},
      {"11.4 300 random operations on a grid with a hole, valid after each", ""},
      {"11.4 1,000 random operations on an icosphere, valid after each", ""},
      {"11.4 60,000 random operations on a 405,000-face grid, each local", "timed out"},
      {"11.5 one step on a 100,352-face grid in about linear time", "timed out"},
      // The reference simplify, collapsing with the scanning collapse_edge: 47,000 scans of the mesh.
      {"11.6 100,352 faces to 5,000 in about n log n time", "timed out"},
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
