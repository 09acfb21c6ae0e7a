// Module 04: the depth-precision study agrees with theory (zbuffer_precision.h): separations well
// above a format's resolution (8x) order every pixel right; separations well below it (1/8) leave the
// order to rounding of the corners' float depths, at best a coin flip, so many pixels are wrong
// (at least 30% in every such cell, 80% on average), on the CPU and on GL alike.
#include <gtest/gtest.h>

#include <cstdio>

#include "module_api/gl_session.h"
#include "modules/04_zbuffer/precision.h"
#include "modules/registry.h"

namespace gfxlab {
namespace {

using namespace zbuffer;

TEST(ZbufferPrecision, TheoryMatchesTheTextbookFormulas) {
  // unorm24 at d = 50 with n = 0.1, f = 100: d^2 (f - n) / (f n (2^24 - 1)) plus the position term.
  const double expected = 2500.0 * 99.9 / (100.0 * 0.1 * 16777215.0) + 50.0 / 16777216.0;
  EXPECT_NEAR(depth_resolution(DepthFormat::Unorm24, 0.1, 100, 50), expected, 1e-12);
  EXPECT_NEAR(depth_resolution(DepthFormat::Unorm16, 0.1, 100, 50) /
                  depth_resolution(DepthFormat::Unorm24, 0.1, 100, 50),
              256.0, 1.0);
  // Reversed float keeps relative precision: about the same Δd / d at ratios 1e2 and 1e6.
  const double r2 = depth_resolution(DepthFormat::ReversedFloat32, 0.1, 10, 5) / 5;
  const double r6 = depth_resolution(DepthFormat::ReversedFloat32, 0.1, 1e5, 5e4) / 5e4;
  EXPECT_LT(r6 / r2, 4.0);
  EXPECT_LT(r6, 4e-7);
  // Standard float32 is no better than unorm24 far from the eye.
  EXPECT_GT(depth_resolution(DepthFormat::Float32, 0.1, 1e5, 5e4),
            0.5 * depth_resolution(DepthFormat::Unorm24, 0.1, 1e5, 5e4));
}

TEST(ZbufferPrecision, TableAgreesWithTheory) {
  GlSession gl;
  const std::vector<PrecisionEntry> table = zbuffer_precision_table(*find_module("04"), &gl, 32);
  std::printf("%s", precision_table_markdown(table).c_str());
  int resolved = 0, unresolved = 0;
  double cpu_sum = 0, gl_sum = 0;
  for (const PrecisionEntry& e : table) {
    const std::string where = std::string(depth_format_name(e.format)) + " f/n " +
                              std::to_string(e.near_far_ratio) + " separation/d " +
                              std::to_string(e.relative_separation);
    if (e.separation_over_resolution >= 8) {
      ++resolved;
      EXPECT_EQ(e.cpu_wrong_percent, 0.0) << where;
      EXPECT_EQ(e.gl_wrong_percent.value_or(-1), 0.0) << where;
    } else if (e.separation_over_resolution <= 1.0 / 8) {
      ++unresolved;
      EXPECT_GE(e.cpu_wrong_percent, 30.0) << where;
      EXPECT_GE(e.gl_wrong_percent.value_or(-1), 30.0) << where;
      cpu_sum += e.cpu_wrong_percent;
      gl_sum += e.gl_wrong_percent.value_or(0);
    }
  }
  EXPECT_GT(resolved, 20);  // the study covers both sides of the prediction
  EXPECT_GT(unresolved, 20);
  EXPECT_GE(cpu_sum / unresolved, 80.0);
  EXPECT_GE(gl_sum / unresolved, 80.0);
}

}  // namespace
}  // namespace gfxlab
