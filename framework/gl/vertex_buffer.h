#pragma once
// An indexed, interleaved vertex buffer with its vertex array object: the framework's GL host code
// for the later modules uploads each draw's vertices through this (students write the shaders).

#include <glad/gl.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace gfxlab {

/// One float vertex attribute of an interleaved buffer: `layout(location = location) in vecN`.
struct VertexAttribute {
  GLuint location = 0;
  int components = 4;      ///< 1..4 floats
  std::size_t offset = 0;  ///< in floats, from the start of a vertex
};

/// A VAO with one interleaved GL_ARRAY_BUFFER of floats and a GL_ELEMENT_ARRAY_BUFFER of 32-bit
/// indices. Needs a current context for its whole life (create, draw and destroy in the same one).
class VertexBuffer {
 public:
  /// Uploads `floats` (floats_per_vertex floats a vertex) and `indices`, and describes `attributes`.
  VertexBuffer(const std::vector<float>& floats, int floats_per_vertex,
               const std::vector<VertexAttribute>& attributes, const std::vector<std::uint32_t>& indices);
  ~VertexBuffer();
  VertexBuffer(const VertexBuffer&) = delete;
  VertexBuffer& operator=(const VertexBuffer&) = delete;

  /// glDrawElements(GL_TRIANGLES) over every index, with this VAO bound; unbinds it afterwards.
  void draw_triangles() const;
  /// glDrawElements(GL_POINTS) over every index (one point a vertex: a GPU pass writing one texel a
  /// point), with this VAO bound; unbinds it afterwards.
  void draw_points() const;
  /// The number of indices.
  std::size_t index_count() const { return index_count_; }

 private:
  GLuint vao_ = 0, vbo_ = 0, ebo_ = 0;
  std::size_t index_count_ = 0;
};

}  // namespace gfxlab
