// 10.5 — Cloth: the grid's springs and the vertex normals for shading (the reference solution).
#include <cmath>

#include <glm/geometric.hpp>

#include "contracts/particles.h"

namespace gfxlab::particles {

std::vector<Spring> cloth_springs(int columns, int rows, const std::vector<Vec3>& rest,
                                  const ClothSettings& settings) {
  std::vector<Spring> springs;
  const auto index = [columns](int column, int row) { return row * columns + column; };
  const auto add = [&](int a, int b, double stiffness) {
    const double length = glm::length(rest[static_cast<std::size_t>(b)] - rest[static_cast<std::size_t>(a)]);
    springs.push_back({a, b, length, stiffness, settings.damping});
  };
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c) {
      if (c + 1 < columns) add(index(c, r), index(c + 1, r), settings.structural);
      if (r + 1 < rows) add(index(c, r), index(c, r + 1), settings.structural);
      if (c + 1 < columns && r + 1 < rows) {
        add(index(c, r), index(c + 1, r + 1), settings.shear);
        add(index(c + 1, r), index(c, r + 1), settings.shear);
      }
      if (c + 2 < columns) add(index(c, r), index(c + 2, r), settings.bend);
      if (r + 2 < rows) add(index(c, r), index(c, r + 2), settings.bend);
    }
  return springs;
}

std::vector<glm::vec3> vertex_normals(const std::vector<Vec3>& x, const std::vector<int>& triangles) {
  std::vector<Vec3> sum(x.size(), Vec3(0.0));
  for (std::size_t t = 0; t + 2 < triangles.size(); t += 3) {
    const auto a = static_cast<std::size_t>(triangles[t]), b = static_cast<std::size_t>(triangles[t + 1]),
               c = static_cast<std::size_t>(triangles[t + 2]);
    const Vec3 face = glm::cross(x[b] - x[a], x[c] - x[a]);  // twice the area, along the normal
    sum[a] += face;
    sum[b] += face;
    sum[c] += face;
  }
  std::vector<glm::vec3> normals(x.size(), glm::vec3(0.0f, 0.0f, 1.0f));
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double l = glm::length(sum[i]);
    if (l > 0.0 && std::isfinite(l)) normals[i] = glm::vec3(sum[i] / l);
  }
  return normals;
}

}  // namespace gfxlab::particles
