// Module 11's Loop subdivision (11.5, reference solutions): the counts V + E, 4F and 2E + 3F with
// the topology kept, over several levels; and repeated steps converging on the limit positions at
// the rate the subdivision matrix's eigenvalues say.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include "modules/11_meshes/cases.h"
#include "modules/11_meshes/truth.h"

namespace gfxlab::meshes {
namespace {

TEST(MeshesSubdivision, ThreeLevelsKeepTheCountsAndTheTopology) {
  for (const IndexedMesh& start : {icosphere(0), grid(4, 3, {{1, 1}}, false), fan_disk(7)}) {
    IndexedMesh mesh = start;
    const Topology before = topology(build_half_edge(mesh));
    for (int level = 0; level < 3; ++level) {
      const HalfEdgeMesh m = build_half_edge(mesh);
      const std::size_t V = m.vertices.size(), E = m.edges.size(), F = m.faces.size();
      mesh = loop_subdivide(m, LoopOptions{});
      ASSERT_EQ(mesh.positions.size(), V + E);
      ASSERT_EQ(mesh.faces.size(), 4 * F);
      const HalfEdgeMesh finer = build_half_edge(mesh);
      ASSERT_TRUE(validate(finer).empty());
      EXPECT_EQ(finer.edges.size(), 2 * E + 3 * F);
      const Topology after = topology(finer);
      EXPECT_EQ(after.euler_characteristic, before.euler_characteristic);
      EXPECT_EQ(after.genus, before.genus);
      EXPECT_EQ(after.boundary_loops, before.boundary_loops);
    }
  }
}

/// An icosahedron's vertex 0 (valence 5, Loop's beta) under repeated steps: its distance to the
/// limit position falls by mu = 5/8 - n beta each step. (The even rule and the mean of the ring's
/// odd rules are a closed 2 x 2 system, v' = (1 - n beta) v + n beta r, r' = 3/8 v + 5/8 r, whose
/// eigenvalues are 1 and mu; for Loop's beta mu = (3/8 + cos(2 pi / n) / 4)^2.)
/// The largest distance to the unit sphere settles near 0.30: Loop approximates, and its limit
/// surface lies inside the icosahedron's sphere.
TEST(MeshesSubdivision, RepeatedStepsConvergeOnTheLimitAtTheRateOfTheSubdivisionMatrix) {
  IndexedMesh mesh = icosphere(0);
  const HalfEdgeMesh start = build_half_edge(mesh);
  const Vec3 limit = loop_limit_positions(start, LoopOptions{})[0];
  const double w = 3.0 / 8.0 + std::cos(2.0 * glm::pi<double>() / 5.0) / 4.0, mu = w * w;
  double distance = glm::length(mesh.positions[0] - limit);
  std::cout << "level | distance of vertex 0 to its limit | ratio | largest |1 - |p|| over the vertices\n";
  for (int level = 1; level <= 6; ++level) {
    mesh = loop_subdivide(build_half_edge(mesh), LoopOptions{});
    const double next = glm::length(mesh.positions[0] - limit);
    double off_sphere = 0;
    for (const Vec3& p : mesh.positions) off_sphere = std::max(off_sphere, std::abs(1.0 - glm::length(p)));
    std::cout << level << " | " << next << " | " << next / distance << " | " << off_sphere << "\n";
    EXPECT_NEAR(next / distance, mu, 1e-6) << level;
    distance = next;
  }
  EXPECT_LT(distance, 1e-3);
}

}  // namespace
}  // namespace gfxlab::meshes
