// Module 12 on stiff and extreme input, with the reference solutions: no crash, no hang, no NaN
// where the input is finite, and the bound measured. A NaN control point (which no scene can hold:
// scenes refuse it naming the file) still ends: flattening stops at its depth limit at the latest.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include <glm/geometric.hpp>

#include "modules/12_bezier/cases.h"
#include "modules/12_bezier/truth.h"

namespace gfxlab::bezier {
namespace {

bool finite(const Vec3& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

/// The largest coordinate difference (a length would square 1e300 past the double range).
double largest_difference(const Vec3& a, const Vec3& b) {
  return std::max({std::fabs(a.x - b.x), std::fabs(a.y - b.y), std::fabs(a.z - b.z)});
}

// Evaluation and subdivision are convex combinations: they never overflow or underflow where the
// control points do not (1e-300 to 1e300). The flatness squares distances: the contract's range for
// it is 1e-150 to 1e150, where the flattening is the same at every scale.
TEST(BezierStability, HugeAndTinyCoordinatesKeepTheirRelativeAccuracy) {
  for (const double scale : {1e-300, 1e-150, 1.0, 1e150, 1e300}) {
    const ControlPolygon c = random_polygon(12, 7, scale);
    for (const double t : {0.0, 0.25, 0.5, 0.9, 1.0}) {
      const Vec3 p = de_casteljau(c, t), exact = reference_point(c, t);
      ASSERT_TRUE(finite(p)) << scale;
      EXPECT_LE(largest_difference(p, exact), 4e-15 * scale) << scale << " at " << t;
    }
    const Split s = subdivide(c, 0.3);
    ASSERT_EQ(s.left.size(), c.size());
    for (const Vec3& q : s.left) EXPECT_TRUE(finite(q)) << scale;
    if (scale < 1e-150 || scale > 1e150) continue;
    // The flatness and the flattening scale with the curve (a tolerance of 1e-3 of its size).
    const std::vector<Vec3> line = flatten_adaptive(c, 1e-3 * scale);
    EXPECT_EQ(line.size(), flatten_adaptive(random_polygon(12, 7, 1.0), 1e-3).size()) << scale;
  }
}

TEST(BezierStability, CoincidentPointsACuspAndExtrapolation) {
  const ControlPolygon same(8, Vec3(2, -1, 5));
  EXPECT_EQ(flatten_adaptive(same, 0.1).size(), 2u);
  EXPECT_EQ(de_casteljau(same, 0.37), Vec3(2, -1, 5));
  for (const Vec3& q : hodograph(same)) EXPECT_EQ(q, Vec3(0.0));
  // At the cusp the derivative is zero; the flattening stays within its tolerance through it.
  EXPECT_LT(glm::length(de_casteljau(hodograph(cusp_cubic()), 0.5)), 1e-12);
  EXPECT_LE(curve_to_polyline_distance(cusp_cubic(), flatten_adaptive(cusp_cubic(), 0.05)), 0.05);
  // t outside [0, 1] extrapolates by the same rounds: the polynomial, as the power basis gives it.
  const ControlPolygon c = random_polygon(3, 9);
  for (const double t : {-0.5, 1.5})
    EXPECT_LT(glm::length(de_casteljau(c, t) - horner(power_basis(c), t)), 1e-13) << t;
}

TEST(BezierStability, ANaNControlPointEndsAtTheDepthLimitAndToleranceZeroIsBounded) {
  ControlPolygon c = loop_cubic();
  c[1].x = std::nan("");
  const auto start = std::chrono::steady_clock::now();
  const std::vector<Vec3> line = flatten_adaptive(c, 0.5);
  EXPECT_LE(line.size(), (1u << kMaxFlattenDepth) + 1) << "at most the depth limit's points";
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
  // Tolerance 0 and NaN split to the depth limit: 65,537 points, the last P_n exactly.
  const std::vector<Vec3> deepest = flatten_adaptive(random_polygon(30, 3), 0.0);
  ASSERT_EQ(deepest.size(), (1u << kMaxFlattenDepth) + 1);
  EXPECT_EQ(deepest.back(), random_polygon(30, 3).back());
  EXPECT_EQ(flatten_adaptive(random_polygon(5, 3), std::nan("")).size(), (1u << kMaxFlattenDepth) + 1);
}

TEST(BezierStability, Degree30PatchesAndExtremeRatesTessellateFinitely) {
  const Patch big = random_patch(30, 3, 4);               // degree 30 in u
  const PatchMesh mesh = tessellate_adaptive(big, 1e-9);  // every rate at kMaxRate
  EXPECT_EQ(mesh.triangles.size(), static_cast<std::size_t>(2 * kMaxRate * kMaxRate));
  double worst = 0;
  for (std::size_t v = 0; v < mesh.uvs.size(); v += 97) {
    ASSERT_TRUE(finite(mesh.positions[v]) && finite(mesh.normals[v]));
    worst = std::max(worst, glm::length(mesh.positions[v] -
                                        reference_patch_frame(big, mesh.uvs[v].x, mesh.uvs[v].y).position));
  }
  EXPECT_LT(worst, 1e-14);
  EXPECT_EQ(tessellate_uniform(big, 100000).triangles.size(),
            static_cast<std::size_t>(2 * kMaxRate * kMaxRate));
  EXPECT_EQ(tessellate_uniform(big, -3).triangles.size(), 2u);
  // A patch that is a point: every normal (0, 0, 0), never NaN.
  for (const Vec3& n : tessellate_adaptive(point_patch(), 0.01).normals) EXPECT_EQ(n, Vec3(0.0));
}

}  // namespace
}  // namespace gfxlab::bezier
