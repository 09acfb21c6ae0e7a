// 12.4 — Tessellation: the uniform grid, each edge's rate, and the adaptive, crack-free
// tessellation stitched to its edges. Your code goes here; see framework/contracts/bezier.h.
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <utility>

#include <glm/geometric.hpp>

#include "contracts/bezier.h"

namespace gfxlab::bezier {

namespace {

/// Builds a PatchMesh vertex by vertex, each (u, v) once: vertices are keyed by their integer
/// grid coordinates over a common denominator, so an edge's k / e and the inner grid's j / r meet.
class MeshBuilder {
 public:
  MeshBuilder(const Patch& patch, long long denominator) : patch_(patch), denominator_(denominator) {}

  /// The vertex at (a / denominator, b / denominator).
  int vertex(long long a, long long b) {
    const auto [it, added] = index_.try_emplace({a, b}, static_cast<int>(mesh_.uvs.size()));
    if (added) {
      const Vec2 uv(static_cast<double>(a) / static_cast<double>(denominator_),
                    static_cast<double>(b) / static_cast<double>(denominator_));
      const PatchFrame frame = patch_frame(patch_, uv.x, uv.y);
      mesh_.uvs.push_back(uv);
      mesh_.positions.push_back(frame.position);
      mesh_.normals.push_back(frame.normal);
    }
    return it->second;
  }

  /// Triangle a, b, c turned counter-clockwise in (u, v); a triangle of zero uv area is left out.
  void triangle(int a, int b, int c) {
    const Vec2 e1 = mesh_.uvs[b] - mesh_.uvs[a], e2 = mesh_.uvs[c] - mesh_.uvs[a];
    const double area = e1.x * e2.y - e1.y * e2.x;
    if (area == 0.0) return;
    mesh_.triangles.push_back(area > 0 ? std::array<int, 3>{a, b, c} : std::array<int, 3>{a, c, b});
  }

  PatchMesh take() { return std::move(mesh_); }

 private:
  const Patch& patch_;
  long long denominator_;
  std::map<std::pair<long long, long long>, int> index_;
  PatchMesh mesh_;
};

/// Row i (P_i0 .. P_in, a curve in v) and column j (P_0j .. P_mj, a curve in u).
ControlPolygon row(const Patch& p, int i) {
  ControlPolygon c;
  for (int j = 0; j <= p.n; ++j) c.push_back(p.at(i, j));
  return c;
}
ControlPolygon column(const Patch& p, int j) {
  ControlPolygon c;
  for (int i = 0; i <= p.m; ++i) c.push_back(p.at(i, j));
  return c;
}

}  // namespace

PatchMesh tessellate_uniform(const Patch& patch, int rate) {
  rate = std::clamp(rate, 1, kMaxRate);
  PatchMesh mesh;
  for (int i = 0; i <= rate; ++i)
    for (int j = 0; j <= rate; ++j) {
      const Vec2 uv(static_cast<double>(i) / rate, static_cast<double>(j) / rate);
      const PatchFrame frame = patch_frame(patch, uv.x, uv.y);
      mesh.uvs.push_back(uv);
      mesh.positions.push_back(frame.position);
      mesh.normals.push_back(frame.normal);
    }
  for (int i = 0; i < rate; ++i)
    for (int j = 0; j < rate; ++j) {
      const int a = i * (rate + 1) + j, b = a + 1, c = a + rate + 1, d = c + 1;
      mesh.triangles.push_back({a, c, d});
      mesh.triangles.push_back({a, d, b});
    }
  return mesh;
}

int edge_rate(const ControlPolygon& edge, double tolerance) {
  const int n = static_cast<int>(edge.size()) - 1;
  if (n < 2) return 1;
  if (!(tolerance > 0.0)) return kMaxRate;
  double m = 0.0;
  for (std::size_t i = 0; i + 2 < edge.size(); ++i)
    m = std::max(m, glm::length(edge[i + 2] - 2.0 * edge[i + 1] + edge[i]));
  const double k = std::ceil(std::sqrt(n * (n - 1) * m / (8.0 * tolerance)));
  if (!(k < kMaxRate)) return kMaxRate;
  return std::max(1, static_cast<int>(k));
}

PatchMesh tessellate_adaptive(const Patch& patch, double tolerance) {
  // The four edges, each as (its curve, its start corner and direction in (u, v)).
  const ControlPolygon edges[4] = {row(patch, 0), row(patch, patch.m), column(patch, 0),
                                   column(patch, patch.n)};
  int rates[4];
  int r = 1;
  for (int k = 0; k < 4; ++k) r = std::max(r, rates[k] = edge_rate(edges[k], tolerance));
  for (int i = 0; i <= patch.m; ++i) r = std::max(r, edge_rate(row(patch, i), tolerance));
  for (int j = 0; j <= patch.n; ++j) r = std::max(r, edge_rate(column(patch, j), tolerance));
  if (r == 1) return tessellate_uniform(patch, 1);

  long long denominator = r;
  for (const int e : rates) denominator = std::lcm(denominator, static_cast<long long>(e));
  MeshBuilder mesh(patch, denominator);
  const long long g = denominator / r;  // one inner grid step in the common denominator
  // The inner grid's cells.
  for (int i = 1; i + 1 < r; ++i)
    for (int j = 1; j + 1 < r; ++j) {
      const int a = mesh.vertex(i * g, j * g), b = mesh.vertex(i * g, (j + 1) * g),
                c = mesh.vertex((i + 1) * g, j * g), d = mesh.vertex((i + 1) * g, (j + 1) * g);
      mesh.triangle(a, c, d);
      mesh.triangle(a, d, b);
    }
  // Each trapezoid: the edge's points (fixed coordinate 0 or 1, running k / e) against the inner
  // side's (fixed 1 / r or (r - 1) / r, running j / r for j = 1 .. r - 1).
  for (int k = 0; k < 4; ++k) {
    const long long e = rates[k], step = denominator / e;
    const bool along_v = k < 2;  // rows u = 0, u = 1 run along v
    const long long fixed = (k % 2 == 0) ? 0 : denominator;
    const long long inner_fixed = (k % 2 == 0) ? g : denominator - g;
    const auto point = [&](long long f, long long s) {
      return along_v ? mesh.vertex(f, s) : mesh.vertex(s, f);
    };
    long long a = 0, b = 1;  // the edge's next point index (0 .. e), the inner side's (1 .. r - 1)
    while (a < e || b < r - 1) {
      const bool edge_next = b >= r - 1 || (a < e && (a + 1) * step <= (b + 1) * g);
      if (edge_next) {
        mesh.triangle(point(fixed, a * step), point(fixed, (a + 1) * step), point(inner_fixed, b * g));
        ++a;
      } else {
        mesh.triangle(point(fixed, a * step), point(inner_fixed, (b + 1) * g), point(inner_fixed, b * g));
        ++b;
      }
    }
  }
  return mesh.take();
}

}  // namespace gfxlab::bezier
