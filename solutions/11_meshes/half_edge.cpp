// 11.2 — Building the half-edge mesh from a face list (reference solution).
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "contracts/meshes.h"

namespace gfxlab::meshes {

namespace {

/// The key of the directed edge a -> b (or, with a < b, of the undirected edge).
std::uint64_t edge_key(int a, int b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}

std::string edge_text(int a, int b) {
  return std::to_string(a) + " -> " + std::to_string(b);
}

/// Step 1: each face on its own (too small, a vertex out of range, a vertex named twice).
void check_faces(const IndexedMesh& mesh) {
  const int vertex_count = static_cast<int>(mesh.positions.size());
  for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f) {
    const std::vector<int>& face = mesh.faces[f];
    if (face.size() < 3)
      throw MeshError(Defect::FaceTooSmall, f, -1, -1,
                      "face " + std::to_string(f) + " has " + std::to_string(face.size()) + " vertices");
    for (std::size_t k = 0; k < face.size(); ++k) {
      const int v = face[k];
      if (v < 0 || v >= vertex_count)
        throw MeshError(Defect::VertexOutOfRange, f, v, -1,
                        "face " + std::to_string(f) + " names vertex " + std::to_string(v) + " of " +
                            std::to_string(vertex_count));
      for (std::size_t j = 0; j < k; ++j)
        if (face[j] == v)
          throw MeshError(Defect::RepeatedVertex, f, v, -1,
                          "face " + std::to_string(f) + " names vertex " + std::to_string(v) + " twice");
    }
  }
}

/// Step 2: every face's half-edges, each edge's pair and edge; fails at an edge with a third face
/// or a second face running the same way along it.
void add_face_half_edges(const IndexedMesh& mesh, HalfEdgeMesh& out) {
  std::unordered_map<std::uint64_t, int> directed;  // a -> b: its half-edge
  std::unordered_map<std::uint64_t, int> faces_on;  // {a, b} with a < b: how many faces
  for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f) {
    const std::vector<int>& face = mesh.faces[f];
    const int first = static_cast<int>(out.halfedges.size()), n = static_cast<int>(face.size());
    for (int k = 0; k < n; ++k) {
      const int a = face[k], b = face[(k + 1) % n];
      int& count = faces_on[a < b ? edge_key(a, b) : edge_key(b, a)];
      if (count == 2)
        throw MeshError(Defect::EdgeWithManyFaces, f, a, b,
                        "edge " + edge_text(a, b) + " of face " + std::to_string(f) + " has a third face");
      if (directed.count(edge_key(a, b)))
        throw MeshError(Defect::OppositeOrientation, f, a, b,
                        "face " + std::to_string(f) + " runs " + edge_text(a, b) +
                            " as an earlier face does: the two are oriented oppositely");
      ++count;
      HalfEdge h;
      h.face = f;
      h.origin = a;
      h.next = first + (k + 1) % n;
      h.prev = first + (k + n - 1) % n;
      const int index = first + k;
      directed[edge_key(a, b)] = index;
      if (const auto back = directed.find(edge_key(b, a)); back != directed.end()) {
        h.pair = back->second;
        h.edge = out.halfedges[back->second].edge;
        out.halfedges[back->second].pair = index;
      } else {
        h.edge = static_cast<int>(out.edges.size());
        out.edges.push_back({index});
      }
      out.halfedges.push_back(h);
    }
    out.faces.push_back({first});
  }
}

/// Step 3: a boundary half-edge opposite every unpaired one; returns each vertex's outgoing
/// boundary half-edges.
std::vector<std::vector<int>> add_boundary_half_edges(HalfEdgeMesh& out) {
  std::vector<std::vector<int>> boundary_out(out.vertices.size());
  const int interior = static_cast<int>(out.halfedges.size());
  for (int h = 0; h < interior; ++h) {
    if (out.halfedges[h].pair >= 0) continue;
    HalfEdge b;
    b.origin = out.destination(h);
    b.pair = h;
    b.edge = out.halfedges[h].edge;
    const int index = static_cast<int>(out.halfedges.size());
    out.halfedges[h].pair = index;
    out.halfedges.push_back(b);
    boundary_out[b.origin].push_back(index);
  }
  // next of a boundary half-edge u -> v: the boundary half-edge out of v (one, unless v is an
  // hourglass, found below).
  for (int h = interior; h < static_cast<int>(out.halfedges.size()); ++h) {
    const int v = out.origin(out.halfedges[h].pair);
    if (boundary_out[v].size() != 1) continue;
    out.halfedges[h].next = boundary_out[v][0];
    out.halfedges[boundary_out[v][0]].prev = h;
  }
  return boundary_out;
}

/// Each vertex's halfedge; fails at a vertex whose faces form more than one fan.
void link_vertices(HalfEdgeMesh& out, const std::vector<std::vector<int>>& boundary_out) {
  std::vector<int> outgoing(out.vertices.size(), 0);
  for (int h = 0; h < static_cast<int>(out.halfedges.size()); ++h) {
    ++outgoing[out.halfedges[h].origin];
    if (out.vertices[out.halfedges[h].origin].halfedge < 0)
      out.vertices[out.halfedges[h].origin].halfedge = h;
  }
  for (int v = 0; v < static_cast<int>(out.vertices.size()); ++v) {
    const auto hourglass = [&] {
      return MeshError(Defect::HourglassVertex, -1, v, -1,
                       "vertex " + std::to_string(v) + " joins more than one fan of faces (an hourglass)");
    };
    if (boundary_out[v].size() > 1) throw hourglass();
    if (boundary_out[v].size() == 1) out.vertices[v].halfedge = boundary_out[v][0];
    const int start = out.vertices[v].halfedge;
    if (start < 0) continue;  // isolated
    int steps = 0;
    for (int h = start; steps <= outgoing[v];) {
      ++steps;
      h = out.next(out.pair(h));
      if (h == start) break;
    }
    if (steps != outgoing[v]) throw hourglass();
  }
}

}  // namespace

HalfEdgeMesh build_half_edge(const IndexedMesh& mesh) {
  check_faces(mesh);
  HalfEdgeMesh out;
  for (const Vec3& p : mesh.positions) out.vertices.push_back({p, -1});
  add_face_half_edges(mesh, out);
  link_vertices(out, add_boundary_half_edges(out));
  return out;
}

}  // namespace gfxlab::meshes
