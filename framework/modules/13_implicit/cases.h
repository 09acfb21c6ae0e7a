#pragma once
// Module 13: what the checks, the tests and the benchmark run on (both sides of the grader use
// these: the framework's code, not the student's): the trees, the rays, the grids of every cube
// configuration, and the measures of a mesh (closed or not, Euler characteristic, area, volume).

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "contracts/implicit.h"

namespace gfxlab::implicit {

/// A tree of one primitive.
CsgTree single(const Primitive& primitive);
/// Primitives of each shape, placed off the origin (the checks' cases).
Primitive sphere_at(const Vec3& center, double radius);
Primitive box_at(const Vec3& center, const Vec3& half_size);
Primitive torus_at(const Vec3& center, double major, double minor);
Primitive plane_of(const Vec3& normal, double offset);
Primitive capsule_at(const Vec3& center, const Vec3& a, const Vec3& b, double radius);

/// The checks' CSG scene: (box minus sphere) smooth-unioned with a capsule, over a plane.
CsgTree csg_scene();
/// A box twisted by `rate` radians a unit (not 1-Lipschitz).
CsgTree twisted_box(double rate);
/// A sphere displaced by sin^3 of `frequency` (amplitude `amplitude`).
CsgTree displaced_sphere(double amplitude, double frequency);

/// `count` points in the box lo..hi from `seed` (one draw a statement: the same on every compiler).
std::vector<Vec3> random_points(std::uint32_t seed, int count, const Vec3& lo, const Vec3& hi);
/// `count` rays from points around `eye` towards points in the box lo..hi (unit directions,
/// t from 0 to `t_max`).
std::vector<Ray> random_rays(std::uint32_t seed, int count, const Vec3& eye, const Vec3& lo, const Vec3& hi,
                             double t_max);

/// A grid of (n + 2)^3 samples, spacing 1, whose outer layer is +1 (outside) and whose inner n^3
/// samples are -(0.1 .. 1) where bit i of `inside_bits` is set (i in x-fastest order) and +(0.1 .. 1)
/// otherwise, magnitudes from `seed`: every cube configuration (n = 2) and every pair of cubes
/// sharing a face (n = 3 x 2 x 2 by `long_x`), ambiguous faces both ways, meshed closed.
Grid configuration_grid(std::uint32_t inside_bits, int n, std::uint32_t seed, bool long_x = false);

/// What a mesh is, measured.
struct MeshMeasures {
  std::size_t vertices = 0, triangles = 0;
  std::size_t edges = 0;
  std::size_t open_edges = 0;         ///< edges in one triangle only (a crack or a hole)
  std::size_t overfull_edges = 0;     ///< edges in three or more triangles
  std::size_t misoriented_edges = 0;  ///< edges two triangles run the same way (inconsistent winding)
  std::size_t unused_vertices = 0;    ///< in no triangle
  std::size_t repeated_vertices = 0;  ///< at the same position as an earlier vertex (not shared)
  long euler = 0;                     ///< V - E + F
  double area = 0, volume = 0;        ///< volume by the divergence theorem (signed: > 0 outwards)
  std::size_t non_finite = 0;         ///< vertices with a NaN or infinite coordinate
};
MeshMeasures measure_mesh(const TriangleMesh& mesh);

}  // namespace gfxlab::implicit

namespace gfxlab::implicit {

/// What scikit-image's marching cubes (Lewiner's, the outside anchor) made of a grid.
struct AnchorMesh {
  double ms = 0;  ///< the median of its runs
  std::size_t vertices = 0, triangles = 0;
  std::size_t edge_vertices = 0;  ///< vertices on grid edges (one per crossed edge)
  std::size_t cube_vertices = 0;  ///< vertices inside a cube (Lewiner's extra points)
  double area = 0;
};

/// Runs bench/marching_cubes_anchor.py (Debian's /usr/bin/python3 with its python3-skimage) on `grid` at
/// `iso`, `runs` timed runs; throws std::runtime_error naming what failed (no python3, no skimage).
AnchorMesh lewiner_anchor(const Grid& grid, double iso, int runs);

/// The grid edges the surface crosses (one corner < iso, the other not): every method's vertices
/// on grid edges.
std::size_t crossed_edges(const Grid& grid, double iso);

/// A mesh's vertices on grid edges (two coordinates on the grid's lines) and inside cubes.
std::pair<std::size_t, std::size_t> edge_and_cube_vertices(const TriangleMesh& mesh, const Grid& grid);

}  // namespace gfxlab::implicit
