// Module 12's GL version of the patches (see gl.h).
#include "modules/12_bezier/gl.h"

#include <glad/gl.h>

#include <algorithm>
#include <numeric>

#include "core/timing.h"
#include "gl/buffer_texture.h"
#include "gl/shader.h"
#include "gl/vertex_buffer.h"
#include "module_api/gl_session.h"
#include "module_api/implementation.h"
#include "module_api/module.h"
#include "modules/12_bezier/cases.h"

namespace gfxlab::bezier {

namespace {

/// A curve of degree k raised to degree k + 1: Q_i = i / (k + 1) P_(i-1) + (1 - i / (k + 1)) P_i.
ControlPolygon elevated(const ControlPolygon& p) {
  const double k1 = static_cast<double>(p.size());
  ControlPolygon q(p.size() + 1);
  q.front() = p.front();
  q.back() = p.back();
  for (std::size_t i = 1; i < p.size(); ++i) {
    const double w = static_cast<double>(i) / k1;
    q[i] = w * p[i - 1] + (1.0 - w) * p[i];
  }
  return q;
}

ControlPolygon to_cubic(ControlPolygon p) {
  while (p.size() < 4) p = elevated(p);
  return p;
}

/// `grid`'s vertices in a VertexBuffer (a_vertex at location 0), with `indices`.
VertexBuffer grid_buffer(const GpuGrid& grid, const std::vector<std::uint32_t>& indices) {
  return VertexBuffer(grid.vertices, 3, {{0, 3, 0}}, indices);
}

}  // namespace

Patch elevated_to_bicubic(const Patch& patch) {
  if (patch.m == 3 && patch.n == 3) return patch;
  // Rows (along v) first, then the columns (along u) of the result.
  std::vector<ControlPolygon> rows;
  for (int i = 0; i <= patch.m; ++i) rows.push_back(to_cubic(row_of(patch, i)));
  Patch out;
  out.control.assign(16, Vec3(0.0));
  for (int j = 0; j < 4; ++j) {
    ControlPolygon column;
    for (const ControlPolygon& row : rows) column.push_back(row[static_cast<std::size_t>(j)]);
    column = to_cubic(column);
    for (int i = 0; i < 4; ++i)
      out.control[static_cast<std::size_t>(4 * i + j)] = column[static_cast<std::size_t>(i)];
  }
  return out;
}

GpuPatches gpu_patches(const std::vector<Patch>& patches) {
  GpuPatches gpu;
  for (const Patch& p : patches) {
    if (p.m > 3 || p.n > 3) {
      gpu.slot.push_back(-1);
      continue;
    }
    gpu.slot.push_back(gpu.count++);
    for (const Vec3& q : elevated_to_bicubic(p).control)
      gpu.texels.insert(gpu.texels.end(),
                        {static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(q.z), 1.0f});
  }
  return gpu;
}

GpuGrid uniform_grid(const GpuPatches& gpu, const std::vector<int>& rates) {
  GpuGrid grid;
  for (std::size_t p = 0; p < gpu.slot.size(); ++p) {
    if (gpu.slot[p] < 0) continue;
    const int rate = std::clamp(rates[p], 1, kMaxRate);
    const auto first = static_cast<std::uint32_t>(grid.vertices.size() / 3);
    for (int i = 0; i <= rate; ++i)
      for (int j = 0; j <= rate; ++j)
        grid.vertices.insert(grid.vertices.end(), {static_cast<float>(static_cast<double>(i) / rate),
                                                   static_cast<float>(static_cast<double>(j) / rate),
                                                   static_cast<float>(gpu.slot[p])});
    for (int i = 0; i < rate; ++i)
      for (int j = 0; j < rate; ++j) {
        const std::uint32_t a = first + static_cast<std::uint32_t>(i * (rate + 1) + j), b = a + 1,
                            c = a + static_cast<std::uint32_t>(rate + 1), d = c + 1;
        grid.indices.insert(grid.indices.end(), {a, c, d, a, d, b});
      }
  }
  return grid;
}

GpuGrid grid_of_meshes(const GpuPatches& gpu, const std::vector<PatchMesh>& meshes) {
  GpuGrid grid;
  for (std::size_t p = 0; p < gpu.slot.size() && p < meshes.size(); ++p) {
    if (gpu.slot[p] < 0) continue;
    const auto first = static_cast<std::uint32_t>(grid.vertices.size() / 3);
    for (const Vec2& uv : meshes[p].uvs)
      grid.vertices.insert(grid.vertices.end(), {static_cast<float>(uv.x), static_cast<float>(uv.y),
                                                 static_cast<float>(gpu.slot[p])});
    for (const std::array<int, 3>& t : meshes[p].triangles)
      for (const int k : t) grid.indices.push_back(first + static_cast<std::uint32_t>(k));
  }
  return grid;
}

GpuFrames evaluate_patches_gl(const GpuPatches& gpu, const GpuGrid& grid, GlSession& gl,
                              const std::string& module_folder) {
  ShaderProgram& program =
      gl.program(student_file(module_folder, "bezier_patch.vert").string(),
                 shader_file(module_folder, "patch_feedback.frag"), {},
                 {shader_file(module_folder, "patch_given.glsl")}, {"tf_position", "tf_normal"});
  Stopwatch watch;
  program.use();
  const BufferTexture patches(gpu.texels);
  patches.bind(program, "u_patches", 0);
  const auto count = static_cast<GLsizei>(grid.vertices.size() / 3);
  GpuFrames out;
  {
    // One point a vertex, in the grid's vertex order.
    std::vector<std::uint32_t> every_vertex(static_cast<std::size_t>(count));
    std::iota(every_vertex.begin(), every_vertex.end(), 0u);
    const VertexBuffer buffer = grid_buffer(grid, every_vertex);
    GLuint feedback = 0;
    glGenBuffers(1, &feedback);
    glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, feedback);
    glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, static_cast<GLsizeiptr>(count) * 6 * sizeof(float), nullptr,
                 GL_STREAM_READ);
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, feedback);
    glEnable(GL_RASTERIZER_DISCARD);
    glBeginTransformFeedback(GL_POINTS);
    buffer.draw_points();
    glEndTransformFeedback();
    glDisable(GL_RASTERIZER_DISCARD);
    std::vector<float> captured(static_cast<std::size_t>(count) * 6);
    glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0,
                       static_cast<GLsizeiptr>(captured.size() * sizeof(float)), captured.data());
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
    glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, 0);
    glDeleteBuffers(1, &feedback);
    for (std::size_t i = 0; i + 5 < captured.size(); i += 6) {
      out.positions.emplace_back(captured[i], captured[i + 1], captured[i + 2]);
      out.normals.emplace_back(captured[i + 3], captured[i + 4], captured[i + 5]);
    }
  }
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_BUFFER, 0);
  glUseProgram(0);
  out.ms = watch.elapsed_ms();
  return out;
}

void draw_grid_gl(const GpuPatches& gpu, const GpuGrid& grid, const ShaderProgram& program) {
  const BufferTexture patches(gpu.texels);
  patches.bind(program, "u_patches", 0);
  grid_buffer(grid, grid.indices).draw_triangles();
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_BUFFER, 0);
}

}  // namespace gfxlab::bezier
