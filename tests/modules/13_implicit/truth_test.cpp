// Module 13's references and measured bounds, with the reference solutions: the march against the
// analytic hits and the torus, the Lipschitz bound against sampled slopes, overstepping measured
// and cured by the safety factor, marching cubes closed on every cube configuration for several
// seeds, its area and volume converging at second order, Euler characteristics, and the iso-level
// exactly at sample values.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include <glm/geometric.hpp>

#include "contracts/meshes.h"
#include "modules/13_implicit/cases.h"
#include "modules/13_implicit/pipeline.h"
#include "modules/13_implicit/scene.h"
#include "modules/13_implicit/truth.h"

namespace gfxlab::implicit {
namespace {

// The sanitizer build runs the heavy workloads smaller; gfxlab_full_size_tests runs them at full size
// in the Release tree (tests/CMakeLists.txt).
#if defined(GFXLAB_SANITIZER_BUILD)
constexpr bool kFullSize = false;
#else
constexpr bool kFullSize = true;
#endif

Sdf of_tree(const CsgTree& tree) {
  return [tree](const Vec3& p) { return tree_distance(tree, tree.root, p); };
}

TEST(ImplicitTruth, TheReferenceFirstHitIsTheAnalyticOneOnSpheresPlanesAndBoxes) {
  const Primitive sphere = sphere_at(Vec3(0.2, 0.1, -0.1), 0.8);
  const Primitive box = box_at(Vec3(-0.1, 0.2, 0.1), Vec3(0.5, 0.7, 0.4));
  const Primitive plane = plane_of(Vec3(0.1, 1, 0.2), -0.5);
  int hits = 0;
  for (const Ray& r : random_rays(7, 200, Vec3(0.5, 2.5, 3.0), Vec3(-1.0), Vec3(1.0), 20)) {
    const std::optional<double> s = analytic_sphere_hit(r, sphere.center, sphere.radius);
    const std::optional<double> s_ref = reference_first_hit(single(sphere), r, 1.0);
    ASSERT_EQ(s.has_value(), s_ref.has_value());
    if (s) {
      EXPECT_NEAR(*s, *s_ref, 1e-9);
    }
    const std::optional<double> b = analytic_box_hit(r, box.center, box.half_size);
    const std::optional<double> b_ref = reference_first_hit(single(box), r, 1.0);
    ASSERT_EQ(b.has_value(), b_ref.has_value());
    if (b) {
      EXPECT_NEAR(*b, *b_ref, 1e-9);
    }
    const std::optional<double> p = analytic_plane_hit(r, plane.normal, plane.radius);
    const std::optional<double> p_ref = reference_first_hit(single(plane), r, 1.0);
    ASSERT_EQ(p.has_value(), p_ref.has_value());
    if (p) {
      EXPECT_NEAR(*p, *p_ref, 1e-9);
    }
    hits += s.has_value() + b.has_value() + p.has_value();
  }
  EXPECT_GT(hits, 300);
}

TEST(ImplicitTruth, TheTorusHitSolvesItsQuarticAndTheMarchFindsItWithinTheTolerance) {
  // The torus (|q.xz| - R)^2 + y^2 = r^2 is the quartic ((x^2 + y^2 + z^2 + R^2 - r^2)^2 = 4 R^2
  // (x^2 + z^2)): the reference's hit satisfies it to 1e-9, and the student's march is within its
  // tolerance of it where the ray does not graze (|cos| > 0.1).
  const Primitive torus = torus_at(Vec3(0.0), 1.0, 0.35);
  MarchSettings s;
  s.tolerance = 1e-6;
  s.max_steps = 5000;
  double worst = 0;
  int hits = 0;
  for (const Ray& r :
       random_rays(8, 300, Vec3(0.0, 2.2, 2.6), Vec3(-1.2, -0.3, -1.2), Vec3(1.2, 0.3, 1.2), 10)) {
    const std::optional<double> t = reference_first_hit(single(torus), r, 1.0);
    const MarchResult m = sphere_trace(of_tree(single(torus)), r, s);
    if (!t) {
      EXPECT_NE(m.status, MarchStatus::Hit);
      continue;
    }
    const Vec3 p = r.origin + *t * r.direction;
    const double w = glm::dot(p, p) + 1.0 - 0.35 * 0.35;
    EXPECT_NEAR(w * w, 4.0 * (p.x * p.x + p.z * p.z), 1e-8);
    const double cosine = std::abs(glm::dot(reference_gradient(torus, p), r.direction));
    if (cosine < 0.1) continue;
    ASSERT_EQ(m.status, MarchStatus::Hit);
    worst = std::max(worst, std::abs(m.t - *t));
    ++hits;
  }
  std::cout << hits << " torus hits, the march within " << worst << " of the quartic's root\n";
  EXPECT_GT(hits, 100);
  EXPECT_LT(worst, 1e-5);
}

TEST(ImplicitTruth, TheLipschitzBoundHoldsOnSampledSlopesAndIsNotLoose) {
  for (const CsgTree& tree : {twisted_box(2.5), displaced_sphere(0.1, 8.0), csg_scene()}) {
    const double bound = lipschitz_bound(tree, Vec3(-1.5), Vec3(1.5));
    const std::vector<Vec3> a = random_points(9, 20000, Vec3(-1.5), Vec3(1.5));
    const std::vector<Vec3> step = random_points(10, 20000, Vec3(-1e-4), Vec3(1e-4));
    double slope = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      const Vec3 b = glm::clamp(a[i] + step[i], Vec3(-1.5), Vec3(1.5));
      const double d = glm::length(b - a[i]);
      if (d > 0)
        slope = std::max(slope, std::abs(reference_distance(tree, a[i]) - reference_distance(tree, b)) / d);
    }
    std::cout << "Lipschitz bound " << bound << ", largest sampled slope " << slope << "\n";
    EXPECT_LE(slope, bound * (1 + 1e-6));
    // The twist's bound is the largest stretch anywhere in the box, in any direction; the distance's
    // own slope meets it only where its gradient lies along that direction: within a factor 4 here.
    EXPECT_GT(slope, bound / 4) << "the bound is not far above the slopes";
  }
}

TEST(ImplicitTruth, MarchingByTheFullDistanceOverstepsATwistedBoxAndTheSafetyFactorCuresIt) {
  const CsgTree tree = twisted_box(2.5);
  // The bound over the whole region the rays cross, their origins included (a twist's stretch grows
  // with the distance from its axis).
  const double lipschitz = lipschitz_bound(tree, Vec3(-3.5), Vec3(3.5));
  const int count = kFullSize ? 2000 : 400;
  const std::vector<Ray> rays =
      random_rays(11, count, Vec3(0.3, 0.8, 3.0), Vec3(-0.4, -1.0, -0.4), Vec3(0.4, 1.0, 0.4), 8);
  int tunnelled[2] = {0, 0}, evaluations[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    MarchSettings s;
    s.tolerance = 1e-5;
    s.max_steps = 4000;
    s.safety = k == 0 ? 1.0 : 1.0 / lipschitz;
    for (const Ray& r : rays) {
      const std::optional<double> t = reference_first_hit(tree, r, lipschitz);
      const MarchResult m = sphere_trace(of_tree(tree), r, s);
      evaluations[k] += m.steps;
      // A miss where the surface is crossed, or a hit past the first crossing (a grazing ray that
      // runs out of steps has not tunnelled).
      if (t && ((m.status == MarchStatus::Miss) || (m.status == MarchStatus::Hit && m.t > *t + 1e-3)))
        ++tunnelled[k];
    }
  }
  std::cout << "twisted box, " << count << " rays: safety 1 tunnels " << tunnelled[0] << " ("
            << evaluations[0] << " evaluations), safety 1/L = " << 1 / lipschitz << " tunnels "
            << tunnelled[1] << " (" << evaluations[1] << " evaluations)\n";
  EXPECT_GT(tunnelled[0], count / 200) << "the full step oversteps the twisted box";
  EXPECT_EQ(tunnelled[1], 0);
}

TEST(ImplicitTruth, EveryCubeConfigurationMeshesClosedForSeveralSeeds) {
  for (std::uint32_t seed = 0; seed < (kFullSize ? 6u : 1u); ++seed)
    for (const bool pairs : {false, true})
      for (std::uint32_t bits = 0; bits < (pairs ? 4096u : 256u); ++bits) {
        const TriangleMesh mesh = marching_cubes(configuration_grid(bits, 2, 1000 * seed + bits, pairs), 0.0);
        const MeshMeasures m = measure_mesh(mesh);
        ASSERT_EQ(m.open_edges + m.overfull_edges + m.misoriented_edges, 0u)
            << "bits " << bits << " seed " << seed;
        ASSERT_GT(m.volume, -1e-12) << "outwards";
      }
}

TEST(ImplicitTruth, SphereAndTorusMeshesAreClosedWithTheirEulerCharacteristicAndConvergeAtSecondOrder) {
  const CsgTree sphere = single(sphere_at(Vec3(0.013, -0.021, 0.007), 1.0));
  const CsgTree torus = single(torus_at(Vec3(0.0), 1.0, 0.4));
  double previous_area = 1, previous_volume = 1;
  for (const int n : {16, 32, 64, 128}) {
    if (!kFullSize && n > 64) break;
    const TriangleMesh s = marching_cubes(sample_grid(of_tree(sphere), Vec3(-1.3), Vec3(1.3), n), 0.0);
    const MeshMeasures m = measure_mesh(s);
    EXPECT_EQ(m.open_edges, 0u);
    EXPECT_EQ(m.euler, 2);
    const double area = std::abs(m.area - 4 * M_PI) / (4 * M_PI),
                 volume = std::abs(m.volume - 4 * M_PI / 3) / (4 * M_PI / 3);
    double on_surface = 0;
    for (const Vec3& v : s.vertices)
      on_surface = std::max(on_surface, std::abs(reference_distance(sphere, v)));
    std::cout << "sphere at " << n << "^3: " << m.vertices << " vertices, area error " << area
              << ", volume error " << volume << ", vertices within " << on_surface << " of the surface\n";
    if (n > 16) {
      EXPECT_LT(area, previous_area / 3) << "second order: a quarter each halving of the spacing";
      EXPECT_LT(volume, previous_volume / 3);
    }
    // Linear interpolation of the distance along an edge of length h puts the vertex off the unit
    // sphere by O(h^2): measured 0.36 h^2 to 0.37 h^2 from 16^3 to 128^3.
    const double h = 2.6 / (n - 1);
    EXPECT_LT(on_surface, h * h / 2);
    previous_area = area;
    previous_volume = volume;
    const MeshMeasures t =
        measure_mesh(marching_cubes(sample_grid(of_tree(torus), Vec3(-1.6), Vec3(1.6), n), 0.0));
    EXPECT_EQ(t.open_edges, 0u);
    EXPECT_EQ(t.euler, 0) << n;
  }
}

TEST(ImplicitTruth, Module11sHalfEdgeBuildAndValidatorAcceptTheMeshesWithTheirGenus) {
  // Module 11 (polygon meshes, its solutions here) takes the mesh as a closed 2-manifold: its
  // half-edge build throws on an edge of three faces or one run twice the same way, its given
  // validate() checks every invariant, and its topology gives one piece of genus 0 or 1.
  struct Case {
    CsgTree tree;
    int genus;
  };
  const Case cases[] = {{single(sphere_at(Vec3(0.02, 0.01, -0.03), 1.0)), 0},
                        {single(torus_at(Vec3(0.0), 1.0, 0.4)), 1},
                        {twisted_box(1.5), 0}};
  for (const Case& c : cases) {
    const TriangleMesh mesh = marching_cubes(sample_grid(of_tree(c.tree), Vec3(-1.6), Vec3(1.6), 40), 0.0);
    meshes::IndexedMesh indexed;
    indexed.positions = mesh.vertices;
    indexed.normals.assign(mesh.vertices.size(), Vec3(0.0));
    indexed.uvs.assign(mesh.vertices.size(), glm::dvec2(0.0));
    indexed.colors.assign(mesh.vertices.size(), Vec3(1.0));
    for (const std::array<int, 3>& t : mesh.triangles) indexed.faces.push_back({t[0], t[1], t[2]});
    const meshes::HalfEdgeMesh half_edges = meshes::build_half_edge(indexed);
    EXPECT_TRUE(meshes::validate(half_edges).empty());
    const meshes::Topology topology = meshes::topology(half_edges);
    EXPECT_EQ(topology.boundary_loops, 0);
    EXPECT_EQ(topology.components, 1);
    EXPECT_EQ(topology.genus, c.genus);
  }
}

TEST(ImplicitTruth, AnIsoLevelExactlyAtSampleValuesStaysClosed) {
  // x^2 + y^2 + z^2 on the integers, iso 9: the samples at radius 3 are exactly iso (outside).
  Grid g;
  g.nx = g.ny = g.nz = 11;
  g.origin = Vec3(-5.0);
  for (int z = -5; z <= 5; ++z)
    for (int y = -5; y <= 5; ++y)
      for (int x = -5; x <= 5; ++x) g.values.push_back(double(x * x + y * y + z * z));
  for (const double iso : {9.0, 8.0, 4.0, 1.0, 0.5}) {
    const MeshMeasures m = measure_mesh(marching_cubes(g, iso));
    EXPECT_EQ(m.open_edges + m.overfull_edges + m.misoriented_edges, 0u) << iso;
    EXPECT_EQ(m.euler, 2) << iso;
    EXPECT_EQ(m.non_finite, 0u);
  }
}

}  // namespace
}  // namespace gfxlab::implicit
