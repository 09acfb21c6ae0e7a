// Module 09 on stiff and extreme cases, with the reference solutions: rays parallel to and through
// the edges and corners of triangles, NaN and zero directions, a scene 1e5 from the origin,
// degenerate and edge-on triangles, a camera inside a closed mesh (leaks of both triangle tests),
// mirrors facing each other, no NaN pixel and no read outside the GL buffers, shadow acne of each
// guard, and bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include "contracts/ray_tracing.h"
#include "core/errors.h"
#include "core/paths.h"
#include "image/compare.h"
#include "module_api/gl_session.h"
#include "module_api/render.h"
#include "modules/09_ray_tracing/pipeline.h"
#include "modules/09_ray_tracing/truth.h"
#include "modules/registry.h"
#include "scene/shapes.h"

namespace gfxlab::ray_tracing {
namespace {

using ::testing::HasSubstr;

const std::string kDir = "data/scenes/09_ray_tracing/";
const float kNan = std::numeric_limits<float>::quiet_NaN();
const float kInf = std::numeric_limits<float>::infinity();

Scene bundled(const std::string& name) {
  return load_scene(resolve_path(kDir + name + ".json"));
}

GlSession& session() {
  static GlSession gl;
  return gl;
}

bool finite_hit(const TriangleHit& h) {
  return !h.hit || (std::isfinite(h.t) && std::isfinite(h.b1) && std::isfinite(h.b2));
}

TEST(RayTracingStability, ParallelNanZeroAndInfiniteRaysGiveNoNanAndNoHitFromNothing) {
  const glm::vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  const std::vector<glm::vec3> directions = {{1, 0, 0},          {0, 1, 0},     {1, 1, 0},
                                             {0, 0, 0},          {kNan, 0, -1}, {0, kInf, -1},
                                             {kInf, kInf, kInf}, {1e-30f, 0, 0}};
  for (const glm::vec3& d : directions)
    for (const glm::vec3& o : {glm::vec3(0.2f, 0.2f, 0), glm::vec3(-1, 0.3f, 0), glm::vec3(0.2f, 0.2f, 1)}) {
      const Ray ray{o, d, 0, kInfinity};
      for (const TriangleHit& h :
           {intersect_triangle(ray, a, b, c), intersect_triangle_watertight(ray, a, b, c)}) {
        EXPECT_TRUE(finite_hit(h));
        if (d.z == 0.0f && std::isfinite(d.x + d.y)) {
          EXPECT_FALSE(h.hit) << "a ray in or parallel to the plane";
        }
      }
      const float ts = intersect_sphere(ray, {0, 0, -3}, 1), tp = intersect_plane(ray, {0, 0, -1}, {0, 0, 1});
      EXPECT_TRUE(ts == kInfinity || std::isfinite(ts));
      EXPECT_TRUE(tp == kInfinity || std::isfinite(tp));
    }
  const Ray nan_origin{{kNan, 0, 1}, {0, 0, -1}, 0, kInfinity};
  EXPECT_FALSE(intersect_triangle_watertight(nan_origin, a, b, c).hit);
  EXPECT_FALSE(intersect_triangle(nan_origin, a, b, c).hit);
}

TEST(RayTracingStability, TheStableQuadraticFindsASmallSphereFarAwayWhereTheTextbookOneCancels) {
  // Radius 1e-3 at 1e4: b'^2 and a c agree to 13 digits; the textbook discriminant b'^2 - a c is
  // all rounding in float.
  const Ray ray{{0, 0, 0}, {0, 0, -1}, 0, kInfinity};
  for (float offset : {0.0f, 5e-4f, 9e-4f}) {
    const float t = intersect_sphere(ray, {offset, 0, -1e4f}, 1e-3f);
    const double truth = reference_sphere_t({{offset, 0, -1e4f}, 1e-3f, 0}, {0, 0, 0}, {0, 0, -1}, 0, 1e300);
    ASSERT_LT(t, kInfinity) << "offset " << offset;
    EXPECT_NEAR(t, truth, 1e-3 * 2) << "within a float step at 1e4";
    const float b = -1e4f, c = 1e8f - 1e-6f + offset * offset;  // textbook, in float
    std::printf(
        "[ rt       ] sphere r 1e-3 at 1e4, offset %g: stable t %.6f (truth %.6f); textbook b^2 - c = %g\n",
        static_cast<double>(offset), static_cast<double>(t), truth, static_cast<double>(b * b - c));
  }
  EXPECT_LT(intersect_sphere(ray, {0, 0, -1e3f}, 1e3f), kInfinity) << "radius 1e3 touching the origin's ray";
}

TEST(RayTracingStability, FromInsideAClosedMeshTheWatertightTestNeverLeaksAndTheBvhKeepsBruteForcesTies) {
  const Mesh sphere = make_icosphere(1.0f, 4);
  std::vector<Triangle> mesh;
  const glm::vec3 shift(0.17f, -0.11f, 0.05f);
  for (std::size_t i = 0; i < sphere.indices.size(); i += 3)
    mesh.push_back({sphere.positions[sphere.indices[i]] + shift,
                    sphere.positions[sphere.indices[i + 1]] + shift,
                    sphere.positions[sphere.indices[i + 2]] + shift});
  std::vector<Aabb> boxes;
  for (const Triangle& t : mesh) boxes.push_back(enclose(enclose(enclose(Aabb{}, t.a), t.b), t.c));
  const Bvh bvh = build_bvh(boxes, {});
  std::size_t rays = 0, watertight_leaks = 0, mt_leaks = 0, unlike_brute_force = 0;
  const glm::vec3 inside = shift + glm::vec3(0.01f, 0.02f, -0.03f);
  for (const Triangle& t : mesh)
    for (const glm::vec3 target : {t.a, 0.5f * (t.a + t.b), 0.5f * (t.b + t.c), 0.5f * (t.c + t.a)}) {
      const Ray ray{inside, target - inside, 0.0f, kInfinity};
      ++rays;
      for (bool watertight : {true, false}) {
        const Hit through_bvh = bvh_closest_hit(bvh, mesh, ray, watertight, nullptr);
        (watertight ? watertight_leaks : mt_leaks) += through_bvh.found() ? 0 : 1;
        Hit brute;  // every triangle in index order: ties to the smaller index
        for (std::size_t i = 0; i < mesh.size(); ++i) {
          const TriangleHit h = watertight
                                    ? intersect_triangle_watertight(ray, mesh[i].a, mesh[i].b, mesh[i].c)
                                    : intersect_triangle(ray, mesh[i].a, mesh[i].b, mesh[i].c);
          if (h.hit && h.t < brute.t) brute = {h.t, h.b1, h.b2, static_cast<int>(i)};
        }
        unlike_brute_force += through_bvh.primitive != brute.primitive || through_bvh.t != brute.t ? 1 : 0;
      }
    }
  std::printf(
      "[ rt       ] camera inside a closed icosphere(4), %zu rays through its vertices and edges: "
      "watertight %zu leaks, Moller-Trumbore %zu; BVH hits unlike brute force's %zu\n",
      rays, watertight_leaks, mt_leaks, unlike_brute_force);
  EXPECT_EQ(watertight_leaks, 0u);
  EXPECT_EQ(unlike_brute_force, 0u)
      << "a tie at a shared vertex or edge goes to the smaller index through the BVH too";
}

TEST(RayTracingStability, TheSceneFarFromTheOriginLooksLikeTheSceneAtTheOrigin) {
  // far_from_origin.json is whitted_spheres' lamp, box, big sphere and floor moved by 1e5.
  nlohmann::json near = nlohmann::json::parse(R"({"size": [96, 72], "background": [0.35, 0.5, 0.75],
    "camera": {"eye": [0.2, 1.6, 5.2], "target": [0, 0.3, 0], "fov_y_degrees": 45, "near": 0.1, "far": 50},
    "lights": [{"type": "ambient", "color": [0.6, 0.7, 1.0], "intensity": 0.12},
               {"type": "point", "position": [2.5, 4, 3], "color": [1, 0.95, 0.85], "intensity": 22}],
    "objects": [{"shape": "cube", "size": 0.8, "color": [0.85, 0.35, 0.25], "translate": [-1.5, -0.1, -0.4],
                 "rotate_degrees": [0, 30, 0]}],
    "ray_tracing": {"spheres": [{"center": [0, 0.5, 0], "radius": 1, "color": [0.9, 0.9, 0.95],
                                 "material": {"specular": [0.6, 0.6, 0.6], "shininess": 96, "reflectivity": 0.5}}],
                    "planes": [{"point": [0, -0.5, 0], "normal": [0, 1, 0], "color": [0.75, 0.72, 0.65]}]}})");
  const std::unique_ptr<Module> module = find_module("09");
  const ParameterValues params(module->info().parameters);
  const Image at_origin = render_cpu(*module, parse_scene(near, "near.json"), 96, 72, params).image;
  const Image far = render_cpu(*module, bundled("far_from_origin"), 96, 72, params).image;
  const Image far_gl = render_gl(*module, bundled("far_from_origin"), 96, 72, params, session()).image;
  std::size_t over = 0, over_gl = 0;
  for (int y = 0; y < 72; ++y)
    for (int x = 0; x < 96; ++x)
      for (int k = 0; k < 3; ++k) {
        over +=
            std::abs(quantize_channel(at_origin.at(x, y)[k]) - quantize_channel(far.at(x, y)[k])) > 8 ? 1 : 0;
        over_gl +=
            std::abs(quantize_channel(far.at(x, y)[k]) - quantize_channel(far_gl.at(x, y)[k])) > 8 ? 1 : 0;
      }
  std::printf(
      "[ rt       ] 1e5 from the origin: %zu channel values more than 8 steps from the scene at the "
      "origin (of %d), CPU vs GL there %zu\n",
      over, 96 * 72 * 3, over_gl);
  EXPECT_LT(over, 96u * 72u * 3u / 50u) << "no acne, no holes: the same picture to 2%";
  EXPECT_LT(over_gl, 96u * 72u * 3u / 50u);
}

TEST(RayTracingStability, DegenerateAndEdgeOnTrianglesDrawNoNanInEitherVersion) {
  const nlohmann::json doc = nlohmann::json::parse(R"({"size": [48, 36], "background": [0.1, 0.1, 0.1],
    "camera": {"eye": [0, 0, 3], "target": [0, 0, 0]},
    "lights": [{"type": "point", "position": [0, 1, 3], "intensity": 5}],
    "objects": [{"shape": "triangles", "color": [1, 1, 1],
      "positions": [[0, 0, 0], [1, 0, 0], [2, 0, 0],  [0, 0, 0], [0, 0, 0], [0, 0, 0],
                    [-1, -1, 0], [1, -1, 0], [0, 1, 0],  [-2, 0, -1], [2, 0, -1], [0, 0, 1]],
      "indices": [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]}]})");
  const Scene scene = parse_scene(doc, "degenerate.json");
  const std::unique_ptr<Module> module = find_module("09");
  ParameterValues params(module->info().parameters);
  params.set("checked_reads", "true");
  for (const Image& image : {render_cpu(*module, scene, 48, 36, params).image,
                             render_gl(*module, scene, 48, 36, params, session()).image})
    for (const Color& c : image.pixels()) {
      ASSERT_TRUE(std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b));
      ASSERT_FALSE(c.r == 1 && c.g == 0 && c.b == 1) << "magenta: a read outside a GL buffer";
    }
}

TEST(RayTracingStability, MirrorsFacingEachOtherStopAtMaxDepthAndEveryBundledSceneIsFinite) {
  const std::unique_ptr<Module> module = find_module("09");
  ParameterValues deep(module->info().parameters), shallow(module->info().parameters);
  deep.set("max_depth", "16");
  deep.set("checked_reads", "true");
  shallow.set("max_depth", "1");
  const Scene corridor = bundled("mirror_corridor");
  const Image deep_cpu = render_cpu(*module, corridor, 64, 32, deep).image;
  const Image deep_gl = render_gl(*module, corridor, 64, 32, deep, session()).image;
  EXPECT_GT(compare_images(deep_cpu, render_cpu(*module, corridor, 64, 32, shallow).image).mean_abs_rgb(),
            0.5)
      << "deeper reflections show more";
  EXPECT_LT(compare_images(deep_cpu, deep_gl).mean_abs_rgb(), 1.0)
      << "the GL mirror loop matches the recursion";
  for (const std::string& path : module->info().scenes) {
    const Scene scene = load_scene(resolve_path(path));
    for (const Image& image : {render_cpu(*module, scene, 48, 36, deep).image,
                               render_gl(*module, scene, 48, 36, deep, session()).image})
      for (const Color& c : image.pixels()) {
        ASSERT_TRUE(std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b)) << path;
        ASSERT_FALSE(c.r == 1 && c.g == 0 && c.b == 1) << path << ": a read outside a GL buffer";
      }
  }
}

TEST(RayTracingStability, ShadowAcneOfEachGuardAgainstTheDoubleTruth) {
  const std::unique_ptr<Module> module = find_module("09");
  std::map<std::string, std::size_t> acne;
  for (const char* guard : {"offset", "t_min", "none"}) {
    ParameterValues params(module->info().parameters);
    params.set("guard", guard);
    StageLog log;
    const Scene scene = bundled("whitted_spheres");
    const RenderRequest request{scene, 128, 96, params, log};
    const Image image = render_cpu(*module, scene, 128, 96, params).image;
    acne[guard] = static_cast<std::size_t>(find_truth("09")->error(request, image, image).value);
  }
  std::printf(
      "[ rt       ] whitted_spheres 128x96, pixels over 2 steps from the double truth: offset %zu, "
      "t_min %zu, none %zu\n",
      acne["offset"], acne["t_min"], acne["none"]);
  EXPECT_LE(acne["offset"], 20u);
  EXPECT_LE(acne["t_min"], 40u);
  EXPECT_GT(acne["none"], 10 * std::max<std::size_t>(acne["offset"], 1)) << "no guard: acne everywhere";
}

std::string error_of(const nlohmann::json& section) {
  nlohmann::json doc = {{"size", {16, 16}}, {"ray_tracing", section}};
  const std::unique_ptr<Module> module = find_module("09");
  try {
    render_cpu(*module, parse_scene(doc, "bad.json"), 16, 16, ParameterValues(module->info().parameters));
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(RayTracingStability, BadInputIsAClearErrorNamingTheJsonPath) {
  using json = nlohmann::json;
  EXPECT_THAT(error_of(json::parse(R"({"spheres": [{"center": [0, 0, 0], "radius": 0}]})")),
              HasSubstr("bad.json: ray_tracing.spheres[0].radius: expected a radius > 0"));
  EXPECT_THAT(error_of(json::parse(R"({"planes": [{"point": [0, 0, 0], "normal": [0, 0, 0]}]})")),
              HasSubstr("ray_tracing.planes[0].normal: the zero vector is no normal"));
  EXPECT_THAT(error_of(json::parse(R"({"generated": {"kind": "teapot"}})")),
              HasSubstr("ray_tracing.generated.kind: unknown generator \"teapot\""));
  EXPECT_THAT(error_of(json::parse(R"({"lenses": []})")), HasSubstr("ray_tracing"));
  EXPECT_THAT(error_of(json::parse(R"({"spheres": [{"center": [0, 0, "x"], "radius": 1}]})")),
              HasSubstr("ray_tracing.spheres[0].center"));
  json many = {{"spheres", json::array()}};
  for (int i = 0; i < 9; ++i) many["spheres"].push_back({{"center", {i, 0, 0}}, {"radius", 0.1}});
  EXPECT_THAT(error_of(many), HasSubstr("9 spheres, module 09 takes at most 8"));
}

}  // namespace
}  // namespace gfxlab::ray_tracing
