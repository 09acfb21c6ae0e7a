#pragma once
// Procedural shapes, centred on the origin, with unit normals and texture coordinates.
//
// Every shape's triangles are CCW seen from outside (from the side the normals point to), and its uvs lie
// in [0, 1]. Curved shapes duplicate the vertices along their uv seam (u = 0 and u = 1) and at their poles,
// so a texture wraps without a smeared column. Sizes must be positive and finite; counts have the minimums
// below; a request for more than 50 million vertices is refused. Bad arguments throw InputError naming the
// shape and the argument.

#include "scene/mesh.h"

namespace gfxlab {

/// The most vertices a procedural shape may have.
inline constexpr long long kMaxShapeVertices = 50'000'000;

/// A square of side `size` in the XZ plane (y = 0), facing +Y, cut into subdivisions x subdivisions
/// quads (subdivisions >= 1). u runs along +X and v along -Z, so a texture reads upright seen from above
/// with -Z up. (subdivisions + 1)^2 vertices, 2 subdivisions^2 triangles.
Mesh make_plane(float size, int subdivisions);

/// An axis-aligned cube of edge length `size`: 24 vertices (four per face, so each face has its own flat
/// normal) and 12 triangles; each face carries the whole texture.
Mesh make_cube(float size);

/// A latitude-longitude sphere: `slices` meridians (>= 3) by `stacks` bands of latitude (>= 2), with the
/// poles on the y axis. u = longitude / 360 degrees, starting at +X and running towards -Z; v = 1 at the
/// north pole (+Y), 0 at the south pole. (stacks - 1)(slices + 1) + 2 slices vertices (each pole has one
/// vertex per slice, at the middle of its u range), 2 slices (stacks - 1) triangles.
Mesh make_uv_sphere(float radius, int slices, int stacks);

/// A geodesic sphere: an icosahedron standing on a vertex, each triangle split into four
/// `subdivisions` times (>= 0), the new vertices pushed onto the sphere. UVs are spherical as for
/// make_uv_sphere (longitude, latitude). To keep the u seam on mesh edges, the two base faces the seam
/// meridian would cross are each halved along it, so the base has 22 triangles:
/// 22 * 4^subdivisions triangles, 11 * 4^s + 3 * 2^s + 10 vertices (seam and pole copies included).
Mesh make_icosphere(float radius, int subdivisions);

/// A torus around the y axis: a tube of radius `minor_radius` whose centre circles at `major_radius`
/// (0 < minor_radius < major_radius), with `major_segments` (>= 3) steps around y and `minor_segments`
/// (>= 3) around the tube. u runs around y from +X towards -Z, v around the tube from the outer equator
/// upwards. (major_segments + 1)(minor_segments + 1) vertices, 2 major_segments minor_segments triangles.
Mesh make_torus(float major_radius, float minor_radius, int major_segments, int minor_segments);

/// An open tube around the y axis (no caps): radius `radius`, from y = -length / 2 to y = length / 2,
/// with `segments` (>= 3) steps around y and `rings` (>= 1) bands along it, so a skinned tube bends
/// and twists smoothly (module 08's candy wrapper). u runs around y from +X towards -Z, v along +y.
/// (segments + 1)(rings + 1) vertices, 2 segments rings triangles.
Mesh make_tube(float radius, float length, int segments, int rings);

}  // namespace gfxlab
