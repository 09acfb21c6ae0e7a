#pragma once
// Vertex normals for a mesh that has none (an OBJ with positions and faces only, inline triangles):
// each vertex's normal is the sum of the unit normals of the faces around it, each weighted by the
// face's angle at that vertex (Thürmer and Wüthrich 1998), normalised.
//
// Why angle weights: the normal then depends on the surface, not on how it was cut into triangles.
// Splitting a face into a fan of thinner ones keeps the angles at every old vertex, so the normal
// there stays as it was; area weights lean towards big faces, uniform weights towards wherever more
// faces happen to meet.
//
// The faces around a vertex are all those with a corner at its position (coordinates exactly equal),
// so a mesh split at uv seams, or a soup of unconnected triangles, is still smooth across the seam.
// With a crease angle, a face joins a corner's normal only when its own normal is within that angle
// of the corner's face: a vertex on a hard edge (a cube's) is split, one copy for each side.
//
// Degenerate input: a face of zero area (or with a non-finite corner) has no normal and weight 0;
// a vertex no proper face touches gets +z; a vertex whose weighted normals cancel (two faces back
// to back) takes its largest-angle face's normal. No NaN, ever.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "scene/mesh.h"

namespace gfxlab {

/// How compute_normals smooths.
struct NormalOptions {
  /// Faces meeting at more than this angle (degrees) are not smoothed together; 180: every face at
  /// a position is (no vertex is split).
  double crease_degrees = 180;
};

/// What compute_normals did (for --verbose).
struct NormalReport {
  std::vector<std::uint32_t> copy_of;  ///< for each vertex added at a crease (in order): its original
  std::size_t degenerate_faces = 0;    ///< faces of zero area or with a non-finite corner
  std::size_t untouched_vertices = 0;  ///< vertices no proper face touches (normal +z)
  double crease_degrees = 180;
  /// "normals computed (angle-weighted, crease 30 degrees: 24 vertices added; 2 degenerate faces)"
  std::string describe() const;
};

/// Replaces `mesh.normals` by angle-weighted vertex normals (see the file comment), unit length.
/// With a crease below 180 degrees, vertices on sharper edges are copied (position and uv; appended,
/// so the first vertices keep their numbers) and the indices rewritten to use the copies. Indices must be in
/// range (validate_mesh).
NormalReport compute_normals(Mesh& mesh, const NormalOptions& options = {});

}  // namespace gfxlab
