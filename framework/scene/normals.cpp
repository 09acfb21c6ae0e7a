#include "scene/normals.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <unordered_map>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <glm/vec3.hpp>

namespace gfxlab {

namespace {

/// One face's unit normal and its angle at each corner; `proper` is false for a face of zero area
/// or with a non-finite corner (no normal, weight 0).
struct Face {
  glm::dvec3 normal{0};
  std::array<double, 3> angle{};
  bool proper = false;
};

Face face_of(const Mesh& mesh, std::size_t f) {
  std::array<glm::dvec3, 3> p;
  for (int k = 0; k < 3; ++k) p[k] = glm::dvec3(mesh.positions[mesh.indices[3 * f + k]]);
  Face face;
  const glm::dvec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
  const double length = glm::length(n);
  if (!(length > 0) || !std::isfinite(length)) return face;
  face.normal = n / length;
  face.proper = true;
  for (int k = 0; k < 3; ++k) {
    const glm::dvec3 a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
    face.angle[k] = std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));  // stable for thin angles
  }
  return face;
}

/// A position as a hash key (-0 and +0 the same).
struct PositionKey {
  std::array<std::uint32_t, 3> bits;
  bool operator==(const PositionKey&) const = default;
};
struct PositionHash {
  std::size_t operator()(const PositionKey& k) const {
    std::uint64_t h = 1469598103934665603ull;
    for (std::uint32_t b : k.bits) h = (h ^ b) * 1099511628211ull;
    return static_cast<std::size_t>(h);
  }
};
PositionKey key_of(glm::vec3 p) {
  PositionKey key{};
  for (int k = 0; k < 3; ++k) {
    const float c = p[k] == 0.0f ? 0.0f : p[k];
    std::memcpy(&key.bits[k], &c, sizeof c);
  }
  return key;
}

/// The corners (3 face + corner) at each group of equal positions, as compressed rows.
struct Corners {
  std::vector<std::uint32_t> group;  ///< per vertex
  std::vector<std::size_t> start;    ///< per group, into `corner`; one more at the end
  std::vector<std::size_t> corner;
};

Corners corners_by_position(const Mesh& mesh) {
  Corners out;
  out.group.resize(mesh.positions.size());
  std::unordered_map<PositionKey, std::uint32_t, PositionHash> ids;
  ids.reserve(mesh.positions.size());
  for (std::size_t v = 0; v < mesh.positions.size(); ++v)
    out.group[v] =
        ids.emplace(key_of(mesh.positions[v]), static_cast<std::uint32_t>(ids.size())).first->second;
  out.start.assign(ids.size() + 1, 0);
  for (std::uint32_t v : mesh.indices) ++out.start[out.group[v] + 1];
  for (std::size_t g = 0; g < ids.size(); ++g) out.start[g + 1] += out.start[g];
  std::vector<std::size_t> fill(out.start.begin(), out.start.end() - 1);
  out.corner.resize(mesh.indices.size());
  for (std::size_t c = 0; c < mesh.indices.size(); ++c) out.corner[fill[out.group[mesh.indices[c]]]++] = c;
  return out;
}

/// The angle-weighted normal of the faces at `group`'s corners that `joins` accepts; when they
/// cancel, the largest-angle accepted face's normal; none accepted: nullopt-like zero.
template <class Joins>
glm::dvec3 weighted_normal(const Corners& corners, std::uint32_t group, const std::vector<Face>& faces,
                           Joins joins) {
  glm::dvec3 sum(0), widest(0);
  double widest_angle = -1;
  for (std::size_t i = corners.start[group]; i < corners.start[group + 1]; ++i) {
    const std::size_t c = corners.corner[i];
    const Face& face = faces[c / 3];
    if (!face.proper || !joins(face)) continue;
    const double angle = face.angle[c % 3];
    sum += angle * face.normal;
    if (angle > widest_angle) widest_angle = angle, widest = face.normal;
  }
  const double length = glm::length(sum);
  return length > 1e-12 ? sum / length : widest;
}

}  // namespace

std::string NormalReport::describe() const {
  std::string text = "normals computed (angle-weighted";
  if (crease_degrees < 180) {
    char crease[32];
    std::snprintf(crease, sizeof crease, "%g", crease_degrees);
    text +=
        std::string(", crease ") + crease + " degrees: " + std::to_string(copy_of.size()) + " vertices added";
  }
  if (degenerate_faces > 0) text += "; " + std::to_string(degenerate_faces) + " degenerate faces left out";
  if (untouched_vertices > 0)
    text += "; " + std::to_string(untouched_vertices) + " vertices on no proper face: +z";
  return text + ")";
}

NormalReport compute_normals(Mesh& mesh, const NormalOptions& options) {
  NormalReport report;
  report.crease_degrees = options.crease_degrees;
  const std::size_t face_count = mesh.indices.size() / 3;
  std::vector<Face> faces(face_count);
  for (std::size_t f = 0; f < face_count; ++f) {
    faces[f] = face_of(mesh, f);
    report.degenerate_faces += faces[f].proper ? 0 : 1;
  }
  const Corners corners = corners_by_position(mesh);
  const std::size_t groups = corners.start.size() - 1;
  std::vector<glm::dvec3> smooth(groups);
  for (std::uint32_t g = 0; g < groups; ++g)
    smooth[g] = weighted_normal(corners, g, faces, [](const Face&) { return true; });

  const glm::vec3 up(0, 0, 1);
  mesh.normals.assign(mesh.positions.size(), up);
  std::vector<bool> placed(mesh.positions.size(), false);
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const glm::dvec3 n = smooth[corners.group[v]];
    if (glm::length(n) > 0)
      mesh.normals[v] = glm::vec3(n);
    else
      ++report.untouched_vertices;
  }
  if (options.crease_degrees >= 180) return report;

  // Creases: each corner's own normal from the faces within the crease angle of its face; a vertex
  // whose corners disagree gets a copy for each further normal.
  const double min_cos = std::cos(glm::radians(options.crease_degrees));
  std::unordered_map<std::uint32_t, std::vector<std::uint32_t>> copies;  // vertex -> its copies
  const bool uvs = mesh.has_uvs();
  for (std::size_t c = 0; c < mesh.indices.size(); ++c) {
    const std::uint32_t v = mesh.indices[c];
    const Face& own = faces[c / 3];
    if (!own.proper) continue;  // keeps the vertex's smooth normal
    const glm::dvec3 d = weighted_normal(corners, corners.group[v], faces, [&](const Face& other) {
      return glm::dot(other.normal, own.normal) >= min_cos;
    });
    const glm::vec3 n = glm::length(d) > 0 ? glm::vec3(d) : glm::vec3(own.normal);
    if (!placed[v]) {
      placed[v] = true;
      mesh.normals[v] = n;
      continue;
    }
    if (mesh.normals[v] == n) continue;
    std::uint32_t use = 0;
    bool found = false;
    for (std::uint32_t copy : copies[v])
      if (mesh.normals[copy] == n) use = copy, found = true;
    if (!found) {
      use = static_cast<std::uint32_t>(mesh.positions.size());
      mesh.positions.push_back(mesh.positions[v]);
      if (uvs) mesh.uvs.push_back(mesh.uvs[v]);
      mesh.normals.push_back(n);
      copies[v].push_back(use);
      report.copy_of.push_back(v);
    }
    mesh.indices[c] = use;
  }
  return report;
}

}  // namespace gfxlab
