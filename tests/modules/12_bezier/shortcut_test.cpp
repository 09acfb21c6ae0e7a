// Shortcuts module 12's grader must not pay for (tests/fixtures/submissions/bezier_shortcuts): de
// Casteljau by the power basis (monomial coefficients and Horner), adaptive flattening by sampling the
// curve uniformly at a count chosen from the flatness bound, the partial derivatives by central
// differences (h = 1e-6), the adaptive tessellation as the uniform one at kMaxRate (crack-free, but
// not the stated triangles), and arc-length parameters from a 64-segment polyline. Each is right
// enough on easy inputs. Graded like a submission, the power basis loses the degree 1 to 30 check
// (off past 1e-12 from degree 13), the sampler every adaptive flattening check that compares points
// (but not tolerance 0, whose 2^16 samples are the depth limit's end points, nor the one whose control
// points are all the same), the differences every check that compares derivatives or normals to 1e-12
// (the uniform tessellations' normals too; the degenerate corners pass: the vase's normals there are
// (0, 0, +-1) and the differences are within 1e-13 of them), the fine grid every adaptive
// tessellation check (32,768 triangles where the rule gives a few hundred) and the vase's CPU picture
// (other triangles, other Gouraud shading), but not the crack check, and the polyline every
// arc-length check but the zero-length and count-1 ones. Every other check scores.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "support/fixture_grading.h"

namespace gfxlab {
namespace {

TEST(BezierShortcuts, PowerBasisSamplingFiniteDifferencesAFineGridAndChordsLoseTheirChecksAndNothingElse) {
#if defined(GFXLAB_SANITIZER_BUILD)
  GTEST_SKIP() << "graded at full speed by gfxlab_full_size_tests (Release): the fixture's kMaxRate "
                  "tessellations take 1.5 to 2.5 s a check there, which the sanitizers would take past "
                  "the 10 s per check";
#endif
  const nlohmann::json results = testing::grade_fixture("bezier_shortcuts", "12", 2);
  // The first value a failure lists names what is off: a derivative, a normal, a parameter.
  const std::string close = "(tolerance 1e-12 + 1e-12 |expected|)\n  ";
  // kMaxRate's grid: 2 x 128^2 triangles, where the rule gives a few dozen to a few hundred.
  const std::string too_many = "triangles = 32768, expected ";
  const std::map<std::string, std::string> must_fail = {
      // curves.cpp: the power basis.
      {"12.1 de Casteljau: degrees 1 to 30 against exact arithmetic",
       "of 450 values differ " + close + "degree "},
      // flattening.cpp: uniform samples, other points and another number of them.
      {"12.2 adaptive flattening: a loop, exactly the subdivided end points", "points = 25, expected 33"},
      {"12.2 adaptive flattening: a cusp", "points = 49, expected 47"},
      {"12.2 adaptive flattening: an S curve at a coarse tolerance", "points = 9, expected 15"},
      {"12.2 adaptive flattening: degree 30", "points = 64, expected 127"},
      {"12.2 adaptive flattening: a 3D curve", "points = 70, expected 154"},
      // patches.cpp: finite differences, and the normals made from them.
      {"12.3 partial derivatives du and dv: bicubic", close + "du at S("},
      {"12.3 partial derivatives: a 4 x 1 patch", close + "du at S("},
      {"12.3 normals of the saddle z = x y against the analytic ones", close + "normal at ("},
      {"12.3 normals: a 3 x 3 patch", close + "normal at S("},
      {"12.3 normals and derivatives: a 6 x 6 patch", close + "du at S("},
      // The uniform tessellation is right, but its normals are patch_frame's.
      {"12.4 uniform tessellation at rate 3: vertices, numbering, triangles", close + "normal[0]"},
      {"12.4 uniform tessellation: rate 0 counts as 1", close + "normal[0]"},
      // tessellation.cpp: the uniform grid at kMaxRate, 32,768 triangles of 15 values each.
      {"12.4 adaptive tessellation: a vase patch, the stated triangles", too_many},
      {"12.4 adaptive tessellation: a collapsed edge", too_many},
      {"12.4 adaptive tessellation: four edges at four rates", too_many},
      {"12.4 adaptive tessellation: a coarse tolerance (rate 1)", too_many},
      {"12.4 the vase, adaptive, lit by your 05 (cpu)", "pixel(s) differ from the golden"},
      // point_clouds.cpp: a polyline's chords.
      {"12.6 arc length: 12 points on an S curve, equally spaced along it", "(tolerance 1e-07)\n  t[1] = "},
      {"12.6 arc length: 20 points on a degree-9 curve in 3D", "(tolerance 1e-07)\n  t[1] = "},
      {"12.6 arc length: a cusp (speed zero at t = 1/2)", "(tolerance 1e-07)\n  t[1] = "},
      {"12.6 arc length: a loop, 33 points", "(tolerance 1e-07)\n  t[1] = "},
  };
  testing::expect_only_these_fail(results, must_fail);
}

}  // namespace
}  // namespace gfxlab
