// Module 13's marching cubes beside the outside anchor, scikit-image's measure.marching_cubes
// (Lewiner et al. 2003: the 33-case table with its own face and interior decisions; Debian's
// python3-skimage, installed by scripts/install-deps.sh), on the same grids: the same vertices on
// grid edges (one a crossed edge, in both), the interior points each adds stated apart, and the
// areas within 2e-3 of each other.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "modules/13_implicit/cases.h"

namespace gfxlab::implicit {
namespace {

TEST(ImplicitAnchor, TheLewinerMeshHasTheSameEdgeVerticesAndNearlyTheSameArea) {
  const CsgTree blend = [] {
    CsgTree t;
    t.primitives = {sphere_at(Vec3(0.0), 0.6), torus_at(Vec3(0.0), 0.9, 0.2)};
    t.nodes = {{Operation::Primitive, 0, -1, -1, 0},
               {Operation::Primitive, 1, -1, -1, 0},
               {Operation::SmoothUnion, -1, 0, 1, 0.25}};
    t.root = 2;
    return t;
  }();
  CsgTree floorless = csg_scene();  // the CSG scene without its floor (a plane reaches the grid's sides)
  floorless.root = 4;
  for (const CsgTree& tree : {blend, floorless, single(torus_at(Vec3(0.01, 0.02, -0.01), 1.0, 0.3))})
    for (const int n : {24, 48}) {
      const Sdf f = [&tree](const Vec3& p) { return tree_distance(tree, tree.root, p); };
      const Grid grid = sample_grid(f, Vec3(-1.6, -1.2, -1.6), Vec3(1.6, 2.0, 1.6), n);
      const TriangleMesh ours = marching_cubes(grid, 0.0);
      const AnchorMesh theirs = lewiner_anchor(grid, 0.0, 1);
      const auto [edge, cube] = edge_and_cube_vertices(ours, grid);
      const MeshMeasures m = measure_mesh(ours);
      std::cout << n << "^3: ours " << ours.vertices.size() << " vertices (" << cube << " loop centres), "
                << ours.triangles.size() << " triangles, area " << m.area << "; Lewiner " << theirs.vertices
                << " vertices (" << theirs.cube_vertices << " inside cubes), " << theirs.triangles
                << " triangles, area " << theirs.area << "\n";
      EXPECT_EQ(edge, crossed_edges(grid, 0.0));
      EXPECT_EQ(theirs.edge_vertices, crossed_edges(grid, 0.0));
      EXPECT_LT(std::abs(m.area - theirs.area) / theirs.area, 2e-3);
      EXPECT_EQ(m.open_edges, 0u);
    }
}

}  // namespace
}  // namespace gfxlab::implicit
