// 11.3 — Traversal: one-rings, face loops, boundary loops, topology and vertex normals (reference
// solution).
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "contracts/meshes.h"

namespace gfxlab::meshes {

std::vector<int> one_ring(const HalfEdgeMesh& mesh, int v) {
  std::vector<int> ring;
  const int start = mesh.vertices[v].halfedge;
  if (start < 0) return ring;
  int h = start;
  do {
    ring.push_back(mesh.destination(h));
    h = mesh.next(mesh.pair(h));
  } while (h != start);
  return ring;
}

std::vector<int> face_vertices(const HalfEdgeMesh& mesh, int f) {
  std::vector<int> loop;
  const int start = mesh.faces[f].halfedge;
  int h = start;
  do {
    loop.push_back(mesh.origin(h));
    h = mesh.next(h);
  } while (h != start);
  return loop;
}

std::vector<std::vector<int>> boundary_loops(const HalfEdgeMesh& mesh) {
  std::vector<std::vector<int>> loops;
  std::vector<char> seen(mesh.halfedges.size(), 0);
  for (int start = 0; start < static_cast<int>(mesh.halfedges.size()); ++start) {
    if (!mesh.is_boundary(start) || seen[start]) continue;
    std::vector<int> loop;
    int h = start;
    do {
      seen[h] = 1;
      loop.push_back(mesh.origin(h));
      h = mesh.next(h);
    } while (h != start);
    loops.push_back(loop);
  }
  return loops;
}

namespace {

/// The connected pieces of the surface: a flood fill over faces through their half-edges' pairs.
int count_components(const HalfEdgeMesh& mesh) {
  std::vector<char> reached(mesh.faces.size(), 0);
  int components = 0;
  std::vector<int> stack;
  for (int seed = 0; seed < static_cast<int>(mesh.faces.size()); ++seed) {
    if (reached[seed]) continue;
    ++components;
    reached[seed] = 1;
    stack.push_back(seed);
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      int h = mesh.faces[f].halfedge;
      do {
        const int other = mesh.halfedges[mesh.pair(h)].face;
        if (other >= 0 && !reached[other]) reached[other] = 1, stack.push_back(other);
        h = mesh.next(h);
      } while (h != mesh.faces[f].halfedge);
    }
  }
  return components;
}

}  // namespace

Topology topology(const HalfEdgeMesh& mesh) {
  Topology t;
  for (const Vertex& v : mesh.vertices) (v.halfedge < 0 ? t.isolated_vertices : t.vertices) += 1;
  t.edges = static_cast<int>(mesh.edges.size());
  t.faces = static_cast<int>(mesh.faces.size());
  t.boundary_loops = static_cast<int>(boundary_loops(mesh).size());
  t.components = count_components(mesh);
  t.euler_characteristic = t.vertices - t.edges + t.faces;
  t.genus = (2 * t.components - t.euler_characteristic - t.boundary_loops) / 2;
  return t;
}

std::vector<Vec3> vertex_normals(const HalfEdgeMesh& mesh) {
  std::vector<Vec3> normals(mesh.vertices.size(), Vec3(0, 0, 1));
  for (int v = 0; v < static_cast<int>(mesh.vertices.size()); ++v) {
    const int start = mesh.vertices[v].halfedge;
    if (start < 0) continue;
    const Vec3 p = mesh.vertices[v].position;
    Vec3 sum(0.0), widest(0.0);
    double widest_angle = -1;
    int widest_face = -1;
    int h = start;
    do {
      if (!mesh.is_boundary(h)) {
        const Vec3 a = mesh.vertices[mesh.destination(h)].position - p;
        const Vec3 b = mesh.vertices[mesh.origin(mesh.prev(h))].position - p;
        const Vec3 n = glm::cross(a, b);
        const double length = glm::length(n);
        if (length > 0) {
          const double angle = std::atan2(length, glm::dot(a, b));
          sum += angle * (n / length);
          const int face = mesh.halfedges[h].face;
          if (angle > widest_angle || (angle == widest_angle && face < widest_face))
            widest_angle = angle, widest = n / length, widest_face = face;
        }
      }
      h = mesh.next(mesh.pair(h));
    } while (h != start);
    if (glm::length(sum) > 1e-12)
      normals[v] = sum / glm::length(sum);
    else if (widest_angle >= 0)
      normals[v] = widest;
  }
  return normals;
}

}  // namespace gfxlab::meshes
