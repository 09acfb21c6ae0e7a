#include "gl/vertex_buffer.h"

namespace gfxlab {

VertexBuffer::VertexBuffer(const std::vector<float>& floats, int floats_per_vertex,
                           const std::vector<VertexAttribute>& attributes,
                           const std::vector<std::uint32_t>& indices)
    : index_count_(indices.size()) {
  glGenVertexArrays(1, &vao_);
  glBindVertexArray(vao_);
  glGenBuffers(1, &vbo_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(floats.size() * sizeof(float)), floats.data(),
               GL_STREAM_DRAW);
  glGenBuffers(1, &ebo_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)),
               indices.data(), GL_STREAM_DRAW);
  const auto stride = static_cast<GLsizei>(floats_per_vertex * sizeof(float));
  for (const VertexAttribute& a : attributes) {
    glEnableVertexAttribArray(a.location);
    glVertexAttribPointer(a.location, a.components, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<void*>(a.offset * sizeof(float)));
  }
  glBindVertexArray(0);
}

VertexBuffer::~VertexBuffer() {
  glDeleteBuffers(1, &ebo_);
  glDeleteBuffers(1, &vbo_);
  glDeleteVertexArrays(1, &vao_);
}

void VertexBuffer::draw_triangles() const {
  glBindVertexArray(vao_);
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(index_count_), GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
}

void VertexBuffer::draw_points() const {
  glBindVertexArray(vao_);
  glDrawElements(GL_POINTS, static_cast<GLsizei>(index_count_), GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
}

}  // namespace gfxlab
