// Module 11's simplification (11.6, reference solutions): against the references' simplification
// (the Hausdorff errors side by side), the error falling as the target grows, the planar case exact,
// and a shortcut that skips the quadrics (the shortest edge first) losing to it by far: the checks'
// bound of half the reference's error either way holds it out.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include <glm/geometric.hpp>

#include "modules/11_meshes/cases.h"
#include "modules/11_meshes/truth.h"

namespace gfxlab::meshes {
namespace {

int live_faces(const HalfEdgeMesh& m) {
  return static_cast<int>(
      std::count_if(m.faces.begin(), m.faces.end(), [](const Face& f) { return f.halfedge >= 0; }));
}

IndexedMesh without_removed(IndexedMesh m) {
  m.faces.erase(std::remove_if(m.faces.begin(), m.faces.end(), [](const auto& f) { return f.empty(); }),
                m.faces.end());
  return m;
}

/// The shortcut: collapse the shortest allowed edge (midpoint) until the target, no quadrics.
HalfEdgeMesh shortest_edge_first(HalfEdgeMesh m, int target) {
  while (live_faces(m) > target) {
    std::vector<std::pair<double, int>> edges;
    for (int e = 0; e < static_cast<int>(m.edges.size()); ++e) {
      if (m.edges[e].halfedge < 0) continue;
      const int h = m.edges[e].halfedge;
      edges.push_back(
          {glm::length(m.vertices[m.origin(h)].position - m.vertices[m.destination(h)].position), e});
    }
    std::sort(edges.begin(), edges.end());
    bool done = false;
    for (const auto& [length, e] : edges)
      if (collapse_edge(m, e) >= 0) {
        done = true;
        break;
      }
    if (!done) break;
  }
  return m;
}

TEST(MeshesSimplification, AgreesWithTheReferencesAndBeatsTheShortestEdgeFirstByFar) {
  const std::vector<std::pair<IndexedMesh, int>> cases = {
      {icosphere(3), 200}, {bumpy_grid(24), 150}, {grid(16, 12, {{4, 4}, {10, 7}}, false), 60}};
  for (const auto& [mesh, target] : cases) {
    const HalfEdgeMesh ours = simplify(build_half_edge(mesh), target);
    ASSERT_TRUE(validate(ours).empty());
    EXPECT_LE(live_faces(ours), target);
    EXPECT_GE(live_faces(ours), target - 2);
    const double e_ours = hausdorff_distance(mesh, live_face_list(ours), 4);
    const double e_reference = hausdorff_distance(mesh, without_removed(reference_simplify(mesh, target)), 4);
    const double e_shortcut =
        hausdorff_distance(mesh, live_face_list(shortest_edge_first(build_half_edge(mesh), target)), 4);
    std::cout << mesh.faces.size() << " -> " << target << " faces: Hausdorff ours " << e_ours
              << ", reference " << e_reference << ", shortest edge first " << e_shortcut << "\n";
    EXPECT_NEAR(e_ours, e_reference, 1e-9 + 0.5 * e_reference);
    if (e_reference > 1e-9) {
      EXPECT_GT(e_shortcut, 1.5 * e_reference + 1e-9);
    }
  }
}

TEST(MeshesSimplification, TheErrorFallsAsTheTargetGrowsAndThePlanarCaseIsExact) {
  const IndexedMesh sphere = icosphere(3);
  double previous = 1e300;
  std::cout << "target faces | Hausdorff error of a 1,280-face icosphere\n";
  for (const int target : {40, 80, 160, 320, 640}) {
    const double e = hausdorff_distance(sphere, live_face_list(simplify(build_half_edge(sphere), target)), 4);
    std::cout << target << " | " << e << "\n";
    EXPECT_LT(e, previous) << target;
    previous = e;
  }
  const IndexedMesh flat = grid(16, 12, {{4, 4}, {10, 7}}, false);
  const HalfEdgeMesh simplified = simplify(build_half_edge(flat), 60);
  for (const Vertex& v : simplified.vertices)
    if (v.halfedge >= 0) {
      EXPECT_EQ(v.position.z, 0.0);
    }
  EXPECT_LT(hausdorff_distance(flat, live_face_list(simplified), 4), 1e-9);
}

}  // namespace
}  // namespace gfxlab::meshes
