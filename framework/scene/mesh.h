#pragma once
// Triangle meshes: indexed vertex arrays, as a GL vertex buffer holds them.
//
// Conventions:
//  - Every three indices make one triangle. Its front face is the one from which the corners appear
//    counter-clockwise (CCW), as GL's default glFrontFace(GL_CCW); for a closed shape that is the outside.
//  - Attributes are per vertex and parallel: normals[i] and uvs[i] belong to positions[i]. A mesh either has
//    an attribute for every vertex or not at all.
//  - Texture coordinates have (0, 0) at the bottom-left of the image, as in GL.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace gfxlab {

/// An indexed triangle mesh.
struct Mesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;      ///< empty, or one unit normal per position
  std::vector<glm::vec2> uvs;          ///< empty, or one texture coordinate per position
  std::vector<std::uint32_t> indices;  ///< triangles, three indices each, CCW front faces

  /// True when every vertex has a normal.
  bool has_normals() const;
  /// True when every vertex has a texture coordinate.
  bool has_uvs() const;
  /// The number of triangles: indices.size() / 3.
  std::size_t triangle_count() const;
};

/// An axis-aligned bounding box. The box of no points is empty: min = +max float, max = -max float.
struct Aabb {
  glm::vec3 min;
  glm::vec3 max;

  /// True when the box holds no point (min > max on some axis).
  bool empty() const;
  /// The centre, (min + max) / 2. Meaningless for an empty box.
  glm::vec3 center() const;
  /// The edge lengths, max - min. Meaningless for an empty box.
  glm::vec3 size() const;
};

/// Throws InputError when `mesh` is not a well-formed triangle mesh, naming it by `name` (a file, a
/// shape) and the first bad item: an index count that is not a multiple of 3, a normals or uvs count
/// that differs from the positions count, a NaN or infinite position, normal or uv (with its vertex
/// number), or an index past the last vertex (with its index and triangle number).
/// An empty mesh is well formed.
void validate_mesh(const Mesh& mesh, const std::string& name);

/// The bounding box of all positions (referenced by a triangle or not); empty for no positions.
Aabb bounds(const Mesh& mesh);

/// The mesh moved into the space `model` maps to (an affine model matrix, as for a vertex shader).
/// Positions are transformed as points. Normals are transformed by the inverse transpose of the upper
/// 3x3 (so they stay perpendicular to the surface under non-uniform scale) and renormalised; a normal
/// that is zero, or becomes zero under a singular matrix, stays zero and never becomes NaN.
/// A mirroring matrix (negative determinant) would turn CCW triangles CW, so their corner order is
/// reversed to keep front faces CCW. UVs are copied unchanged.
Mesh transformed(const Mesh& mesh, const glm::mat4& model);

}  // namespace gfxlab
