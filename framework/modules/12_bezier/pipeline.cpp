// Module 12's pipeline (see pipeline.h).
#include "modules/12_bezier/pipeline.h"

#include <glad/gl.h>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "contracts/dda_lines.h"
#include "contracts/shading.h"
#include "geometry/pipeline.h"
#include "gl/shader.h"
#include "module_api/gl_session.h"
#include "module_api/implementation.h"
#include "module_api/module.h"
#include "modules/05_shading/pipeline.h"
#include "modules/12_bezier/cases.h"
#include "modules/12_bezier/gl.h"
#include "modules/software_pipeline/pipeline.h"
#include "scene/camera.h"

namespace gfxlab::bezier {

namespace {

const glm::vec3 kControlColor(0.55f, 0.55f, 0.6f);
const glm::vec3 kTreeColors[2] = {{0.2f, 0.8f, 0.9f}, {0.95f, 0.4f, 0.8f}};
const glm::vec3 kPointColor(1.0f, 0.9f, 0.2f);

glm::vec2 window(const Vec3& p) {
  return {static_cast<float>(p.x), static_cast<float>(p.y)};
}

void add_polyline(std::vector<Segment>& out, const std::vector<Vec3>& points, glm::vec3 color) {
  for (std::size_t i = 0; i + 1 < points.size(); ++i)
    out.push_back({window(points[i]), window(points[i + 1]), color});
}

/// de Casteljau's triangle at t, round by round from dark to the curve's colour: round r's points
/// P_i^r are the student's de_casteljau (12.1) of the sub-polygons P_i .. P_(i+r), and C(t) a red point
/// once the last round is drawn. `rounds` < 0: every round; else the first `rounds` (a step-through).
void add_construction(CurveDrawing& out, const ControlPolygon& control, double t, int rounds,
                      glm::vec3 color) {
  const std::size_t last = rounds < 0 ? control.size() : static_cast<std::size_t>(rounds) + 1;
  for (std::size_t r = 1; r + 1 < control.size() && r < last; ++r) {
    std::vector<Vec3> round;
    for (std::size_t i = 0; i + r < control.size(); ++i)
      round.push_back(de_casteljau(ControlPolygon(control.begin() + static_cast<std::ptrdiff_t>(i),
                                                  control.begin() + static_cast<std::ptrdiff_t>(i + r + 1)),
                                   t));
    const float shade = static_cast<float>(r) / static_cast<float>(control.size());
    add_polyline(out.segments, round, glm::mix(glm::vec3(0.35f), color, shade));
  }
  if (rounds >= 0 && static_cast<std::size_t>(rounds) + 1 < control.size()) return;
  out.points.push_back(window(de_casteljau(control, t)));
  out.point_colors.push_back(glm::vec3(1.0f, 0.3f, 0.2f));
}

/// The adaptive flattening's leaves (12.2's rule on 12.1's subdivide), their control polygons.
void add_tree(CurveDrawing& out, const ControlPolygon& piece, double tolerance, int depth, int& leaf) {
  if (depth >= kMaxFlattenDepth || flatness(piece) <= tolerance || out.segments.size() > 200000) {
    add_polyline(out.segments, piece, kTreeColors[leaf++ % 2]);
    return;
  }
  const Split halves = subdivide(piece, 0.5);
  add_tree(out, halves.left, tolerance, depth + 1, leaf);
  add_tree(out, halves.right, tolerance, depth + 1, leaf);
}

void add_points(CurveDrawing& out, const ControlPolygon& control, const BezierSettings& settings) {
  const int count = std::max(settings.point_count, 2);
  std::vector<double> ts;
  if (settings.points == PointCloud::ArcLength) {
    ts = arc_length_parameters(control, count);
  } else {
    for (int k = 0; k < count; ++k) ts.push_back(static_cast<double>(k) / (count - 1));
  }
  for (const double t : ts) {
    const Vec3 p = de_casteljau(control, t);
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
    out.points.push_back(window(p));
    out.point_colors.push_back(kPointColor);
  }
}

bool finite_mesh(const PatchMesh& mesh) {
  if (mesh.positions.size() != mesh.uvs.size() || mesh.normals.size() != mesh.uvs.size()) return false;
  for (std::size_t v = 0; v < mesh.positions.size(); ++v)
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(mesh.positions[v][k]) || !std::isfinite(mesh.normals[v][k])) return false;
  for (const std::array<int, 3>& t : mesh.triangles)
    for (const int i : t)
      if (i < 0 || static_cast<std::size_t>(i) >= mesh.positions.size()) return false;
  return true;
}

}  // namespace

BezierSettings bezier_settings(const ParameterValues& parameters) {
  BezierSettings s;
  s.method = parameters.text("method") == "uniform" ? Method::Uniform : Method::Adaptive;
  s.tolerance = parameters.number("tolerance");
  s.segments = parameters.integer("segments");
  s.rate = parameters.integer("rate");
  s.control_polygon = parameters.flag("control_polygon");
  s.construction_t = parameters.number("construction_t");
  s.construction_rounds = parameters.integer("construction_rounds");
  s.tree = parameters.flag("tree");
  const std::string points = parameters.text("points");
  s.points = points == "parameter"    ? PointCloud::Parameter
             : points == "arc_length" ? PointCloud::ArcLength
                                      : PointCloud::None;
  s.point_count = parameters.integer("point_count");
  s.move_point = parameters.integer("move_point");
  s.move_by = Vec3(parameters.number("move_x"), parameters.number("move_y"), parameters.number("move_z"));
  return s;
}

BezierScene with_point_moved(const BezierScene& scene, const BezierSettings& settings) {
  BezierScene moved = scene;
  std::size_t k = static_cast<std::size_t>(std::max(settings.move_point, 0));
  if (settings.move_point < 0) return moved;
  for (SceneCurve& c : moved.curves) {
    if (k < c.control.size()) {
      c.control[k] += settings.move_by;
      return moved;
    }
    k -= c.control.size();
  }
  for (Patch& p : moved.patches) {
    if (k < p.control.size()) {
      p.control[k] += settings.move_by;
      return moved;
    }
    k -= p.control.size();
  }
  return moved;
}

int uniform_segments(const ControlPolygon& control, const BezierSettings& settings) {
  return settings.segments > 0 ? settings.segments : edge_rate(control, settings.tolerance);
}

std::vector<Vec3> flatten(const ControlPolygon& control, const BezierSettings& settings) {
  return settings.method == Method::Uniform ? flatten_uniform(control, uniform_segments(control, settings))
                                            : flatten_adaptive(control, settings.tolerance);
}

CurvePlacement curve_placement(const Scene& scene, int width, int height) {
  CurvePlacement p;
  if (scene.width <= 0 || scene.height <= 0) return p;
  p.scale = std::min(static_cast<double>(width) / scene.width, static_cast<double>(height) / scene.height);
  p.offset = Vec3(0.5 * (width - p.scale * scene.width), 0.5 * (height - p.scale * scene.height), 0.0);
  return p;
}

CurveDrawing draw_curves(const BezierScene& scene, const BezierSettings& settings,
                         const CurvePlacement& placement, StageLog& log) {
  CurveDrawing out;
  std::size_t segments = 0, first_point = 0;
  for (SceneCurve curve : scene.curves) {
    for (Vec3& q : curve.control) q = placement.scale * q + placement.offset;
    // The control point the sliders move, marked in cyan.
    const std::size_t moved = static_cast<std::size_t>(settings.move_point) - first_point;
    if (settings.move_point >= 0 && static_cast<std::size_t>(settings.move_point) >= first_point &&
        moved < curve.control.size()) {
      out.points.push_back(window(curve.control[moved]));
      out.point_colors.push_back(glm::vec3(0.2f, 0.95f, 1.0f));
    }
    first_point += curve.control.size();
    if (settings.control_polygon) add_polyline(out.segments, curve.control, kControlColor);
    if (settings.tree) {
      int leaf = 0;
      add_tree(out, curve.control, settings.tolerance, 0, leaf);
    }
    out.polylines.push_back(flatten(curve.control, settings));
    segments += out.polylines.back().size() - std::min<std::size_t>(out.polylines.back().size(), 1);
    add_polyline(out.segments, out.polylines.back(), curve.color);
    if (settings.construction_t >= 0)
      add_construction(out, curve.control, settings.construction_t, settings.construction_rounds,
                       curve.color);
    if (settings.points != PointCloud::None) add_points(out, curve.control, settings);
  }
  log.stage(std::string("12.2 ") + (settings.method == Method::Uniform ? "uniform" : "adaptive") +
            " flattening: " + std::to_string(scene.curves.size()) + " curves, " + std::to_string(segments) +
            " segments (tolerance " + std::to_string(settings.tolerance) + " px" +
            (placement.scale != 1 ? ", the scene scaled by " + std::to_string(placement.scale) : "") + ")");
  if (settings.control_polygon)
    log.stage("control polygons drawn");
  else
    log.skip("control polygons (control_polygon=false)");
  if (settings.tree) log.stage("12.1/12.2 the adaptive subdivision's leaves drawn (their control polygons)");
  if (settings.construction_t >= 0)
    log.stage("12.1 de Casteljau's construction at t = " + std::to_string(settings.construction_t) +
              (settings.construction_rounds < 0
                   ? std::string(", every round")
                   : ", its first " + std::to_string(settings.construction_rounds) + " rounds"));
  if (settings.points != PointCloud::None)
    log.stage(
        std::string(settings.points == PointCloud::ArcLength ? "12.6 arc-length" : "uniform-parameter") +
        " point cloud, " + std::to_string(settings.point_count) + " points a curve");
  return out;
}

int uniform_rate(const Patch& patch, const BezierSettings& settings) {
  if (settings.rate > 0) return std::min(settings.rate, kMaxRate);
  int r = 1;
  for (int i = 0; i <= patch.m; ++i) r = std::max(r, edge_rate(row_of(patch, i), settings.tolerance));
  for (int j = 0; j <= patch.n; ++j) r = std::max(r, edge_rate(column_of(patch, j), settings.tolerance));
  return r;
}

std::vector<PatchMesh> tessellate_patches(const BezierScene& scene, const BezierSettings& settings,
                                          StageLog& log) {
  std::vector<PatchMesh> meshes;
  std::size_t triangles = 0;
  for (std::size_t p = 0; p < scene.patches.size(); ++p) {
    const Patch& patch = scene.patches[p];
    PatchMesh mesh = settings.method == Method::Uniform
                         ? tessellate_uniform(patch, uniform_rate(patch, settings))
                         : tessellate_adaptive(patch, settings.tolerance);
    if (!finite_mesh(mesh)) {
      log.warn("patch " + std::to_string(p) +
               ": the tessellation (12.4) is malformed (sizes, indices or a "
               "non-finite value): left out");
      mesh = PatchMesh{};
    }
    triangles += mesh.triangles.size();
    meshes.push_back(std::move(mesh));
  }
  log.stage(std::string("12.4 ") + (settings.method == Method::Uniform ? "uniform" : "adaptive") +
            " tessellation with 12.3's normals: " + std::to_string(scene.patches.size()) + " patches, " +
            std::to_string(triangles) + " triangles");
  return meshes;
}

void draw_curves_cpu(const CurveDrawing& drawing, Framebuffer& framebuffer) {
  const auto snapped = [](glm::vec2 p) { return glm::round(p * 256.0f) / 256.0f; };
  for (const Segment& s : drawing.segments) {
    if (!std::isfinite(s.a.x) || !std::isfinite(s.a.y) || !std::isfinite(s.b.x) || !std::isfinite(s.b.y))
      continue;
    const Color c(s.color, 1.0f);
    dda_lines::draw_line_dda(Line{{snapped(s.a), c}, {snapped(s.b), c}}, framebuffer);
  }
  for (std::size_t i = 0; i < drawing.points.size(); ++i) {
    const int x = static_cast<int>(std::floor(drawing.points[i].x)),
              y = static_cast<int>(std::floor(drawing.points[i].y));
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (x + dx >= 0 && y + dy >= 0 && x + dx < framebuffer.width() && y + dy < framebuffer.height())
          framebuffer.set_pixel(x + dx, y + dy, Color(drawing.point_colors[i], 1.0f));
  }
}

void draw_patches_cpu(const Scene& scene, const BezierScene& patches, const std::vector<PatchMesh>& meshes,
                      Framebuffer& framebuffer, StageLog& log) {
  const int width = framebuffer.width(), height = framebuffer.height();
  if (!framebuffer.depth) framebuffer.depth.emplace(width, height);
  framebuffer.depth->clear(1.0f);
  const PipelineViewport viewport = pipeline_viewport(width, height);
  const Camera camera = scene_camera(scene);
  const glm::mat4 to_clip = camera.view_projection(static_cast<float>(width) / static_cast<float>(height));
  std::vector<software::Vertex> vertices;
  std::vector<std::uint32_t> indices;
  for (const PatchMesh& mesh : meshes) {
    const auto first = static_cast<std::uint32_t>(vertices.size());
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
      const glm::vec3 p(mesh.positions[v]), n(mesh.normals[v]);
      software::Vertex vertex;
      vertex.clip = to_pipeline_clip(to_clip * glm::vec4(p, 1.0f), viewport);
      vertex.varyings[0] = glm::vec4(p, 1.0f);
      vertex.varyings[1] = glm::vec4(n, 0.0f);
      vertices.push_back(vertex);
    }
    for (const std::array<int, 3>& t : mesh.triangles)
      for (const int k : t) indices.push_back(first + static_cast<std::uint32_t>(k));
  }
  const std::vector<Light> lights = shading::checked_lights(scene);
  const glm::vec3 eye = camera.eye;
  const software::FragmentShader shader = [&](const software::Fragment& f) {
    shading::SurfacePoint s;
    s.position = glm::vec3(f.varyings[0]);
    s.normal = glm::vec3(f.varyings[1]);
    s.kd = s.ka = patches.patch_color;
    s.ks = patches.ks;
    s.shininess = patches.shininess;
    return Color(shading::shade_point(s, eye, lights, shading::SpecularModel::BlinnPhong), 1.0f);
  };
  software::DrawSettings settings;
  software::DrawStats stats;
  software::draw(vertices, indices, viewport, settings, shader, framebuffer, &stats);
  log.stage("cpu picture: the software pipeline, module 05's shade_point (Blinn-Phong), " +
            std::to_string(lights.size()) + " lights, no culling: " + stats.describe());
}

void draw_curves_gl(const CurveDrawing& drawing, int width, int height, GlSession& gl,
                    const std::string& module_folder, StageLog& log) {
  ShaderProgram& program =
      gl.program(shader_file(module_folder, "lines.vert"), shader_file(module_folder, "lines.frag"));
  program.use();
  glUniform2f(program.uniform("u_size"), static_cast<float>(width), static_cast<float>(height));
  std::vector<float> lines, squares;
  for (const Segment& s : drawing.segments)
    for (const glm::vec2 p : {s.a, s.b})
      lines.insert(lines.end(), {p.x, p.y, s.color.r, s.color.g, s.color.b});
  for (std::size_t i = 0; i < drawing.points.size(); ++i) {
    const glm::vec2 c = glm::floor(drawing.points[i]) + 0.5f;
    const glm::vec3 k = drawing.point_colors[i];
    const glm::vec2 lo = c - 1.5f, hi = c + 1.5f;
    for (const glm::vec2 p : {lo, glm::vec2(hi.x, lo.y), hi, lo, hi, glm::vec2(lo.x, hi.y)})
      squares.insert(squares.end(), {p.x, p.y, k.r, k.g, k.b});
  }
  GLuint vao = 0, buffer = 0;
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(1, &buffer);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glEnableVertexAttribArray(0);
  glEnableVertexAttribArray(1);
  for (const auto& [data, mode] : {std::pair{&lines, GL_LINES}, std::pair{&squares, GL_TRIANGLES}}) {
    if (data->empty()) continue;
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data->size() * sizeof(float)), data->data(),
                 GL_STREAM_DRAW);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 5 * sizeof(float), nullptr);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 5 * sizeof(float),
                          reinterpret_cast<const void*>(2 * sizeof(float)));
    glDrawArrays(mode, 0, static_cast<GLsizei>(data->size() / 5));
  }
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glDeleteBuffers(1, &buffer);
  glDeleteVertexArrays(1, &vao);
  glUseProgram(0);
  log.stage("gl picture: " + std::to_string(drawing.segments.size()) + " GL lines, " +
            std::to_string(drawing.points.size()) + " point squares");
}

void draw_patches_gl(const Scene& scene, const BezierScene& patches, const BezierSettings& settings,
                     const std::vector<PatchMesh>& meshes, int width, int height, GlSession& gl,
                     const std::string& module_folder, const std::string& shading_folder, StageLog& log) {
  const GpuPatches gpu = gpu_patches(patches.patches);
  const std::size_t skipped = static_cast<std::size_t>(std::count(gpu.slot.begin(), gpu.slot.end(), -1));
  if (skipped > 0)
    log.warn(std::to_string(skipped) +
             " patches of a degree over 3: the GL version evaluates bicubic patches "
             "only, and leaves them out");
  GpuGrid grid;
  if (settings.method == Method::Uniform) {
    std::vector<int> rates;
    for (const Patch& p : patches.patches) rates.push_back(uniform_rate(p, settings));
    grid = uniform_grid(gpu, rates);
  } else {
    grid = grid_of_meshes(gpu, meshes);
  }
  const std::map<std::string, std::string> defines = {{"MAX_LIGHTS", std::to_string(shading::kMaxLights)},
                                                      {"BLINN_PHONG", "1"}};
  ShaderProgram& program = gl.program(
      student_file(module_folder, "bezier_patch.vert").string(),
      shader_file(module_folder, "patch_shade.frag"), defines,
      {shader_file(module_folder, "patch_given.glsl"), shading::lighting_model_file(shading_folder)});
  program.use();
  const Camera camera = scene_camera(scene);
  const glm::mat4 clip = camera.view_projection(static_cast<float>(width) / static_cast<float>(height));
  glUniformMatrix4fv(program.uniform("u_clip_from_world"), 1, GL_FALSE, &clip[0][0]);
  glUniform3fv(program.uniform("u_eye"), 1, &camera.eye[0]);
  glUniform3fv(program.uniform("u_kd"), 1, &patches.patch_color[0]);
  glUniform3fv(program.uniform("u_ka"), 1, &patches.patch_color[0]);
  glUniform3fv(program.uniform("u_ks"), 1, &patches.ks[0]);
  glUniform1f(program.uniform("u_shininess"), patches.shininess);
  glUniform1i(program.uniform("u_has_ambient"), 0);
  shading::set_light_uniforms(program, shading::checked_lights(scene));
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  draw_grid_gl(gpu, grid, program);
  glUseProgram(0);
  log.stage("gl picture: the student's bezier_patch.vert (12.5) over " +
            std::to_string(grid.vertices.size() / 3) + " (u, v) vertices (" +
            (settings.method == Method::Uniform ? "the framework's uniform grid"
                                                : "the student's adaptive 12.4 mesh") +
            "), " + std::to_string(grid.indices.size() / 3) + " triangles, module 05's lighting.glsl");
}

}  // namespace gfxlab::bezier
