// 11.5 — Loop subdivision and its limit positions (reference solution).
#include <cmath>
#include <vector>

#include <glm/gtc/constants.hpp>

#include "contracts/meshes.h"

namespace gfxlab::meshes {

namespace {

/// A boundary edge, or one the options name as a crease.
bool is_sharp(const HalfEdgeMesh& m, const LoopOptions& options, int h) {
  const std::size_t e = static_cast<std::size_t>(m.halfedges[h].edge);
  return m.is_boundary(h) || m.is_boundary(m.pair(h)) || (e < options.creases.size() && options.creases[e]);
}

/// The weight of each of a smooth vertex's n neighbours.
double beta(LoopWeights weights, int n) {
  if (weights == LoopWeights::Warren) return n == 3 ? 3.0 / 16.0 : 3.0 / (8.0 * n);
  const double w = 3.0 / 8.0 + std::cos(2.0 * glm::pi<double>() / n) / 4.0;
  return (5.0 / 8.0 - w * w) / n;
}

/// What an even vertex's rules need: its neighbours' count and sum, and its sharp edges' count and
/// the sum of their other ends (one walk around the vertex).
struct Ring {
  int n = 0, sharp = 0;
  Vec3 sum{0.0}, sharp_sum{0.0};
};

Ring ring_of(const HalfEdgeMesh& m, const LoopOptions& options, int v) {
  Ring ring;
  const int start = m.vertices[v].halfedge;
  if (start < 0) return ring;
  int h = start;
  do {
    const Vec3 r = m.vertices[m.destination(h)].position;
    ++ring.n;
    ring.sum += r;
    if (is_sharp(m, options, h)) ++ring.sharp, ring.sharp_sum += r;
    h = m.next(m.pair(h));
  } while (h != start);
  return ring;
}

Vec3 even_position(const HalfEdgeMesh& m, const LoopOptions& options, int v) {
  const Ring ring = ring_of(m, options, v);
  const Vec3 p = m.vertices[v].position;
  if (ring.n == 0 || ring.sharp > 2) return p;
  if (ring.sharp == 2) return 0.75 * p + 0.125 * ring.sharp_sum;
  const double b = beta(options.weights, ring.n);
  return (1.0 - ring.n * b) * p + b * ring.sum;
}

Vec3 odd_position(const HalfEdgeMesh& m, const LoopOptions& options, int e) {
  const int h = m.edges[e].halfedge, g = m.pair(h);
  const Vec3 a = m.vertices[m.origin(h)].position, b = m.vertices[m.origin(g)].position;
  if (is_sharp(m, options, h)) return 0.5 * (a + b);
  const Vec3 c = m.vertices[m.origin(m.prev(h))].position, d = m.vertices[m.origin(m.prev(g))].position;
  return 0.375 * (a + b) + 0.125 * (c + d);
}

}  // namespace

IndexedMesh loop_subdivide(const HalfEdgeMesh& mesh, const LoopOptions& options) {
  const int V = static_cast<int>(mesh.vertices.size()), E = static_cast<int>(mesh.edges.size());
  IndexedMesh out;
  out.positions.resize(static_cast<std::size_t>(V + E));
  for (int v = 0; v < V; ++v) out.positions[v] = even_position(mesh, options, v);
  for (int e = 0; e < E; ++e) out.positions[V + e] = odd_position(mesh, options, e);
  out.faces.reserve(4 * mesh.faces.size());
  for (const Face& f : mesh.faces) {
    const int h0 = f.halfedge, h1 = mesh.next(h0), h2 = mesh.next(h1);
    const int v0 = mesh.origin(h0), v1 = mesh.origin(h1), v2 = mesh.origin(h2);
    const int m01 = V + mesh.halfedges[h0].edge, m12 = V + mesh.halfedges[h1].edge,
              m20 = V + mesh.halfedges[h2].edge;
    out.faces.push_back({v0, m01, m20});
    out.faces.push_back({v1, m12, m01});
    out.faces.push_back({v2, m20, m12});
    out.faces.push_back({m01, m12, m20});
  }
  return out;
}

std::vector<Vec3> loop_limit_positions(const HalfEdgeMesh& mesh, const LoopOptions& options) {
  std::vector<Vec3> limit(mesh.vertices.size());
  for (int v = 0; v < static_cast<int>(mesh.vertices.size()); ++v) {
    const Ring ring = ring_of(mesh, options, v);
    const Vec3 p = mesh.vertices[v].position;
    if (ring.n == 0 || ring.sharp > 2) {
      limit[v] = p;
    } else if (ring.sharp == 2) {
      limit[v] = (2.0 / 3.0) * p + (1.0 / 6.0) * ring.sharp_sum;
    } else {
      const double chi = 1.0 / (3.0 / (8.0 * beta(options.weights, ring.n)) + ring.n);
      limit[v] = (1.0 - ring.n * chi) * p + chi * ring.sum;
    }
  }
  return limit;
}

}  // namespace gfxlab::meshes
