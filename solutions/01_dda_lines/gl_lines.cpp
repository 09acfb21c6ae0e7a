// 01.4 — The GL version: lines through a vertex buffer and GL_LINES (reference solution).
#include <glad/gl.h>

#include <cstddef>

#include "contracts/dda_lines.h"

namespace gfxlab::dda_lines {

namespace {

/// One vertex as the vertex shader reads it: attribute 0 is the position, attribute 1 the colour.
struct GpuVertex {
  float position[2];
  float color[4];
};

GpuVertex to_gpu(const LineVertex& v) {
  return {{v.position.x, v.position.y}, {v.color.r, v.color.g, v.color.b, v.color.a}};
}

}  // namespace

void draw_lines_gl(const std::vector<Line>& lines) {
  if (lines.empty()) return;
  std::vector<GpuVertex> vertices;
  vertices.reserve(lines.size() * 2);
  for (const Line& line : lines) {
    vertices.push_back(to_gpu(line.start));
    vertices.push_back(to_gpu(line.end));
  }

  GLuint vao = 0, vbo = 0;
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(1, &vbo);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(GpuVertex)), vertices.data(),
               GL_STREAM_DRAW);

  const auto stride = static_cast<GLsizei>(sizeof(GpuVertex));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<void*>(offsetof(GpuVertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<void*>(offsetof(GpuVertex, color)));

  glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(vertices.size()));

  glBindVertexArray(0);
  glDeleteBuffers(1, &vbo);
  glDeleteVertexArrays(1, &vao);
}

}  // namespace gfxlab::dda_lines
