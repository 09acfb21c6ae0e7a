// Module 03's framework side of the pipeline (see barycentrics_pipeline.h).
#include "modules/03_barycentrics/pipeline.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "geometry/polygon_clip.h"
#include "geometry/vertex_stage.h"
#include "scene/objects.h"

namespace gfxlab::barycentrics {

namespace {

/// How many dropped triangles are named one by one before the rest are only counted.
constexpr std::size_t kNamedDrops = 5;

bool same_position(const ClipVertex& a, const ClipVertex& b) {
  return a.position.x == b.position.x && a.position.y == b.position.y && a.position.z == b.position.z &&
         a.position.w == b.position.w;
}

/// The planes GL (Mesa's draw module, as llvmpipe runs it) clips a triangle against, in the order it
/// clips them (the order of its clip-mask bits): the pipeline viewport's sides x <= w, x >= -w,
/// y <= w, y >= -w, then near and far.
constexpr std::array<glm::vec4, 6> kPlanes = {glm::vec4(-1, 0, 0, 1),
                                              glm::vec4(1, 0, 0, 1),
                                              glm::vec4(0, -1, 0, 1),
                                              glm::vec4(0, 1, 0, 1),
                                              kNearPlane,
                                              kFarPlane};

/// The planes `v` is outside of, one bit each (Mesa's clip mask).
unsigned outside_mask(const ClipVertex& v) {
  unsigned mask = 0;
  for (std::size_t i = 0; i < kPlanes.size(); ++i)
    if (plane_distance(v, kPlanes[i]) < 0) mask |= 1u << i;
  return mask;
}

/// to_pipeline_clip in double precision.
glm::dvec4 exact_pipeline_clip(glm::dvec4 clip, const PipelineViewport& vp, int width, int height) {
  const double half_w = vp.width / 2.0, half_h = vp.height / 2.0;
  const double sx = static_cast<double>(width) / vp.width, sy = static_cast<double>(height) / vp.height;
  const double ox = sx - (vp.x + half_w) / half_w, oy = sy - (vp.y + half_h) / half_h;
  return {clip.x * sx + clip.w * ox, clip.y * sy + clip.w * oy, clip.z, clip.w};
}

/// Keeps the triangles whose corners are all finite; names the others in `log`.
void keep_finite(ClipScene& out, const std::vector<ClipVertex>& vertices,
                 const std::vector<glm::dvec4>& exact, const std::vector<std::string>& names,
                 const std::string& file, StageLog& log) {
  const std::size_t count = vertices.size() / 3;
  out.vertices.reserve(vertices.size());
  out.exact.reserve(vertices.size());
  out.source.reserve(count);
  for (std::size_t t = 0; t < count; ++t) {
    const bool finite =
        is_finite(vertices[3 * t]) && is_finite(vertices[3 * t + 1]) && is_finite(vertices[3 * t + 2]);
    if (!finite) {
      if (out.dropped < kNamedDrops)
        log.warn(file + ": " + names[t] + " skipped: a corner is not a finite number after the vertex stage");
      ++out.dropped;
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      out.vertices.push_back(vertices[3 * t + k]);
      out.exact.push_back(exact[3 * t + k]);
    }
    out.source.push_back(t);
  }
  if (out.dropped > kNamedDrops)
    log.warn(file + ": " + std::to_string(out.dropped) + " triangles skipped in all (non-finite corners)");
}

}  // namespace

Interpolation interpolation_from_name(const std::string& name) {
  if (const std::optional<Interpolation> mode = parse_name(kInterpolationNames, name)) return *mode;
  throw UsageError("interpolation: \"" + name + "\" is not one of " + name_list(kInterpolationNames, ", "));
}

ClipScene clip_scene(const Scene& scene, int width, int height, StageLog& log, int max_viewport) {
  ClipScene out;
  out.viewport = pipeline_viewport(width, height, DepthRange::MinusOneToOne, max_viewport);
  const PipelineViewport& vp = out.viewport;
  std::vector<ClipVertex> vertices;
  std::vector<glm::dvec4> exact;
  std::vector<std::string> names;
  if (!scene.objects->empty()) {
    const auto objects = cached_scene_objects(scene);
    const Camera camera = scene_camera(scene);
    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    const ClipMesh mesh = vertex_stage(*objects, camera.view_projection(aspect), vp);
    const glm::dmat4 view_projection = camera.exact_view_projection(static_cast<double>(aspect));
    vertices.reserve(mesh.indices.size());
    exact.reserve(mesh.indices.size());
    for (std::uint32_t index : mesh.indices) vertices.push_back(mesh.vertices[index]);
    for (const SceneObject& object : *objects) {
      const glm::dmat4 mvp = view_projection * glm::dmat4(object.model);
      for (std::size_t t = 0; t < object.mesh.triangle_count(); ++t) {
        names.push_back(object.name + " triangle " + std::to_string(t));
        for (int k = 0; k < 3; ++k) {
          const glm::dvec3 p(object.mesh.positions[object.mesh.indices[3 * t + k]]);
          exact.push_back(exact_pipeline_clip(mvp * glm::dvec4(p, 1.0), vp, width, height));
        }
      }
    }
  } else {
    const ClipMesh mesh = window_triangles(scene.triangles, vp);
    for (std::uint32_t index : mesh.indices) vertices.push_back(mesh.vertices[index]);
    for (std::size_t t = 0; t < scene.triangles.size(); ++t) {
      names.push_back("triangles: triangle " + std::to_string(t));
      for (const Vertex2D& corner : scene.triangles[t].corners)
        exact.emplace_back((corner.position.x - static_cast<double>(vp.translate.x)) / vp.scale.x,
                           (corner.position.y - static_cast<double>(vp.translate.y)) / vp.scale.y, 0.0, 1.0);
    }
  }
  keep_finite(out, vertices, exact, names, scene.file, log);
  return out;
}

ClipScene clip_scene(const std::vector<ClipVertex>& vertices, const PipelineViewport& viewport,
                     const std::string& name, StageLog& log) {
  ClipScene out;
  out.viewport = viewport;
  std::vector<glm::dvec4> exact;
  std::vector<std::string> names;
  for (const ClipVertex& v : vertices) exact.emplace_back(v.position);
  for (std::size_t t = 0; t < vertices.size() / 3; ++t) names.push_back("triangle " + std::to_string(t));
  keep_finite(out, vertices, exact, names, name, log);
  return out;
}

void noperspective_corners(const ClipPolygon& before, glm::vec4 plane, ClipPolygon& after) {
  const std::size_t n = before.size();
  for (ClipVertex& corner : after) {
    if (std::any_of(before.begin(), before.end(),
                    [&](const ClipVertex& v) { return same_position(v, corner); }))
      continue;
    // The crossing edge this corner lies on: the one whose clip-space crossing point is nearest.
    double best = std::numeric_limits<double>::infinity();
    std::size_t edge = n;
    for (std::size_t i = 0; i < n; ++i) {
      const ClipVertex &a = before[i], &b = before[(i + 1) % n];
      const float da = plane_distance(a, plane), db = plane_distance(b, plane);
      if ((da >= 0) == (db >= 0)) continue;
      const double t = static_cast<double>(da) / (static_cast<double>(da) - db);
      const glm::dvec4 p = glm::dvec4(a.position) + t * (glm::dvec4(b.position) - glm::dvec4(a.position));
      const glm::dvec4 d = p - glm::dvec4(corner.position);
      const double error = std::fabs(d.x) + std::fabs(d.y) + std::fabs(d.z) + std::fabs(d.w);
      if (error < best) best = error, edge = i;
    }
    if (edge == n) continue;
    const ClipVertex& a = before[edge];
    const ClipVertex& b = before[(edge + 1) % n];
    const float da = plane_distance(a, plane), db = plane_distance(b, plane);
    // Mesa's interp(): `out` is the corner t is measured from, `in` the other.
    const bool from_a = cut_from_first_corner(da, db, CrossingRule::FromNearerCorner);
    const ClipVertex& out = from_a ? a : b;
    const ClipVertex& in = from_a ? b : a;
    float t = from_a ? da / (da - db) : db / (db - da);
    for (int k = 0; k < 2; ++k) {
      if (in.position[k] != out.position[k]) {
        const float in_coord = in.position[k] / in.position.w, out_coord = out.position[k] / out.position.w;
        const float dst_coord = corner.position[k] / corner.position.w;
        t = (dst_coord - out_coord) / (in_coord - out_coord);  // may be NaN, as in GL (see window_triangles)
        break;
      }
    }
    corner.color = out.color + t * (in.color - out.color);
    corner.uv = out.uv + t * (in.uv - out.uv);
  }
}

void window_triangles(const std::array<ClipVertex, 3>& triangle, std::size_t source,
                      const PipelineViewport& viewport, Interpolation mode, ClipFunction clip,
                      std::vector<WindowTriangle>& out) {
  const unsigned m0 = outside_mask(triangle[0]), m1 = outside_mask(triangle[1]),
                 m2 = outside_mask(triangle[2]);
  if ((m0 & m1 & m2) != 0) return;  // wholly outside one plane (behind the camera, say)
  WindowTriangle window;
  window.source = source;
  const unsigned planes = m0 | m1 | m2;
  if (planes == 0) {  // the common case: nothing to clip
    for (int k = 0; k < 3; ++k) window.corners[k] = to_window(triangle[k], viewport);
    out.push_back(window);
    return;
  }
  // As GL: only against the planes some corner is outside of, in GL's order.
  ClipPolygon polygon(triangle.begin(), triangle.end());
  for (std::size_t i = 0; i < kPlanes.size() && polygon.size() >= 3; ++i) {
    if ((planes & (1u << i)) == 0) continue;
    ClipPolygon clipped = clip(polygon, kPlanes[i]);
    if (mode == Interpolation::ScreenSpace) noperspective_corners(polygon, kPlanes[i], clipped);
    polygon = std::move(clipped);
  }
  for (std::size_t k = 1; k + 1 < polygon.size(); ++k) {  // a fan around the first corner
    window.corners = {to_window(polygon[0], viewport), to_window(polygon[k], viewport),
                      to_window(polygon[k + 1], viewport)};
    // The noperspective rule can give a corner NaN attributes (a window fraction 0 / 0 for an edge
    // through w = 0); GL then writes 0 in every channel of every fragment of that triangle. Do the
    // same with finite numbers, so no pixel is NaN.
    const bool nan = std::any_of(window.corners.begin(), window.corners.end(), [](const WindowVertex& v) {
      return !std::isfinite(v.color.r + v.color.g + v.color.b + v.color.a + v.uv.x + v.uv.y);
    });
    if (nan)
      for (WindowVertex& v : window.corners) v.color = Color(0), v.uv = glm::vec2(0);
    out.push_back(window);
  }
}

std::vector<WindowTriangle> window_triangles(const ClipScene& scene, Interpolation mode, ClipFunction clip) {
  std::vector<WindowTriangle> out;
  out.reserve(scene.triangle_count());
  for (std::size_t t = 0; t < scene.triangle_count(); ++t) {
    const std::array<ClipVertex, 3> triangle = {scene.vertices[3 * t], scene.vertices[3 * t + 1],
                                                scene.vertices[3 * t + 2]};
    window_triangles(triangle, scene.source[t], scene.viewport, mode, clip, out);
  }
  return out;
}

}  // namespace gfxlab::barycentrics
