// 11.2 — Building the half-edge mesh from a face list (reference solution).
#include <string>
#include <vector>

#include "contracts/meshes.h"

namespace gfxlab::meshes {

namespace {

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

/// The half-edges made so far out of each vertex, with the vertex each points to. Every face corner
/// is one, so counting them first gives each vertex a fixed slice of one array: a lookup scans the
/// vertex's few half-edges, with no hashing and no allocation per edge.
class OutgoingHalfEdges {
 public:
  explicit OutgoingHalfEdges(const IndexedMesh& mesh) : start_(mesh.positions.size() + 1, 0) {
    for (const std::vector<int>& face : mesh.faces)
      for (const int v : face) ++start_[v + 1];
    for (std::size_t v = 0; v + 1 < start_.size(); ++v) start_[v + 1] += start_[v];
    filled_.assign(start_.begin(), start_.end() - 1);
    entries_.resize(start_.back());
  }
  /// The half-edge a -> b made so far, or -1.
  int find(int a, int b) const {
    for (int i = start_[a]; i < filled_[a]; ++i)
      if (entries_[i].to == b) return entries_[i].halfedge;
    return -1;
  }
  void add(int a, int b, int halfedge) { entries_[filled_[a]++] = {b, halfedge}; }

 private:
  struct Entry {
    int to, halfedge;
  };
  std::vector<int> start_, filled_;
  std::vector<Entry> entries_;
};

/// Step 2: every face's half-edges, each edge's pair and edge; fails at an edge with a third face
/// or a second face running the same way along it.
void add_face_half_edges(const IndexedMesh& mesh, HalfEdgeMesh& out) {
  OutgoingHalfEdges outgoing(mesh);
  for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f) {
    const std::vector<int>& face = mesh.faces[f];
    const int first = static_cast<int>(out.halfedges.size()), n = static_cast<int>(face.size());
    for (int k = 0; k < n; ++k) {
      const int a = face[k], b = face[(k + 1) % n];
      const int same = outgoing.find(a, b), back = outgoing.find(b, a);
      if (same >= 0 && back >= 0)
        throw MeshError(Defect::EdgeWithManyFaces, f, a, b,
                        "edge " + edge_text(a, b) + " of face " + std::to_string(f) + " has a third face");
      if (same >= 0)
        throw MeshError(Defect::OppositeOrientation, f, a, b,
                        "face " + std::to_string(f) + " runs " + edge_text(a, b) +
                            " as an earlier face does: the two are oriented oppositely");
      HalfEdge h;
      h.face = f;
      h.origin = a;
      h.next = first + (k + 1) % n;
      h.prev = first + (k + n - 1) % n;
      const int index = first + k;
      outgoing.add(a, b, index);
      if (back >= 0) {
        h.pair = back;
        h.edge = out.halfedges[back].edge;
        out.halfedges[back].pair = index;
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
  out.vertices.reserve(mesh.positions.size());
  for (const Vec3& p : mesh.positions) out.vertices.push_back({p, -1});
  std::size_t corners = 0;
  for (const std::vector<int>& face : mesh.faces) corners += face.size();
  out.halfedges.reserve(corners + corners / 8);
  out.edges.reserve(corners / 2 + corners / 8);
  out.faces.reserve(mesh.faces.size());
  add_face_half_edges(mesh, out);
  link_vertices(out, add_boundary_half_edges(out));
  return out;
}

}  // namespace gfxlab::meshes
