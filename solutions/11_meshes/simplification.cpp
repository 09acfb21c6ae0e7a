// 11.6 — Simplification by quadric error (Garland-Heckbert; reference solution).
#include <cmath>
#include <queue>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "contracts/meshes.h"

namespace gfxlab::meshes {

namespace {

using Quadric = glm::dmat4;

/// The quadric of the plane n . x + d = 0 (n a unit vector): p p^T with p = (n, d).
Quadric plane_quadric(const Vec3& n, const Vec3& on_plane) {
  const glm::dvec4 p(n, -glm::dot(n, on_plane));
  Quadric q(0.0);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) q[i][j] = p[i] * p[j];
  return q;
}

Vec3 face_normal(const HalfEdgeMesh& m, int h) {
  const Vec3 a = m.vertices[m.origin(h)].position, b = m.vertices[m.destination(h)].position;
  const Vec3 c = m.vertices[m.origin(m.prev(h))].position;
  const Vec3 n = glm::cross(b - a, c - a);
  return glm::length(n) > 0 ? glm::normalize(n) : Vec3(0.0);
}

/// Each vertex's quadric: its faces' planes, and a plane perpendicular to the face along each of its
/// boundary edges.
std::vector<Quadric> vertex_quadrics(const HalfEdgeMesh& m) {
  std::vector<Quadric> q(m.vertices.size(), Quadric(0.0));
  for (const Face& f : m.faces) {
    const int h = f.halfedge;
    const Vec3 n = face_normal(m, h);
    if (n == Vec3(0.0)) continue;
    const Quadric k = plane_quadric(n, m.vertices[m.origin(h)].position);
    for (int x = h, k3 = 0; k3 < 3; ++k3, x = m.next(x)) q[m.origin(x)] += k;
  }
  for (int h = 0; h < static_cast<int>(m.halfedges.size()); ++h) {
    if (!m.is_boundary(h)) continue;
    const int inside = m.pair(h);  // a -> b in its face
    const Vec3 a = m.vertices[m.origin(inside)].position, b = m.vertices[m.destination(inside)].position;
    const Vec3 side = glm::cross(b - a, face_normal(m, inside));
    if (glm::length(side) == 0) continue;
    const Quadric k = plane_quadric(glm::normalize(side), a);
    q[m.origin(inside)] += k;
    q[m.destination(inside)] += k;
  }
  return q;
}

double error_at(const Quadric& q, const Vec3& x) {
  const glm::dvec4 p(x, 1.0);
  return glm::dot(p, q * p);
}

/// An edge's best point and its cost.
struct Candidate {
  double cost = 0;
  Vec3 x{0.0};
};

Candidate best_point(const Quadric& q, const Vec3& a, const Vec3& b) {
  const glm::dmat3 A(q);
  const double scale = (A[0][0] + A[1][1] + A[2][2]) / 3.0;
  if (std::abs(glm::determinant(A)) > 1e-12 * scale * scale * scale) {
    const Vec3 x = -(glm::inverse(A) * Vec3(q[3]));
    return {error_at(q, x), x};
  }
  Candidate best{error_at(q, a), a};
  for (const Vec3& x : {b, 0.5 * (a + b)})
    if (const double c = error_at(q, x); c < best.cost) best = {c, x};
  return best;
}

/// Whether moving a and b to x (the collapse of the edge of half-edge h) keeps every face around them
/// that stays facing the way it did (e's own faces go; a face with a zero normal is not tested).
bool keeps_orientation(const HalfEdgeMesh& m, int h, const Vec3& x) {
  const int a = m.origin(h), b = m.destination(h);
  const int gone0 = m.halfedges[h].face, gone1 = m.halfedges[m.pair(h)].face;
  for (const int v : {a, b}) {
    const int start = m.vertices[v].halfedge;
    int around = start;
    do {
      const int f = m.halfedges[around].face;
      if (f >= 0 && f != gone0 && f != gone1) {
        Vec3 p[3];
        for (int k = 0, x3 = around; k < 3; ++k, x3 = m.next(x3)) {
          const int w = m.origin(x3);
          p[k] = w == a || w == b ? x : m.vertices[w].position;
        }
        const Vec3 before = face_normal(m, around);
        if (before != Vec3(0.0) && !(glm::dot(before, glm::cross(p[1] - p[0], p[2] - p[0])) > 0))
          return false;
      }
      around = m.next(m.pair(around));
    } while (around != start);
  }
  return true;
}

/// A queued edge: its cost when queued, and the stamp it was queued with (a later one makes it stale).
struct Queued {
  double cost;
  int edge;
  int stamp;
  bool operator>(const Queued& o) const { return cost > o.cost || (cost == o.cost && edge > o.edge); }
};

}  // namespace

HalfEdgeMesh simplify(const HalfEdgeMesh& mesh, int target_faces) {
  HalfEdgeMesh m = mesh;
  std::vector<Quadric> q = vertex_quadrics(m);
  std::vector<int> stamp(m.edges.size(), 0);
  std::vector<Candidate> best(m.edges.size());
  std::priority_queue<Queued, std::vector<Queued>, std::greater<Queued>> queue;
  const auto push = [&](int e) {
    const int h = m.edges[e].halfedge, a = m.origin(h), b = m.destination(h);
    best[e] = best_point(q[a] + q[b], m.vertices[a].position, m.vertices[b].position);
    queue.push({best[e].cost, e, ++stamp[e]});
  };
  for (int e = 0; e < static_cast<int>(m.edges.size()); ++e) push(e);
  int faces = static_cast<int>(m.faces.size());
  while (faces > target_faces && !queue.empty()) {
    const Queued top = queue.top();
    queue.pop();
    if (m.edges[top.edge].halfedge < 0 || top.stamp != stamp[top.edge]) continue;  // removed, or stale
    const int h = m.edges[top.edge].halfedge;
    const Quadric sum = q[m.origin(h)] + q[m.destination(h)];
    const int removed_faces = m.is_boundary(h) || m.is_boundary(m.pair(h)) ? 1 : 2;
    const Vec3 x = best[top.edge].x;
    if (!keeps_orientation(m, h, x)) continue;  // a fold-over: it comes back when its neighbourhood changes
    const int kept = collapse_edge(m, top.edge);
    if (kept < 0) continue;  // refused: it comes back when a collapse beside it changes its neighbourhood
    faces -= removed_faces;
    m.vertices[kept].position = x;
    q[kept] = sum;
    const int start = m.vertices[kept].halfedge;
    int around = start;
    do {
      push(m.halfedges[around].edge);
      around = m.next(m.pair(around));
    } while (around != start);
  }
  return m;
}

}  // namespace gfxlab::meshes
