#include "modules/02_triangles/scene.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "geometry/fixed_point.h"

namespace gfxlab::triangles {

namespace {

bool finite(const Triangle2D& triangle) {
  for (const Vertex2D& v : triangle.corners) {
    if (!std::isfinite(v.position.x) || !std::isfinite(v.position.y)) return false;
    for (int k = 0; k < 4; ++k)
      if (!std::isfinite(v.color[k])) return false;
  }
  return true;
}

bool inside_band(const Triangle2D& triangle, const Rect& band) {
  for (const Vertex2D& v : triangle.corners) {
    const glm::dvec2 p = v.position;
    if (p.x < band.min.x || p.x > band.max.x || p.y < band.min.y || p.y > band.max.y) return false;
  }
  return true;
}

/// One boundary of the band: the points with sign * p[axis] <= sign * value are inside.
struct Boundary {
  int axis;
  double value;
  double sign;
  bool inside(glm::dvec2 p) const { return sign * p[axis] <= sign * value; }
};

/// Where the segment a-b crosses the boundary, computed from the endpoints in a fixed order so
/// that a-b and b-a give the same point to the last bit.
glm::dvec2 crossing(glm::dvec2 a, glm::dvec2 b, const Boundary& boundary) {
  if (b.x < a.x || (b.x == a.x && b.y < a.y)) std::swap(a, b);
  const int axis = boundary.axis, other = 1 - axis;
  const double t = (boundary.value - a[axis]) / (b[axis] - a[axis]);
  glm::dvec2 p;
  p[axis] = boundary.value;
  p[other] = a[other] + t * (b[other] - a[other]);
  return p;
}

/// Sutherland–Hodgman: the polygon cut by one boundary.
std::vector<glm::dvec2> clip_polygon(const std::vector<glm::dvec2>& polygon, const Boundary& boundary) {
  std::vector<glm::dvec2> out;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const glm::dvec2 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
    const bool a_in = boundary.inside(a), b_in = boundary.inside(b);
    if (a_in) out.push_back(a);
    if (a_in != b_in) out.push_back(crossing(a, b, boundary));
  }
  return out;
}

float snapped(double v) {
  return static_cast<float>(std::nearbyint(v * static_cast<double>(kFixedOne)) /
                            static_cast<double>(kFixedOne));
}

}  // namespace

std::vector<Triangle2D> clip_to_band(const Triangle2D& triangle, const Rect& band) {
  std::vector<glm::dvec2> polygon;
  for (const Vertex2D& v : triangle.corners) polygon.push_back(glm::dvec2(v.position));
  const Boundary boundaries[4] = {
      {0, band.min.x, -1}, {0, band.max.x, 1}, {1, band.min.y, -1}, {1, band.max.y, 1}};
  for (const Boundary& boundary : boundaries) {
    polygon = clip_polygon(polygon, boundary);
    if (polygon.size() < 3) return {};
  }
  const Color color = triangle.corners[2].color;
  auto vertex = [&](glm::dvec2 p) { return Vertex2D{glm::vec2(snapped(p.x), snapped(p.y)), color}; };
  std::vector<Triangle2D> out;
  for (std::size_t i = 1; i + 1 < polygon.size(); ++i)
    out.push_back(Triangle2D{{vertex(polygon[0]), vertex(polygon[i]), vertex(polygon[i + 1])}});
  return out;
}

PreparedTriangles prepare_triangles(const std::vector<Triangle2D>& triangles, const std::string& scene_file,
                                    int width, int height, StageLog& log) {
  PreparedTriangles out;
  out.viewport = pipeline_viewport(width, height);
  const Rect band = guard_band(width, height);
  std::vector<Triangle2D> kept;
  kept.reserve(triangles.size());
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    const Triangle2D& triangle = triangles[i];
    if (!finite(triangle)) {
      log.warn(scene_file + ": triangles[" + std::to_string(i) +
               "] skipped: a corner's position or colour is not a finite number");
      ++out.dropped;
      continue;
    }
    if (inside_band(triangle, band)) {
      kept.push_back(triangle);
      out.source.push_back(i);
      continue;
    }
    ++out.clipped;
    for (const Triangle2D& piece : clip_to_band(triangle, band)) {
      kept.push_back(piece);
      out.source.push_back(i);
    }
  }
  if (out.clipped > 0)
    log.stage("triangles clipped to the guard band: " + std::to_string(out.clipped) + " reached beyond it");
  out.mesh = window_triangles(kept, out.viewport);
  return out;
}

FixedTriangle fixed_triangle(const ClipMesh& mesh, std::size_t t, const PipelineViewport& viewport) {
  FixedTriangle triangle;
  for (std::size_t k = 0; k < 3; ++k) {
    const WindowVertex w = to_window(mesh.vertices[mesh.indices[3 * t + k]], viewport);
    triangle.corners[k] = to_fixed(glm::vec2(w.position.x, w.position.y));
  }
  return triangle;
}

}  // namespace gfxlab::triangles
