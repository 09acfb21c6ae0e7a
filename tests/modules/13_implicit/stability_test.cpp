// Module 13 on stiff and extreme input, with the reference solutions: shapes a million units away
// and a millionth of a unit across, a capsule whose ends coincide, grazing rays that run out of
// steps (stopped, not hung), rays that start inside, every bundled scene at extreme knobs (no NaN
// pixel), non-finite scene values refused, and grids with nothing to mesh.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <glm/geometric.hpp>

#include "core/errors.h"
#include "core/paths.h"
#include "module_api/gl_session.h"
#include "module_api/render.h"
#include "modules/13_implicit/cases.h"
#include "modules/13_implicit/scene.h"
#include "modules/13_implicit/truth.h"
#include "modules/registry.h"
#include "support/build_paths.h"

namespace gfxlab::implicit {
namespace {

namespace fs = std::filesystem;

Sdf of_tree(const CsgTree& tree) {
  return [tree](const Vec3& p) { return tree_distance(tree, tree.root, p); };
}

TEST(ImplicitStability, HugeAndTinyShapesAreHitWithRelativeAccuracy) {
  for (const double scale : {1e-6, 1e-3, 1.0, 1e3, 1e5}) {
    const Primitive sphere = sphere_at(Vec3(3.0 * scale, -scale, 2.0 * scale), scale);
    Ray ray;
    ray.origin = Vec3(0.0);
    ray.direction = glm::normalize(sphere.center - ray.origin);
    ray.t_max = 10 * scale;
    MarchSettings s;
    s.tolerance = 1e-9 * scale;
    s.max_steps = 1000;
    const MarchResult m = sphere_trace(of_tree(single(sphere)), ray, s);
    ASSERT_EQ(m.status, MarchStatus::Hit) << scale;
    const double exact = *analytic_sphere_hit(ray, sphere.center, sphere.radius);
    EXPECT_NEAR(m.t, exact, 1e-8 * scale) << scale;
    EXPECT_LT(m.steps, 20) << "a head-on ray converges in a few steps";
  }
}

TEST(ImplicitStability, DegenerateShapesGiveFiniteValuesAndGradients) {
  const Primitive point_capsule = capsule_at(Vec3(0.0), Vec3(0.2, 0.1, 0), Vec3(0.2, 0.1, 0), 0.3);
  const Primitive thin_box = box_at(Vec3(0.0), Vec3(1e-12, 1.0, 1.0));
  const Primitive thin_torus = torus_at(Vec3(0.0), 1.0, 1e-9);
  const Primitive fat_torus = torus_at(Vec3(0.0), 0.1, 0.8);  // its hole closed: a spindle torus
  for (const Primitive& p : {point_capsule, thin_box, thin_torus, fat_torus})
    for (const Vec3& q : random_points(3, 500, Vec3(-2.0), Vec3(2.0))) {
      const double d = primitive_distance(p, q);
      const Vec3 g = primitive_gradient(p, q);
      ASSERT_TRUE(std::isfinite(d) && std::isfinite(g.x) && std::isfinite(g.y) && std::isfinite(g.z));
      EXPECT_NEAR(d, reference_primitive(p, q), 1e-12);
      EXPECT_NEAR(glm::length(g), 1.0, 1e-9);
    }
  // The capsule with coincident ends is the sphere about them.
  EXPECT_NEAR(primitive_distance(point_capsule, Vec3(1, 1, 1)),
              glm::length(Vec3(1, 1, 1) - Vec3(0.2, 0.1, 0)) - 0.3, 1e-15);
  // Awkward points: every shape's own singular points are finite, unit gradients.
  for (const Vec3& q : {Vec3(0.0), Vec3(0.2, 0.1, 0), Vec3(1.0, 0, 0)}) {
    EXPECT_NEAR(glm::length(primitive_gradient(point_capsule, q)), 1.0, 1e-12);
    EXPECT_NEAR(glm::length(primitive_gradient(thin_torus, q)), 1.0, 1e-12);
  }
}

TEST(ImplicitStability, GrazingRaysStopAtTheStepLimitAndInsideRaysStopAtOnce) {
  const CsgTree floor = single(plane_of(Vec3(0, 1, 0), 0.0));
  Ray ray;
  ray.origin = Vec3(0, 1e-3, 0);
  ray.direction = glm::normalize(Vec3(1, -1e-7, 0));
  ray.t_max = 1e9;
  MarchSettings s;
  s.max_steps = 100000;
  s.tolerance = 1e-9;
  const auto start = std::chrono::steady_clock::now();
  const MarchResult m = sphere_trace(of_tree(floor), ray, s);
  EXPECT_EQ(m.status, MarchStatus::StepLimit);
  EXPECT_EQ(m.steps, 100000);
  EXPECT_TRUE(std::isfinite(m.t));
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
  Ray inside;
  inside.origin = Vec3(0, -1, 0);
  const MarchResult in = sphere_trace(of_tree(floor), inside, s);
  EXPECT_EQ(in.status, MarchStatus::Inside);
  EXPECT_EQ(in.steps, 1);
  // A ray whose range is empty (t_min past t_max) takes its one evaluation and misses.
  Ray empty;
  empty.origin = Vec3(0, 5, 0);
  empty.t_min = 2;
  empty.t_max = 1;
  EXPECT_EQ(sphere_trace(of_tree(floor), empty, s).status, MarchStatus::Miss);
}

TEST(ImplicitStability, EveryBundledSceneAtExtremeKnobsHasNoNanPixel) {
  const auto module = find_module("13");
  GlSession gl;
  const std::vector<std::vector<std::string>> knobs = {{"tolerance=1e-7", "max_steps=2000"},
                                                       {"tolerance=1", "max_steps=1"},
                                                       {"safety=0.05", "max_steps=64"},
                                                       {"safety=1", "shadow_k=128"},
                                                       {"method=marching_cubes", "resolution=4"}};
  for (const std::string& file : module->info().scenes) {
    const Scene scene = load_scene(resolve_path(file));
    for (const std::vector<std::string>& sets : knobs) {
      ParameterValues p(module->info().parameters);
      for (const std::string& s : sets) p.set_assignment(s);
      for (const bool on_gl : {false, true}) {
        const RenderOutput out =
            on_gl ? render_gl(*module, scene, 40, 30, p, gl) : render_cpu(*module, scene, 40, 30, p);
        for (const Color& c : out.image.pixels())
          ASSERT_TRUE(std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b) && c.r >= 0 && c.r <= 1)
              << file << " " << sets[0] << (on_gl ? " gl" : " cpu");
      }
    }
  }
}

TEST(ImplicitStability, NonFiniteSceneValuesAreRefusedNamingThePlace) {
  const fs::path dir = fs::path(testing::test_tmp()) / "implicit-stability";
  fs::create_directories(dir);
  for (const char* value : {"1e999", "-1e999"}) {
    const fs::path file = dir / "inf.json";
    std::ofstream(file)
        << R"({"camera": {"eye": [0, 1, 3]}, "implicit": {"primitives": [{"name": "a", "shape": "sphere", "radius": 1, "center": [0, )"
        << value << R"(, 0]}]}})";
    std::string error;
    try {
      (void)implicit_scene(load_scene(file));
    } catch (const InputError& e) {
      error = e.what();
    }
    // The parser refuses a number past double's range itself, naming the file and the number.
    EXPECT_NE(error.find("inf.json: invalid JSON"), std::string::npos) << error;
    EXPECT_NE(error.find(std::string("number overflow parsing '") + value + "'"), std::string::npos) << error;
  }
}

TEST(ImplicitStability, GridsWithNothingToMeshGiveEmptyMeshes) {
  for (const double value : {-1.0, 1.0, 0.0}) {
    Grid g;
    g.nx = g.ny = g.nz = 6;
    g.values.assign(216, value);
    EXPECT_TRUE(marching_cubes(g, 0.0).triangles.empty()) << value;
  }
  Grid two;
  two.nx = two.ny = two.nz = 2;
  two.values = {-1, 1, 1, 1, 1, 1, 1, 1};
  const TriangleMesh corner = marching_cubes(two, 0.0);
  EXPECT_EQ(corner.vertices.size(), 3u);
  EXPECT_EQ(corner.triangles.size(), 1u);
  EXPECT_EQ(measure_mesh(corner).open_edges, 3u)
      << "a surface that reaches the grid's boundary is open there";
}

}  // namespace
}  // namespace gfxlab::implicit
