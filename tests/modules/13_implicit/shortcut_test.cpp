// Shortcuts module 13's grader must not pay for (tests/fixtures/submissions/implicit_shortcuts): the
// march as a fixed-step search of 0.01 units refined by bisection (right to 1e-9 on these scenes,
// and honest about its steps), and marching cubes deciding an ambiguous face by the cube's own
// configuration, as the classic 15-case table does (face_contour itself keeps the decider). Graded
// like a submission, the search loses every check that counts the march's evaluations (and the
// step-limit check: it has no step limit), the table every check whose meshes hold ambiguous
// faces read two ways: the configurations, the face-sharing pairs. Every other check scores.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "support/fixture_grading.h"

namespace gfxlab {
namespace {

TEST(ImplicitShortcuts, AFixedStepSearchAndTheClassicTableLoseTheirChecksAndNothingElse) {
  const nlohmann::json results = testing::grade_fixture("implicit_shortcuts", "13", 2);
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
  testing::expect_only_these_fail(results, must_fail);
}

}  // namespace
}  // namespace gfxlab
