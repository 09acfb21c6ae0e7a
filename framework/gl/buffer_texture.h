#pragma once
// A buffer texture of RGBA32F texels (GL 3.1 core, samplerBuffer in GLSL): how the later modules
// hand shaders arrays too large for uniforms (09's BVH and triangles, 10's spring topology).

#include <glad/gl.h>

#include <vector>

#include "gl/shader.h"

namespace gfxlab {

/// A buffer object of RGBA32F texels and the texture that reads it. Needs a current context for its
/// whole life.
class BufferTexture {
 public:
  /// Uploads `texels` (four floats each; empty: one zero texel, since a zero-byte texture buffer is
  /// incomplete). `usage` is glBufferData's (GL_STATIC_DRAW, GL_DYNAMIC_COPY, ...).
  explicit BufferTexture(const std::vector<float>& texels, GLenum usage = GL_STATIC_DRAW);
  /// A texture over an existing buffer object (not owned: e.g. a transform feedback buffer).
  static BufferTexture over(GLuint buffer);
  ~BufferTexture();
  BufferTexture(BufferTexture&& other) noexcept;
  BufferTexture& operator=(BufferTexture&&) = delete;
  BufferTexture(const BufferTexture&) = delete;
  BufferTexture& operator=(const BufferTexture&) = delete;

  /// Binds it to texture unit `unit` and points `program`'s sampler `uniform` there.
  void bind(const ShaderProgram& program, const char* uniform, int unit) const;
  /// The buffer object.
  GLuint buffer() const { return buffer_; }

 private:
  BufferTexture() = default;
  GLuint buffer_ = 0, texture_ = 0;
  bool owns_buffer_ = true;
};

}  // namespace gfxlab
