#include "scene/mesh.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "core/errors.h"

namespace gfxlab {
namespace {

bool is_finite(glm::vec3 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
bool is_finite(glm::vec2 v) {
  return std::isfinite(v.x) && std::isfinite(v.y);
}

std::string describe(glm::vec3 v) {
  std::ostringstream out;
  out << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return out.str();
}

std::string describe(glm::vec2 v) {
  std::ostringstream out;
  out << "(" << v.x << ", " << v.y << ")";
  return out.str();
}

// Throws for the first non-finite entry of a per-vertex attribute.
template <typename Vec>
void check_finite(const std::vector<Vec>& values, const char* what, const std::string& name) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!is_finite(values[i])) {
      throw InputError(name + ": vertex " + std::to_string(i) + " has a non-finite " + what + " " +
                       describe(values[i]));
    }
  }
}

// The cofactor matrix of m: det(m) times its inverse transpose, but defined for singular m too.
// Its columns are the cross products of pairs of m's columns.
glm::mat3 cofactor(const glm::mat3& m) {
  return glm::mat3(glm::cross(m[1], m[2]), glm::cross(m[2], m[0]), glm::cross(m[0], m[1]));
}

// n / |n|, or zero when n is zero or not finite (never NaN).
glm::vec3 normalize_or_zero(glm::vec3 n) {
  const float length = glm::length(n);
  if (!(length > 0.0f) || !std::isfinite(length)) return glm::vec3(0.0f);
  return n / length;
}

}  // namespace

bool Mesh::has_normals() const {
  return !positions.empty() && normals.size() == positions.size();
}

bool Mesh::has_uvs() const {
  return !positions.empty() && uvs.size() == positions.size();
}

std::size_t Mesh::triangle_count() const {
  return indices.size() / 3;
}

bool Aabb::empty() const {
  return min.x > max.x || min.y > max.y || min.z > max.z;
}

glm::vec3 Aabb::center() const {
  return 0.5f * (min + max);
}

glm::vec3 Aabb::size() const {
  return max - min;
}

void validate_mesh(const Mesh& mesh, const std::string& name) {
  const std::size_t vertex_count = mesh.positions.size();
  if (mesh.indices.size() % 3 != 0) {
    throw InputError(name + ": the index count " + std::to_string(mesh.indices.size()) +
                     " is not a multiple of 3 (triangles need three indices each)");
  }
  if (!mesh.normals.empty() && mesh.normals.size() != vertex_count) {
    throw InputError(name + ": " + std::to_string(mesh.normals.size()) + " normals for " +
                     std::to_string(vertex_count) + " positions (need one per vertex, or none)");
  }
  if (!mesh.uvs.empty() && mesh.uvs.size() != vertex_count) {
    throw InputError(name + ": " + std::to_string(mesh.uvs.size()) + " uvs for " +
                     std::to_string(vertex_count) + " positions (need one per vertex, or none)");
  }
  check_finite(mesh.positions, "position", name);
  check_finite(mesh.normals, "normal", name);
  check_finite(mesh.uvs, "uv", name);
  for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
    if (mesh.indices[i] >= vertex_count) {
      throw InputError(name + ": index " + std::to_string(i) + " (triangle " + std::to_string(i / 3) +
                       ") is " + std::to_string(mesh.indices[i]) + ", but the mesh has only " +
                       std::to_string(vertex_count) + " vertices");
    }
  }
}

Aabb bounds(const Mesh& mesh) {
  constexpr float kBig = std::numeric_limits<float>::max();
  Aabb box{glm::vec3(kBig), glm::vec3(-kBig)};
  for (const glm::vec3& p : mesh.positions) {
    box.min = glm::min(box.min, p);
    box.max = glm::max(box.max, p);
  }
  return box;
}

Mesh transformed(const Mesh& mesh, const glm::mat4& model) {
  Mesh out = mesh;
  for (glm::vec3& p : out.positions) p = glm::vec3(model * glm::vec4(p, 1.0f));

  // The inverse transpose up to the factor 1/det, which renormalising removes, except for its sign:
  // a mirror (det < 0) would otherwise turn outward normals inward.
  const glm::mat3 linear(model);
  const float det = glm::determinant(linear);
  const glm::mat3 normal_matrix = det < 0.0f ? -cofactor(linear) : cofactor(linear);
  for (glm::vec3& n : out.normals) n = normalize_or_zero(normal_matrix * n);

  if (det < 0.0f) {
    for (std::size_t t = 0; t + 2 < out.indices.size(); t += 3)
      std::swap(out.indices[t + 1], out.indices[t + 2]);
  }
  return out;
}

}  // namespace gfxlab
