// Module 03 unit tests: 03.1 barycentric coordinates, 03.2 interpolation and draw_triangle, 03.3
// perspective correction, 03.4 clipping (incl. triangles crossing w = 0), the wiring's noperspective
// rule for clipped corners, and the ground truth.
#include <gtest/gtest.h>

#include <cmath>

#include "contracts/barycentrics.h"
#include "core/paths.h"
#include "module_api/render.h"
#include "modules/03_barycentrics/pipeline.h"
#include "modules/03_barycentrics/truth.h"
#include "modules/registry.h"
#include "support/raster_ascii.h"

namespace gfxlab {
namespace {

using barycentrics::Interpolation;

ClipVertex clip_vertex(glm::vec4 position, Color color = Color(1, 1, 1, 1), glm::vec2 uv = {0, 0}) {
  ClipVertex v;
  v.position = position;
  v.color = color;
  v.uv = uv;
  return v;
}

float plane_distance(const ClipVertex& v, glm::vec4 p) {
  return v.position.x * p.x + v.position.y * p.y + v.position.z * p.z + v.position.w * p.w;
}

// ---- 03.1 ----

TEST(Barycentrics, FromEdgesIsTheAreaRatio) {
  const glm::dvec3 l = barycentrics::barycentric_from_edges({100, 200, 700}, 1000);
  EXPECT_DOUBLE_EQ(l.x, 0.1);
  EXPECT_DOUBLE_EQ(l.y, 0.2);
  EXPECT_DOUBLE_EQ(l.z, 0.7);
  const glm::dvec3 outside = barycentrics::barycentric_from_edges({-50, 300, 250}, 500);
  EXPECT_DOUBLE_EQ(outside.x, -0.1);
  EXPECT_DOUBLE_EQ(outside.x + outside.y + outside.z, 1.0);
}

TEST(Barycentrics, CornersCentroidAndOutsidePoints) {
  const triangles::TriangleSetup setup =
      triangles::setup_triangle({{FixedPoint{0, 0}, FixedPoint{3 * 256, 0}, FixedPoint{0, 3 * 256}}}, 8, 8);
  const glm::dvec3 at_c0 = barycentrics::barycentric(setup, {0, 0});
  EXPECT_EQ(at_c0, glm::dvec3(1, 0, 0));
  EXPECT_EQ(barycentrics::barycentric(setup, {768, 0}), glm::dvec3(0, 1, 0));
  EXPECT_EQ(barycentrics::barycentric(setup, {0, 768}), glm::dvec3(0, 0, 1));
  const glm::dvec3 centroid = barycentrics::barycentric(setup, {256, 256});
  EXPECT_NEAR(centroid.x, 1.0 / 3, 1e-15);
  EXPECT_NEAR(centroid.y, 1.0 / 3, 1e-15);
  const glm::dvec3 outside = barycentrics::barycentric(setup, {1024, 512});
  EXPECT_LT(outside.x, 0);
  EXPECT_NEAR(outside.x + outside.y + outside.z, 1.0, 1e-15);
}

TEST(Barycentrics, ClockwiseSetupUsesTheSwappedCorners) {
  // Given clockwise {a, c, b}, setup_triangle stores {a, b, c}: coordinates refer to that order.
  const triangles::TriangleSetup setup =
      triangles::setup_triangle({{FixedPoint{0, 0}, FixedPoint{0, 768}, FixedPoint{768, 0}}}, 8, 8);
  ASSERT_TRUE(setup.was_clockwise);
  EXPECT_EQ(barycentrics::barycentric(setup, {768, 0}), glm::dvec3(0, 1, 0));
  EXPECT_EQ(barycentrics::barycentric(setup, {0, 768}), glm::dvec3(0, 0, 1));
}

// ---- 03.2 ----

TEST(Barycentrics, InterpolateIsTheWeightedSum) {
  const glm::vec4 a =
      barycentrics::interpolate({0.25, 0.5, 0.25}, {-1, 0, 2, 1}, {3, 1, 0, 0.5f}, {1, 1, 1, 0});
  EXPECT_EQ(a, glm::vec4(1.5f, 0.75f, 0.75f, 0.5f));
}

WindowTriangle window_triangle(glm::vec2 a, glm::vec2 b, glm::vec2 c, Color ca, Color cb, Color cc,
                               glm::vec3 inv_w = glm::vec3(1)) {
  WindowTriangle t;
  t.corners[0].position = {a, 0};
  t.corners[1].position = {b, 0};
  t.corners[2].position = {c, 0};
  t.corners[0].color = ca, t.corners[1].color = cb, t.corners[2].color = cc;
  t.corners[0].inv_w = inv_w.x, t.corners[1].inv_w = inv_w.y, t.corners[2].inv_w = inv_w.z;
  return t;
}

TEST(Barycentrics, DrawTriangleCoversWhat02Covers) {
  // The same pixels as 02's draw_triangle (one sample at the centre), the tie rule included.
  const WindowTriangle t =
      window_triangle({1.5f, 1.5f}, {9.5f, 1.5f}, {1.5f, 7.5f}, {1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1});
  Framebuffer fb(12, 10, false);
  barycentrics::draw_triangle(t, Interpolation::ScreenSpace, fb);
  const triangles::FixedTriangle fixed = {
      {to_fixed({1.5f, 1.5f}), to_fixed({9.5f, 1.5f}), to_fixed({1.5f, 7.5f})}};
  std::size_t drawn = 0;
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 12; ++x) {
      const bool covered = triangles::covers(fixed, pixel_centre(x, y));
      EXPECT_EQ(fb.color.at(x, y) != Color(0, 0, 0, 1), covered) << x << ", " << y;
      drawn += covered ? 1 : 0;
    }
  EXPECT_EQ(drawn, 30u);  // the hypotenuse owns none of the centres on it (not a left or bottom edge)
  EXPECT_EQ(fb.out_of_bounds_writes(), 0u);
  // The corner pixel centres carry the corner colours.
  EXPECT_EQ(fb.color.at(1, 1), Color(1, 0, 0, 1));
}

TEST(Barycentrics, DrawTriangleEitherWindingGivesTheSameImage) {
  const Color r(1, 0, 0, 1), g(0, 1, 0, 1), b(0, 0, 1, 1);
  Framebuffer ccw(16, 16, false), cw(16, 16, false);
  barycentrics::draw_triangle(window_triangle({0.7f, 1.2f}, {15.1f, 3.3f}, {6.2f, 14.9f}, r, g, b),
                              Interpolation::ScreenSpace, ccw);
  barycentrics::draw_triangle(window_triangle({0.7f, 1.2f}, {6.2f, 14.9f}, {15.1f, 3.3f}, r, b, g),
                              Interpolation::ScreenSpace, cw);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) EXPECT_EQ(ccw.color.at(x, y), cw.color.at(x, y)) << x << ", " << y;
}

TEST(Barycentrics, SharedEdgeIsDrawnOnce) {
  // Two triangles of a square, additive-free check: every pixel centre inside the square drawn by
  // exactly one triangle (count with distinct alpha).
  Framebuffer first(10, 10, false, Color(0, 0, 0, 0)), second(10, 10, false, Color(0, 0, 0, 0));
  const Color c(1, 1, 1, 1);
  barycentrics::draw_triangle(window_triangle({1, 1}, {9, 1}, {9, 9}, c, c, c), Interpolation::ScreenSpace,
                              first);
  barycentrics::draw_triangle(window_triangle({1, 1}, {9, 9}, {1, 9}, c, c, c), Interpolation::ScreenSpace,
                              second);
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 10; ++x) {
      const int count = (first.color.at(x, y).a > 0) + (second.color.at(x, y).a > 0);
      EXPECT_EQ(count, x >= 1 && x < 9 && y >= 1 && y < 9 ? 1 : 0) << x << ", " << y;
    }
}

// ---- 03.3 ----

TEST(Barycentrics, PerspectiveCorrectWeighsByInverseW) {
  const glm::dvec3 same = barycentrics::perspective_correct({0.2, 0.3, 0.5}, {0.5, 0.5, 0.5});
  EXPECT_NEAR(same.x, 0.2, 1e-15);
  EXPECT_NEAR(same.z, 0.5, 1e-15);
  const glm::dvec3 l = barycentrics::perspective_correct({0.5, 0.5, 0}, {2, 0.25, 1});
  EXPECT_NEAR(l.x, 1.0 / 1.125, 1e-15);  // (0.5 * 2) / (0.5 * 2 + 0.5 * 0.25)
  EXPECT_NEAR(l.x + l.y + l.z, 1.0, 1e-15);
}

TEST(Barycentrics, PerspectiveMidpointOfAnEdgeLeansToTheNearCorner) {
  // Corner 0 at w = 1, corner 1 at w = 4: the window midpoint of the edge is 1/5 of the way in depth.
  const WindowTriangle t = window_triangle({0.5f, 0.5f}, {16.5f, 0.5f}, {0.5f, 16.5f}, {0, 0, 0, 1},
                                           {1, 0, 0, 1}, {0, 0, 0, 1}, {1.0f, 0.25f, 1.0f});
  Framebuffer perspective(20, 20, false), screen(20, 20, false);
  barycentrics::draw_triangle(t, Interpolation::Perspective, perspective);
  barycentrics::draw_triangle(t, Interpolation::ScreenSpace, screen);
  EXPECT_NEAR(screen.color.at(8, 0).r, 0.5f, 1e-6);
  EXPECT_NEAR(perspective.color.at(8, 0).r, 0.5 * 0.25 / (0.5 + 0.5 * 0.25), 1e-6);
}

// ---- 03.4 ----

TEST(Barycentrics, ClipOneCornerOutsideGivesAQuad) {
  const ClipPolygon triangle = {clip_vertex({-1, -1, 0, 1}, {1, 0, 0, 1}),
                                clip_vertex({1, -1, 0, 1}, {0, 1, 0, 1}),
                                clip_vertex({0, 1, -3, 1}, {0, 0, 1, 1})};
  const ClipPolygon out = barycentrics::clip_polygon(triangle, barycentrics::kNearPlane);
  ASSERT_EQ(out.size(), 4u);
  EXPECT_EQ(out[0].position, triangle[0].position);
  EXPECT_EQ(out[1].position, triangle[1].position);
  // Edge 1 -> 2: d = 1 and -2, so the cut is a third of the way: z = -1, colour 2/3 green, 1/3 blue.
  EXPECT_NEAR(out[2].position.z, -1, 1e-6);
  EXPECT_NEAR(out[2].color.g, 2.0 / 3, 1e-6);
  EXPECT_NEAR(out[3].color.b, 1.0 / 3, 1e-6);
  for (const ClipVertex& v : out) EXPECT_GE(plane_distance(v, barycentrics::kNearPlane), -1e-6f);
}

TEST(Barycentrics, ClipTwoCornersOutsideGivesATriangle) {
  const ClipPolygon triangle = {clip_vertex({-1, -1, -4, 2}), clip_vertex({1, -1, 0, 1}),
                                clip_vertex({0, 1, -6, 3})};
  EXPECT_EQ(barycentrics::clip_polygon(triangle, barycentrics::kNearPlane).size(), 3u);
}

TEST(Barycentrics, ClipInsideOutsideAndOnThePlane) {
  const ClipPolygon inside = {clip_vertex({-1, -1, 0, 1}), clip_vertex({1, -1, 0.2f, 1}),
                              clip_vertex({0, 1, -0.5f, 1})};
  const ClipPolygon kept = barycentrics::clip_polygon(inside, barycentrics::kNearPlane);
  ASSERT_EQ(kept.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(kept[i].position, inside[i].position);
  const ClipPolygon behind = {clip_vertex({0, 0, -0.5f, -1}), clip_vertex({1, 0, -1, -2}),
                              clip_vertex({0, 1, -0.5f, -1})};
  EXPECT_TRUE(barycentrics::clip_polygon(behind, barycentrics::kNearPlane).empty());
  const ClipPolygon touching = {clip_vertex({0, 0, -1, 1}), clip_vertex({1, 0, 0, 1}),
                                clip_vertex({0, 1, 0, 1})};
  EXPECT_EQ(barycentrics::clip_polygon(touching, barycentrics::kNearPlane).size(), 3u);
  const ClipPolygon nan_corner = {clip_vertex({0, 0, std::nanf(""), 1}), clip_vertex({1, 0, 0, 1}),
                                  clip_vertex({0, 1, 0, 1})};
  EXPECT_TRUE(barycentrics::clip_polygon(nan_corner, barycentrics::kNearPlane).empty());
}

TEST(Barycentrics, ClipTrianglesCrossingTheEyePlane) {
  // A corner behind the eye (w < 0) and one exactly at w = 0: every corner kept or made has w > 0.
  for (float w : {-1.0f, 0.0f, -1e-7f, -1e6f}) {
    const ClipPolygon triangle = {clip_vertex({-0.5f, 0.2f, 1.5f, 2}), clip_vertex({0.6f, -0.3f, 1.8f, 2.5f}),
                                  clip_vertex({0.1f, 0.4f, -1.2f - std::fabs(w), w})};
    const ClipPolygon out = barycentrics::clip_polygon(triangle, barycentrics::kNearPlane);
    ASSERT_EQ(out.size(), 4u) << "w = " << w;
    for (const ClipVertex& v : out) {
      EXPECT_GT(v.position.w, 0) << "w = " << w;
      EXPECT_GE(plane_distance(v, barycentrics::kNearPlane), -1e-5f * v.position.w) << "w = " << w;
      EXPECT_TRUE(is_finite(v));
    }
  }
}

TEST(Barycentrics, ClipMatchesTheFrameworkReference) {
  const ClipPolygon quad = {
      clip_vertex({-1, -1, 0, 1}, {1, 0, 0, 1}), clip_vertex({1, -1, -2, 1}, {0, 1, 0, 1}),
      clip_vertex({1, 1, -3, 1}, {0, 0, 1, 1}), clip_vertex({-1, 1, 0.5f, 1}, {1, 1, 0, 1})};
  const ClipPolygon a = barycentrics::clip_polygon(quad, barycentrics::kNearPlane);
  const ClipPolygon b = barycentrics::reference_clip_polygon(quad, barycentrics::kNearPlane);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(a[i].position[k], b[i].position[k], 1e-6);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(a[i].color[k], b[i].color[k], 1e-6);
  }
}

TEST(Barycentrics, MesaCrossingRuleMeasuresFromTheNearerCorner) {
  // d = 0.001 and -1000: t from the inside corner would round to the corner itself; from the outside
  // corner t = 1000 / 1000.001 keeps the cut on the plane to float precision.
  const ClipPolygon triangle = {clip_vertex({0, 0, -0.999f, 1}), clip_vertex({1, 0, -1001, 1}),
                                clip_vertex({0, 1, 0, 1})};
  const ClipPolygon out = barycentrics::reference_clip_polygon(triangle, barycentrics::kNearPlane);
  ASSERT_EQ(out.size(), 4u);
  for (const ClipVertex& v : out) EXPECT_GE(plane_distance(v, barycentrics::kNearPlane), -1e-3f);
}

// ---- the wiring ----

TEST(BarycentricsPipeline, NoperspectiveCornersTakeTheWindowFraction) {
  // Far plane: d = w - z is 1 at A and -4 at B, so the cut on A -> B is at t = 1/5 in clip space,
  // (0.4, 0, 1.2, 1.2), whose window x (after the divide) 1/3 is a third of the way from A's (0) to
  // B's (1): its noperspective colour is 1/3 of the way, its perspective (clip-space) one 1/5.
  const ClipPolygon triangle = {clip_vertex({0, 0, 0, 1}, {0, 0, 0, 1}),
                                clip_vertex({2, 0, 6, 2}, {1, 0, 0, 1}),
                                clip_vertex({0, 0.5f, 0, 1}, {0, 0, 0, 1})};
  ClipPolygon clipped = barycentrics::reference_clip_polygon(triangle, barycentrics::kFarPlane);
  ASSERT_EQ(clipped.size(), 4u);
  EXPECT_NEAR(clipped[1].color.r, 0.2, 1e-6);
  EXPECT_NEAR(clipped[2].color.r, 0.2, 1e-6);
  barycentrics::noperspective_corners(triangle, barycentrics::kFarPlane, clipped);
  EXPECT_NEAR(clipped[1].color.r, 1.0 / 3, 1e-6);
  EXPECT_NEAR(clipped[2].color.r, 1.0 / 3, 1e-6);
  EXPECT_EQ(clipped[0].color, triangle[0].color);  // kept corners keep their colours
  EXPECT_EQ(clipped[3].color, triangle[2].color);
}

TEST(BarycentricsPipeline, TrianglesWhollyBehindTheCameraVanishAndCrossingOnesAreCut) {
  const PipelineViewport vp = pipeline_viewport(32, 32);
  std::vector<WindowTriangle> out;
  barycentrics::window_triangles(
      {clip_vertex({0, 0, -2, -1}), clip_vertex({1, 0, -2, -1}), clip_vertex({0, 1, -2, -1})}, 0, vp,
      Interpolation::Perspective, &barycentrics::clip_polygon, out);
  EXPECT_TRUE(out.empty());
  barycentrics::window_triangles({clip_vertex({-0.3f, -0.3f, 0, 1}), clip_vertex({0.0f, -0.3f, 0, 1}),
                                  clip_vertex({-0.2f, 0.1f, -3, -1})},
                                 7, vp, Interpolation::Perspective, &barycentrics::clip_polygon, out);
  ASSERT_FALSE(out.empty());
  for (const WindowTriangle& t : out) {
    EXPECT_EQ(t.source, 7u);
    for (const WindowVertex& v : t.corners) {
      EXPECT_GT(v.inv_w, 0);
      EXPECT_TRUE(std::isfinite(v.position.x) && std::isfinite(v.position.y));
      // clipped to the pipeline viewport: window coordinates stay within it
      EXPECT_GE(v.position.x, static_cast<float>(vp.x) - 1);
      EXPECT_LE(v.position.x, static_cast<float>(vp.x + vp.width) + 1);
    }
  }
}

TEST(BarycentricsPipeline, GroundTruthOfTheRgbTriangleIsCloseToTheCpuImage) {
  auto module = find_module("03");
  const Scene scene = load_scene(resolve_path("data/scenes/03_barycentrics/rgb_triangle.json"));
  ParameterValues params(module->info().parameters);
  const RenderOutput cpu = render_cpu(*module, scene, scene.width, scene.height, params);
  StageLog log;
  const RenderRequest request{scene, scene.width, scene.height, params, log};
  const auto truth = find_truth("03")->image(request);
  ASSERT_TRUE(truth.has_value());
  const Metric error = find_truth("03")->error(request, cpu.image, *truth);
  RecordProperty("rgb_triangle truth error", std::to_string(error.value));
  EXPECT_LT(error.value, 0.5) << error.unit;  // only edge pixels whose centres the 1/256 snap moves
}

TEST(BarycentricsPipeline, ScreenSpaceIsFurtherFromTheTruthThanPerspective) {
  auto module = find_module("03");
  const Scene scene = load_scene(resolve_path("data/scenes/03_barycentrics/perspective_plane.json"));
  double errors[2] = {0, 0};
  int i = 0;
  for (const char* mode : {"perspective", "screen"}) {
    ParameterValues params(module->info().parameters);
    params.set("interpolation", mode);
    const RenderOutput cpu = render_cpu(*module, scene, scene.width, scene.height, params);
    StageLog log;
    const RenderRequest request{scene, scene.width, scene.height, params, log};
    errors[i++] = find_truth("03")->error(request, cpu.image, *find_truth("03")->image(request)).value;
  }
  RecordProperty("perspective_plane truth error perspective", std::to_string(errors[0]));
  RecordProperty("perspective_plane truth error screen", std::to_string(errors[1]));
  EXPECT_LT(errors[0], 0.1);
  EXPECT_GT(errors[1], 5 * errors[0]);
}

}  // namespace
}  // namespace gfxlab
