// Module 11's GL Loop step (loop_gl.h).
#include "modules/11_meshes/loop_gl.h"

#include <glad/gl.h>

#include "core/timing.h"
#include "gl/buffer_texture.h"
#include "gl/shader.h"
#include "module_api/gl_session.h"
#include "module_api/implementation.h"
#include "module_api/module.h"

namespace gfxlab::meshes {

namespace {

bool sharp(const HalfEdgeMesh& m, const LoopOptions& options, int h) {
  const std::size_t e = static_cast<std::size_t>(m.halfedges[h].edge);
  return m.is_boundary(h) || m.is_boundary(m.pair(h)) || (e < options.creases.size() && options.creases[e]);
}

/// Appends one stencil of `kind` reading `read`.
void add_stencil(LoopStencils& table, StencilKind kind, const std::vector<int>& read) {
  table.stencils.insert(table.stencils.end(),
                        {static_cast<float>(kind), static_cast<float>(table.vertices.size() / 4),
                         static_cast<float>(read.size()), 0.0f});
  for (const int v : read)
    table.vertices.insert(table.vertices.end(), {static_cast<float>(v), 0.0f, 0.0f, 0.0f});
}

void add_even(LoopStencils& table, const HalfEdgeMesh& m, const LoopOptions& options, int v) {
  std::vector<int> ring = {v}, ends = {v};
  const int start = m.vertices[v].halfedge;
  if (start >= 0) {
    int h = start;
    do {
      ring.push_back(m.destination(h));
      if (sharp(m, options, h)) ends.push_back(m.destination(h));
      h = m.next(m.pair(h));
    } while (h != start);
  }
  const std::size_t sharp_edges = ends.size() - 1;
  if (ring.size() == 1 || sharp_edges > 2)
    add_stencil(table, StencilKind::FixedEven, {v});
  else if (sharp_edges == 2)
    add_stencil(table, StencilKind::CreaseEven, ends);
  else
    add_stencil(table, StencilKind::SmoothEven, ring);
}

void add_odd(LoopStencils& table, const HalfEdgeMesh& m, const LoopOptions& options, int e) {
  const int h = m.edges[e].halfedge, g = m.pair(h);
  if (sharp(m, options, h)) {
    add_stencil(table, StencilKind::SharpOdd, {m.origin(h), m.origin(g)});
    return;
  }
  add_stencil(table, StencilKind::SmoothOdd,
              {m.origin(h), m.origin(g), m.origin(m.prev(h)), m.origin(m.prev(g))});
}

}  // namespace

LoopStencils loop_stencils(const HalfEdgeMesh& mesh, const LoopOptions& options) {
  LoopStencils table;
  for (int v = 0; v < static_cast<int>(mesh.vertices.size()); ++v) add_even(table, mesh, options, v);
  for (int e = 0; e < static_cast<int>(mesh.edges.size()); ++e) add_odd(table, mesh, options, e);
  return table;
}

std::vector<std::vector<int>> loop_faces(const HalfEdgeMesh& mesh) {
  const int V = static_cast<int>(mesh.vertices.size());
  std::vector<std::vector<int>> faces;
  faces.reserve(4 * mesh.faces.size());
  for (const Face& f : mesh.faces) {
    const int h0 = f.halfedge, h1 = mesh.next(h0), h2 = mesh.next(h1);
    const int v0 = mesh.origin(h0), v1 = mesh.origin(h1), v2 = mesh.origin(h2);
    const int m01 = V + mesh.halfedges[h0].edge, m12 = V + mesh.halfedges[h1].edge,
              m20 = V + mesh.halfedges[h2].edge;
    faces.insert(faces.end(), {{v0, m01, m20}, {v1, m12, m01}, {v2, m20, m12}, {m01, m12, m20}});
  }
  return faces;
}

std::vector<Vec3> loop_step_gl(const HalfEdgeMesh& mesh, const LoopOptions& options, GlSession& gl,
                               const std::string& module_folder, double* gpu_ms) {
  const LoopStencils table = loop_stencils(mesh, options);
  std::vector<float> positions;
  for (const Vertex& v : mesh.vertices)
    positions.insert(positions.end(), {static_cast<float>(v.position.x), static_cast<float>(v.position.y),
                                       static_cast<float>(v.position.z), 1.0f});
  const GLsizei count = static_cast<GLsizei>(table.stencils.size() / 4);
  ShaderProgram& program = gl.program(student_file(module_folder, "loop_step.vert").string(),
                                      shader_file(module_folder, "loop_feedback.frag"), {},
                                      {shader_file(module_folder, "loop_given.glsl")}, {"tf_position"});
  Stopwatch watch;
  program.use();
  glUniform1i(program.uniform("u_warren"), options.weights == LoopWeights::Warren ? 1 : 0);
  const BufferTexture positions_texture(positions), vertices_texture(table.vertices);
  positions_texture.bind(program, "u_positions", 0);
  vertices_texture.bind(program, "u_stencil_vertices", 1);
  GLuint vao = 0, buffers[2] = {0, 0};
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(2, buffers);
  glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(table.stencils.size() * sizeof(float)),
               table.stencils.data(), GL_STATIC_DRAW);
  const GLint stencil = program.attribute("a_stencil");
  if (stencil >= 0) {
    glEnableVertexAttribArray(static_cast<GLuint>(stencil));
    glVertexAttribPointer(static_cast<GLuint>(stencil), 4, GL_FLOAT, GL_FALSE, 4 * sizeof(float), nullptr);
  }
  glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, buffers[1]);
  glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, static_cast<GLsizeiptr>(count) * 3 * sizeof(float), nullptr,
               GL_STREAM_READ);
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, buffers[1]);
  glEnable(GL_RASTERIZER_DISCARD);
  glBeginTransformFeedback(GL_POINTS);
  glDrawArrays(GL_POINTS, 0, count);
  glEndTransformFeedback();
  glDisable(GL_RASTERIZER_DISCARD);
  std::vector<float> captured(static_cast<std::size_t>(count) * 3);
  glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0,
                     static_cast<GLsizeiptr>(captured.size() * sizeof(float)), captured.data());
  if (gpu_ms) *gpu_ms = watch.elapsed_ms();
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
  glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, 0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glDeleteBuffers(2, buffers);
  glBindVertexArray(0);
  glDeleteVertexArrays(1, &vao);
  for (int unit = 1; unit >= 0; --unit) {
    glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
    glBindTexture(GL_TEXTURE_BUFFER, 0);
  }
  glUseProgram(0);
  std::vector<Vec3> out;
  out.reserve(static_cast<std::size_t>(count));
  for (std::size_t i = 0; i + 2 < captured.size(); i += 3)
    out.push_back(Vec3(captured[i], captured[i + 1], captured[i + 2]));
  return out;
}

}  // namespace gfxlab::meshes
