// 12.2 — Flattening: the flatness test, adaptive subdivision and uniform sampling. Your code goes
// here; see framework/contracts/bezier.h for the contract.
#include <algorithm>

#include <glm/geometric.hpp>

#include "contracts/bezier.h"

namespace gfxlab::bezier {

namespace {

/// The distance from `p` to the segment a b (to a when the segment is a point).
double distance_to_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double length2 = glm::dot(ab, ab);
  if (!(length2 > 0.0)) return glm::length(p - a);
  const double s = std::clamp(glm::dot(p - a, ab) / length2, 0.0, 1.0);
  return glm::length(p - (a + s * ab));
}

void flatten_piece(const ControlPolygon& piece, double tolerance, int depth, std::vector<Vec3>& out) {
  if (depth >= kMaxFlattenDepth || flatness(piece) <= tolerance) {
    out.push_back(piece.front());
    return;
  }
  const Split halves = subdivide(piece, 0.5);
  flatten_piece(halves.left, tolerance, depth + 1, out);
  flatten_piece(halves.right, tolerance, depth + 1, out);
}

}  // namespace

double flatness(const ControlPolygon& control) {
  double worst = 0.0;
  for (std::size_t i = 1; i + 1 < control.size(); ++i)
    worst = std::max(worst, distance_to_segment(control[i], control.front(), control.back()));
  return worst;
}

std::vector<Vec3> flatten_adaptive(const ControlPolygon& control, double tolerance) {
  if (control.size() < 2) return control;
  std::vector<Vec3> points;
  flatten_piece(control, tolerance, 0, points);
  points.push_back(control.back());
  return points;
}

std::vector<Vec3> flatten_uniform(const ControlPolygon& control, int segments) {
  segments = std::max(segments, 1);
  std::vector<Vec3> points;
  points.reserve(static_cast<std::size_t>(segments) + 1);
  for (int k = 0; k <= segments; ++k)
    points.push_back(de_casteljau(control, static_cast<double>(k) / static_cast<double>(segments)));
  return points;
}

}  // namespace gfxlab::bezier
