// Module 12's references and the stability table: de Casteljau in double against the long-double
// reference to degree 30 (bounded near the rounding of one coordinate), the power basis (Horner)
// beside it (its error grows by orders of magnitude: the README's table), the reference arc
// length against closed forms, and the dense distance measure against a polyline it can check.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>

#include "modules/12_bezier/cases.h"
#include "modules/12_bezier/truth.h"

namespace gfxlab::bezier {
namespace {

/// The largest error over 2,001 parameters of `evaluate` against the reference, over the degree's
/// ten random curves (coordinates in [-1, 1]).
template <class Evaluate>
double worst_error(int degree, Evaluate evaluate) {
  double worst = 0;
  for (std::uint32_t seed = 0; seed < 10; ++seed) {
    const ControlPolygon c = random_polygon(degree, 1000 + seed);
    for (int k = 0; k <= 2000; ++k) {
      const double t = k / 2000.0;
      worst = std::max(worst, glm::length(evaluate(c, t) - reference_point(c, t)));
    }
  }
  return worst;
}

TEST(BezierTruth, DeCasteljauStaysNearRoundingToDegree30WhereThePowerBasisDoesNot) {
  std::printf("degree  de Casteljau (double)  power basis (Horner)\n");
  double casteljau_30 = 0, horner_30 = 0, casteljau_max = 0;
  for (int n : {1, 2, 3, 5, 8, 10, 15, 20, 25, 30}) {
    const double casteljau = worst_error(n, [](const ControlPolygon& c, double t) {
      ControlPolygon p = c;
      for (std::size_t r = 1; r < p.size(); ++r)
        for (std::size_t i = 0; i + r < p.size(); ++i) p[i] = (1.0 - t) * p[i] + t * p[i + 1];
      return p[0];
    });
    const double power =
        worst_error(n, [](const ControlPolygon& c, double t) { return horner(power_basis(c), t); });
    std::printf("%6d  %21.3g  %20.3g\n", n, casteljau, power);
    casteljau_max = std::max(casteljau_max, casteljau);
    if (n == 30) casteljau_30 = casteljau, horner_30 = power;
  }
  // de Casteljau's convex combinations: a few units in the last place at every degree.
  EXPECT_LT(casteljau_max, 4e-15);
  // The power basis at degree 30: binomials near 1.5e8 cancel; measured 1e-7 and more.
  EXPECT_GT(horner_30, 1e-9);
  EXPECT_GT(horner_30, 1e6 * casteljau_30);
}

TEST(BezierTruth, ArcLengthMatchesClosedForms) {
  // A straight line's length, spaced unevenly in parameter (its control points bunched).
  const ControlPolygon line = {Vec3(0, 0, 0), Vec3(0.3, 0.4, 0), Vec3(0.6, 0.8, 0), Vec3(3, 4, 0)};
  EXPECT_NEAR(reference_arc_length(line, 0, 1), 5.0, 1e-14);
  // The parabola (t, t^2) on [0, 1]: (2 sqrt(5) + asinh(2)) / 4.
  const ControlPolygon parabola = {Vec3(0, 0, 0), Vec3(0.5, 0, 0), Vec3(1, 1, 0)};
  EXPECT_NEAR(reference_arc_length(parabola, 0, 1), (2 * std::sqrt(5.0) + std::asinh(2.0)) / 4, 1e-14);
  // The cusp is symmetric about t = 1/2: its midpoint by arc length is t = 1/2. There the speed is
  // zero, s(t) - s(1/2) grows as (t - 1/2)^2, and a length good to 1e-16 of the whole fixes t to
  // about 5e-9 only: the check's 1e-7 leaves room for it.
  const std::vector<double> t = reference_arc_length_parameters(cusp_cubic(), 9);
  ASSERT_EQ(t.size(), 9u);
  EXPECT_NEAR(t[4], 0.5, 1e-8);
  const double total = reference_arc_length(cusp_cubic(), 0, 1);
  for (int k = 1; k < 9; ++k)
    EXPECT_NEAR(reference_arc_length(cusp_cubic(), t[k - 1], t[k]), total / 8, 1e-10 * total) << k;
}

TEST(BezierTruth, TheDistanceMeasureSeesAChordsSag) {
  // A quadratic's chord sags by a quarter of the control point's distance from it.
  const ControlPolygon arch = {Vec3(0, 0, 0), Vec3(50, 40, 0), Vec3(100, 0, 0)};
  EXPECT_NEAR(curve_to_polyline_distance(arch, {arch.front(), arch.back()}), 20.0, 1e-6);
  // Split in two, each half's chord (tilted) sags by a little under a quarter of that: 4.64.
  const std::vector<Vec3> two = {arch.front(), reference_point(arch, 0.5), arch.back()};
  EXPECT_NEAR(curve_to_polyline_distance(arch, two), 4.642, 0.005);
  EXPECT_LT(curve_to_polyline_distance(arch, reference_flatten_adaptive(arch, 0.1).points), 0.1);
}

}  // namespace
}  // namespace gfxlab::bezier
