// 03.5 — The GL version: clip-space triangles from one interleaved vertex buffer (reference solution).
#include <glad/gl.h>

#include <cstddef>

#include "contracts/barycentrics.h"

namespace gfxlab::barycentrics {

void draw_clip_triangles_gl(const std::vector<ClipVertex>& vertices) {
  if (vertices.size() < 3) return;
  GLuint vao = 0, vbo = 0;
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(1, &vbo);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(ClipVertex)),
               vertices.data(), GL_STREAM_DRAW);

  // One interleaved buffer: each attribute at its member's offset, all with the struct's stride.
  const auto stride = static_cast<GLsizei>(sizeof(ClipVertex));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<void*>(offsetof(ClipVertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<void*>(offsetof(ClipVertex, color)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(ClipVertex, uv)));

  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices.size() / 3 * 3));

  glBindVertexArray(0);
  glDeleteBuffers(1, &vbo);
  glDeleteVertexArrays(1, &vao);
}

}  // namespace gfxlab::barycentrics
