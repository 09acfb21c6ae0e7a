// 10.5 — Cloth: the grid's springs and the vertex normals for shading. Your code goes here; see
// framework/contracts/particles.h for the contract.
#include <cmath>

#include <glm/geometric.hpp>

#include "contracts/particles.h"

namespace gfxlab::particles {

namespace {
// Put helper functions here, inside this anonymous namespace.
}  // namespace

std::vector<Spring> cloth_springs(int columns, int rows, const std::vector<Vec3>& rest,
                                  const ClothSettings& settings) {
  // TODO(10.5): structural springs to the right and upper neighbours, shear springs along both
  // diagonals of each cell, bend springs two apart; rest lengths from `rest`.
  (void)columns, (void)rows, (void)rest, (void)settings;
  return {};
}

std::vector<glm::vec3> vertex_normals(const std::vector<Vec3>& x, const std::vector<int>& triangles) {
  // TODO(10.5): sum each triangle's (b - a) x (c - a) into its three vertices, then normalise;
  // (0, 0, 1) where the sum is zero.
  (void)triangles;
  return std::vector<glm::vec3>(x.size(), glm::vec3(0.0f, 0.0f, 1.0f));
}

}  // namespace gfxlab::particles
