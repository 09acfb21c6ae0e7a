// 11.1 — Soup to indexed mesh: welding corners into vertices (reference solution).
#include <cmath>
#include <cstdint>
#include <cstring>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "contracts/meshes.h"

namespace gfxlab::meshes {

namespace {

/// A grid cell (or, at tolerance 0, an exact position): three whole numbers.
struct CellKey {
  std::int64_t x, y, z;
  bool operator==(const CellKey&) const = default;
};

struct CellHash {
  std::size_t operator()(const CellKey& k) const {
    std::uint64_t h = 1469598103934665603ull;
    for (const std::int64_t c : {k.x, k.y, k.z}) h = (h ^ static_cast<std::uint64_t>(c)) * 1099511628211ull;
    return static_cast<std::size_t>(h);
  }
};

/// The bits of a coordinate, with -0.0 made 0.0 (they are equal, so they must weld).
std::int64_t exact_bits(double c) {
  const double plain = c == 0.0 ? 0.0 : c;
  std::int64_t bits = 0;
  static_assert(sizeof bits == sizeof plain);
  std::memcpy(&bits, &plain, sizeof bits);
  return bits;
}

CellKey exact_key(const Vec3& p) {
  return {exact_bits(p.x), exact_bits(p.y), exact_bits(p.z)};
}

/// The cell 2 tolerance wide that holds p: a vertex within the tolerance of p is at most half a cell
/// away, so in p's cell or a neighbour even where the division rounds across a cell border.
CellKey cell_of(const Vec3& p, double tolerance) {
  const double width = 2.0 * tolerance;
  return {static_cast<std::int64_t>(std::floor(p.x / width)),
          static_cast<std::int64_t>(std::floor(p.y / width)),
          static_cast<std::int64_t>(std::floor(p.z / width))};
}

/// Vertices by cell: every vertex lies in the cell of its position.
using Grid = std::unordered_map<CellKey, std::vector<int>, CellHash>;

/// The lowest-numbered vertex within `tolerance` of p, or -1: a vertex that near lies in p's cell
/// or one of the 26 around it.
int nearest_low_vertex(const Grid& grid, const IndexedMesh& mesh, const Vec3& p, double tolerance) {
  const CellKey c = cell_of(p, tolerance);
  int best = -1;
  for (std::int64_t dx = -1; dx <= 1; ++dx)
    for (std::int64_t dy = -1; dy <= 1; ++dy)
      for (std::int64_t dz = -1; dz <= 1; ++dz) {
        const auto found = grid.find({c.x + dx, c.y + dy, c.z + dz});
        if (found == grid.end()) continue;
        for (const int v : found->second)
          if ((best < 0 || v < best) && glm::distance(mesh.positions[v], p) <= tolerance) best = v;
      }
  return best;
}

/// A new vertex from `corner`'s position and attributes.
int add_vertex(IndexedMesh& mesh, const Corner& corner) {
  mesh.positions.push_back(corner.position);
  mesh.normals.push_back(corner.normal);
  mesh.uvs.push_back(corner.uv);
  mesh.colors.push_back(corner.color);
  return static_cast<int>(mesh.positions.size()) - 1;
}

}  // namespace

IndexedMesh weld(const std::vector<Corner>& soup, double tolerance) {
  IndexedMesh mesh;
  std::vector<int> vertex_of(soup.size());
  if (tolerance > 0) {
    Grid grid;
    for (std::size_t i = 0; i < soup.size(); ++i) {
      int v = nearest_low_vertex(grid, mesh, soup[i].position, tolerance);
      if (v < 0) {
        v = add_vertex(mesh, soup[i]);
        grid[cell_of(soup[i].position, tolerance)].push_back(v);
      }
      vertex_of[i] = v;
    }
  } else {
    std::unordered_map<CellKey, int, CellHash> exact;
    exact.reserve(soup.size());
    for (std::size_t i = 0; i < soup.size(); ++i) {
      const auto [at, is_new] = exact.try_emplace(exact_key(soup[i].position), 0);
      if (is_new) at->second = add_vertex(mesh, soup[i]);
      vertex_of[i] = at->second;
    }
  }
  for (std::size_t t = 0; t + 2 < soup.size(); t += 3) {
    const int a = vertex_of[t], b = vertex_of[t + 1], c = vertex_of[t + 2];
    if (a != b && b != c && c != a) mesh.faces.push_back({a, b, c});
  }
  return mesh;
}

}  // namespace gfxlab::meshes
