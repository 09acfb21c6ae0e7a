// Module 11's pipeline: the scene's meshes through the student's functions, and the draw list both
// versions draw (pipeline.h).
#include "modules/11_meshes/pipeline.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <utility>

#include <glad/gl.h>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <nlohmann/json.hpp>

#include "core/recent_cache.h"
#include "core/timing.h"
#include "gl/shader.h"
#include "gl/vertex_buffer.h"
#include "module_api/gl_session.h"
#include "module_api/implementation.h"
#include "module_api/module.h"
#include "modules/11_meshes/cases.h"
#include "modules/11_meshes/loop_gl.h"
#include "modules/software_pipeline/pipeline.h"
#include "scene/objects.h"

namespace gfxlab::meshes {

LabSettings lab_settings(const ParameterValues& parameters) {
  LabSettings s;
  s.weld_tolerance = parameters.number("weld_tolerance");
  s.ring_vertex = parameters.integer("ring_vertex");
  s.wireframe = parameters.flag("wireframe");
  s.arrows = parameters.flag("halfedge_arrows");
  s.walk_face = parameters.integer("walk_face");
  s.walk_steps = parameters.integer("walk_steps");
  s.keep_faces = parameters.number("keep_faces");
  s.subdivision_levels = parameters.integer("subdivision_levels");
  s.weights = parameters.text("loop_weights") == "warren" ? LoopWeights::Warren : LoopWeights::Loop;
  s.crease_angle = parameters.number("crease_angle");
  s.reuse = parameters.flag("reuse_preparation");
  return s;
}

namespace {

std::string count_text(std::size_t n, const std::string& what) {
  return std::to_string(n) + " " + what;
}

/// `v` for a log ("%g"), or `exact`ly (every double apart: a cache key).
std::string number_text(double v, bool exact = false) {
  char text[32];
  if (exact)
    std::snprintf(text, sizeof text, "%.17g", v);
  else
    std::snprintf(text, sizeof text, "%g", v);
  return text;
}

}  // namespace

std::vector<Corner> object_soup(const SceneObject& object) {
  const glm::dmat4 model(object.model);
  const glm::dmat3 normal_matrix = glm::inverseTranspose(glm::dmat3(model));
  std::vector<Corner> soup;
  soup.reserve(object.mesh.indices.size());
  for (const std::uint32_t i : object.mesh.indices) {
    Corner c;
    c.position = Vec3(model * glm::dvec4(glm::dvec3(object.mesh.positions[i]), 1.0));
    if (object.mesh.has_normals()) {
      const Vec3 n = normal_matrix * Vec3(object.mesh.normals[i]);
      c.normal = glm::length(n) > 0 ? glm::normalize(n) : Vec3(0.0);
    }
    if (object.mesh.has_uvs()) c.uv = Vec2(object.mesh.uvs[i]);
    const Color& color = object.colors[i];
    c.color = Vec3(color.r, color.g, color.b);
    soup.push_back(c);
  }
  return soup;
}

double allowed_tolerance(const std::vector<Corner>& soup, double tolerance, StageLog& log) {
  if (tolerance <= 0) return 0;
  double largest = 0;
  for (const Corner& c : soup)
    largest = std::max({largest, std::abs(c.position.x), std::abs(c.position.y), std::abs(c.position.z)});
  const double floor = 1e-9 * largest;
  if (tolerance >= floor) return tolerance;
  log.warn("weld_tolerance " + number_text(tolerance) + " raised to " + number_text(floor) +
           " (1e-9 of the largest coordinate, as the contract allows)");
  return floor;
}

namespace {

/// What is wrong with the student's weld result (empty: nothing): sizes, indices, finite values.
std::string weld_problem(const IndexedMesh& m) {
  const std::size_t n = m.positions.size();
  if (m.normals.size() != n || m.uvs.size() != n || m.colors.size() != n)
    return "its attribute arrays are not one entry a vertex";
  for (std::size_t v = 0; v < n; ++v)
    if (!std::isfinite(m.positions[v].x + m.positions[v].y + m.positions[v].z))
      return "vertex " + std::to_string(v) + "'s position is not finite";
  for (std::size_t f = 0; f < m.faces.size(); ++f)
    for (const int v : m.faces[f])
      if (v < 0 || static_cast<std::size_t>(v) >= n)
        return "face " + std::to_string(f) + " names vertex " + std::to_string(v) + " of " +
               std::to_string(n);
  return "";
}

/// 11.2 and 11.3 on a welded object: the half-edge mesh if the student's builds one that
/// validates, then (with `traverse`) the traversals.
void build_and_traverse(LabObject& o, const LabSettings& settings, bool traverse, StageLog& log) {
  const int ring_vertex = settings.ring_vertex;
  try {
    HalfEdgeMesh mesh = build_half_edge(o.welded);
    if (mesh.vertices.size() != o.welded.positions.size() || mesh.faces.size() != o.welded.faces.size()) {
      o.refusal = "build_half_edge (11.2) made " + count_text(mesh.vertices.size(), "vertices") + " and " +
                  count_text(mesh.faces.size(), "faces") + " of the indexed mesh's " +
                  std::to_string(o.welded.positions.size()) + " and " + std::to_string(o.welded.faces.size());
      log.warn(o.name + ": " + o.refusal + " (traversals left out, drawn flat)");
      return;
    }
    const std::vector<std::string> problems = validate(mesh);
    if (!problems.empty()) {
      o.refusal = "build_half_edge (11.2) made a mesh validate() rejects: " + problems.front();
      log.warn(o.name + ": " + o.refusal + " (" + std::to_string(problems.size()) +
               " problem(s); traversals left out)");
      return;
    }
    std::size_t boundary = 0;
    for (const HalfEdge& h : mesh.halfedges) boundary += h.face < 0 ? 1 : 0;
    log.stage("half-edge (11.2): " + o.name + ": " + count_text(mesh.halfedges.size(), "half-edges") + " (" +
              std::to_string(boundary) + " on the boundary), " + count_text(mesh.edges.size(), "edges") +
              "; validate(): valid");
    o.mesh = std::move(mesh);
  } catch (const MeshError& e) {
    o.error = e;
    o.refusal = std::string("build_half_edge (11.2) refused it: ") + e.what();
    log.warn(o.name + ": not a manifold surface: " + e.what() + " (drawn flat, the element in magenta)");
    return;
  } catch (const std::exception& e) {
    o.refusal = std::string("build_half_edge (11.2) threw: ") + e.what();
    log.warn(o.name + ": " + o.refusal);
    return;
  }
  if (!traverse) return;
  const HalfEdgeMesh& mesh = *o.mesh;
  o.normals = vertex_normals(mesh);
  if (o.normals.size() != mesh.vertices.size() ||
      std::any_of(o.normals.begin(), o.normals.end(),
                  [](const Vec3& n) { return !std::isfinite(n.x + n.y + n.z); })) {
    log.warn(o.name + ": vertex_normals (11.3) gave " + std::to_string(o.normals.size()) + " normals for " +
             std::to_string(mesh.vertices.size()) + " vertices or a non-finite one: drawn flat");
    o.normals.clear();
  } else {
    log.stage("vertex normals (11.3): " + o.name + ": from the one-rings (angle-weighted)");
  }
  o.boundary = boundary_loops(mesh);
  o.topology = topology(mesh);
  const Topology& t = *o.topology;
  log.stage("topology (11.3): " + o.name + ": V " + std::to_string(t.vertices) + ", E " +
            std::to_string(t.edges) + ", F " + std::to_string(t.faces) + ", boundary loops " +
            std::to_string(t.boundary_loops) + ", components " + std::to_string(t.components) + ", chi " +
            std::to_string(t.euler_characteristic) + ", genus " + std::to_string(t.genus) +
            (t.isolated_vertices ? ", isolated vertices " + std::to_string(t.isolated_vertices) : ""));
  if (ring_vertex < 0) {
    log.skip("one-ring (11.3): left out (ring_vertex -1)");
  } else if (ring_vertex >= static_cast<int>(mesh.vertices.size())) {
    log.warn(o.name + ": ring_vertex " + std::to_string(ring_vertex) + " is past its last vertex (" +
             std::to_string(mesh.vertices.size() - 1) + "): no one-ring shown");
  } else {
    o.ring = one_ring(mesh, ring_vertex);
    log.stage("one-ring (11.3): " + o.name + ": vertex " + std::to_string(ring_vertex) + ", valence " +
              std::to_string(o.ring.size()));
  }
  if (settings.walk_face < 0) {
    log.skip("face loop (11.3): left out (walk_face -1)");
  } else if (settings.walk_face >= static_cast<int>(mesh.faces.size())) {
    log.warn(o.name + ": walk_face " + std::to_string(settings.walk_face) + " is past its last face (" +
             std::to_string(mesh.faces.size() - 1) + "): no face loop shown");
  } else {
    o.face_walk = face_vertices(mesh, settings.walk_face);
    log.stage("face loop (11.3): " + o.name + ": face " + std::to_string(settings.walk_face) + ", " +
              count_text(o.face_walk.size(), "vertices"));
  }
}

/// One object through 11.1, 11.2 and 11.3.
LabObject prepare_object(const SceneObject& object, const LabSettings& settings, StageLog& log) {
  LabObject o;
  o.name = object.name;
  const std::vector<Corner> soup = object_soup(object);
  o.soup_triangles = soup.size() / 3;
  const double tolerance = allowed_tolerance(soup, settings.weld_tolerance, log);
  try {
    o.welded = weld(soup, tolerance);
  } catch (const std::exception& e) {
    log.warn(o.name + ": weld (11.1) threw: " + e.what() + " (the object is not drawn)");
    return o;
  }
  if (const std::string problem = weld_problem(o.welded); !problem.empty()) {
    log.warn(o.name + ": weld (11.1) returned a mesh where " + problem + " (the object is not drawn)");
    o.welded = {};
    return o;
  }
  const std::size_t dropped = o.soup_triangles - std::min(o.soup_triangles, o.welded.faces.size());
  log.stage("weld (11.1): " + o.name + ": " + count_text(soup.size(), "corners") + " -> " +
            count_text(o.welded.positions.size(), "vertices") + ", " +
            count_text(o.welded.faces.size(), "faces") +
            (dropped ? " (" + std::to_string(dropped) + " degenerate triangle(s) left out)" : "") +
            ", tolerance " + number_text(tolerance));
  build_and_traverse(o, settings, true, log);
  return o;
}

/// The kind of the face edge a -> b of face f: boundary, a spoke of the shown ring, or interior.
EdgeKind kind_of(const LabObject& o, int f, int a, int b, int ring_vertex) {
  if (o.error && o.error->face == f && o.error->vertex_a == a && o.error->vertex_b == b)
    return EdgeKind::Refused;
  if (o.error && o.error->defect == Defect::HourglassVertex &&
      (a == o.error->vertex_a || b == o.error->vertex_a))
    return EdgeKind::Refused;
  if (!o.ring.empty() && (a == ring_vertex || b == ring_vertex)) return EdgeKind::Spoke;
  if (!o.mesh) return EdgeKind::Interior;
  const HalfEdgeMesh& m = *o.mesh;
  int h = m.faces[f].halfedge;
  for (std::size_t step = 0; step < m.halfedges.size(); ++step, h = m.next(h))
    if (m.origin(h) == a && m.destination(h) == b)
      return m.is_boundary(m.pair(h)) ? EdgeKind::Boundary : EdgeKind::Interior;
  return EdgeKind::Interior;
}

/// A face's tint: magenta at a refusal, yellow around the shown ring's vertex, else none (alpha 0).
glm::vec4 tint_of(const LabObject& o, int f, int ring_vertex) {
  const std::vector<int>& face = o.welded.faces[f];
  const auto has = [&](int v) { return std::find(face.begin(), face.end(), v) != face.end(); };
  if (o.error &&
      (o.error->face == f || (o.error->defect == Defect::HourglassVertex && has(o.error->vertex_a))))
    return {1.0f, 0.0f, 1.0f, 0.6f};
  if (!o.ring.empty() && has(ring_vertex)) return {1.0f, 0.85f, 0.1f, 0.45f};
  return glm::vec4(0.0f);
}

/// Appends object o's faces, fanned into triangles, to the draw list.
void add_to_draw(const LabObject& o, int ring_vertex, LabDraw& draw) {
  for (int f = 0; f < static_cast<int>(o.welded.faces.size()); ++f) {
    const std::vector<int>& face = o.welded.faces[f];
    const int n = static_cast<int>(face.size());
    if (n < 3) continue;
    const glm::vec4 tint = tint_of(o, f, ring_vertex);
    // Without the student's vertex normals, each face is drawn flat with its own.
    const Vec3 cross = glm::cross(o.welded.positions[face[1]] - o.welded.positions[face[0]],
                                  o.welded.positions[face[n - 1]] - o.welded.positions[face[0]]);
    const glm::vec3 flat = glm::length(cross) > 0 ? glm::vec3(glm::normalize(cross)) : glm::vec3(0, 0, 1);
    for (int k = 1; k + 1 < n; ++k) {
      const int corner[3] = {face[0], face[k], face[k + 1]};
      // The edge opposite each corner, and whether it is an edge of the face (not a fan diagonal).
      const glm::vec3 kinds(
          static_cast<float>(kind_of(o, f, corner[1], corner[2], ring_vertex)),
          k + 2 == n ? static_cast<float>(kind_of(o, f, corner[2], corner[0], ring_vertex)) : 0.0f,
          k == 1 ? static_cast<float>(kind_of(o, f, corner[0], corner[1], ring_vertex)) : 0.0f);
      for (int c = 0; c < 3; ++c) {
        const int v = corner[c];
        draw.positions.push_back(glm::vec3(o.welded.positions[v]));
        draw.normals.push_back(o.normals.empty() ? flat : glm::vec3(o.normals[v]));
        const glm::vec3 color(o.welded.colors[v]);
        draw.colors.push_back(glm::mix(color, glm::vec3(tint), tint.a));
        draw.barycentrics.push_back(glm::vec3(c == 0, c == 1, c == 2));
        draw.edge_kinds.push_back(kinds);
      }
    }
  }
}

/// The most half-edges an object's arrows are drawn for (more would be a grey blur).
constexpr std::size_t kMostArrows = 20000;

/// One arrow's colours: the half-edges', a boundary half-edge's, a walk's steps and its last step.
const glm::vec3 kArrowColor(0.15f, 0.3f, 0.9f), kBoundaryArrowColor(0.9f, 0.1f, 0.1f),
    kStepColor(1.0f, 0.55f, 0.0f), kLastStepColor(0.1f, 0.95f, 0.95f);

/// Appends a triangle with no edges (an arrow's piece) to the draw list.
void add_plain_triangle(const std::array<Vec3, 3>& corners, const Vec3& normal, glm::vec3 color,
                        LabDraw& draw) {
  for (int c = 0; c < 3; ++c) {
    draw.positions.push_back(glm::vec3(corners[c]));
    draw.normals.push_back(glm::vec3(normal));
    draw.colors.push_back(color);
    draw.barycentrics.push_back(glm::vec3(c == 0, c == 1, c == 2));
    draw.edge_kinds.push_back(glm::vec3(0.0f));
  }
}

/// Appends the arrow of the edge a -> b on the side of `inside` (a point of the face it belongs to;
/// a boundary half-edge's is mirrored to lie outside): a shaft from 20% to 70% of the way along,
/// set in from the edge by a fifth of the way to `inside`, and a head to 85%, `scale` times the
/// usual width. `normal` is the face's (its front), which the arrow is lifted towards: by 1/500 of
/// the edge, a walk's step (scale over 1) by 1/100, so that it covers the half-edge's own arrow.
void add_edge_arrow(const Vec3& a, const Vec3& b, const Vec3& inside, const Vec3& normal, bool outside,
                    double scale, glm::vec3 color, LabDraw& draw) {
  const Vec3 along = b - a;
  const double length = glm::length(along);
  if (!(length > 0) || !std::isfinite(length)) return;
  const Vec3 dir = along / length;
  Vec3 in = inside - 0.5 * (a + b);
  in -= dir * glm::dot(in, dir);
  if (outside) in = -in;
  const double in_length = glm::length(in);
  const Vec3 across = glm::cross(normal, dir);
  const double across_length = glm::length(across);
  if (!(in_length > 0) && !(across_length > 0)) return;  // no side to set the arrow on
  const Vec3 side = in_length > 0 ? in / in_length : across / across_length;
  const double lift = length / (scale > 1 ? 100.0 : 500.0);
  const Vec3 offset = side * std::min(0.2 * in_length, 0.15 * length) + normal * lift;
  const double half = 0.03 * length * scale, head = 0.08 * length * scale;
  const Vec3 s0 = a + along * 0.2 + offset, s1 = a + along * 0.7 + offset, tip = a + along * 0.85 + offset;
  add_plain_triangle({s0 - side * half, s1 - side * half, s1 + side * half}, normal, color, draw);
  add_plain_triangle({s0 - side * half, s1 + side * half, s0 + side * half}, normal, color, draw);
  add_plain_triangle({s1 - side * head, tip, s1 + side * head}, normal, color, draw);
}

/// The centroid and unit normal (Newell's, cases.h) of a loop of vertices.
std::pair<Vec3, Vec3> loop_frame(const std::vector<Vec3>& positions, const std::vector<int>& loop) {
  Vec3 centroid(0.0);
  for (const int v : loop) centroid += positions[v];
  const Vec3 normal = newell_normal(positions, loop);
  const double n = glm::length(normal);
  return {centroid / static_cast<double>(std::max<std::size_t>(loop.size(), 1)),
          n > 0 ? normal / n : Vec3(0, 0, 1)};
}

/// Appends half-edge h's arrow of mesh m (inside its face, or outside its pair's on the boundary).
void add_halfedge_arrow(const HalfEdgeMesh& m, int h, double scale, glm::vec3 color, LabDraw& draw) {
  const bool boundary = m.is_boundary(h);
  const int f = boundary ? m.halfedges[m.pair(h)].face : m.halfedges[h].face;
  if (f < 0) return;
  std::vector<int> loop;
  std::vector<Vec3> positions;
  int g = m.faces[f].halfedge;
  for (std::size_t step = 0; step < m.halfedges.size(); ++step) {
    loop.push_back(static_cast<int>(positions.size()));
    positions.push_back(m.vertices[m.origin(g)].position);
    g = m.next(g);
    if (g == m.faces[f].halfedge) break;
  }
  const auto [centroid, normal] = loop_frame(positions, loop);
  add_edge_arrow(m.vertices[m.origin(h)].position, m.vertices[m.destination(h)].position, centroid, normal,
                 boundary, scale, boundary ? kBoundaryArrowColor : color, draw);
}

/// The half-edge v -> w of mesh m, found by the walk around v (-1: none).
int halfedge_between(const HalfEdgeMesh& m, int v, int w) {
  const int first = m.vertices[v].halfedge;
  int h = first;
  for (std::size_t step = 0; first >= 0 && step < m.halfedges.size(); ++step) {
    if (m.destination(h) == w) return h;
    h = m.next(m.pair(h));
    if (h == first) break;
  }
  return -1;
}

/// The colour and width of step i of a walk shown to step `shown` (walk_steps).
std::pair<glm::vec3, double> step_style(std::size_t i, std::size_t shown) {
  return i + 1 == shown ? std::pair(kLastStepColor, 1.6) : std::pair(kStepColor, 1.2);
}

/// Appends object o's arrows (draw_list, pipeline.h).
void add_arrows(const LabObject& o, const LabSettings& settings, LabDraw& draw, StageLog& log) {
  if (!o.mesh) return;
  const HalfEdgeMesh& m = *o.mesh;
  if (settings.arrows && m.halfedges.size() > kMostArrows) {
    log.warn(o.name + ": half-edge arrows left out (" + count_text(m.halfedges.size(), "half-edges") +
             ", more than " + std::to_string(kMostArrows) + ")");
  } else if (settings.arrows) {
    for (int h = 0; h < static_cast<int>(m.halfedges.size()); ++h)
      if (m.halfedges[h].origin >= 0) add_halfedge_arrow(m, h, 1.0, kArrowColor, draw);
    log.stage("half-edge arrows: " + o.name + ": " + count_text(m.halfedges.size(), "arrows"));
  }
  const auto shown = [&](std::size_t steps) {
    return settings.walk_steps < 0 ? steps : std::min(steps, static_cast<std::size_t>(settings.walk_steps));
  };
  // The one-ring's walk: the half-edges v -> ring[i] (found around v; a step the mesh does not
  // have, from a wrong one_ring, is drawn straight from v in the magenta of a refusal).
  const std::size_t ring_steps = shown(o.ring.size());
  for (std::size_t i = 0; i < ring_steps; ++i) {
    const auto [color, scale] = step_style(i, ring_steps);
    const int h = halfedge_between(m, settings.ring_vertex, o.ring[i]);
    if (h >= 0)
      add_halfedge_arrow(m, h, scale, color, draw);
    else if (o.ring[i] >= 0 && o.ring[i] < static_cast<int>(m.vertices.size()))
      add_edge_arrow(m.vertices[settings.ring_vertex].position, m.vertices[o.ring[i]].position,
                     m.vertices[settings.ring_vertex].position, Vec3(0, 0, 1), false, scale,
                     edge_color(EdgeKind::Refused), draw);
  }
  // The face loop's walk: face_walk[i] -> face_walk[i + 1], inside the face.
  const std::size_t face_steps = shown(o.face_walk.size());
  bool in_range = true;
  for (const int v : o.face_walk) in_range = in_range && v >= 0 && v < static_cast<int>(m.vertices.size());
  if (!in_range || o.face_walk.size() < 3) return;
  std::vector<Vec3> positions;
  for (const Vertex& v : m.vertices) positions.push_back(v.position);
  const auto [centroid, normal] = loop_frame(positions, o.face_walk);
  for (std::size_t i = 0; i < face_steps; ++i) {
    const auto [color, scale] = step_style(i, face_steps);
    add_edge_arrow(positions[o.face_walk[i]], positions[o.face_walk[(i + 1) % o.face_walk.size()]], centroid,
                   normal, false, scale, color, draw);
  }
  if (ring_steps || face_steps)
    log.stage("walk arrows: " + o.name + ": " + std::to_string(ring_steps) + " of the one-ring's " +
              std::to_string(o.ring.size()) + " steps, " + std::to_string(face_steps) +
              " of the face loop's " + std::to_string(o.face_walk.size()));
}

/// What prepare() made a Lab from: the scene and the settings 11.1-11.3 read.
std::string prepare_key(const Scene& scene, const LabSettings& settings) {
  return scene.file + "\n" + scene.objects->dump() + "\n" + number_text(settings.weld_tolerance, true) + " " +
         std::to_string(settings.ring_vertex) + " " + std::to_string(settings.wireframe) + " " +
         std::to_string(settings.arrows) + " " + std::to_string(settings.walk_face) + " " +
         std::to_string(settings.walk_steps);
}

/// Replays a prepared log into `log`.
void replay(const StageLog& from, StageLog& log) {
  for (const StageEntry& e : from.entries()) {
    if (e.kind == "warning")
      log.warn(e.detail);
    else if (e.kind == "skip")
      log.skip(e.detail);
    else
      log.stage(e.detail);
  }
}

/// What is wrong with one Loop level of the student's (empty: nothing): its sizes, its faces'
/// indices, a non-finite position.
std::string level_problem(const IndexedMesh& finer, const HalfEdgeMesh& coarser) {
  const std::size_t V = coarser.vertices.size() + coarser.edges.size();
  if (finer.positions.size() != V || finer.faces.size() != 4 * coarser.faces.size())
    return count_text(finer.positions.size(), "vertices") + " and " +
           count_text(finer.faces.size(), "faces") + ", not V + E = " + std::to_string(V) +
           " and 4F = " + std::to_string(4 * coarser.faces.size());
  return weld_problem(finer);
}

/// A finer level's attribute arrays: an even vertex keeps its own, an odd one its edge's mean
/// (normals left zero: the traversal computes them).
void carry_attributes(IndexedMesh& finer, const IndexedMesh& coarser, const HalfEdgeMesh& m) {
  const std::size_t V = coarser.positions.size(), n = finer.positions.size();
  finer.normals.assign(n, Vec3(0.0));
  finer.colors.assign(n, Vec3(1.0));
  finer.uvs.assign(n, Vec2(0.0));
  for (std::size_t v = 0; v < V && v < n; ++v)
    finer.colors[v] = coarser.colors[v], finer.uvs[v] = coarser.uvs[v];
  for (std::size_t e = 0; e < m.edges.size() && V + e < n; ++e) {
    const int h = m.edges[e].halfedge, a = m.origin(h), b = m.destination(h);
    finer.colors[V + e] = 0.5 * (coarser.colors[a] + coarser.colors[b]);
    finer.uvs[V + e] = 0.5 * (coarser.uvs[a] + coarser.uvs[b]);
  }
}

/// The object simplified by the student's simplify to settings.keep_faces of its faces (11.6), or
/// itself when the result is wrong (a warning) or none is asked.
LabObject simplify_object(const LabObject& base, const LabSettings& settings, StageLog& log) {
  if (settings.keep_faces >= 1) return base;
  const int target = std::max(
      1, static_cast<int>(std::lround(settings.keep_faces * static_cast<double>(base.welded.faces.size()))));
  Stopwatch watch;
  HalfEdgeMesh simplified;
  try {
    simplified = simplify(*base.mesh, target);
  } catch (const std::exception& e) {
    log.warn(base.name + ": simplify (11.6) threw: " + e.what() + " (shown unsimplified)");
    return base;
  }
  const double ms = watch.elapsed_ms();
  const std::vector<std::string> problems = validate(simplified);
  if (!problems.empty()) {
    log.warn(base.name + ": simplify (11.6) made a mesh validate() rejects: " + problems.front() +
             " (shown unsimplified)");
    return base;
  }
  LabObject next;
  next.name = base.name;
  next.soup_triangles = base.soup_triangles;
  const HalfEdgeMesh kept = compact(simplified);
  next.welded = live_face_list(kept);
  const std::size_t n = next.welded.positions.size();
  next.welded.normals.assign(n, Vec3(0.0));
  next.welded.uvs.assign(n, Vec2(0.0));
  next.welded.colors.clear();
  for (std::size_t v = 0; v < simplified.vertices.size() && v < base.welded.colors.size(); ++v)
    if (simplified.vertices[v].halfedge >= 0) next.welded.colors.push_back(base.welded.colors[v]);
  next.welded.colors.resize(n, Vec3(1.0));
  log.stage("simplify (11.6): " + base.name + ": " + count_text(base.welded.faces.size(), "faces") + " -> " +
            count_text(next.welded.faces.size(), "faces") + " (target " + std::to_string(target) + ") in " +
            number_text(ms) + " ms");
  if (static_cast<int>(next.welded.faces.size()) > target)
    log.warn(base.name + ": simplify (11.6) left " + count_text(next.welded.faces.size(), "faces") +
             ", more than its target " + std::to_string(target));
  build_and_traverse(next, settings, settings.subdivision_levels == 0, log);
  return next.mesh ? next : base;
}

/// One Loop step's options for `mesh` (the half-edge mesh of `faces`): the settings' weights, and
/// the creases by settings.crease_angle in the mesh's edge order.
LoopOptions level_options(const IndexedMesh& faces, const HalfEdgeMesh& mesh, const LabSettings& settings) {
  LoopOptions options{settings.weights, {}};
  if (settings.crease_angle <= 0) return options;
  std::vector<std::pair<int, int>> edges;
  for (const Edge& e : mesh.edges) edges.emplace_back(mesh.origin(e.halfedge), mesh.destination(e.halfedge));
  options.creases = creases_by_angle(faces, edges, settings.crease_angle);
  return options;
}

/// One object through `levels` Loop steps (subdivide_lab, pipeline.h).
LabObject subdivide_object(const LabObject& base, const LabSettings& settings, GlSession* gl,
                           const std::string& module_folder, StageLog& log) {
  if (!base.mesh) {
    log.skip("loop subdivision: " + base.name + ": left out (no valid half-edge mesh)");
    return base;
  }
  if (std::any_of(base.welded.faces.begin(), base.welded.faces.end(),
                  [](const std::vector<int>& f) { return f.size() != 3; })) {
    log.skip("loop subdivision: " + base.name + ": left out (a face that is not a triangle)");
    return base;
  }
  const std::string how = gl ? "(11.7, loop_step.vert by transform feedback)" : "(11.5, loop_subdivide)";
  LabObject current = simplify_object(base, settings, log);
  for (int level = 1; level <= settings.subdivision_levels; ++level) {
    const HalfEdgeMesh& mesh = *current.mesh;
    const LoopOptions options = level_options(current.welded, mesh, settings);
    Stopwatch watch;
    IndexedMesh finer;
    try {
      if (gl) {
        finer.positions = loop_step_gl(mesh, options, *gl, module_folder);
        finer.faces = loop_faces(mesh);
      } else {
        finer = loop_subdivide(mesh, options);
      }
    } catch (const std::exception& e) {
      log.warn(base.name + ": loop subdivision " + how + " threw at level " + std::to_string(level) + ": " +
               e.what() + " (shown at level " + std::to_string(level - 1) + ")");
      break;
    }
    const double ms = watch.elapsed_ms();
    carry_attributes(finer, current.welded, mesh);
    if (const std::string problem = level_problem(finer, mesh); !problem.empty()) {
      log.warn(base.name + ": loop subdivision " + how + " at level " + std::to_string(level) + " made " +
               problem + " (shown at level " + std::to_string(level - 1) + ")");
      break;
    }
    const std::size_t creases =
        static_cast<std::size_t>(std::count(options.creases.begin(), options.creases.end(), 1));
    log.stage("loop subdivision " + how + ": " + base.name + ": level " + std::to_string(level) + ": " +
              count_text(mesh.faces.size(), "faces") + " -> " + count_text(finer.faces.size(), "faces") +
              ", " + count_text(finer.positions.size(), "vertices") +
              (settings.crease_angle > 0 ? ", " + count_text(creases, "crease edges") : "") + " in " +
              number_text(ms) + " ms");
    LabObject next;
    next.name = base.name;
    next.soup_triangles = base.soup_triangles;
    next.welded = std::move(finer);
    build_and_traverse(next, settings, level == settings.subdivision_levels, log);
    current = std::move(next);
    if (!current.mesh) break;  // drawn flat, as build_and_traverse said
  }
  return current;
}

Lab prepare(const Scene& scene, const LabSettings& settings) {
  Lab lab;
  const std::shared_ptr<const std::vector<SceneObject>> objects = cached_scene_objects(scene);
  for (const SceneObject& object : *objects) lab.objects.push_back(prepare_object(object, settings, lab.log));
  lab.draw = draw_list(lab.objects, settings, lab.log);
  if (!settings.wireframe) lab.log.skip("wireframe: left out (wireframe=false)");
  return lab;
}

}  // namespace

LabDraw draw_list(const std::vector<LabObject>& objects, const LabSettings& settings, StageLog& log) {
  LabDraw draw;
  for (const LabObject& o : objects) add_to_draw(o, settings.ring_vertex, draw);
  for (const LabObject& o : objects) add_arrows(o, settings, draw, log);
  return draw;
}

std::shared_ptr<const Lab> prepare_lab(const Scene& scene, const LabSettings& settings, StageLog& log) {
  static RecentCache<Lab> cache(4);
  const auto make = [&] { return prepare(scene, settings); };
  std::shared_ptr<const Lab> lab =
      settings.reuse ? cache.get(prepare_key(scene, settings), make) : std::make_shared<const Lab>(make());
  replay(lab->log, log);
  return lab;
}

std::shared_ptr<const Lab> subdivide_lab(const std::shared_ptr<const Lab>& lab, const Scene& scene,
                                         const LabSettings& settings, GlSession* gl,
                                         const std::string& module_folder, StageLog& log) {
  if (settings.keep_faces >= 1) log.skip("simplify (11.6): left out (keep_faces 1)");
  if (settings.subdivision_levels == 0)
    log.skip("loop subdivision (11.5, 11.7): left out (subdivision_levels 0)");
  if (settings.subdivision_levels <= 0 && settings.keep_faces >= 1) return lab;
  static RecentCache<Lab> cache(4);
  std::string key = prepare_key(scene, settings) + "\nkeep " + number_text(settings.keep_faces, true) +
                    " levels " + std::to_string(settings.subdivision_levels) + " crease " +
                    number_text(settings.crease_angle, true) +
                    (settings.weights == LoopWeights::Warren ? " warren" : " loop");
  if (gl) {
    std::error_code error;
    const auto written =
        std::filesystem::last_write_time(student_file(module_folder, "loop_step.vert"), error);
    key += " gl " + std::to_string(error ? 0 : written.time_since_epoch().count());
  }
  const auto make = [&] {
    Lab out;
    for (const LabObject& o : lab->objects)
      out.objects.push_back(subdivide_object(o, settings, gl, module_folder, out.log));
    out.draw = draw_list(out.objects, settings, out.log);
    return out;
  };
  std::shared_ptr<const Lab> finer =
      settings.reuse ? cache.get(key, make) : std::make_shared<const Lab>(make());
  replay(finer->log, log);
  return finer;
}

glm::vec3 edge_color(EdgeKind kind) {
  switch (kind) {
    case EdgeKind::Interior:
      return {0.08f, 0.08f, 0.1f};
    case EdgeKind::Boundary:
      return {0.9f, 0.1f, 0.1f};
    case EdgeKind::Spoke:
      return {1.0f, 0.75f, 0.0f};
    case EdgeKind::Refused:
      return {1.0f, 0.0f, 1.0f};
    case EdgeKind::None:
      break;
  }
  return glm::vec3(0.0f);
}

glm::vec3 lab_shade(glm::vec3 color, glm::vec3 normal) {
  const glm::vec3 light = glm::normalize(glm::vec3(0.4f, 0.8f, 0.5f));
  const glm::vec3 n = glm::dot(normal, normal) > 0.0f ? glm::normalize(normal) : glm::vec3(0, 0, 1);
  return color * (0.25f + 0.75f * std::abs(glm::dot(n, light)));
}

float edge_coverage(float distance) {
  return std::clamp(1.25f - distance, 0.0f, 1.0f);
}

void draw_lab_cpu(const Lab& lab, const Camera& camera, const LabSettings& settings, Framebuffer& framebuffer,
                  StageLog& log) {
  const int width = framebuffer.width(), height = framebuffer.height();
  if (!framebuffer.depth) framebuffer.depth.emplace(width, height);
  framebuffer.depth->clear(1.0f);
  const PipelineViewport viewport = pipeline_viewport(width, height);
  const glm::mat4 to_clip = camera.view_projection(static_cast<float>(width) / static_cast<float>(height));
  const LabDraw& d = lab.draw;
  std::vector<software::Vertex> vertices(d.positions.size());
  std::vector<std::uint32_t> indices(d.positions.size());
  for (std::size_t v = 0; v < vertices.size(); ++v) {
    vertices[v].clip = to_pipeline_clip(to_clip * glm::vec4(d.positions[v], 1.0f), viewport);
    vertices[v].varyings = {glm::vec4(d.normals[v], 0.0f), glm::vec4(d.colors[v], 1.0f),
                            glm::vec4(d.barycentrics[v], 0.0f), glm::vec4(d.edge_kinds[v], 0.0f)};
    indices[v] = static_cast<std::uint32_t>(v);
  }
  software::DrawSettings draw_settings;
  draw_settings.interpolation = barycentrics::Interpolation::ScreenSpace;
  const bool wireframe = settings.wireframe;
  const software::FragmentShader shader = [wireframe](const software::Fragment& f) {
    glm::vec3 color = lab_shade(glm::vec3(f.varyings[1]), glm::vec3(f.varyings[0]));
    if (!wireframe) return Color(color, 1.0f);
    // The distance to each edge line: the barycentric coordinate over its window-space gradient.
    const software::Varyings right = f.raster->varyings_at(f.x + 1, f.y),
                             up = f.raster->varyings_at(f.x, f.y + 1);
    for (int e = 0; e < 3; ++e) {
      const int kind = static_cast<int>(std::lround(f.varyings[3][e]));
      if (kind == 0) continue;
      const glm::vec2 gradient(right[2][e] - f.varyings[2][e], up[2][e] - f.varyings[2][e]);
      const float length = glm::length(gradient);
      if (!(length > 0)) continue;
      color =
          glm::mix(color, edge_color(static_cast<EdgeKind>(kind)), edge_coverage(f.varyings[2][e] / length));
    }
    return Color(color, 1.0f);
  };
  software::DrawStats stats;
  software::draw(vertices, indices, viewport, draw_settings, shader, framebuffer, &stats);
  log.stage("cpu picture: " + stats.describe());
}

void draw_lab_gl(const Lab& lab, const Camera& camera, const LabSettings& settings, int width, int height,
                 GlSession& gl, const std::string& module_folder, StageLog& log) {
  ShaderProgram& program =
      gl.program(shader_file(module_folder, "mesh_draw.vert"), shader_file(module_folder, "mesh_draw.frag"));
  program.use();
  const glm::mat4 clip = camera.view_projection(static_cast<float>(width) / static_cast<float>(height));
  glUniformMatrix4fv(program.uniform("u_clip_from_world"), 1, GL_FALSE, &clip[0][0]);
  glUniform1i(program.uniform("u_wireframe"), settings.wireframe ? 1 : 0);
  const LabDraw& d = lab.draw;
  std::vector<float> floats;
  floats.reserve(d.positions.size() * 15);
  std::vector<std::uint32_t> indices(d.positions.size());
  for (std::size_t i = 0; i < d.positions.size(); ++i) {
    for (const glm::vec3& v : {d.positions[i], d.normals[i], d.colors[i], d.barycentrics[i], d.edge_kinds[i]})
      floats.insert(floats.end(), {v.x, v.y, v.z});
    indices[i] = static_cast<std::uint32_t>(i);
  }
  const VertexBuffer buffer(floats, 15, {{0, 3, 0}, {1, 3, 3}, {2, 3, 6}, {3, 3, 9}, {4, 3, 12}}, indices);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  buffer.draw_triangles();
  glUseProgram(0);
  log.stage("gl picture: mesh_draw shaders, " + std::to_string(d.positions.size() / 3) + " triangles" +
            (settings.wireframe ? ", wireframe from the barycentric coordinates' derivatives" : ""));
}

}  // namespace gfxlab::meshes
