// Module 11's references (truth.h): the contract's rules again, from the face list, by sorting, maps
// and union-find (no hash map, no half-edge mesh).
#include "modules/11_meshes/truth.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <tuple>
#include <utility>

#include <glm/geometric.hpp>

namespace gfxlab::meshes {

namespace {

using DirectedEdge = std::pair<int, int>;  // a -> b, in a face's order

/// A face's corner at a vertex: the vertex after it in the face (next) and the one before (prev).
struct FaceCorner {
  int next = -1, prev = -1;
};

/// Disjoint sets over 0 .. size - 1, by parent links with path halving.
struct UnionFind {
  explicit UnionFind(int size) : parent(static_cast<std::size_t>(size)) {
    std::iota(parent.begin(), parent.end(), 0);
  }
  int root(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void join(int a, int b) { parent[root(a)] = root(b); }
  std::vector<int> parent;
};

int count(const std::vector<Vec3>& positions) {
  return static_cast<int>(positions.size());
}

// ---- weld -------------------------------------------------------------------------------------------

/// A coordinate with -0.0 made 0.0, so that equal coordinates are equal keys.
double plain(double c) {
  return c == 0.0 ? 0.0 : c;
}

std::array<double, 3> exact_key(const Vec3& p) {
  return {plain(p.x), plain(p.y), plain(p.z)};
}

/// Appends a vertex with `corner`'s position and attributes; returns its number.
int add_vertex(IndexedMesh& mesh, const Corner& corner) {
  mesh.positions.push_back(corner.position);
  mesh.normals.push_back(corner.normal);
  mesh.uvs.push_back(corner.uv);
  mesh.colors.push_back(corner.color);
  return count(mesh.positions) - 1;
}

/// Tolerance 0: each corner's vertex, from the corners sorted by position (ties by soup order), the
/// runs of equal positions numbered in the order of their first corner.
std::vector<int> exact_vertices(const std::vector<Corner>& soup, IndexedMesh& mesh) {
  std::vector<int> order(soup.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&soup](int i, int j) {
    const auto ki = exact_key(soup[i].position), kj = exact_key(soup[j].position);
    return ki != kj ? ki < kj : i < j;
  });
  std::vector<int> run_of(soup.size());
  int runs = 0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (k > 0 && exact_key(soup[order[k]].position) != exact_key(soup[order[k - 1]].position)) ++runs;
    run_of[order[k]] = runs;
  }
  std::vector<int> vertex_of_run(order.size(), -1), vertex_of(soup.size());
  for (std::size_t i = 0; i < soup.size(); ++i) {
    int& v = vertex_of_run[run_of[i]];
    if (v < 0) v = add_vertex(mesh, soup[i]);
    vertex_of[i] = v;
  }
  return vertex_of;
}

/// Tolerance > 0: each corner against every vertex made so far, the lowest within tolerance.
std::vector<int> near_vertices(const std::vector<Corner>& soup, double tolerance, IndexedMesh& mesh) {
  std::vector<int> vertex_of(soup.size());
  for (std::size_t i = 0; i < soup.size(); ++i) {
    int found = -1;
    for (int v = 0; v < count(mesh.positions) && found < 0; ++v)
      if (glm::length(soup[i].position - mesh.positions[v]) <= tolerance) found = v;
    vertex_of[i] = found >= 0 ? found : add_vertex(mesh, soup[i]);
  }
  return vertex_of;
}

// ---- the faces around a vertex ----------------------------------------------------------------------

/// Every vertex's corners, face by face.
std::vector<std::vector<FaceCorner>> corners_by_vertex(const IndexedMesh& mesh) {
  std::vector<std::vector<FaceCorner>> corners(mesh.positions.size());
  for (const std::vector<int>& face : mesh.faces) {
    const std::size_t m = face.size();
    for (std::size_t k = 0; k < m; ++k)
      corners[face[k]].push_back({face[(k + 1) % m], face[(k + m - 1) % m]});
  }
  return corners;
}

/// v's corners, face by face (one pass over the face list).
std::vector<FaceCorner> corners_at(const IndexedMesh& mesh, int v) {
  std::vector<FaceCorner> corners;
  for (const std::vector<int>& face : mesh.faces) {
    const std::size_t m = face.size();
    for (std::size_t k = 0; k < m; ++k)
      if (face[k] == v) corners.push_back({face[(k + 1) % m], face[(k + m - 1) % m]});
  }
  return corners;
}

/// How many fans the corners make: groups of corners linked through a shared neighbour (two faces at
/// the vertex that share a neighbour share the edge to it).
int fan_count(const std::vector<FaceCorner>& corners) {
  std::vector<int> neighbours;
  for (const FaceCorner& c : corners) neighbours.insert(neighbours.end(), {c.next, c.prev});
  std::sort(neighbours.begin(), neighbours.end());
  neighbours.erase(std::unique(neighbours.begin(), neighbours.end()), neighbours.end());
  const auto local = [&neighbours](int x) {
    return static_cast<int>(std::lower_bound(neighbours.begin(), neighbours.end(), x) - neighbours.begin());
  };
  UnionFind groups(static_cast<int>(neighbours.size()));
  for (const FaceCorner& c : corners) groups.join(local(c.next), local(c.prev));
  int fans = 0;
  for (int i = 0; i < static_cast<int>(neighbours.size()); ++i) fans += groups.root(i) == i;
  return fans;
}

// ---- defects ------------------------------------------------------------------------------------------

/// Step 1: each face on its own.
std::optional<ReferenceDefect> face_defect(const IndexedMesh& mesh) {
  for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f) {
    const std::vector<int>& face = mesh.faces[f];
    if (face.size() < 3) return ReferenceDefect{Defect::FaceTooSmall, f};
    for (auto corner = face.begin(); corner != face.end(); ++corner) {
      if (*corner < 0 || *corner >= count(mesh.positions))
        return ReferenceDefect{Defect::VertexOutOfRange, f, *corner};
      if (std::find(face.begin(), corner, *corner) != corner)
        return ReferenceDefect{Defect::RepeatedVertex, f, *corner};
    }
  }
  return std::nullopt;
}

/// Step 2: each face's edges against the faces before it.
std::optional<ReferenceDefect> edge_defect(const IndexedMesh& mesh) {
  std::map<DirectedEdge, int> faces_on;  // the undirected edge, smaller vertex first
  std::set<DirectedEdge> runs;           // the face edges met so far
  for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f) {
    const std::vector<int>& face = mesh.faces[f];
    for (std::size_t k = 0; k < face.size(); ++k) {
      const int a = face[k], b = face[(k + 1) % face.size()];
      int& faces = faces_on[{std::min(a, b), std::max(a, b)}];
      if (faces == 2) return ReferenceDefect{Defect::EdgeWithManyFaces, f, a, b};
      if (!runs.insert({a, b}).second) return ReferenceDefect{Defect::OppositeOrientation, f, a, b};
      ++faces;
    }
  }
  return std::nullopt;
}

/// Step 3: the first vertex whose faces make more than one fan.
std::optional<ReferenceDefect> vertex_defect(const IndexedMesh& mesh) {
  const std::vector<std::vector<FaceCorner>> corners = corners_by_vertex(mesh);
  for (int v = 0; v < count(mesh.positions); ++v)
    if (fan_count(corners[v]) > 1) return ReferenceDefect{Defect::HourglassVertex, -1, v};
  return std::nullopt;
}

// ---- boundaries -----------------------------------------------------------------------------------------

/// Each boundary half-edge as origin -> destination: b -> a for a face edge a -> b no face runs back.
std::map<int, int> boundary_half_edges(const IndexedMesh& mesh) {
  std::set<DirectedEdge> runs;
  for (const std::vector<int>& face : mesh.faces)
    for (std::size_t k = 0; k < face.size(); ++k) runs.insert({face[k], face[(k + 1) % face.size()]});
  std::map<int, int> boundary;
  for (const auto& [a, b] : runs)
    if (!runs.count({b, a})) boundary[b] = a;
  return boundary;
}

}  // namespace

IndexedMesh reference_weld(const std::vector<Corner>& soup, double tolerance) {
  IndexedMesh mesh;
  const std::vector<int> vertex_of =
      tolerance > 0 ? near_vertices(soup, tolerance, mesh) : exact_vertices(soup, mesh);
  for (std::size_t t = 0; t + 2 < soup.size(); t += 3) {
    const int a = vertex_of[t], b = vertex_of[t + 1], c = vertex_of[t + 2];
    if (a != b && b != c && c != a) mesh.faces.push_back({a, b, c});
  }
  return mesh;
}

std::optional<ReferenceDefect> reference_defect(const IndexedMesh& mesh) {
  if (auto defect = face_defect(mesh)) return defect;
  if (auto defect = edge_defect(mesh)) return defect;
  return vertex_defect(mesh);
}

std::vector<int> reference_one_ring(const IndexedMesh& mesh, int v) {
  const std::vector<FaceCorner> corners = corners_at(mesh, v);
  if (corners.empty()) return {};
  std::map<int, int> after;  // neighbour x -> the n of the corner whose p is x
  std::set<int> nexts;
  for (const FaceCorner& c : corners) after[c.prev] = c.next, nexts.insert(c.next);
  int start = after.begin()->first;  // inside: the smallest neighbour
  for (const auto& [prev, next] : after)
    if (!nexts.count(prev)) start = prev;  // on a boundary: the p that is no corner's n
  std::vector<int> ring{start};
  for (auto at = after.find(start); at != after.end() && at->second != start; at = after.find(at->second)) {
    if (ring.size() > corners.size()) break;  // not a fan (a defect): no endless walk
    ring.push_back(at->second);
  }
  return ring;
}

std::vector<std::vector<int>> reference_boundary_loops(const IndexedMesh& mesh) {
  const std::map<int, int> boundary = boundary_half_edges(mesh);
  std::set<int> seen;
  std::vector<std::vector<int>> loops;
  for (const auto& [origin, destination] : boundary) {  // ascending, so each loop from its smallest
    if (seen.count(origin)) continue;
    std::vector<int> loop;
    for (int u = origin; seen.insert(u).second; u = boundary.at(u)) loop.push_back(u);
    loops.push_back(loop);
  }
  return loops;
}

Topology reference_topology(const IndexedMesh& mesh) {
  Topology t;
  std::vector<char> in_face(mesh.positions.size(), 0);
  std::set<DirectedEdge> edges;  // smaller vertex first
  UnionFind pieces(count(mesh.positions));
  for (const std::vector<int>& face : mesh.faces)
    for (std::size_t k = 0; k < face.size(); ++k) {
      const int a = face[k], b = face[(k + 1) % face.size()];
      in_face[a] = 1;
      edges.insert({std::min(a, b), std::max(a, b)});
      pieces.join(a, b);
    }
  for (int v = 0; v < count(mesh.positions); ++v) {
    (in_face[v] ? t.vertices : t.isolated_vertices) += 1;
    t.components += in_face[v] && pieces.root(v) == v;
  }
  t.edges = static_cast<int>(edges.size());
  t.faces = static_cast<int>(mesh.faces.size());
  t.boundary_loops = static_cast<int>(reference_boundary_loops(mesh).size());
  t.euler_characteristic = t.vertices - t.edges + t.faces;
  t.genus = (2 * t.components - t.euler_characteristic - t.boundary_loops) / 2;
  return t;
}

std::vector<Vec3> reference_vertex_normals(const IndexedMesh& mesh) {
  const std::size_t n = mesh.positions.size();
  std::vector<Vec3> sum(n, Vec3(0.0)), widest(n, Vec3(0.0));
  std::vector<double> widest_angle(n, -1.0);
  for (const std::vector<int>& face : mesh.faces) {
    const std::size_t m = face.size();
    for (std::size_t k = 0; k < m; ++k) {
      const int v = face[k];
      const Vec3 p = mesh.positions[v];
      const Vec3 a = mesh.positions[face[(k + 1) % m]] - p, b = mesh.positions[face[(k + m - 1) % m]] - p;
      const Vec3 c = glm::cross(a, b);
      const double length = glm::length(c);
      if (!(length > 0.0)) continue;
      const double angle = std::atan2(length, glm::dot(a, b));
      sum[v] += angle * (c / length);
      if (angle > widest_angle[v]) widest_angle[v] = angle, widest[v] = c / length;
    }
  }
  std::vector<Vec3> normals(n, Vec3(0.0, 0.0, 1.0));
  for (std::size_t v = 0; v < n; ++v) {
    if (widest_angle[v] < 0.0) continue;
    const double length = glm::length(sum[v]);
    normals[v] = length > 1e-12 ? sum[v] / length : widest[v];
  }
  return normals;
}

// ---- local operations -------------------------------------------------------------------------------

namespace {

/// The face list's directed edges, each with its face, and each vertex's neighbours.
struct FaceListEdges {
  explicit FaceListEdges(const IndexedMesh& mesh) : neighbours(mesh.positions.size()) {
    for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f) {
      const std::vector<int>& face = mesh.faces[f];
      for (std::size_t k = 0; k < face.size(); ++k) {
        const int u = face[k], v = face[(k + 1) % face.size()];
        face_of[{u, v}] = f;
        neighbours[u].insert(v);
        neighbours[v].insert(u);
      }
    }
  }
  int face(int u, int v) const {
    const auto it = face_of.find({u, v});
    return it == face_of.end() ? -1 : it->second;
  }
  bool boundary_edge(int u, int v) const { return (face(u, v) < 0) != (face(v, u) < 0); }
  bool on_boundary(int v) const {
    for (const int x : neighbours[v])
      if (boundary_edge(v, x)) return true;
    return false;
  }
  std::map<DirectedEdge, int> face_of;
  std::vector<std::set<int>> neighbours;
};

/// The vertex of triangle `face` that is neither u nor v.
int third_vertex(const std::vector<int>& face, int u, int v) {
  for (const int x : face)
    if (x != u && x != v) return x;
  return -1;
}

int reference_flip(IndexedMesh& mesh, const FaceListEdges& edges, int a, int b) {
  const int f0 = edges.face(a, b), f1 = edges.face(b, a);
  if (f1 < 0) return 1;
  if (mesh.faces[f0].size() != 3 || mesh.faces[f1].size() != 3) return 2;
  const int c = third_vertex(mesh.faces[f0], a, b), d = third_vertex(mesh.faces[f1], a, b);
  if (c == d || edges.neighbours[c].count(d)) return 3;
  mesh.faces[f0] = {d, c, a};
  mesh.faces[f1] = {c, d, b};
  return 0;
}

int reference_split(IndexedMesh& mesh, const FaceListEdges& edges, int a, int b) {
  const int f0 = edges.face(a, b), f1 = edges.face(b, a);
  if (mesh.faces[f0].size() != 3 || (f1 >= 0 && mesh.faces[f1].size() != 3)) return 1;
  const int m = count(mesh.positions);
  mesh.positions.push_back(0.5 * (mesh.positions[a] + mesh.positions[b]));
  const int c = third_vertex(mesh.faces[f0], a, b);
  mesh.faces[f0] = {a, m, c};
  mesh.faces.push_back({m, b, c});
  if (f1 >= 0) {
    const int d = third_vertex(mesh.faces[f1], a, b);
    mesh.faces[f1] = {b, m, d};
    mesh.faces.push_back({m, a, d});
  }
  return 0;
}

int reference_collapse(IndexedMesh& mesh, const FaceListEdges& edges, int a, int b) {
  const int f0 = edges.face(a, b), f1 = edges.face(b, a);
  if (mesh.faces[f0].size() != 3 || (f1 >= 0 && mesh.faces[f1].size() != 3)) return 1;
  const int c = third_vertex(mesh.faces[f0], a, b), d = f1 >= 0 ? third_vertex(mesh.faces[f1], a, b) : -1;
  const auto hangs = [&](int x) { return edges.boundary_edge(a, x) && edges.boundary_edge(b, x); };
  if (hangs(c) || (f1 >= 0 && hangs(d))) return 2;
  if (f1 >= 0 && edges.on_boundary(a) && edges.on_boundary(b)) return 3;
  for (const int x : edges.neighbours[a])
    if (x != b && x != c && x != d && edges.neighbours[b].count(x)) return 4;
  if (f1 >= 0) {
    const int across_ac = edges.face(a, c), across_cb = edges.face(c, b);
    const auto has_d = [&](int f) {  // f is the triangle of the edge and d
      return f >= 0 && mesh.faces[f].size() == 3 &&
             std::find(mesh.faces[f].begin(), mesh.faces[f].end(), d) != mesh.faces[f].end();
    };
    if (c == d || (has_d(across_ac) && has_d(across_cb))) return 5;
  }
  mesh.positions[a] = 0.5 * (mesh.positions[a] + mesh.positions[b]);
  mesh.faces[f0].clear();
  if (f1 >= 0) mesh.faces[f1].clear();
  for (std::vector<int>& face : mesh.faces) std::replace(face.begin(), face.end(), b, a);
  return 0;
}

}  // namespace

int reference_operation(IndexedMesh& mesh, Operation op, int a, int b) {
  const FaceListEdges edges(mesh);
  if (edges.face(a, b) < 0) std::swap(a, b);
  if (edges.face(a, b) < 0) return -1;
  switch (op) {
    case Operation::Flip:
      return reference_flip(mesh, edges, a, b);
    case Operation::Split:
      return reference_split(mesh, edges, a, b);
    case Operation::Collapse:
      return reference_collapse(mesh, edges, a, b);
  }
  return -1;
}

// ---- Loop subdivision ------------------------------------------------------------------------------

namespace {

/// Each vertex's neighbours, and among them the other ends of its sharp edges.
struct SharpRings {
  std::vector<std::set<int>> neighbours, sharp;
};

SharpRings sharp_rings(const IndexedMesh& mesh, const std::vector<std::pair<int, int>>& edges,
                       const LoopOptions& options) {
  const FaceListEdges directed(mesh);
  SharpRings rings{std::vector<std::set<int>>(mesh.positions.size()),
                   std::vector<std::set<int>>(mesh.positions.size())};
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const auto [a, b] = edges[e];
    rings.neighbours[a].insert(b);
    rings.neighbours[b].insert(a);
    const bool crease = e < options.creases.size() && options.creases[e];
    if (crease || directed.boundary_edge(a, b)) {
      rings.sharp[a].insert(b);
      rings.sharp[b].insert(a);
    }
  }
  return rings;
}

double loop_beta(LoopWeights weights, int n) {
  if (weights == LoopWeights::Warren) return n == 3 ? 3.0 / 16.0 : 3.0 / (8.0 * n);
  const double w = 3.0 / 8.0 + std::cos(2.0 * 3.14159265358979323846 / n) / 4.0;
  return (5.0 / 8.0 - w * w) / n;
}

Vec3 sum_of(const IndexedMesh& mesh, const std::set<int>& vertices) {
  Vec3 sum(0.0);
  for (const int v : vertices) sum += mesh.positions[v];
  return sum;
}

/// The left eigenvector for eigenvalue 1 of a row-stochastic matrix whose other eigenvalues are
/// smaller in size, by power iteration (x <- x S) from the first unit vector.
std::vector<double> left_fixed_vector(const std::vector<std::vector<double>>& S) {
  std::vector<double> x(S.size(), 0.0);
  x[0] = 1.0;
  for (int step = 0; step < 2000; ++step) {
    std::vector<double> y(S.size(), 0.0);
    for (std::size_t i = 0; i < S.size(); ++i)
      for (std::size_t j = 0; j < S.size(); ++j) y[j] += x[i] * S[i][j];
    x = y;
  }
  return x;
}

/// The subdivision matrix of a smooth vertex of valence n on (v, r_1 .. r_n): row 0 its even rule,
/// row i the odd rule of the edge v-r_i (3/8 v + 3/8 r_i + 1/8 r_(i-1) + 1/8 r_(i+1)).
std::vector<std::vector<double>> smooth_matrix(int n, double beta) {
  std::vector<std::vector<double>> S(n + 1, std::vector<double>(n + 1, 0.0));
  S[0][0] = 1.0 - n * beta;
  for (int i = 1; i <= n; ++i) {
    S[0][i] = beta;
    S[i][0] = 3.0 / 8.0;
    S[i][i] += 3.0 / 8.0;
    S[i][1 + (i % n)] += 1.0 / 8.0;
    S[i][1 + ((i + n - 2) % n)] += 1.0 / 8.0;
  }
  return S;
}

}  // namespace

IndexedMesh reference_loop_subdivide(const IndexedMesh& mesh, const std::vector<std::pair<int, int>>& edges,
                                     const LoopOptions& options) {
  const SharpRings rings = sharp_rings(mesh, edges, options);
  const FaceListEdges directed(mesh);
  const int V = count(mesh.positions);
  IndexedMesh out;
  for (int v = 0; v < V; ++v) {
    const int n = static_cast<int>(rings.neighbours[v].size()),
              sharp = static_cast<int>(rings.sharp[v].size());
    const Vec3 p = mesh.positions[v];
    if (n == 0 || sharp > 2) {
      out.positions.push_back(p);
    } else if (sharp == 2) {
      out.positions.push_back(0.75 * p + 0.125 * sum_of(mesh, rings.sharp[v]));
    } else {
      const double b = loop_beta(options.weights, n);
      out.positions.push_back((1.0 - n * b) * p + b * sum_of(mesh, rings.neighbours[v]));
    }
  }
  std::map<DirectedEdge, int> odd;
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const auto [a, b] = edges[e];
    odd[{a, b}] = odd[{b, a}] = V + static_cast<int>(e);
    const Vec3 pa = mesh.positions[a], pb = mesh.positions[b];
    if (rings.sharp[a].count(b)) {
      out.positions.push_back(0.5 * (pa + pb));
      continue;
    }
    const int c = third_vertex(mesh.faces[directed.face(a, b)], a, b);
    const int d = third_vertex(mesh.faces[directed.face(b, a)], a, b);
    out.positions.push_back(0.375 * (pa + pb) + 0.125 * (mesh.positions[c] + mesh.positions[d]));
  }
  for (const std::vector<int>& f : mesh.faces) {
    const int m01 = odd.at({f[0], f[1]}), m12 = odd.at({f[1], f[2]}), m20 = odd.at({f[2], f[0]});
    out.faces.insert(out.faces.end(),
                     {{f[0], m01, m20}, {f[1], m12, m01}, {f[2], m20, m12}, {m01, m12, m20}});
  }
  return out;
}

std::vector<Vec3> reference_limit_positions(const IndexedMesh& mesh,
                                            const std::vector<std::pair<int, int>>& edges,
                                            const LoopOptions& options) {
  const SharpRings rings = sharp_rings(mesh, edges, options);
  // The B-spline rules on (v, s_1, s_2): v' = 3/4 v + 1/8 (s_1 + s_2), s_i' = 1/2 (v + s_i).
  const std::vector<double> crease =
      left_fixed_vector({{0.75, 0.125, 0.125}, {0.5, 0.5, 0.0}, {0.5, 0.0, 0.5}});
  std::vector<Vec3> limit;
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const int n = static_cast<int>(rings.neighbours[v].size()),
              sharp = static_cast<int>(rings.sharp[v].size());
    const Vec3 p = mesh.positions[v];
    if (n == 0 || sharp > 2) {
      limit.push_back(p);
    } else if (sharp == 2) {
      limit.push_back(crease[0] * p + crease[1] * sum_of(mesh, rings.sharp[v]));
    } else {
      const std::vector<double> l = left_fixed_vector(smooth_matrix(n, loop_beta(options.weights, n)));
      limit.push_back(l[0] * p + l[1] * sum_of(mesh, rings.neighbours[v]));
    }
  }
  return limit;
}

// ---- simplification ---------------------------------------------------------------------------------

namespace {

using Quadric4 = std::array<std::array<double, 4>, 4>;

void add_plane(Quadric4& q, const Vec3& n, const Vec3& on_plane) {
  const double p[4] = {n.x, n.y, n.z, -glm::dot(n, on_plane)};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) q[i][j] += p[i] * p[j];
}

Quadric4 sum_of(const Quadric4& a, const Quadric4& b) {
  Quadric4 s{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) s[i][j] = a[i][j] + b[i][j];
  return s;
}

double quadric_error(const Quadric4& q, const Vec3& x) {
  const double p[4] = {x.x, x.y, x.z, 1.0};
  double e = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) e += p[i] * q[i][j] * p[j];
  return e;
}

/// The minimiser of x^T Q x by Cramer's rule on A x = -b, or the best of a, b and their midpoint
/// when |det A| is at most 1e-12 (trace A / 3)^3; with its error.
std::pair<double, Vec3> reference_best_point(const Quadric4& q, const Vec3& a, const Vec3& b) {
  const auto det3 = [](const double m[3][3]) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  double A[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) A[i][j] = q[i][j];
  const double det = det3(A), scale = (A[0][0] + A[1][1] + A[2][2]) / 3.0;
  if (std::abs(det) > 1e-12 * scale * scale * scale) {
    double x[3];
    for (int k = 0; k < 3; ++k) {
      double M[3][3];
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) M[i][j] = j == k ? -q[i][3] : A[i][j];
      x[k] = det3(M) / det;
    }
    const Vec3 p(x[0], x[1], x[2]);
    return {quadric_error(q, p), p};
  }
  std::pair<double, Vec3> best{quadric_error(q, a), a};
  for (const Vec3& p : {b, 0.5 * (a + b)})
    if (const double e = quadric_error(q, p); e < best.first) best = {e, p};
  return best;
}

std::vector<Quadric4> reference_quadrics(const IndexedMesh& mesh) {
  std::vector<Quadric4> q(mesh.positions.size(), Quadric4{});
  const FaceListEdges edges(mesh);
  for (const std::vector<int>& f : mesh.faces) {
    if (f.size() != 3) continue;
    const Vec3 a = mesh.positions[f[0]], b = mesh.positions[f[1]], c = mesh.positions[f[2]];
    const Vec3 n = glm::cross(b - a, c - a);
    if (glm::length(n) == 0) continue;
    for (const int v : f) add_plane(q[v], glm::normalize(n), a);
    for (int k = 0; k < 3; ++k) {
      const int u = f[k], w = f[(k + 1) % 3];
      if (edges.face(w, u) >= 0) continue;  // interior edge
      const Vec3 side = glm::cross(mesh.positions[w] - mesh.positions[u], glm::normalize(n));
      if (glm::length(side) == 0) continue;
      add_plane(q[u], glm::normalize(side), mesh.positions[u]);
      add_plane(q[w], glm::normalize(side), mesh.positions[u]);
    }
  }
  return q;
}

/// Whether moving u and v to x turns a face that stays (one with u or v but not both) to face the
/// other way or to no way (its normal's dot with the old one at most 0); faces of zero area before
/// are not tested.
bool folds_over(const IndexedMesh& m, int u, int v, const Vec3& x) {
  for (const std::vector<int>& f : m.faces) {
    if (f.size() != 3) continue;
    const bool has_u = std::count(f.begin(), f.end(), u) > 0, has_v = std::count(f.begin(), f.end(), v) > 0;
    if (has_u == has_v) continue;  // untouched, or one of the edge's own faces
    const Vec3 a = m.positions[f[0]], b = m.positions[f[1]], c = m.positions[f[2]];
    const Vec3 before = glm::cross(b - a, c - a);
    if (glm::length(before) == 0) continue;
    const auto moved = [&](int w) { return w == u || w == v ? x : m.positions[w]; };
    const Vec3 after = glm::cross(moved(f[1]) - moved(f[0]), moved(f[2]) - moved(f[0]));
    if (!(glm::dot(before, after) > 0)) return true;
  }
  return false;
}

}  // namespace

IndexedMesh reference_simplify(const IndexedMesh& mesh, int target_faces) {
  IndexedMesh m = mesh;
  std::vector<Quadric4> q = reference_quadrics(m);
  const auto live_faces = [&] {
    return static_cast<int>(
        std::count_if(m.faces.begin(), m.faces.end(), [](const auto& f) { return !f.empty(); }));
  };
  while (live_faces() > target_faces) {
    std::set<DirectedEdge> undirected;
    for (const std::vector<int>& f : m.faces)
      for (std::size_t k = 0; k < f.size(); ++k) undirected.insert(std::minmax(f[k], f[(k + 1) % f.size()]));
    std::vector<std::tuple<double, DirectedEdge, Vec3>> candidates;
    for (const DirectedEdge& e : undirected) {
      const auto [cost, x] =
          reference_best_point(sum_of(q[e.first], q[e.second]), m.positions[e.first], m.positions[e.second]);
      candidates.emplace_back(cost, e, x);
    }
    std::sort(candidates.begin(), candidates.end(), [](const auto& l, const auto& r) {
      return std::tie(std::get<0>(l), std::get<1>(l)) < std::tie(std::get<0>(r), std::get<1>(r));
    });
    bool collapsed = false;
    for (const auto& [cost, e, x] : candidates) {
      if (folds_over(m, e.first, e.second, x)) continue;
      const FaceListEdges edges(m);
      const int kept = edges.face(e.first, e.second) >= 0 ? e.first : e.second;
      const int other = kept == e.first ? e.second : e.first;
      if (reference_operation(m, Operation::Collapse, e.first, e.second) != 0) continue;
      m.positions[kept] = x;
      q[kept] = sum_of(q[kept], q[other]);
      collapsed = true;
      break;
    }
    if (!collapsed) break;
  }
  return m;
}

}  // namespace gfxlab::meshes
