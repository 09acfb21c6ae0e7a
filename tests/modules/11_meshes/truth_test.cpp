// Module 11's ground truth and its measuring tools: NearestTriangle against a brute-force search, and
// the sweep's distance to the limit surface against Loop's closed form, falling by four a level,
// both versions alike, and blind to nothing a wrong level does.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <optional>
#include <random>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include "core/paths.h"
#include "module_api/gl_session.h"
#include "module_api/ground_truth.h"
#include "module_api/sweep.h"
#include "modules/11_meshes/cases.h"
#include "modules/registry.h"
#include "scene/scene.h"

namespace gfxlab::meshes {
namespace {

const std::string kDir = "data/scenes/11_meshes/";

/// The brute-force nearest distance: every triangle of the fans.
double brute_nearest(const IndexedMesh& mesh, const Vec3& p) {
  IndexedMesh one;
  double best = std::numeric_limits<double>::infinity();
  for (const std::vector<int>& f : mesh.faces)
    for (std::size_t k = 1; k + 1 < f.size(); ++k) {
      one.positions = {mesh.positions[f[0]], mesh.positions[f[k]], mesh.positions[f[k + 1]]};
      one.faces = {{0, 1, 2}};
      best = std::min(best, NearestTriangle(one).nearest(p).distance);
    }
  return best;
}

TEST(MeshesTruthTools, NearestTriangleFindsTheBruteForceMinimumInsideOutsideAndOnAFlatMesh) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const std::vector<IndexedMesh> meshes = {icosphere(2), grid(12, 9, {{3, 3}}, true), bumpy_grid(20),
                                           tetrahedron()};
  int queries = 0;
  for (const IndexedMesh& mesh : meshes) {
    const NearestTriangle grid_search(mesh);
    for (int q = 0; q < 300; ++q) {
      // Near the surface, across the box, and far away (outside the grid).
      const double spread = q < 100 ? 1.2 : q < 200 ? 3.0 : 40.0;
      const Vec3 p(unit(rng) * spread, unit(rng) * spread, unit(rng) * spread);
      EXPECT_EQ(grid_search.nearest(p).distance, brute_nearest(mesh, p)) << q;
      ++queries;
    }
  }
  std::cout << queries << " queries agree with the brute force\n";
  EXPECT_EQ(NearestTriangle(IndexedMesh{}).nearest(Vec3(0.0)).triangle, -1);
}

/// A sweep point's detail by name (the test fails when it is missing).
double detail(const std::vector<Metric>& details, const std::string& name) {
  for (const Metric& m : details)
    if (m.name == name) return m.value;
  ADD_FAILURE() << "no detail " << name;
  return std::numeric_limits<double>::quiet_NaN();
}

bool has_detail(const std::vector<Metric>& details, const std::string& name) {
  for (const Metric& m : details)
    if (m.name == name) return true;
  return false;
}

TEST(MeshesTruth, TheIcosahedronsLimitDistanceIsLoopsClosedFormAndFallsByFourALevel) {
  const auto module = find_module("11");
  const auto truth = find_truth("11");
  ASSERT_TRUE(truth);
  const Scene scene = load_scene(resolve_path(kDir + "icosahedron.json"));
  GlSession gl;
  SweepOptions options;
  options.runs = 1;
  options.values = {"0", "1", "2", "3"};
  options.sets = {"keep_faces=1"};
  const SweepResult r = run_sweep(*module, truth.get(), scene, 64, 48, options, &gl);
  ASSERT_TRUE(r.truth);
  ASSERT_EQ(r.points.size(), 4u);
  EXPECT_EQ(r.error_name, "limit_point_distance_max");
  const std::optional<std::string> cost = sweep_cost_svg(r);
  ASSERT_TRUE(cost) << "level 0 is a knob value of the cost plot too";
  EXPECT_NE(cost->find("<polyline"), std::string::npos);
  // Level 0: every vertex of valence 5, its limit point nu v + (1 - nu) times its neighbours'
  // centroid, nu = 1 - n lambda, lambda = 1 / (n + 3 / (8 beta)); the centroid is cos(theta) v, with
  // cos(theta) = 1 / sqrt(5) between an icosahedron's neighbours. So |v - limit| = n lambda (1 - cos).
  const double n = 5, c = 3.0 / 8.0 + 0.25 * std::cos(2 * glm::pi<double>() / n);
  const double beta = (5.0 / 8.0 - c * c) / n, lambda = 1.0 / (n + 3.0 / (8.0 * beta));
  const double closed_form = n * lambda * (1.0 - 1.0 / std::sqrt(5.0));
  EXPECT_NEAR(*r.points[0].cpu_error, closed_form, 1e-6);
  EXPECT_NEAR(detail(r.points[0].cpu_details, "sphere_distance_max"), 0.0, 1e-6);
  for (std::size_t k = 0; k < r.points.size(); ++k) {
    const SweepPoint& p = r.points[k];
    EXPECT_NEAR(*p.gl_error, *p.cpu_error, 1e-6) << k;
    EXPECT_FALSE(has_detail(p.cpu_details, "hausdorff_to_input")) << "keep_faces 1 simplifies nothing";
    EXPECT_EQ(detail(p.cpu_details, "faces"), 20.0 * std::pow(4.0, static_cast<double>(k)));
    std::cout << "level " << k << ": limit distance " << *p.cpu_error << ", sphere distance "
              << detail(p.cpu_details, "sphere_distance_max") << "\n";
    if (k > 0) {
      const double ratio = *r.points[k - 1].cpu_error / *p.cpu_error;
      EXPECT_GT(ratio, 3.5) << k;
      EXPECT_LT(ratio, 4.5) << k;
      // The limit surface lies inside the sphere, further with each level's vertices.
      EXPECT_GT(detail(p.cpu_details, "sphere_distance_max"),
                detail(r.points[k - 1].cpu_details, "sphere_distance_max"));
    }
  }
}

TEST(MeshesTruth, SimplifyingReportsTheHausdorffDistanceToTheInputAndItGrowsAsTheTargetFalls) {
  const auto module = find_module("11");
  const auto truth = find_truth("11");
  const Scene scene = load_scene(resolve_path(kDir + "torus.json"));
  const auto details_at = [&](const std::string& keep) {
    ParameterValues p(module->info().parameters);
    p.set("keep_faces", keep);
    StageLog quiet;
    return truth->details(RenderRequest{scene, 64, 48, p, quiet}, Image(), Image(), nullptr);
  };
  const std::vector<Metric> half = details_at("0.5"), tenth = details_at("0.1");
  const double h = detail(half, "hausdorff_to_input"), t = detail(tenth, "hausdorff_to_input");
  std::cout << "torus 576 faces: Hausdorff to the input at 288 faces " << h << ", at 58 faces " << t << "\n";
  EXPECT_GT(h, 0.0);
  EXPECT_GT(t, 2 * h);
  EXPECT_EQ(detail(half, "faces"), 288.0);
  EXPECT_GT(detail(tenth, "limit_point_distance_max"), detail(half, "limit_point_distance_max"));
}

TEST(MeshesTruth, ASceneWithNoManifoldObjectHasNoTruth) {
  const auto module = find_module("11");
  const auto truth = find_truth("11");
  const Scene scene = load_scene(resolve_path(kDir + "non_manifold.json"));
  StageLog quiet;
  const RenderRequest request{scene, 32, 24, ParameterValues(module->info().parameters), quiet};
  EXPECT_FALSE(truth->image(request));
}

}  // namespace
}  // namespace gfxlab::meshes
