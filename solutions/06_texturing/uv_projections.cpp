// 06.1 — Texture coordinates from an object-space position: planar, cylindrical and spherical
// projections, and the atlas case (reference solution).
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "contracts/texturing.h"

namespace gfxlab::texturing {

namespace {

constexpr double kTwoPi = 6.283185307179586;
constexpr double kPi = 3.141592653589793;

/// Longitude / 2 pi in [0, 1): 0 on +x, growing towards -z; 0 on the axis.
float longitude_u(glm::vec3 p) {
  if (p.x == 0 && p.z == 0) return 0.0f;
  double u = std::atan2(-static_cast<double>(p.z), static_cast<double>(p.x)) / kTwoPi;
  if (u < 0) u += 1.0;
  const auto f = static_cast<float>(u);
  return f >= 1.0f ? 0.0f : f;  // a tiny negative angle rounds up to 1: that is the seam, u = 0
}

}  // namespace

glm::vec2 planar_uv(glm::vec3 p) {
  return {p.x + 0.5f, p.y + 0.5f};
}

glm::vec2 cylindrical_uv(glm::vec3 p) {
  return {longitude_u(p), p.y + 0.5f};
}

glm::vec2 spherical_uv(glm::vec3 p) {
  const double length = std::sqrt(double{p.x} * p.x + double{p.y} * p.y + double{p.z} * p.z);
  if (!(length > 0)) return {0.0f, 0.5f};
  const double latitude = std::asin(std::clamp(p.y / length, -1.0, 1.0));
  return {longitude_u(p), static_cast<float>(latitude / kPi + 0.5)};
}

glm::vec2 atlas_uv(glm::vec2 face_uv, int cell, int columns, int rows) {
  columns = std::max(columns, 1);
  rows = std::max(rows, 1);
  const int cells = columns * rows;
  cell = ((cell % cells) + cells) % cells;
  const float u = std::clamp(face_uv.x, 0.0f, 1.0f), v = std::clamp(face_uv.y, 0.0f, 1.0f);
  return {(static_cast<float>(cell % columns) + u) / static_cast<float>(columns),
          (static_cast<float>(cell / columns) + v) / static_cast<float>(rows)};
}

}  // namespace gfxlab::texturing
