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

#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "support/fixture_grading.h"

namespace gfxlab {
namespace {

TEST(MeshesShortcuts, BruteForceASkippedStructureAndARebuildLoseTheirChecksAndNothingElse) {
#if defined(GFXLAB_SANITIZER_BUILD)
  GTEST_SKIP() << "graded at full speed by gfxlab_full_size_tests (Release): under the sanitizers the "
                  "fixture's runner takes most of a minute";
#endif
  const nlohmann::json results = testing::grade_fixture("meshes_shortcuts", "11", 6);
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
  testing::expect_only_these_fail(results, must_fail);
}

}  // namespace
}  // namespace gfxlab
