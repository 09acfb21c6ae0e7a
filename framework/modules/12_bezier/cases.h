#pragma once
// Module 12's cases: the curves and patches the checks and the tests run on, made the same way in
// the check runner and in the grader (no reference here, no student function).

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "contracts/bezier.h"

namespace gfxlab::bezier {

/// Row i of a patch, P_i0 .. P_in (a curve in v), and column j, P_0j .. P_mj (a curve in u).
ControlPolygon row_of(const Patch& patch, int i);
ControlPolygon column_of(const Patch& patch, int j);

/// `degree` + 1 points with coordinates in [-scale, scale] from a fixed generator (xorshift: the same
/// numbers in every build).
ControlPolygon random_polygon(int degree, std::uint32_t seed, double scale = 1.0, bool planar = false);

/// A cubic whose curve crosses itself (a loop), in pixels.
ControlPolygon loop_cubic();
/// A cubic with a cusp at t = 1/2 (its derivative is zero there), in pixels.
ControlPolygon cusp_cubic();
/// An S-shaped cubic (an inflection), in pixels.
ControlPolygon s_cubic();

/// An m x n patch of random points over a wavy grid ([-1, 1]^2 in x, y).
Patch random_patch(int m, int n, std::uint32_t seed);
/// The hyperbolic paraboloid z = x y over [-1, 1]^2 as a bicubic patch (x linear in u, y in v), and
/// its analytic unit normal at (u, v): normalize(-y, -x, 1).
Patch saddle_patch();
Vec3 saddle_normal(double u, double v);

/// The closed vase: a surface of revolution (scene.h revolve) whose profile starts and ends on the
/// axis, so its first and last rings of patches have a collapsed edge (as the teapot's lid and
/// bottom); `profile_pieces` cubic pieces, 4 arcs around. Its patches share edges at different
/// flatness, so the adaptive tessellation gives neighbours different inner rates.
std::vector<Patch> vase_patches();

/// The patch with all its control points at one point (no tangent plane anywhere).
Patch point_patch();

/// A triangle's three corners, each its (u, v) and its position.
struct Corner3 {
  Vec2 uv{0.0};
  Vec3 position{0.0};
};
using Corners = std::array<Corner3, 3>;

/// A tessellation's triangles as corners, each triangle rotated to start at its smallest (u, v)
/// (u, then v) and the list sorted: the same for any numbering of the same triangles. A corner
/// whose index is out of range has (u, v) = (-1, -1).
std::vector<Corners> canonical_triangles(const PatchMesh& mesh);

/// The vertices whose (u, v) an earlier vertex of the mesh has (the contract has none).
std::size_t repeated_vertices(const PatchMesh& mesh);

/// The signed area of the mesh's triangles in (u, v): 1 for a tessellation of the unit square
/// counter-clockwise, without holes or overlaps.
double uv_area(const PatchMesh& mesh);

/// The edges that exactly one triangle has, once positions within `tolerance` of each other (in
/// every coordinate) are one vertex; edges whose two ends became one are not counted.
std::size_t unmatched_edges(const std::vector<Vec3>& positions,
                            const std::vector<std::array<int, 3>>& triangles, double tolerance);

}  // namespace gfxlab::bezier
