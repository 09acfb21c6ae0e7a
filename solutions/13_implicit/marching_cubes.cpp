// 13.4 — Marching cubes: the samples, the edge crossings, marching squares on a face with the
// asymptotic decider, and the cubes' loops and fans. Your code goes here; see
// framework/contracts/implicit.h for the contract.
#include <algorithm>
#include <cstdint>
#include <unordered_map>

#include "contracts/implicit.h"

namespace gfxlab::implicit {

namespace {

/// A loop's triangles: a fan from its first vertex for up to kFanLimit vertices, else a fan from
/// its centre (a vertex more), so no triangle edge crosses a cube face.
void fan(const std::vector<int>& loop, TriangleMesh& mesh) {
  if (loop.size() <= kFanLimit) {
    for (std::size_t i = 1; i + 1 < loop.size(); ++i)
      mesh.triangles.push_back({loop[0], loop[i], loop[i + 1]});
    return;
  }
  Vec3 centre(0.0);
  for (const int v : loop) centre += mesh.vertices[static_cast<std::size_t>(v)];
  const int c = static_cast<int>(mesh.vertices.size());
  mesh.vertices.push_back(centre / static_cast<double>(loop.size()));
  for (std::size_t i = 0; i < loop.size(); ++i)
    mesh.triangles.push_back({c, loop[i], loop[(i + 1) % loop.size()]});
}

/// A cube corner's offset from the cube's lowest corner.
int offset_x(int corner) {
  return corner & 1;
}
int offset_y(int corner) {
  return (corner >> 1) & 1;
}
int offset_z(int corner) {
  return (corner >> 2) & 1;
}

/// One vertex per crossed grid edge: the grid edge starting at sample (x, y, z) along `axis`.
class EdgeVertices {
 public:
  EdgeVertices(const Grid& grid, double iso, TriangleMesh& mesh) : grid_(grid), iso_(iso), mesh_(mesh) {}

  /// The vertex on cube (x, y, z)'s edge `edge`, made the first time any cube asks for it.
  int vertex(int x, int y, int z, int edge) {
    const int a = kCubeEdges[static_cast<std::size_t>(edge)][0],
              b = kCubeEdges[static_cast<std::size_t>(edge)][1];
    const int ax = x + offset_x(a), ay = y + offset_y(a), az = z + offset_z(a);
    const int bx = x + offset_x(b), by = y + offset_y(b), bz = z + offset_z(b);
    const std::int64_t key =
        3 * (ax + static_cast<std::int64_t>(grid_.nx) * (ay + static_cast<std::int64_t>(grid_.ny) * az)) +
        edge / 4;
    const auto [at, made] = index_.try_emplace(key, static_cast<int>(mesh_.vertices.size()));
    if (made)
      mesh_.vertices.push_back(edge_crossing(grid_.point(ax, ay, az), grid_.point(bx, by, bz),
                                             grid_.at(ax, ay, az), grid_.at(bx, by, bz), iso_));
    return at->second;
  }

 private:
  const Grid& grid_;
  double iso_;
  TriangleMesh& mesh_;
  std::unordered_map<std::int64_t, int> index_;
};

/// The cube (x, y, z)'s loops, each a fan from its smallest edge.
void polygonise_cube(const Grid& grid, double iso, int x, int y, int z, EdgeVertices& vertices,
                     TriangleMesh& mesh) {
  std::array<double, 8> value{};
  int inside = 0;
  for (int c = 0; c < 8; ++c) {
    value[static_cast<std::size_t>(c)] = grid.at(x + offset_x(c), y + offset_y(c), z + offset_z(c));
    if (value[static_cast<std::size_t>(c)] < iso) ++inside;
  }
  if (inside == 0 || inside == 8) return;
  std::array<int, 12> next;
  next.fill(-1);
  for (const CubeFace& face : kCubeFaces) {
    std::array<double, 4> corners{};
    for (std::size_t k = 0; k < 4; ++k) corners[k] = value[static_cast<std::size_t>(face.corners[k])];
    for (const FaceSegment& s : face_contour(corners, iso))
      next[static_cast<std::size_t>(face.edges[static_cast<std::size_t>(s.from)])] =
          face.edges[static_cast<std::size_t>(s.to)];
  }
  std::array<bool, 12> visited{};
  for (int start = 0; start < 12; ++start) {
    if (next[static_cast<std::size_t>(start)] < 0 || visited[static_cast<std::size_t>(start)]) continue;
    std::vector<int> loop;
    for (int e = start; !visited[static_cast<std::size_t>(e)]; e = next[static_cast<std::size_t>(e)]) {
      visited[static_cast<std::size_t>(e)] = true;
      loop.push_back(vertices.vertex(x, y, z, e));
    }
    fan(loop, mesh);
  }
}

}  // namespace

Grid sample_grid(const Sdf& f, const Vec3& lo, const Vec3& hi, int n) {
  n = std::max(n, 2);
  Grid grid;
  grid.origin = lo;
  grid.spacing = (hi - lo) / static_cast<double>(n - 1);
  grid.nx = grid.ny = grid.nz = n;
  grid.values.reserve(static_cast<std::size_t>(n) * static_cast<std::size_t>(n) *
                      static_cast<std::size_t>(n));
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) grid.values.push_back(f(grid.point(x, y, z)));
  return grid;
}

Vec3 edge_crossing(const Vec3& a, const Vec3& b, double fa, double fb, double iso) {
  const double s = fa == fb ? 0.5 : std::clamp((iso - fa) / (fb - fa), 0.0, 1.0);
  return a + s * (b - a);
}

std::vector<FaceSegment> face_contour(const std::array<double, 4>& values, double iso) {
  std::array<bool, 4> inside{};
  for (std::size_t k = 0; k < 4; ++k) inside[k] = values[k] < iso;
  // Edge k runs from corner k to corner k + 1: it enters the inside (a segment's start) where it
  // goes from an outside corner to an inside one, and leaves it (a segment's end) the other way.
  std::vector<int> from;
  for (int k = 0; k < 4; ++k)
    if (!inside[static_cast<std::size_t>(k)] && inside[static_cast<std::size_t>((k + 1) % 4)])
      from.push_back(k);
  std::vector<FaceSegment> segments;
  if (from.size() == 1) {
    for (int k = 0; k < 4; ++k)
      if (inside[static_cast<std::size_t>(k)] && !inside[static_cast<std::size_t>((k + 1) % 4)])
        segments.push_back({from[0], k});
    return segments;
  }
  if (from.size() != 2) return segments;
  // The ambiguous face: the saddle of the bilinear interpolant decides.
  const double saddle =
      (values[0] * values[2] - values[1] * values[3]) / (values[0] + values[2] - values[1] - values[3]);
  const bool joined = saddle < iso;
  for (const int f : from)
    // Joined: the segment turns back round the outside corner f (to edge f - 1); apart, it cuts
    // off the inside corner f + 1 (to edge f + 1).
    segments.push_back({f, joined ? (f + 3) % 4 : (f + 1) % 4});
  return segments;
}

TriangleMesh marching_cubes(const Grid& grid, double iso) {
  TriangleMesh mesh;
  EdgeVertices vertices(grid, iso, mesh);
  for (int z = 0; z + 1 < grid.nz; ++z)
    for (int y = 0; y + 1 < grid.ny; ++y)
      for (int x = 0; x + 1 < grid.nx; ++x) polygonise_cube(grid, iso, x, y, z, vertices, mesh);
  return mesh;
}

}  // namespace gfxlab::implicit
