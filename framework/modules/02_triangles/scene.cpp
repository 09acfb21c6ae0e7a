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

/// The double-precision edge function of a -> b at p (positive to the left).
double edge(glm::dvec2 a, glm::dvec2 b, glm::dvec2 p) {
  return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

/// Left or bottom edge of a counter-clockwise triangle (y up): the edge owns the samples on it.
bool owns(glm::dvec2 a, glm::dvec2 b) {
  return b.y < a.y || (b.y == a.y && b.x > a.x);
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

Image coverage_ground_truth(const PreparedTriangles& prepared, int width, int height,
                            const Color& background) {
  constexpr int kGrid = 16;  // 16 x 16 samples per pixel
  const std::size_t count = prepared.mesh.triangle_count();
  struct Exact {
    glm::dvec2 c[3];
    Color color;
    int y0, y1;
  };
  std::vector<Exact> exact;
  exact.reserve(count);
  for (std::size_t t = 0; t < count; ++t) {
    const FixedTriangle f = fixed_triangle(prepared.mesh, t, prepared.viewport);
    Exact e;
    for (int k = 0; k < 3; ++k) e.c[k] = to_window(f.corners[k]);
    if (edge(e.c[0], e.c[1], e.c[2]) < 0) std::swap(e.c[1], e.c[2]);
    e.color = prepared.mesh.vertices[prepared.mesh.indices[3 * t + 2]].color;
    const double lo = std::min({e.c[0].y, e.c[1].y, e.c[2].y}), hi = std::max({e.c[0].y, e.c[1].y, e.c[2].y});
    e.y0 = static_cast<int>(std::clamp(std::floor(lo), 0.0, static_cast<double>(height)));
    e.y1 = static_cast<int>(std::clamp(std::floor(hi), -1.0, static_cast<double>(height - 1)));
    if (edge(e.c[0], e.c[1], e.c[2]) > 0) exact.push_back(e);
  }
  Image out(width, height);
  // One row of pixels at a time: the colour of every sample of the row, the last covering triangle's.
  std::vector<Color> row(static_cast<std::size_t>(width) * kGrid * kGrid);
  for (int y = 0; y < height; ++y) {
    std::fill(row.begin(), row.end(), background);
    for (const Exact& e : exact) {
      if (y < e.y0 || y > e.y1) continue;
      const double lo = std::min({e.c[0].x, e.c[1].x, e.c[2].x}),
                   hi = std::max({e.c[0].x, e.c[1].x, e.c[2].x});
      const int x0 = static_cast<int>(std::clamp(std::floor(lo), 0.0, static_cast<double>(width)));
      const int x1 = static_cast<int>(std::clamp(std::floor(hi), -1.0, static_cast<double>(width - 1)));
      for (int x = x0; x <= x1; ++x)
        for (int j = 0; j < kGrid; ++j)
          for (int i = 0; i < kGrid; ++i) {
            const glm::dvec2 p(x + (i + 0.5) / kGrid, y + (j + 0.5) / kGrid);
            bool in = true;
            for (int k = 0; k < 3 && in; ++k) {
              const glm::dvec2 a = e.c[(k + 1) % 3], b = e.c[(k + 2) % 3];
              const double v = edge(a, b, p);
              in = v > 0 || (v == 0 && owns(a, b));
            }
            if (in) row[(static_cast<std::size_t>(x) * kGrid + j) * kGrid + i] = e.color;
          }
    }
    for (int x = 0; x < width; ++x) {
      Color sum(0);
      for (int s = 0; s < kGrid * kGrid; ++s) sum += row[static_cast<std::size_t>(x) * kGrid * kGrid + s];
      out.at(x, y) = sum / static_cast<float>(kGrid * kGrid);
    }
  }
  return out;
}

}  // namespace gfxlab::triangles
