// 11.4 — Local operations: edge flip, edge split and edge collapse (reference solution).
#include <algorithm>
#include <vector>

#include "contracts/meshes.h"

namespace gfxlab::meshes {

namespace {

/// The neighbourhood of edge e, named as the contract names it: f0 = (a, b, c) with h: a -> b,
/// h1: b -> c, h2: c -> a; f1 = (b, a, d) with g: b -> a, g1: a -> d, g2: d -> b (g is the boundary
/// half-edge b -> a, and f1, d, g1, g2 are -1, when e is a boundary edge).
struct Around {
  int e = -1, h = -1, h1 = -1, h2 = -1, g = -1, g1 = -1, g2 = -1;
  int a = -1, b = -1, c = -1, d = -1, f0 = -1, f1 = -1;
  bool interior() const { return f1 >= 0; }
};

bool is_triangle(const HalfEdgeMesh& m, int h) {
  return m.next(m.next(m.next(h))) == h;
}

/// e's neighbourhood, or nothing when a face on it is not a triangle (every operation refuses then).
bool around(const HalfEdgeMesh& m, int e, Around& out) {
  Around n;
  n.e = e;
  n.h = m.edges[e].halfedge;
  if (m.is_boundary(n.h)) n.h = m.pair(n.h);
  n.g = m.pair(n.h);
  if (!is_triangle(m, n.h) || (!m.is_boundary(n.g) && !is_triangle(m, n.g))) return false;
  n.h1 = m.next(n.h), n.h2 = m.next(n.h1);
  n.a = m.origin(n.h), n.b = m.origin(n.h1), n.c = m.origin(n.h2), n.f0 = m.halfedges[n.h].face;
  if (!m.is_boundary(n.g)) {
    n.g1 = m.next(n.g), n.g2 = m.next(n.g1);
    n.d = m.origin(n.g2), n.f1 = m.halfedges[n.g].face;
  }
  out = n;
  return true;
}

/// The vertices around v (one walk of its outgoing half-edges).
std::vector<int> neighbours(const HalfEdgeMesh& m, int v) {
  std::vector<int> ring;
  const int start = m.vertices[v].halfedge;
  if (start < 0) return ring;
  int h = start;
  do {
    ring.push_back(m.destination(h));
    h = m.next(m.pair(h));
  } while (h != start);
  return ring;
}

bool joined(const HalfEdgeMesh& m, int u, int v) {
  const std::vector<int> ring = neighbours(m, u);
  return std::find(ring.begin(), ring.end(), v) != ring.end();
}

bool on_boundary(const HalfEdgeMesh& m, int v) {
  const int h = m.vertices[v].halfedge;
  return h >= 0 && m.is_boundary(h);
}

/// Links a face (or boundary) loop x -> y -> z -> x.
void link_loop(HalfEdgeMesh& m, int x, int y, int z, int face) {
  for (const int h : {x, y, z}) m.halfedges[h].face = face;
  m.halfedges[x].next = y, m.halfedges[y].next = z, m.halfedges[z].next = x;
  m.halfedges[y].prev = x, m.halfedges[z].prev = y, m.halfedges[x].prev = z;
  m.faces[face].halfedge = x;
}

void make_pair(HalfEdgeMesh& m, int x, int y, int edge) {
  m.halfedges[x].pair = y, m.halfedges[y].pair = x;
  m.halfedges[x].edge = m.halfedges[y].edge = edge;
  m.edges[edge].halfedge = x;
}

int add_halfedge(HalfEdgeMesh& m, int origin) {
  m.halfedges.push_back({});
  m.halfedges.back().origin = origin;
  return static_cast<int>(m.halfedges.size()) - 1;
}

int add_edge(HalfEdgeMesh& m) {
  m.edges.push_back({});
  return static_cast<int>(m.edges.size()) - 1;
}

int add_face(HalfEdgeMesh& m) {
  m.faces.push_back({});
  return static_cast<int>(m.faces.size()) - 1;
}

/// Collapse's tests 2-5 (test 1, triangles, is around()'s).
bool collapse_allowed(const HalfEdgeMesh& m, const Around& n) {
  const auto hangs = [&](int x, int y) { return m.is_boundary(m.pair(x)) && m.is_boundary(m.pair(y)); };
  if (hangs(n.h1, n.h2) || (n.interior() && hangs(n.g1, n.g2))) return false;
  if (n.interior() && on_boundary(m, n.a) && on_boundary(m, n.b)) return false;
  const std::vector<int> ring_b = neighbours(m, n.b);
  for (const int x : neighbours(m, n.a))
    if (x != n.b && x != n.c && x != n.d && std::find(ring_b.begin(), ring_b.end(), x) != ring_b.end())
      return false;
  if (n.interior() && n.c == n.d) return false;  // a pillow
  if (n.interior()) {
    // A tetrahedron: the face across a -> c (o2's) and the one across c -> b (o1's) both have d.
    const int o2 = m.pair(n.h2), o1 = m.pair(n.h1);
    const auto third = [&](int x) {
      return m.is_boundary(x) || !is_triangle(m, x) ? -1 : m.origin(m.prev(x));
    };
    if (third(o2) == n.d && third(o1) == n.d) return false;
  }
  return true;
}

/// Joins the two outer half-edges x and y of a removed face's corner into one edge `kept`
/// (the removed edge's record goes).
void join(HalfEdgeMesh& m, int x, int y, int kept, int removed) {
  make_pair(m, x, y, kept);
  m.edges[removed] = {};
}

}  // namespace

bool flip_edge(HalfEdgeMesh& mesh, int e) {
  Around n;
  if (!around(mesh, e, n) || !n.interior() || n.c == n.d || joined(mesh, n.c, n.d)) return false;
  HalfEdgeMesh& m = mesh;
  // f0 = (d, c, a): h d -> c, h2 c -> a, g1 a -> d. f1 = (c, d, b): g c -> d, g2 d -> b, h1 b -> c.
  if (m.vertices[n.a].halfedge == n.h) m.vertices[n.a].halfedge = n.g1;
  if (m.vertices[n.b].halfedge == n.g) m.vertices[n.b].halfedge = n.h1;
  m.halfedges[n.h].origin = n.d, m.halfedges[n.g].origin = n.c;
  link_loop(m, n.h, n.h2, n.g1, n.f0);
  link_loop(m, n.g, n.g2, n.h1, n.f1);
  return true;
}

int split_edge(HalfEdgeMesh& mesh, int e) {
  Around n;
  if (!around(mesh, e, n)) return -1;
  HalfEdgeMesh& m = mesh;
  const int v = static_cast<int>(m.vertices.size());
  m.vertices.push_back({0.5 * (m.vertices[n.a].position + m.vertices[n.b].position), -1});
  // f0 = (a, m, c) and (m, b, c); h becomes a -> m, the new mc / cm join m to c.
  const int mc = add_halfedge(m, v), cm = add_halfedge(m, n.c), mb = add_halfedge(m, v);
  const int ma = add_halfedge(m, v);
  const int edge_mb = add_edge(m), edge_mc = add_edge(m);
  const int face_mbc = add_face(m);
  link_loop(m, n.h, mc, n.h2, n.f0);
  link_loop(m, mb, n.h1, cm, face_mbc);
  make_pair(m, mc, cm, edge_mc);
  make_pair(m, n.h, ma, e);
  make_pair(m, n.g, mb, edge_mb);  // g runs b -> m now
  m.vertices[v].halfedge = mb;
  if (n.interior()) {
    // f1 = (b, m, d) and (m, a, d).
    const int md = add_halfedge(m, v), dm = add_halfedge(m, n.d);
    const int edge_md = add_edge(m);
    const int face_mad = add_face(m);
    link_loop(m, n.g, md, n.g2, n.f1);
    link_loop(m, ma, n.g1, dm, face_mad);
    make_pair(m, md, dm, edge_md);
  } else {
    // The boundary loop ... -> g (b -> m) -> ma (m -> a) -> ...: m's outgoing boundary half-edge.
    const int after = m.next(n.g);
    m.halfedges[ma].face = -1;
    m.halfedges[n.g].next = ma, m.halfedges[ma].prev = n.g;
    m.halfedges[ma].next = after, m.halfedges[after].prev = ma;
    m.vertices[v].halfedge = ma;
  }
  return v;
}

int collapse_edge(HalfEdgeMesh& mesh, int e) {
  Around n;
  if (!around(mesh, e, n) || !collapse_allowed(mesh, n)) return -1;
  HalfEdgeMesh& m = mesh;
  int start = m.vertices[n.b].halfedge, h = start;
  std::vector<int> out_of_b;
  do {
    out_of_b.push_back(h);
    h = m.next(m.pair(h));
  } while (h != start);
  for (const int x : out_of_b) m.halfedges[x].origin = n.a;

  // a's new halfedge: a boundary one where there is one (its own, or b's), else a -> c.
  const int o1 = m.pair(n.h1), o2 = m.pair(n.h2);
  int keep = o2;
  for (const int x : {m.vertices[n.a].halfedge, m.vertices[n.b].halfedge})
    if (x != n.g && m.is_boundary(x)) keep = x;
  join(m, o1, o2, m.halfedges[n.h2].edge, m.halfedges[n.h1].edge);
  if (m.vertices[n.c].halfedge == n.h2) m.vertices[n.c].halfedge = o1;
  std::vector<int> removed = {n.h, n.h1, n.h2, n.g};
  if (n.interior()) {
    const int p1 = m.pair(n.g1), p2 = m.pair(n.g2);
    if (m.vertices[n.d].halfedge == n.g2) m.vertices[n.d].halfedge = p1;
    join(m, p1, p2, m.halfedges[n.g1].edge, m.halfedges[n.g2].edge);
    removed.insert(removed.end(), {n.g1, n.g2});
    m.faces[n.f1] = {};
  } else {
    // Close the boundary loop over g (b -> a): prev(g) now ends at a, where next(g) starts.
    const int before = m.prev(n.g), after = m.next(n.g);
    m.halfedges[before].next = after, m.halfedges[after].prev = before;
  }
  m.vertices[n.a].position = 0.5 * (m.vertices[n.a].position + m.vertices[n.b].position);
  m.vertices[n.a].halfedge = keep;
  m.vertices[n.b].halfedge = -1;
  m.faces[n.f0] = {};
  m.edges[e] = {};
  for (const int x : removed) m.halfedges[x] = {};
  return n.a;
}

}  // namespace gfxlab::meshes
