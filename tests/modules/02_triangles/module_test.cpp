// Module 02 unit tests: each task's function against hand-worked values (these fail on the stubs).
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "contracts/triangles.h"
#include "geometry/clip.h"
#include "modules/02_triangles/scene.h"
#include "modules/02_triangles/truth.h"
#include "support/raster_ascii.h"

namespace gfxlab {
namespace {

using triangles::FixedTriangle;

FixedTriangle tri(glm::vec2 a, glm::vec2 b, glm::vec2 c) {
  return {{to_fixed(a), to_fixed(b), to_fixed(c)}};
}

/// The pixels whose centres `covers` puts inside, as ASCII rows.
std::vector<std::string> covered_rows(const std::vector<FixedTriangle>& list, int w, int h) {
  Framebuffer fb(w, h, false);
  for (const FixedTriangle& t : list)
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        if (triangles::covers(t, pixel_centre(x, y))) fb.set_pixel(x, y, Color(1, 1, 1, 1));
  return testing::drawn_rows(fb.color);
}

TEST(TrianglesEdges, EdgeFunctionIsTwiceTheSignedAreaInFixedPoint) {
  const FixedPoint a{0, 0}, b{256, 0}, p{0, 256};
  EXPECT_EQ(triangles::edge_function(a, b, p), 256 * 256);   // p left of a -> b
  EXPECT_EQ(triangles::edge_function(b, a, p), -256 * 256);  // right of b -> a
  EXPECT_EQ(triangles::edge_function(a, b, FixedPoint{512, 0}), 0);
  // No overflow for corners at the guard band of a 16384-pixel framebuffer.
  const std::int64_t far = std::int64_t{3 * 16384} * 256;
  EXPECT_EQ(triangles::edge_function({-far, -far}, {far, -far}, {-far, far}), 4 * far * far);
}

TEST(TrianglesEdges, TieRuleOwnsLeftAndBottomEdges) {
  EXPECT_TRUE(triangles::edge_owns_ties({0, 256}, {0, 0}));     // going down: a left edge
  EXPECT_FALSE(triangles::edge_owns_ties({0, 0}, {0, 256}));    // going up: a right edge
  EXPECT_TRUE(triangles::edge_owns_ties({0, 0}, {256, 0}));     // horizontal, going right: bottom
  EXPECT_FALSE(triangles::edge_owns_ties({256, 0}, {0, 0}));    // horizontal, going left: top
  EXPECT_TRUE(triangles::edge_owns_ties({0, 256}, {256, 0}));   // down and right: left
  EXPECT_FALSE(triangles::edge_owns_ties({256, 0}, {0, 256}));  // up and left: right
}

TEST(TrianglesEdges, CoversEitherWindingAndNothingForZeroArea) {
  const glm::vec2 a(1.5f, 1.5f), b(7.5f, 1.5f), c(1.5f, 6.5f);
  const auto ccw = covered_rows({tri(a, b, c)}, 9, 8);
  EXPECT_EQ(ccw, covered_rows({tri(a, c, b)}, 9, 8));
  EXPECT_EQ(ccw, testing::art(R"(
      .........
      .........
      .##......
      .###.....
      .####....
      .#####...
      .######..
      .........)"));
  EXPECT_EQ(covered_rows({tri(a, a, a), tri(a, b, {13.5f, 1.5f}), tri(a, {3.5f, 3.5f}, {5.5f, 5.5f})}, 9, 8),
            covered_rows({}, 9, 8));
}

TEST(TrianglesEdges, SharedEdgeSamplesDrawnExactlyOnce) {
  // A square of two triangles whose diagonal passes through pixel centres, in every corner order.
  const glm::vec2 p0(1.5f, 1.5f), p1(9.5f, 1.5f), p2(9.5f, 9.5f), p3(1.5f, 9.5f);
  for (int order = 0; order < 3; ++order) {
    FixedTriangle t0 = tri(p0, p1, p2), t1 = tri(p2, p3, p0);
    std::rotate(t0.corners.begin(), t0.corners.begin() + order, t0.corners.end());
    std::swap(t1.corners[0], t1.corners[order]);
    for (int y = 0; y < 12; ++y)
      for (int x = 0; x < 12; ++x) {
        const int n = triangles::covers(t0, pixel_centre(x, y)) + triangles::covers(t1, pixel_centre(x, y));
        const bool inside_square = x >= 1 && x < 9 && y >= 1 && y < 9;  // left, bottom owned
        EXPECT_EQ(n, inside_square ? 1 : 0) << "pixel (" << x << ", " << y << ") order " << order;
      }
  }
}

TEST(TrianglesTraversal, BoundingBoxRoundsNegativesDownAndClips) {
  const auto box = triangles::bounding_box(tri({-3.2f, 1.7f}, {9.9f, -2.0f}, {5.3f, 14.0f}), 12, 8);
  EXPECT_EQ(box.x0, 0);
  EXPECT_EQ(box.y0, 0);
  EXPECT_EQ(box.x1, 9);
  EXPECT_EQ(box.y1, 7);
  // Fixed point -129 lies in pixel -1 (spanning [-384, -128)), not pixel 0.
  const FixedTriangle left{{FixedPoint{-129, 0}, FixedPoint{-130, 10}, FixedPoint{-200, 5}}};
  EXPECT_TRUE(triangles::bounding_box(left, 12, 8).empty());
  const FixedTriangle edge{{FixedPoint{-128, 0}, FixedPoint{-130, 10}, FixedPoint{-200, 5}}};
  EXPECT_EQ(triangles::bounding_box(edge, 12, 8).x1, 0);
  EXPECT_TRUE(triangles::bounding_box(tri({20, 1}, {30, 2}, {25, 7}), 12, 8).empty());
}

TEST(TrianglesTraversal, SetupOrientsCounterClockwiseWithConsistentEdges) {
  const FixedTriangle cw = tri({4.5f, 6.5f}, {10.5f, 2.5f}, {1.5f, 1.5f});
  const triangles::TriangleSetup s = triangles::setup_triangle(cw, 12, 8);
  EXPECT_TRUE(s.was_clockwise);
  EXPECT_GT(s.twice_area, 0);
  EXPECT_EQ(s.twice_area,
            triangles::edge_function(s.triangle.corners[0], s.triangle.corners[1], s.triangle.corners[2]));
  for (int i = 0; i < 3; ++i) {
    const FixedPoint a = s.triangle.corners[(i + 1) % 3], b = s.triangle.corners[(i + 2) % 3];
    const FixedPoint o = pixel_centre(s.box.x0, s.box.y0);
    EXPECT_EQ(s.edge_at_box_origin[i], triangles::edge_function(a, b, o));
    EXPECT_EQ(s.edge_at_box_origin[i] + 3 * s.step_x[i] + 5 * s.step_y[i],
              triangles::edge_function(a, b, {o.x + 3, o.y + 5}));
    EXPECT_EQ(s.inside_from[i], triangles::edge_owns_ties(a, b) ? 0 : 1);
  }
  EXPECT_TRUE(triangles::setup_triangle(tri({1, 1}, {2, 2}, {3, 3}), 12, 8).box.empty() ||
              triangles::setup_triangle(tri({1, 1}, {2, 2}, {3, 3}), 12, 8).twice_area == 0);
}

/// draw_triangle agrees with covers at every sample of every pattern, on random triangles.
TEST(TrianglesTraversal, DrawTriangleAgreesWithCoversAtEverySample) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> pos(-6.0f, 22.0f);
  for (int samples : {1, 4, 16}) {
    const SamplePattern pattern = sample_pattern(samples);
    for (int n = 0; n < 200; ++n) {
      const FixedTriangle t = tri({pos(rng), pos(rng)}, {pos(rng), pos(rng)}, {pos(rng), pos(rng)});
      SampleBuffer buffer(16, 12, samples, Color(0, 0, 0, 1));
      triangles::draw_triangle(triangles::setup_triangle(t, 16, 12), pattern, Color(1, 1, 1, 1), buffer);
      for (int y = 0; y < 12; ++y)
        for (int x = 0; x < 16; ++x)
          for (int s = 0; s < samples; ++s) {
            const FixedPoint p{pixel_centre(x, y).x + pattern.offsets[s].x,
                               pixel_centre(x, y).y + pattern.offsets[s].y};
            ASSERT_EQ(buffer.at(x, y, s) == Color(1, 1, 1, 1), triangles::covers(t, p))
                << samples << " spp, triangle " << n << ", pixel (" << x << ", " << y << ") sample " << s;
          }
    }
  }
}

TEST(TrianglesSupersampling, ResolveAveragesEverySampleAndChannel) {
  SampleBuffer samples(2, 1, 4, Color(0, 0, 0, 1));
  samples.at(0, 0, 1) = Color(1, 1, 1, 1);
  samples.at(1, 0, 0) = Color(1, 0.5f, 0, 0);
  samples.at(1, 0, 3) = Color(0, 0.5f, 1, 0);
  Framebuffer fb(2, 1, false);
  triangles::resolve(samples, fb);
  EXPECT_EQ(fb.color.at(0, 0), Color(0.25f, 0.25f, 0.25f, 1));
  EXPECT_EQ(fb.color.at(1, 0), Color(0.25f, 0.25f, 0.25f, 0.5f));
}

TEST(TrianglesSupersampling, SixteenSamplePatternIsTheFourPatternInEachQuarter) {
  const SamplePattern four = sample_pattern(4), sixteen = sample_pattern(16);
  ASSERT_EQ(sixteen.count(), 16);
  for (int q = 0; q < 4; ++q)
    for (int s = 0; s < 4; ++s) {
      const FixedPoint p = sixteen.offsets[q * 4 + s];
      EXPECT_EQ(p.x, (q % 2) * 128 - 64 + four.offsets[s].x / 2);
      EXPECT_EQ(p.y, (q / 2) * 128 - 64 + four.offsets[s].y / 2);
    }
}

TEST(TrianglesScene, ClipToBandKeepsSharedCutsIdentical) {
  const Rect band = guard_band(64, 48);
  const Color c(1, 0, 0, 1);
  const Triangle2D a{{Vertex2D{{-1e9f, -1e9f}, c}, Vertex2D{{1e9f, -1e9f}, c}, Vertex2D{{1e9f, 1e9f}, c}}};
  const Triangle2D b{{Vertex2D{{1e9f, 1e9f}, c}, Vertex2D{{-1e9f, 1e9f}, c}, Vertex2D{{-1e9f, -1e9f}, c}}};
  const auto pa = triangles::clip_to_band(a, band), pb = triangles::clip_to_band(b, band);
  ASSERT_FALSE(pa.empty());
  ASSERT_FALSE(pb.empty());
  for (const auto& list : {pa, pb})
    for (const Triangle2D& t : list)
      for (const Vertex2D& v : t.corners) {
        EXPECT_GE(v.position.x, band.min.x);
        EXPECT_LE(v.position.x, band.max.x);
        EXPECT_GE(v.position.y, band.min.y);
        EXPECT_LE(v.position.y, band.max.y);
      }
  // Both cut the shared diagonal at the same points: where it enters and leaves the band.
  auto on_diagonal = [](const std::vector<Triangle2D>& list) {
    std::set<std::pair<float, float>> points;
    for (const Triangle2D& t : list)
      for (const Vertex2D& v : t.corners)
        if (v.position.x == v.position.y) points.insert({v.position.x, v.position.y});
    return points;
  };
  EXPECT_EQ(on_diagonal(pa), on_diagonal(pb));
  EXPECT_EQ(on_diagonal(pa), (std::set<std::pair<float, float>>{{-48.0f, -48.0f}, {96.0f, 96.0f}}));
  // A triangle wholly outside gives nothing.
  EXPECT_TRUE(triangles::clip_to_band(
                  {{Vertex2D{{1e6f, 0}, c}, Vertex2D{{2e6f, 0}, c}, Vertex2D{{1e6f, 9}, c}}}, band)
                  .empty());
}

TEST(TrianglesScene, GroundTruthIsTheCoveredFraction) {
  StageLog log;
  const Color c(1, 1, 1, 1);
  // The left half of pixel (1, 1) and all of pixel (0, 0)..: a rectangle from x = 0 to 1.5, y = 0 to 2.
  const std::vector<Triangle2D> list = {
      {{Vertex2D{{0, 0}, c}, Vertex2D{{1.5f, 0}, c}, Vertex2D{{1.5f, 2}, c}}},
      {{Vertex2D{{0, 0}, c}, Vertex2D{{1.5f, 2}, c}, Vertex2D{{0, 2}, c}}}};
  const auto prepared = triangles::prepare_triangles(list, "test", 4, 4, log);
  const Image truth = triangles::coverage_ground_truth(prepared, 4, 4, Color(0, 0, 0, 1));
  EXPECT_FLOAT_EQ(truth.at(0, 0).r, 1.0f);
  EXPECT_FLOAT_EQ(truth.at(1, 1).r, 0.5f);
  EXPECT_FLOAT_EQ(truth.at(2, 1).r, 0.0f);
  EXPECT_FLOAT_EQ(truth.at(0, 1).a, 1.0f);
}

}  // namespace
}  // namespace gfxlab
