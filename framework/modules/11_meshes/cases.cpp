// Module 11's meshes, soups and the check's own half-edge builder (cases.h).
#include "modules/11_meshes/cases.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <tuple>
#include <utility>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/trigonometric.hpp>

namespace gfxlab::meshes {

namespace {

/// A whole number below n from the generator (the same on every compiler and library, unlike
/// std::uniform_int_distribution).
std::uint32_t below(std::mt19937& rng, std::size_t n) {
  return static_cast<std::uint32_t>(rng() % n);
}

/// A Fisher-Yates shuffle of `items` by `rng` (std::shuffle's order is the library's own).
template <class T>
void shuffle_by(std::vector<T>& items, std::mt19937& rng) {
  for (std::size_t i = items.size(); i > 1; --i) std::swap(items[i - 1], items[below(rng, i)]);
}

/// Vertices by their integer position, numbered in order of first use.
class LatticeVertices {
 public:
  int at(std::array<int, 3> p) {
    const auto [found, added] = index_.try_emplace(p, static_cast<int>(positions_.size()));
    if (added) positions_.push_back(Vec3(p[0], p[1], p[2]));
    return found->second;
  }
  std::vector<Vec3> positions() && { return std::move(positions_); }

 private:
  std::map<std::array<int, 3>, int> index_;
  std::vector<Vec3> positions_;
};

}  // namespace

IndexedMesh face_list(std::vector<Vec3> positions, std::vector<std::vector<int>> faces) {
  IndexedMesh mesh;
  mesh.positions = std::move(positions);
  mesh.faces = std::move(faces);
  return mesh;
}

IndexedMesh tetrahedron() {
  return face_list({{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}},
                   {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}});
}

IndexedMesh voxel_surface(const std::vector<std::array<int, 3>>& cells) {
  const std::set<std::array<int, 3>> filled(cells.begin(), cells.end());
  LatticeVertices vertices;
  std::vector<std::vector<int>> faces;
  for (const std::array<int, 3>& c : cells)
    for (int axis = 0; axis < 3; ++axis)
      for (const int side : {1, -1}) {
        std::array<int, 3> beside = c;
        beside[axis] += side;
        if (filled.count(beside)) continue;
        // The face's corners in (u, v), with u x v = +axis: CCW from outside on the + side, reversed on -.
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        std::vector<int> quad;
        for (const auto& [du, dv] : {std::pair{0, 0}, {1, 0}, {1, 1}, {0, 1}}) {
          std::array<int, 3> corner = c;
          corner[axis] += side > 0 ? 1 : 0;
          corner[u] += du;
          corner[v] += dv;
          quad.push_back(vertices.at(corner));
        }
        if (side < 0) std::reverse(quad.begin(), quad.end());
        faces.push_back(quad);
      }
  return face_list(std::move(vertices).positions(), std::move(faces));
}

IndexedMesh holed_slab(int w, int h, const std::vector<std::array<int, 2>>& holes) {
  std::vector<std::array<int, 3>> cells;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (std::find(holes.begin(), holes.end(), std::array<int, 2>{x, y}) == holes.end())
        cells.push_back({x, y, 0});
  return voxel_surface(cells);
}

IndexedMesh icosphere(int subdivisions) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> p = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                         {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  for (Vec3& q : p) q = glm::normalize(q);
  std::vector<std::vector<int>> faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                         {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                         {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                         {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int level = 0; level < subdivisions; ++level) {
    std::map<std::pair<int, int>, int> midpoint;
    const auto middle = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto [found, added] = midpoint.try_emplace(key, static_cast<int>(p.size()));
      if (added) p.push_back(glm::normalize(p[a] + p[b]));
      return found->second;
    };
    std::vector<std::vector<int>> finer;
    for (const std::vector<int>& f : faces) {
      const int ab = middle(f[0], f[1]), bc = middle(f[1], f[2]), ca = middle(f[2], f[0]);
      finer.insert(finer.end(), {{f[0], ab, ca}, {f[1], bc, ab}, {f[2], ca, bc}, {ab, bc, ca}});
    }
    faces = std::move(finer);
  }
  return face_list(std::move(p), std::move(faces));
}

IndexedMesh fan_disk(int spokes) {
  std::vector<Vec3> p = {{0, 0, 0}};
  std::vector<std::vector<int>> faces;
  for (int i = 0; i < spokes; ++i) {
    const double a = 2.0 * glm::pi<double>() * i / spokes;
    p.push_back({std::cos(a), std::sin(a), 0});
    faces.push_back({0, 1 + i, 1 + (i + 1) % spokes});
  }
  return face_list(std::move(p), std::move(faces));
}

IndexedMesh grid(int w, int h, const std::vector<std::array<int, 2>>& holes, bool quads) {
  std::vector<Vec3> p;
  for (int j = 0; j <= h; ++j)
    for (int i = 0; i <= w; ++i) p.push_back({i, j, 0});
  std::vector<std::vector<int>> faces;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (std::find(holes.begin(), holes.end(), std::array<int, 2>{x, y}) != holes.end()) continue;
      const int a = y * (w + 1) + x, b = a + 1, c = a + w + 2, d = a + w + 1;
      if (quads) {
        faces.push_back({a, b, c, d});
      } else {
        faces.push_back({a, b, c});
        faces.push_back({a, c, d});
      }
    }
  return face_list(std::move(p), std::move(faces));
}

IndexedMesh disjoint_union(const IndexedMesh& a, const IndexedMesh& b) {
  IndexedMesh out = a;
  const int offset = static_cast<int>(a.positions.size());
  out.positions.insert(out.positions.end(), b.positions.begin(), b.positions.end());
  for (std::vector<int> f : b.faces) {
    for (int& v : f) v += offset;
    out.faces.push_back(f);
  }
  return out;
}

std::vector<DefectCase> defect_cases() {
  const std::vector<Vec3> square = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, -1, 0}, {0.5, 0.5, 1}};
  const std::vector<Vec3> bow_tie = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}};
  IndexedMesh cones = disjoint_union(tetrahedron(), tetrahedron());
  // The second tetrahedron mirrored through the first's corner 0 (faces reversed to stay outward),
  // its own corner 0 (vertex 4, left isolated) replaced by that one.
  for (std::size_t f = 4; f < cones.faces.size(); ++f) {
    std::reverse(cones.faces[f].begin(), cones.faces[f].end());
    for (int& v : cones.faces[f])
      if (v == 4) v = 0;
  }
  for (std::size_t v = 4; v < cones.positions.size(); ++v)
    cones.positions[v] = Vec3(2, 2, 2) - cones.positions[v];
  IndexedMesh late_hourglass =
      disjoint_union(grid(2, 1, {}, false), face_list(bow_tie, {{0, 1, 2}, {0, 3, 4}}));
  return {
      {"a face of two vertices", face_list(square, {{0, 1, 2}, {0, 2}}), Defect::FaceTooSmall, 1, -1, -1},
      {"a vertex past the last", face_list(square, {{0, 1, 2}, {0, 2, 9}}), Defect::VertexOutOfRange, 1, 9,
       -1},
      {"a negative vertex", face_list(square, {{0, 1, -1}}), Defect::VertexOutOfRange, 0, -1, -1},
      {"a face naming a vertex twice", face_list(square, {{0, 1, 2}, {2, 3, 0, 3}}), Defect::RepeatedVertex,
       1, 3, -1},
      {"three faces on one edge", face_list(square, {{0, 1, 2}, {1, 0, 4}, {0, 1, 5}}),
       Defect::EdgeWithManyFaces, 2, 0, 1},
      {"two faces oriented oppositely", face_list(square, {{0, 1, 2}, {0, 2, 3}, {1, 2, 3}}),
       Defect::OppositeOrientation, 2, 1, 2},
      {"two fans at a vertex (a bow tie)", face_list(bow_tie, {{0, 1, 2}, {0, 3, 4}}),
       Defect::HourglassVertex, -1, 0, -1},
      {"two closed cones touching at a tip", cones, Defect::HourglassVertex, -1, 0, -1},
      {"a bow tie after a good grid", late_hourglass, Defect::HourglassVertex, -1, 6, -1},
      {"a repeated vertex after a third face (step 1 first)",
       face_list(square, {{0, 1, 2}, {1, 0, 4}, {0, 1, 5}, {3, 3, 2}}), Defect::RepeatedVertex, 3, 3, -1},
      {"oppositely oriented at a bow tie (step 2 first)",
       face_list(bow_tie, {{0, 1, 2}, {0, 3, 4}, {1, 2, 3}}), Defect::OppositeOrientation, 2, 1, 2},
  };
}

std::vector<Corner> soup_of(const IndexedMesh& mesh, std::uint32_t seed) {
  std::vector<std::array<int, 3>> triangles;
  for (const std::vector<int>& f : mesh.faces)
    for (std::size_t k = 1; k + 1 < f.size(); ++k) triangles.push_back({f[0], f[k], f[k + 1]});
  std::mt19937 rng(seed);
  if (seed != 0) shuffle_by(triangles, rng);
  std::vector<Corner> soup;
  soup.reserve(3 * triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const Vec3 p = mesh.positions[triangles[t][(k + t) % 3]];
      soup.push_back({p, glm::length(p) > 0 ? glm::normalize(p) : Vec3(0, 0, 1), Vec2(p.x, p.y),
                      glm::abs(glm::sin(p * 3.0)) * 0.5 + 0.25});
    }
  return soup;
}

HalfEdgeMesh given_half_edge(const IndexedMesh& mesh, std::uint32_t seed) {
  // Every directed edge a -> b of a face, sorted, so a pair is found by binary search.
  std::vector<std::tuple<int, int, int>> directed;  // (a, b, half-edge)
  HalfEdgeMesh out;
  for (const Vec3& p : mesh.positions) out.vertices.push_back({p, -1});
  for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f) {
    const std::vector<int>& face = mesh.faces[f];
    const int first = static_cast<int>(out.halfedges.size()), n = static_cast<int>(face.size());
    for (int k = 0; k < n; ++k) {
      out.halfedges.push_back({-1, first + (k + 1) % n, first + (k + n - 1) % n, f, face[k], -1});
      directed.emplace_back(face[k], face[(k + 1) % n], first + k);
    }
    out.faces.push_back({first});
  }
  std::sort(directed.begin(), directed.end());
  const auto find_directed = [&](int a, int b) {
    const auto it = std::lower_bound(directed.begin(), directed.end(), std::make_tuple(a, b, -1));
    return it != directed.end() && std::get<0>(*it) == a && std::get<1>(*it) == b ? std::get<2>(*it) : -1;
  };
  const int interior = static_cast<int>(out.halfedges.size());
  std::vector<std::pair<int, int>> boundary_by_origin;  // (origin, half-edge)
  for (const auto& [a, b, h] : directed) {
    if (out.halfedges[h].pair >= 0) continue;
    const int back = find_directed(b, a);
    const int e = static_cast<int>(out.edges.size());
    out.edges.push_back({h});
    out.halfedges[h].edge = e;
    if (back >= 0) {
      out.halfedges[h].pair = back;
      out.halfedges[back].pair = h;
      out.halfedges[back].edge = e;
      continue;
    }
    const int boundary = static_cast<int>(out.halfedges.size());
    out.halfedges.push_back({h, -1, -1, -1, b, e});
    out.halfedges[h].pair = boundary;
    boundary_by_origin.emplace_back(b, boundary);
  }
  std::sort(boundary_by_origin.begin(), boundary_by_origin.end());
  for (int h = interior; h < static_cast<int>(out.halfedges.size()); ++h) {
    const int to = out.origin(out.halfedges[h].pair);  // a boundary half-edge u -> to
    const auto it = std::lower_bound(boundary_by_origin.begin(), boundary_by_origin.end(), std::pair{to, -1});
    out.halfedges[h].next = it->second;
    out.halfedges[it->second].prev = h;
  }
  // Numbered in a shuffled order; interior vertices take a shuffled outgoing half-edge.
  std::mt19937 rng(seed);
  std::vector<int> new_index(out.halfedges.size()), edge_index(out.edges.size());
  for (std::size_t i = 0; i < new_index.size(); ++i) new_index[i] = static_cast<int>(i);
  for (std::size_t i = 0; i < edge_index.size(); ++i) edge_index[i] = static_cast<int>(i);
  shuffle_by(new_index, rng);
  shuffle_by(edge_index, rng);
  HalfEdgeMesh shuffled = out;
  for (std::size_t h = 0; h < out.halfedges.size(); ++h) {
    HalfEdge e = out.halfedges[h];
    e.pair = new_index[e.pair], e.next = new_index[e.next], e.prev = new_index[e.prev];
    e.edge = edge_index[e.edge];
    shuffled.halfedges[new_index[h]] = e;
  }
  for (std::size_t e = 0; e < out.edges.size(); ++e)
    shuffled.edges[edge_index[e]].halfedge = new_index[out.edges[e].halfedge];
  for (Face& f : shuffled.faces) f.halfedge = new_index[f.halfedge];
  std::vector<std::vector<int>> outgoing(out.vertices.size());
  for (int h = 0; h < static_cast<int>(shuffled.halfedges.size()); ++h)
    outgoing[shuffled.halfedges[h].origin].push_back(h);
  for (std::size_t v = 0; v < outgoing.size(); ++v) {
    if (outgoing[v].empty()) continue;
    const auto boundary = std::find_if(outgoing[v].begin(), outgoing[v].end(),
                                       [&](int h) { return shuffled.halfedges[h].face < 0; });
    shuffled.vertices[v].halfedge =
        boundary != outgoing[v].end() ? *boundary : outgoing[v][below(rng, outgoing[v].size())];
  }
  return shuffled;
}

IndexedMesh bumpy_grid(int n) {
  IndexedMesh m = grid(n, n, {}, false);
  for (Vec3& p : m.positions) {
    p.x /= n, p.y /= n;
    p.z = 0.15 * std::sin(2.0 * glm::pi<double>() * p.x) * std::cos(2.0 * glm::pi<double>() * p.y);
  }
  return m;
}

std::vector<std::vector<int>> face_loops(const HalfEdgeMesh& mesh) {
  std::vector<std::vector<int>> loops(mesh.faces.size());
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    if (mesh.faces[f].halfedge < 0) continue;
    int h = mesh.faces[f].halfedge;
    do {
      loops[f].push_back(mesh.origin(h));
      h = mesh.next(h);
    } while (h != mesh.faces[f].halfedge);
  }
  return loops;
}

IndexedMesh triangulated(const IndexedMesh& mesh) {
  IndexedMesh out = face_list(mesh.positions, {});
  for (const std::vector<int>& f : mesh.faces)
    for (std::size_t k = 1; k + 1 < f.size(); ++k) out.faces.push_back({f[0], f[k], f[k + 1]});
  return out;
}

IndexedMesh starred_icosahedron() {
  IndexedMesh m = icosphere(0);
  const std::vector<int> f = m.faces[0];
  m.positions.push_back(1.1 * glm::normalize(m.positions[f[0]] + m.positions[f[1]] + m.positions[f[2]]));
  m.faces[0] = {f[0], f[1], 12};
  m.faces.push_back({f[1], f[2], 12});
  m.faces.push_back({f[2], f[0], 12});
  return m;
}

IndexedMesh live_face_list(const HalfEdgeMesh& mesh) {
  IndexedMesh out;
  for (const Vertex& v : mesh.vertices) out.positions.push_back(v.position);
  for (std::vector<int>& loop : face_loops(mesh))
    if (!loop.empty()) out.faces.push_back(std::move(loop));
  return out;
}

namespace {

/// The distance from p to triangle (a, b, c): the closest point by its Voronoi region (Ericson,
/// Real-Time Collision Detection, 5.1.5).
double point_triangle_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return glm::length(p - a);
  const Vec3 bp = p - b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return glm::length(p - b);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return glm::length(p - (a + ab * (d1 / (d1 - d3))));
  const Vec3 cp = p - c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return glm::length(p - c);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return glm::length(p - (a + ac * (d2 / (d2 - d6))));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return glm::length(p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)))));
  const double denom = 1.0 / (va + vb + vc);
  return glm::length(p - (a + ab * (vb * denom) + ac * (vc * denom)));
}

/// The largest distance from a's sample points to b's surface.
double one_sided(const IndexedMesh& a, const IndexedMesh& b, int samples) {
  const NearestTriangle surface(b);
  double worst = 0;
  for (const std::vector<int>& f : a.faces)
    for (std::size_t k = 1; k + 1 < f.size(); ++k) {
      const Vec3 p0 = a.positions[f[0]], p1 = a.positions[f[k]], p2 = a.positions[f[k + 1]];
      for (int i = 0; i <= samples; ++i)
        for (int j = 0; i + j <= samples; ++j) {
          const Vec3 p = p0 + (p1 - p0) * (double(i) / samples) + (p2 - p0) * (double(j) / samples);
          worst = std::max(worst, surface.nearest(p).distance);
        }
    }
  return worst;
}

}  // namespace

Vec3 newell_normal(const std::vector<Vec3>& positions, const std::vector<int>& loop) {
  Vec3 n(0.0);
  for (std::size_t k = 0; k < loop.size(); ++k)
    n += glm::cross(positions[loop[k]], positions[loop[(k + 1) % loop.size()]]);
  return n;
}

std::vector<char> creases_by_angle(const IndexedMesh& mesh, const std::vector<std::pair<int, int>>& edges,
                                   double degrees) {
  std::vector<char> creases(edges.size(), 0);
  if (!(degrees > 0)) return creases;
  // Each undirected edge's faces' unit normals (Newell's), by its vertex pair.
  std::map<std::pair<int, int>, std::vector<Vec3>> normals;
  for (const std::vector<int>& f : mesh.faces) {
    Vec3 n = newell_normal(mesh.positions, f);
    const double length = glm::length(n);
    if (length > 0) n /= length;
    for (std::size_t k = 0; k < f.size(); ++k) {
      const int a = f[k], b = f[(k + 1) % f.size()];
      normals[{std::min(a, b), std::max(a, b)}].push_back(n);
    }
  }
  const double cos_limit = std::cos(glm::radians(degrees));
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const auto [a, b] = edges[e];
    const auto found = normals.find({std::min(a, b), std::max(a, b)});
    if (found == normals.end() || found->second.size() != 2) continue;
    creases[e] = glm::dot(found->second[0], found->second[1]) < cos_limit ? 1 : 0;
  }
  return creases;
}

NearestTriangle::NearestTriangle(const IndexedMesh& mesh) {
  for (const std::vector<int>& f : mesh.faces)
    for (std::size_t k = 1; k + 1 < f.size(); ++k)
      triangles_.push_back({mesh.positions[f[0]], mesh.positions[f[k]], mesh.positions[f[k + 1]]});
  if (triangles_.empty()) return;
  Vec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (const auto& t : triangles_)
    for (const Vec3& p : t) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const Vec3 extent = hi - lo;
  const double longest = std::max({extent.x, extent.y, extent.z});
  const int along = std::clamp(static_cast<int>(std::ceil(std::cbrt(double(triangles_.size())))), 1, 128);
  cell_ = longest > 0 && std::isfinite(longest) ? longest / along : 1.0;
  origin_ = lo;
  for (int i = 0; i < 3; ++i) dims_[i] = std::clamp(static_cast<int>(std::ceil(extent[i] / cell_)), 1, 128);
  // Each triangle in every cell its bounding box meets (counted, then placed: one array).
  const auto cells_of = [&](const std::array<Vec3, 3>& t, auto visit) {
    const std::array<int, 3> a = cell_of(glm::min(glm::min(t[0], t[1]), t[2]));
    const std::array<int, 3> b = cell_of(glm::max(glm::max(t[0], t[1]), t[2]));
    for (int z = a[2]; z <= b[2]; ++z)
      for (int y = a[1]; y <= b[1]; ++y)
        for (int x = a[0]; x <= b[0]; ++x) visit((z * dims_[1] + y) * dims_[0] + x);
  };
  first_.assign(static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2] + 1, 0);
  for (const auto& t : triangles_) cells_of(t, [&](int c) { ++first_[c + 1]; });
  for (std::size_t c = 1; c < first_.size(); ++c) first_[c] += first_[c - 1];
  members_.resize(first_.back());
  std::vector<std::uint32_t> filled(first_.begin(), first_.end() - 1);
  for (std::size_t t = 0; t < triangles_.size(); ++t)
    cells_of(triangles_[t], [&](int c) { members_[filled[c]++] = static_cast<std::uint32_t>(t); });
}

std::array<int, 3> NearestTriangle::cell_of(const Vec3& p) const {
  std::array<int, 3> c{};
  for (int i = 0; i < 3; ++i) {
    const double at = std::floor((p[i] - origin_[i]) / cell_);
    c[i] = std::isfinite(at) ? static_cast<int>(std::clamp(at, 0.0, double(dims_[i] - 1))) : 0;
  }
  return c;
}

NearestTriangle::Hit NearestTriangle::nearest(const Vec3& p) const {
  Hit best{std::numeric_limits<double>::infinity(), -1};
  if (triangles_.empty()) return best;
  const std::array<int, 3> c = cell_of(p);
  const int widest = std::max({dims_[0], dims_[1], dims_[2]});
  for (int r = 0; r <= widest; ++r) {
    // The cells at Chebyshev distance r from c (inside the grid).
    std::array<int, 3> lo{}, hi{};
    for (int i = 0; i < 3; ++i) lo[i] = std::max(c[i] - r, 0), hi[i] = std::min(c[i] + r, dims_[i] - 1);
    for (int z = lo[2]; z <= hi[2]; ++z)
      for (int y = lo[1]; y <= hi[1]; ++y)
        for (int x = lo[0]; x <= hi[0]; ++x) {
          if (std::max({std::abs(x - c[0]), std::abs(y - c[1]), std::abs(z - c[2])}) != r) continue;
          const int cell = (z * dims_[1] + y) * dims_[0] + x;
          for (std::uint32_t m = first_[cell]; m < first_[cell + 1]; ++m) {
            const std::array<Vec3, 3>& t = triangles_[members_[m]];
            const double d = point_triangle_distance(p, t[0], t[1], t[2]);
            if (d < best.distance || (d == best.distance && members_[m] < best.triangle))
              best = {d, static_cast<long>(members_[m])};
          }
        }
    // Every cell not yet searched lies outside the box of cells c - r .. c + r, so no nearer than
    // p's distance to that box's sides (when p is inside it; 0 otherwise).
    double bound = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; ++i) {
      const double below = p[i] - (origin_[i] + (c[i] - r) * cell_);
      const double above = origin_[i] + (c[i] + r + 1) * cell_ - p[i];
      bound = std::min({bound, below, above});
    }
    if (best.distance <= std::max(bound, 0.0)) break;
  }
  return best;
}

double hausdorff_distance(const IndexedMesh& a, const IndexedMesh& b, int samples) {
  if (a.faces.empty() && b.faces.empty()) return 0;
  if (a.faces.empty() || b.faces.empty()) return std::numeric_limits<double>::infinity();
  return std::max(one_sided(a, b, samples), one_sided(b, a, samples));
}

}  // namespace gfxlab::meshes
