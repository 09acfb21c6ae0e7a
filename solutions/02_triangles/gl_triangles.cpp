// 02.5 — The GL version: an indexed triangle list in vertex buffers, drawn with glDrawElements
// (reference solution).
#include <glad/gl.h>

#include "contracts/triangles.h"

namespace gfxlab::triangles {

void draw_triangles_gl(const std::vector<glm::vec2>& positions, const std::vector<Color>& colors,
                       const std::vector<std::uint32_t>& indices) {
  if (indices.empty() || positions.empty()) return;
  GLuint vao = 0, buffers[3] = {0, 0, 0};
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(3, buffers);

  // Attribute 0: vec2 position.
  glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(positions.size() * sizeof(glm::vec2)),
               positions.data(), GL_STREAM_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(glm::vec2), nullptr);

  // Attribute 1: vec4 colour.
  glBindBuffer(GL_ARRAY_BUFFER, buffers[1]);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(colors.size() * sizeof(Color)), colors.data(),
               GL_STREAM_DRAW);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(Color), nullptr);

  // The element buffer belongs to the vertex array object.
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[2]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)),
               indices.data(), GL_STREAM_DRAW);

  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(indices.size()), GL_UNSIGNED_INT, nullptr);

  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glDeleteBuffers(3, buffers);
  glDeleteVertexArrays(1, &vao);
}

}  // namespace gfxlab::triangles
