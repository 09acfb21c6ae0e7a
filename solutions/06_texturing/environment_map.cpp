// 06.6 — Environment mapping: the reflection vector and the cube map lookup (reference solution).
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "contracts/texturing.h"

namespace gfxlab::texturing {

glm::vec3 reflect_direction(glm::vec3 incident, glm::vec3 normal) {
  const float length = glm::length(normal);
  if (!(length > 0) || !std::isfinite(length)) return incident;
  const glm::vec3 n = normal / length;
  return incident - 2.0f * glm::dot(n, incident) * n;
}

CubeCoordinate cube_coordinate(glm::vec3 r) {
  CubeCoordinate c;
  const float ax = std::abs(r.x), ay = std::abs(r.y), az = std::abs(r.z);
  if (!std::isfinite(ax) || !std::isfinite(ay) || !std::isfinite(az)) return c;
  float sc = 0, tc = 0, ma = 0;
  if (ax >= ay && ax >= az) {
    c.face = r.x >= 0 ? 0 : 1;
    sc = r.x >= 0 ? -r.z : r.z, tc = -r.y, ma = ax;
  } else if (ay >= az) {
    c.face = r.y >= 0 ? 2 : 3;
    sc = r.x, tc = r.y >= 0 ? r.z : -r.z, ma = ay;
  } else {
    c.face = r.z >= 0 ? 4 : 5;
    sc = r.z >= 0 ? r.x : -r.x, tc = -r.y, ma = az;
  }
  if (!(ma > 0)) return CubeCoordinate{};
  c.s = 0.5f * (sc / ma + 1.0f);
  c.t = 0.5f * (tc / ma + 1.0f);
  return c;
}

Color sample_cube(const std::array<Image, 6>& faces, glm::vec3 direction) {
  const CubeCoordinate c = cube_coordinate(direction);
  const Image& face = faces[static_cast<std::size_t>(c.face)];
  if (face.empty()) return Color(0, 0, 0, 1);
  return sample_bilinear(face, {c.s, c.t}, WrapMode::ClampToEdge);
}

}  // namespace gfxlab::texturing
