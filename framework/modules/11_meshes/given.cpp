// What contracts/meshes.h gives the student, defined by the framework: validate() and compact(). Student code
// may call what this file defines; it may call nothing else of the module's (cmake/StudentSymbols.cmake).
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "contracts/meshes.h"

namespace gfxlab::meshes {

namespace {

/// The problems found so far, at most kMaxProblems.
class Problems {
 public:
  static constexpr std::size_t kMaxProblems = 20;
  void add(const std::string& line) {
    if (lines_.size() < kMaxProblems) lines_.push_back(line);
  }
  bool full() const { return lines_.size() >= kMaxProblems; }
  std::vector<std::string> lines() && { return std::move(lines_); }

 private:
  std::vector<std::string> lines_;
};

std::string he(int h) {
  return "half-edge " + std::to_string(h);
}

bool in_range(int index, std::size_t size) {
  return index >= 0 && static_cast<std::size_t>(index) < size;
}

/// A removed half-edge (11.4): every field -1.
bool is_removed(const HalfEdge& e) {
  return e.pair == -1 && e.next == -1 && e.prev == -1 && e.face == -1 && e.origin == -1 && e.edge == -1;
}

/// Every index of every live element points into its array and at a live element (a half-edge's
/// face may be -1, the boundary); false when one does not (then the walks below would read outside
/// the arrays or into removed records, and are not made).
bool check_indices(const HalfEdgeMesh& m, Problems& p) {
  bool ok = true;
  const auto bad = [&](const std::string& line) {
    ok = false;
    p.add(line);
  };
  const std::size_t H = m.halfedges.size();
  const auto live_halfedge = [&](int h) { return in_range(h, H) && !is_removed(m.halfedges[h]); };
  const auto link = [&](const std::string& what, const std::string& field, int h) {
    if (!in_range(h, H))
      bad(what + ": " + field + " " + std::to_string(h) + " out of range");
    else if (is_removed(m.halfedges[h]))
      bad(what + ": " + field + " names removed " + he(h));
  };
  for (std::size_t h = 0; h < H; ++h) {
    const HalfEdge& e = m.halfedges[h];
    if (is_removed(e)) continue;
    const std::string what = he(static_cast<int>(h));
    link(what, "pair", e.pair);
    link(what, "next", e.next);
    link(what, "prev", e.prev);
    if (!in_range(e.origin, m.vertices.size()))
      bad(what + ": origin " + std::to_string(e.origin) + " out of range");
    if (!in_range(e.edge, m.edges.size()))
      bad(what + ": edge " + std::to_string(e.edge) + " out of range");
    else if (m.edges[e.edge].halfedge == -1)
      bad(what + ": edge " + std::to_string(e.edge) + " is removed");
    if (e.face != -1 && !in_range(e.face, m.faces.size()))
      bad(what + ": face " + std::to_string(e.face) + " out of range (-1 is the boundary)");
    else if (e.face != -1 && m.faces[e.face].halfedge == -1)
      bad(what + ": face " + std::to_string(e.face) + " is removed");
  }
  for (std::size_t v = 0; v < m.vertices.size(); ++v)
    if (m.vertices[v].halfedge != -1 && !live_halfedge(m.vertices[v].halfedge))
      bad("vertex " + std::to_string(v) + ": halfedge out of range or removed");
  for (std::size_t e = 0; e < m.edges.size(); ++e)
    if (m.edges[e].halfedge != -1 && !live_halfedge(m.edges[e].halfedge))
      bad("edge " + std::to_string(e) + ": halfedge out of range or removed");
  for (std::size_t f = 0; f < m.faces.size(); ++f)
    if (m.faces[f].halfedge != -1 && !live_halfedge(m.faces[f].halfedge))
      bad("face " + std::to_string(f) + ": halfedge out of range or removed");
  return ok;
}

/// pair, prev and next, and the edges, half-edge by half-edge.
void check_links(const HalfEdgeMesh& m, Problems& p) {
  for (int h = 0; h < static_cast<int>(m.halfedges.size()) && !p.full(); ++h) {
    const HalfEdge& e = m.halfedges[h];
    if (is_removed(e)) continue;
    if (e.pair == h) p.add(he(h) + " is its own pair");
    if (m.pair(e.pair) != h) p.add(he(h) + ": pair(pair(h)) is not h");
    if (m.origin(e.pair) != m.destination(h)) p.add(he(h) + ": its pair does not run back along it");
    if (m.halfedges[e.pair].edge != e.edge) p.add(he(h) + ": its pair names another edge");
    const int named = m.edges[e.edge].halfedge;
    if (named != h && named != e.pair) p.add(he(h) + ": its edge's halfedge is neither it nor its pair");
    if (m.prev(e.next) != h) p.add(he(h) + ": prev(next(h)) is not h");
    if (m.halfedges[e.next].face != e.face) p.add(he(h) + ": next(h) bounds another face");
  }
  for (std::size_t e = 0; e < m.edges.size() && !p.full(); ++e) {
    const int h = m.edges[e].halfedge;
    if (h != -1 && m.halfedges[h].edge != static_cast<int>(e))
      p.add("edge " + std::to_string(e) + ": its halfedge names another edge");
  }
}

/// Each face and each boundary loop is one next cycle of at least 3; every half-edge is on one.
void check_cycles(const HalfEdgeMesh& m, Problems& p) {
  const int H = static_cast<int>(m.halfedges.size());
  std::vector<int> cycle_of(m.halfedges.size(), -1);
  const auto walk = [&](int start, int face, int id, const std::string& what) {
    int length = 0, h = start;
    do {
      if (cycle_of[h] >= 0) {
        p.add(what + ": its next cycle meets " + he(h) + " twice or another cycle's");
        return;
      }
      if (m.halfedges[h].face != face) p.add(what + ": " + he(h) + " on its cycle bounds another face");
      cycle_of[h] = id;
      ++length;
      h = m.next(h);
    } while (h != start && length <= H);
    if (h != start) p.add(what + ": next does not return to its start");
    if (length < 3) p.add(what + ": a cycle of " + std::to_string(length) + " half-edges");
  };
  for (int f = 0; f < static_cast<int>(m.faces.size()) && !p.full(); ++f)
    if (m.faces[f].halfedge != -1) walk(m.faces[f].halfedge, f, f, "face " + std::to_string(f));
  int loops = 0;
  for (int h = 0; h < H && !p.full(); ++h)
    if (cycle_of[h] < 0 && m.halfedges[h].face == -1 && !is_removed(m.halfedges[h]))
      walk(h, -1, static_cast<int>(m.faces.size()) + loops++, "boundary loop at " + he(h));
  for (int h = 0; h < H && !p.full(); ++h)
    if (cycle_of[h] < 0 && !is_removed(m.halfedges[h])) p.add(he(h) + " is on no face's cycle (an orphan)");
}

/// Each vertex's outgoing half-edges are one cycle of h = next(pair(h)) from its halfedge, with at
/// most one boundary half-edge, which is its halfedge.
void check_vertex_stars(const HalfEdgeMesh& m, Problems& p) {
  std::vector<int> outgoing(m.vertices.size(), 0), boundary(m.vertices.size(), 0);
  for (const HalfEdge& e : m.halfedges) {
    if (is_removed(e)) continue;
    ++outgoing[e.origin];
    if (e.face == -1) ++boundary[e.origin];
  }
  for (int v = 0; v < static_cast<int>(m.vertices.size()) && !p.full(); ++v) {
    const std::string what = "vertex " + std::to_string(v);
    const int start = m.vertices[v].halfedge;
    if (start < 0) {
      if (outgoing[v] > 0) p.add(what + ": halfedge -1 but " + std::to_string(outgoing[v]) + " start there");
      continue;
    }
    if (m.origin(start) != v) p.add(what + ": its halfedge does not start at it");
    if (boundary[v] > 1)
      p.add(what + ": " + std::to_string(boundary[v]) + " boundary half-edges start there");
    if (boundary[v] >= 1 && m.halfedges[start].face != -1)
      p.add(what + ": on a boundary, but its halfedge is not the boundary one");
    int steps = 0, h = start;
    do {
      ++steps;
      h = m.next(m.pair(h));
    } while (h != start && steps <= outgoing[v] && m.origin(h) == v);
    if (h != start || steps != outgoing[v])
      p.add(what + ": the walk around it meets " + std::to_string(steps) + " of its " +
            std::to_string(outgoing[v]) + " outgoing half-edges");
  }
}

/// Every position is finite.
void check_positions(const HalfEdgeMesh& m, Problems& p) {
  for (std::size_t v = 0; v < m.vertices.size(); ++v) {
    const Vec3 q = m.vertices[v].position;
    if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z))
      p.add("vertex " + std::to_string(v) + ": position not finite");
  }
}

/// New numbers for the kept records (-1 for the dropped ones), in order.
std::vector<int> renumbering(std::size_t count, const std::function<bool(std::size_t)>& kept) {
  std::vector<int> number(count, -1);
  int next = 0;
  for (std::size_t i = 0; i < count; ++i)
    if (kept(i)) number[i] = next++;
  return number;
}

int renumbered(const std::vector<int>& number, int i) {
  return i < 0 ? -1 : number[i];
}

}  // namespace

HalfEdgeMesh compact(const HalfEdgeMesh& mesh) {
  const std::vector<int> vertex =
      renumbering(mesh.vertices.size(), [&](std::size_t v) { return mesh.vertices[v].halfedge != -1; });
  const std::vector<int> edge =
      renumbering(mesh.edges.size(), [&](std::size_t e) { return mesh.edges[e].halfedge != -1; });
  const std::vector<int> face =
      renumbering(mesh.faces.size(), [&](std::size_t f) { return mesh.faces[f].halfedge != -1; });
  const std::vector<int> halfedge =
      renumbering(mesh.halfedges.size(), [&](std::size_t h) { return !is_removed(mesh.halfedges[h]); });
  HalfEdgeMesh out;
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
    if (vertex[v] >= 0)
      out.vertices.push_back({mesh.vertices[v].position, renumbered(halfedge, mesh.vertices[v].halfedge)});
  for (std::size_t e = 0; e < mesh.edges.size(); ++e)
    if (edge[e] >= 0) out.edges.push_back({renumbered(halfedge, mesh.edges[e].halfedge)});
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    if (face[f] >= 0) out.faces.push_back({renumbered(halfedge, mesh.faces[f].halfedge)});
  for (std::size_t h = 0; h < mesh.halfedges.size(); ++h) {
    if (halfedge[h] < 0) continue;
    const HalfEdge& e = mesh.halfedges[h];
    out.halfedges.push_back({renumbered(halfedge, e.pair), renumbered(halfedge, e.next),
                             renumbered(halfedge, e.prev), renumbered(face, e.face),
                             renumbered(vertex, e.origin), renumbered(edge, e.edge)});
  }
  return out;
}

std::vector<std::string> validate(const HalfEdgeMesh& mesh) {
  Problems problems;
  check_positions(mesh, problems);
  if (check_indices(mesh, problems)) {  // the walks below read in-range indices only
    check_links(mesh, problems);
    check_cycles(mesh, problems);
    check_vertex_stars(mesh, problems);
  }
  return std::move(problems).lines();
}

}  // namespace gfxlab::meshes
