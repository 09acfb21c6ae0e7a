// Module 11's graded checks: which task each tests, its points, what it runs (GFXLAB_RUNS: the
// check runner's side) and what it expects (GFXLAB_EXPECTS: the grader's side); see module_api/check.h.
//
// The grader never links student code, so what it expects comes from the framework's references
// (truth.h: welding by sorting, defects and one-rings from the face list's corners, components by
// union-find, normals face by face). A half-edge mesh is judged by what walking it gives, not by its
// numbering (which is the student's): each face's loop by next, each vertex's ring by next(pair),
// validate()'s count of broken invariants. The traversal checks (11.3) run on the check's own
// half-edge meshes, numbered in a shuffled order (cases.h given_half_edge), so a wrong 11.2 does not
// cost 11.3 and a traversal that assumes an order fails. The big cases (hidden) run at sizes where
// only a hash or a grid finishes in time.
#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <string>

#include "contracts/meshes.h"
#include "module_api/check_kinds.h"
#include "module_api/module.h"
#include "modules/11_meshes/cases.h"
#if !defined(GFXLAB_CHECK_RUNNER)
#include "modules/11_meshes/truth.h"
#endif

namespace gfxlab::meshes {

namespace {

using Values = NamedValues;

constexpr ValueTolerance kExact{0.0, 0.0};
constexpr ValueTolerance kPositions{1e-12, 1e-12};

std::string at(const std::string& name, std::size_t i) {
  return name + "[" + std::to_string(i) + "]";
}

void add_vec(Values& out, const std::string& name, Vec3 v) {
  out.push_back({name + ".x", v.x});
  out.push_back({name + ".y", v.y});
  out.push_back({name + ".z", v.z});
}

// ---- 11.1: welding -------------------------------------------------------------------------------

/// A weld result as named values: the counts, every position (and attributes), every face.
Values weld_values(const IndexedMesh& m, bool attributes) {
  Values out = {{"vertices", static_cast<double>(m.positions.size())},
                {"faces", static_cast<double>(m.faces.size())}};
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    add_vec(out, at("position", v), m.positions[v]);
    if (!attributes) continue;
    if (v < m.normals.size()) add_vec(out, at("normal", v), m.normals[v]);
    if (v < m.uvs.size()) out.push_back({at("uv", v) + ".u", m.uvs[v].x});
    if (v < m.colors.size()) add_vec(out, at("color", v), m.colors[v]);
  }
  for (std::size_t f = 0; f < m.faces.size(); ++f)
    for (std::size_t k = 0; k < m.faces[f].size(); ++k)
      out.push_back({at(at("face", f), k), double(m.faces[f][k])});
  return out;
}

/// A big weld's counts and sums (the whole would be too many values): counts, the sum of the
/// positions, and of each face's vertices weighted by their place.
Values weld_summary(const IndexedMesh& m) {
  Vec3 sum(0.0);
  for (const Vec3& p : m.positions) sum += p;
  double weighted = 0;
  for (std::size_t f = 0; f < m.faces.size(); ++f)
    for (std::size_t k = 0; k < m.faces[f].size(); ++k)
      weighted += static_cast<double>((f % 1000 + 1) * (k + 1)) * m.faces[f][k];
  Values out = {{"vertices", static_cast<double>(m.positions.size())},
                {"faces", static_cast<double>(m.faces.size())},
                {"sum of face vertices (weighted)", weighted}};
  add_vec(out, "sum of positions", sum);
  return out;
}

/// The soup of `mesh` with every corner's attributes its own (colour and uv from the corner's
/// number), so that only the first corner's can come out.
std::vector<Corner> soup_with_own_attributes(const IndexedMesh& mesh, std::uint32_t seed) {
  std::vector<Corner> soup = soup_of(mesh, seed);
  for (std::size_t i = 0; i < soup.size(); ++i) {
    const double s = static_cast<double>(i) / static_cast<double>(soup.size());
    soup[i].color = Vec3(s, 1.0 - s, 0.5);
    soup[i].uv = Vec2(s, 2.0 * s);
    soup[i].normal = glm::normalize(Vec3(1.0, s, 0.5));
  }
  return soup;
}

/// Each corner moved by up to `jitter` on each axis (a scan's or an exporter's rounding).
std::vector<Corner> jittered(std::vector<Corner> soup, double jitter, std::uint32_t seed) {
  std::mt19937 rng(seed);
  const auto offset = [&] { return jitter * (static_cast<double>(rng() % 2001) / 1000.0 - 1.0); };
  for (Corner& c : soup) {
    const double dx = offset(), dy = offset(), dz = offset();
    c.position += Vec3(dx, dy, dz);
  }
  return soup;
}

/// A soup made by hand: -0.0 beside 0.0, a triangle whose corners weld into two (left out), a
/// triangle repeated.
std::vector<Corner> signed_zero_soup() {
  const auto c = [](double x, double y, double z) { return Corner{{x, y, z}, {0, 0, 1}, {x, y}, {1, 1, 1}}; };
  return {c(0.0, 0.0, 0.0), c(1, 0, 0), c(0, 1, 0),    c(-0.0, 0.0, -0.0), c(0, -1, 0),
          c(1, 0, 0),       c(1, 0, 0), c(1, 0, -0.0), c(2, 2, 0),         c(0, 1, 0),
          c(1, 0, 0),       c(1, 1, 0), c(0, -0.0, 0), c(1, 0, 0),         c(0, 1, 0)};
}

/// Corners 0.5 apart in a row with tolerance 1: each joins the lowest vertex within 1 of it, so
/// the chain does not all merge into the first (corner 3 is 1.5 from corner 0), and one exactly 1
/// away joins (the distance is <= tolerance). Then a corner within 1 of two vertices 1.05 apart, the
/// higher-numbered of them on its left: it joins the lower-numbered one, wherever a search meets
/// the other first.
std::vector<Corner> chain_soup() {
  std::vector<Corner> soup;
  const auto corner = [](double x, double y) {
    return Corner{{x, y, 0.0}, {0, 0, 1}, {x, 0}, {0.5, 0.5, 0.5}};
  };
  for (int t = 0; t < 4; ++t)
    for (int k = 0; k < 3; ++k) soup.push_back(corner(0.5 * (t + k), k == 1 ? 5.0 : 0.0));
  for (const Vec2 p : {Vec2(0.95, 20), Vec2(-0.1, 20), Vec2(0, 30), Vec2(0.4, 20), Vec2(0, 40), Vec2(5, 40)})
    soup.push_back(corner(p.x, p.y));
  return soup;
}

Check weld_check(const std::string& what, double points, std::function<std::vector<Corner>()> soup,
                 double tolerance, bool attributes, Visibility visibility = Visibility::Visible) {
  return named_values_check(
      check_header("11.1", points, what, visibility),
      GFXLAB_RUNS([soup, tolerance, attributes] { return weld_values(weld(soup(), tolerance), attributes); }),
      GFXLAB_EXPECTS(weld_values(reference_weld(soup(), tolerance), attributes)), kPositions);
}

/// A 250 x 250 grid of quads as 125,000 triangles: 375,000 corners at 63,001 positions, which only
/// a hash or a grid welds in time (comparing each corner with each vertex is some 10^10 steps).
IndexedMesh big_grid() {
  return grid(250, 250, {}, false);
}

#if !defined(GFXLAB_CHECK_RUNNER)
/// The weld of a soup whose corners lie within 0.01 of the big grid's integer points: each point a
/// vertex numbered by its first corner, with that corner's position (the lattice makes it a lookup).
IndexedMesh lattice_weld(const std::vector<Corner>& soup) {
  const IndexedMesh lattice = big_grid();
  const int columns = 251;
  std::vector<int> vertex_of_point(lattice.positions.size(), -1);
  IndexedMesh out;
  std::vector<int> corner_vertex;
  for (const Corner& c : soup) {
    const int point =
        static_cast<int>(std::lround(c.position.y)) * columns + static_cast<int>(std::lround(c.position.x));
    if (vertex_of_point[point] < 0) {
      vertex_of_point[point] = static_cast<int>(out.positions.size());
      out.positions.push_back(c.position);
    }
    corner_vertex.push_back(vertex_of_point[point]);
  }
  for (std::size_t t = 0; t + 2 < corner_vertex.size(); t += 3)
    out.faces.push_back({corner_vertex[t], corner_vertex[t + 1], corner_vertex[t + 2]});
  return out;
}
#endif

Check big_weld_check(double points) {
  Check check = named_values_check(
      check_header("11.1", points, "375,000 corners weld exactly in about linear time", Visibility::Hidden),
      GFXLAB_RUNS([] { return weld_summary(weld(soup_of(big_grid(), 11), 0.0)); }),
      GFXLAB_EXPECTS(weld_summary(lattice_weld(soup_of(big_grid(), 11)))), {1e-6, 1e-12});
  check.timeout_seconds = 10;
  return check;
}

Check big_tolerance_weld_check(double points) {
  const auto soup = [] { return jittered(soup_of(big_grid(), 12), 1e-7, 5); };
  Check check = named_values_check(
      check_header("11.1", points, "375,000 jittered corners weld within a tolerance in about linear time",
                   Visibility::Hidden),
      GFXLAB_RUNS([soup] { return weld_summary(weld(soup(), 1e-4)); }),
      GFXLAB_EXPECTS(weld_summary(lattice_weld(soup()))), {1e-6, 1e-12});
  check.timeout_seconds = 10;
  return check;
}

std::vector<Check> weld_checks() {
  const auto cube = [] { return soup_of(voxel_surface({{0, 0, 0}}), 7); };
  return {
      weld_check("exact weld: a cube's 12 shuffled triangles into 8 vertices", 5, cube, 0.0, false),
      weld_check("exact weld: -0.0 is 0.0; a triangle whose corners weld into two is left out", 5,
                 signed_zero_soup, 0.0, false),
      weld_check("tolerance: each corner joins the lowest vertex within it (a chain does not merge)", 5,
                 chain_soup, 1.0, false),
      weld_check(
          "attributes: each vertex keeps its first corner's normal, uv and colour", 4,
          [] {
            return soup_with_own_attributes(grid(4, 3, {{1, 1}}, false), 3);
          },
          0.0, true),
      weld_check(
          "tolerance: an icosphere's corners moved by 1e-7 weld within 1e-5", 4,
          [] { return jittered(soup_of(icosphere(2), 9), 1e-7, 4); }, 1e-5, false),
      big_weld_check(4),
      big_tolerance_weld_check(3),
  };
}

// ---- 11.2: the half-edge mesh --------------------------------------------------------------------

/// A vertex's ring rotated to start at its smallest neighbour (an interior vertex's walk may start
/// at any outgoing half-edge).
std::vector<int> rotated_to_smallest(std::vector<int> ring) {
  std::rotate(ring.begin(), std::min_element(ring.begin(), ring.end()), ring.end());
  return ring;
}

void add_ring(Values& out, const std::string& name, const std::vector<int>& ring) {
  out.push_back({name + " valence", static_cast<double>(ring.size())});
  for (std::size_t k = 0; k < ring.size(); ++k) out.push_back({at(name, k), static_cast<double>(ring[k])});
}

#if defined(GFXLAB_CHECK_RUNNER)
/// What walking the student's half-edge mesh gives: validate()'s count of broken invariants, the
/// counts, each face's loop by next from its halfedge, each vertex's ring by next(pair) from its
/// halfedge (an interior one rotated to its smallest neighbour) and whether that starts on the
/// boundary. The walks are made only on a mesh that validates (they stay in range and end).
Values walked_values(const HalfEdgeMesh& m) {
  const std::vector<std::string> problems = validate(m);
  Values out = {{"validate() problems", static_cast<double>(problems.size())},
                {"half-edges", static_cast<double>(m.halfedges.size())},
                {"edges", static_cast<double>(m.edges.size())},
                {"faces", static_cast<double>(m.faces.size())}};
  if (!problems.empty()) return out;
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    int h = m.faces[f].halfedge, k = 0;
    do {
      out.push_back({at(at("face", f), k++), static_cast<double>(m.origin(h))});
      h = m.next(h);
    } while (h != m.faces[f].halfedge);
  }
  for (std::size_t v = 0; v < m.vertices.size(); ++v) {
    const int start = m.vertices[v].halfedge;
    std::vector<int> ring;
    if (start >= 0) {
      int h = start;
      do {
        ring.push_back(m.destination(h));
        h = m.next(m.pair(h));
      } while (h != start);
    }
    const bool boundary = start >= 0 && m.is_boundary(start);
    out.push_back({at("vertex", v) + " starts on the boundary", boundary ? 1.0 : 0.0});
    add_ring(out, at("vertex", v) + " ring", boundary || ring.empty() ? ring : rotated_to_smallest(ring));
  }
  return out;
}
#else
/// What walking a right half-edge mesh of `mesh` gives, from the references (faces as listed,
/// rings from the corners, boundary half-edges one a boundary loop's vertex).
Values expected_walk(const IndexedMesh& mesh) {
  std::size_t corners = 0, boundary = 0;
  for (const std::vector<int>& f : mesh.faces) corners += f.size();
  std::vector<char> on_boundary(mesh.positions.size(), 0);
  for (const std::vector<int>& loop : reference_boundary_loops(mesh)) {
    boundary += loop.size();
    for (const int v : loop) on_boundary[v] = 1;
  }
  Values out = {{"validate() problems", 0.0},
                {"half-edges", static_cast<double>(corners + boundary)},
                {"edges", static_cast<double>((corners + boundary) / 2)},
                {"faces", static_cast<double>(mesh.faces.size())}};
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    for (std::size_t k = 0; k < mesh.faces[f].size(); ++k)
      out.push_back({at(at("face", f), k), static_cast<double>(mesh.faces[f][k])});
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    out.push_back({at("vertex", v) + " starts on the boundary", on_boundary[v] ? 1.0 : 0.0});
    add_ring(out, at("vertex", v) + " ring", reference_one_ring(mesh, static_cast<int>(v)));
  }
  return out;
}
#endif

Check build_check(const std::string& what, double points, std::function<IndexedMesh()> mesh,
                  Visibility visibility = Visibility::Visible) {
  return named_values_check(check_header("11.2", points, what, visibility),
                            GFXLAB_RUNS([mesh] { return walked_values(build_half_edge(mesh())); }),
                            GFXLAB_EXPECTS(expected_walk(mesh())), kExact);
}

#if defined(GFXLAB_CHECK_RUNNER)
/// What build_half_edge throws for each case: its defect and element (-1 each when it returns).
Values defect_values(const std::vector<DefectCase>& cases) {
  Values out;
  for (const DefectCase& c : cases) {
    double defect = -1, face = -1, a = -1, b = -1;
    try {
      build_half_edge(c.mesh);
    } catch (const MeshError& e) {
      defect = static_cast<double>(e.defect), face = e.face, a = e.vertex_a, b = e.vertex_b;
    }
    out.insert(out.end(), {{c.name + ": defect", defect},
                           {c.name + ": face", face},
                           {c.name + ": vertex_a", a},
                           {c.name + ": vertex_b", b}});
  }
  return out;
}
#else
/// The references' defects of the same cases (and the cases' own statement of it, which a test holds
/// equal to the references').
Values expected_defects(const std::vector<DefectCase>& cases) {
  Values out;
  for (const DefectCase& c : cases) {
    const std::optional<ReferenceDefect> d = reference_defect(c.mesh);
    out.insert(out.end(), {{c.name + ": defect", d ? static_cast<double>(d->defect) : -1.0},
                           {c.name + ": face", d ? d->face : -1.0},
                           {c.name + ": vertex_a", d ? d->vertex_a : -1.0},
                           {c.name + ": vertex_b", d ? d->vertex_b : -1.0}});
  }
  return out;
}
#endif

/// The defect cases whose name says which step comes first (the order checks), or the others.
std::vector<DefectCase> defect_cases_where(bool ordering) {
  std::vector<DefectCase> out;
  for (DefectCase& c : defect_cases())
    if ((c.name.find("first)") != std::string::npos) == ordering) out.push_back(std::move(c));
  return out;
}

Check defect_check(const std::string& what, double points, bool ordering) {
  return named_values_check(check_header("11.2", points, what),
                            GFXLAB_RUNS([ordering] { return defect_values(defect_cases_where(ordering)); }),
                            GFXLAB_EXPECTS(expected_defects(defect_cases_where(ordering))), kExact);
}

#if defined(GFXLAB_CHECK_RUNNER)
/// A big build's counts and sums: validate()'s problems, the counts, the boundary half-edges, and
/// the sum of the vertices' valences (walked).
Values build_summary(const HalfEdgeMesh& m) {
  const std::vector<std::string> problems = validate(m);
  double boundary = 0, valences = 0;
  for (const HalfEdge& h : m.halfedges) boundary += h.face < 0 ? 1 : 0;
  if (problems.empty())
    for (const Vertex& v : m.vertices) {
      if (v.halfedge < 0) continue;
      int h = v.halfedge;
      do {
        valences += 1;
        h = m.next(m.pair(h));
      } while (h != v.halfedge);
    }
  return {{"validate() problems", static_cast<double>(problems.size())},
          {"half-edges", static_cast<double>(m.halfedges.size())},
          {"edges", static_cast<double>(m.edges.size())},
          {"boundary half-edges", boundary},
          {"sum of valences", valences}};
}
#endif

#if defined(GFXLAB_CHECK_RUNNER)
IndexedMesh big_holed_grid() {
  return grid(300, 300, {{10, 10}, {100, 50}, {200, 250}}, false);
}
#endif

Check big_build_check(double points) {
  Check check = named_values_check(
      check_header("11.2", points, "a 180,000-face grid with three holes builds in about linear time",
                   Visibility::Hidden),
      GFXLAB_RUNS([] { return build_summary(build_half_edge(big_holed_grid())); }), GFXLAB_EXPECTS([] {
        // 300 x 300 cells less 3, two triangles each; the rim and the three holes' boundaries.
        const double corners = 3.0 * 2.0 * (300.0 * 300.0 - 3.0), boundary = 4.0 * 300.0 + 3.0 * 4.0;
        return Values{{"validate() problems", 0.0},
                      {"half-edges", corners + boundary},
                      {"edges", (corners + boundary) / 2},
                      {"boundary half-edges", boundary},
                      {"sum of valences", corners + boundary}};
      }()),
      kExact);
  check.timeout_seconds = 10;
  return check;
}

std::vector<Check> build_checks() {
  return {
      build_check("a tetrahedron: pairs, face loops and one-rings", 4, tetrahedron),
      build_check("a cube of six quads (faces of four)", 5,
                  [] {
                    return voxel_surface({{0, 0, 0}});
                  }),
      build_check("an icosphere: 80 faces, valences 5 and 6", 5, [] { return icosphere(1); }),
      build_check("an open grid with two holes: boundary half-edges and their loops", 5,
                  [] {
                    return grid(5, 4, {{1, 1}, {3, 2}}, false);
                  }),
      build_check("a 100-spoke fan and three isolated vertices", 4,
                  [] {
                    IndexedMesh m = fan_disk(100);
                    m.positions.insert(m.positions.end(), {{5, 5, 5}, {6, 6, 6}, {7, 7, 7}});
                    return m;
                  }),
      build_check("two pieces: a torus of quads and a lone triangle", 4,
                  [] {
                    return disjoint_union(holed_slab(3, 3, {{1, 1}}),
                                          face_list({{9, 0, 0}, {10, 0, 0}, {9, 1, 0}}, {{0, 1, 2}}));
                  }),
      defect_check("each defect refused, naming its face, edge or vertex", 5, false),
      defect_check("the first defect in the contract's order is the one named", 3, true),
      big_build_check(5),
  };
}

// ---- 11.3: traversal, on the check's own half-edge meshes ----------------------------------------

/// The meshes the traversal checks run on, by name (the same on both sides).
IndexedMesh traversal_mesh(const std::string& name) {
  if (name == "icosphere") return icosphere(1);
  if (name == "grid with holes") return grid(6, 5, {{1, 1}, {4, 1}, {2, 3}}, false);
  if (name == "cube") return voxel_surface({{0, 0, 0}});
  if (name == "fan") return fan_disk(7);
  if (name == "torus") return holed_slab(3, 3, {{1, 1}});
  if (name == "two-holed torus") return holed_slab(3, 5, {{1, 1}, {1, 3}});
  if (name == "quad grid") return grid(3, 2, {}, true);
  if (name == "two pieces") {
    IndexedMesh m = disjoint_union(icosphere(0), grid(2, 2, {}, false));
    m.positions.push_back({4, 4, 4});  // isolated
    return m;
  }
  if (name == "pillow") return face_list({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 1}});
  if (name == "thin")
    return face_list({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {1, 1e-9, 0}}, {{0, 1, 3}, {1, 2, 3}});
  return IndexedMesh{};
}

#if defined(GFXLAB_CHECK_RUNNER)
/// The check's half-edge mesh of traversal mesh `name`, numbered with `seed`.
HalfEdgeMesh traversal_half_edge(const std::string& name, std::uint32_t seed) {
  return given_half_edge(traversal_mesh(name), seed);
}
#endif

using TraversalRun = std::function<Values(const std::string&, const HalfEdgeMesh&)>;
using TraversalExpect = std::function<Values(const std::string&, const IndexedMesh&)>;

/// A check of one traversal on the check's own half-edge meshes of `meshes` (shuffled numbering):
/// `run` (the runner's side) walks each with the student's function, `expect` (the grader's) gives
/// the references' values of the same face list.
Check traversal_check(const std::string& what, double points, std::vector<std::string> meshes,
                      TraversalRun run, TraversalExpect expect, ValueTolerance tolerance = kExact) {
  (void)run, (void)expect;
  return named_values_check(check_header("11.3", points, what), GFXLAB_RUNS([meshes, run] {
                              Values out;
                              std::uint32_t seed = 21;
                              for (const std::string& name : meshes) {
                                const Values v = run(name, traversal_half_edge(name, seed++));
                                out.insert(out.end(), v.begin(), v.end());
                              }
                              return out;
                            }),
                            GFXLAB_EXPECTS([meshes, expect] {
                              Values out;
                              for (const std::string& name : meshes) {
                                const Values v = expect(name, traversal_mesh(name));
                                out.insert(out.end(), v.begin(), v.end());
                              }
                              return out;
                            }()),
                            tolerance);
}

Values topology_values(const std::string& name, const Topology& t) {
  return {{name + ": V", double(t.vertices)},
          {name + ": E", double(t.edges)},
          {name + ": F", double(t.faces)},
          {name + ": boundary loops", double(t.boundary_loops)},
          {name + ": components", double(t.components)},
          {name + ": chi", double(t.euler_characteristic)},
          {name + ": genus", double(t.genus)},
          {name + ": isolated vertices", double(t.isolated_vertices)}};
}

/// Boundary loops as values: how many, and each rotated to its smallest vertex, in order of that.
Values loop_values(const std::string& name, std::vector<std::vector<int>> loops) {
  for (std::vector<int>& loop : loops)
    if (!loop.empty()) loop = rotated_to_smallest(loop);
  std::sort(loops.begin(), loops.end());
  Values out = {{name + ": loops", double(loops.size())}};
  for (std::size_t l = 0; l < loops.size(); ++l) {
    out.push_back({at(name + ": loop", l) + " length", double(loops[l].size())});
    for (std::size_t k = 0; k < loops[l].size(); ++k)
      out.push_back({at(at(name + ": loop", l), k), double(loops[l][k])});
  }
  return out;
}

std::vector<Check> traversal_checks() {
  const TraversalRun ring_of_each = GFXLAB_RUNS([](const std::string& name, const HalfEdgeMesh& m) {
    Values out;
    for (int v = 0; v < static_cast<int>(m.vertices.size()); ++v) {
      const std::vector<int> ring = one_ring(m, v);
      const bool interior = m.vertices[v].halfedge >= 0 && !m.is_boundary(m.vertices[v].halfedge);
      add_ring(out, name + ": " + at("vertex", v),
               interior && !ring.empty() ? rotated_to_smallest(ring) : ring);
    }
    return out;
  });
  const TraversalRun faces_of_each = GFXLAB_RUNS([](const std::string& name, const HalfEdgeMesh& m) {
    Values out;
    for (int f = 0; f < static_cast<int>(m.faces.size()); ++f) {
      const std::vector<int> loop = face_vertices(m, f);
      out.push_back({name + ": " + at("face", f) + " size", double(loop.size())});
      for (std::size_t k = 0; k < loop.size(); ++k)
        out.push_back({name + ": " + at(at("face", f), k), double(loop[k])});
    }
    return out;
  });
  const TraversalRun normals_of_each = GFXLAB_RUNS([](const std::string& name, const HalfEdgeMesh& m) {
    Values out;
    const std::vector<Vec3> normals = vertex_normals(m);
    out.push_back({name + ": normals", double(normals.size())});
    for (std::size_t v = 0; v < normals.size(); ++v) add_vec(out, name + ": " + at("normal", v), normals[v]);
    return out;
  });
  const std::vector<std::string> topologies = {"cube", "torus",           "two-holed torus",
                                               "fan",  "grid with holes", "two pieces"};
  return {
      traversal_check("one_ring: every vertex of an icosphere and of a grid with holes (shuffled numbering)",
                      6, {"icosphere", "grid with holes", "fan"}, ring_of_each,
                      GFXLAB_EXPECTS([](const std::string& name, const IndexedMesh& mesh) {
                        Values out;
                        for (int v = 0; v < static_cast<int>(mesh.positions.size()); ++v)
                          add_ring(out, name + ": " + at("vertex", v), reference_one_ring(mesh, v));
                        return out;
                      })),
      traversal_check(
          "face_vertices: quads, triangles and a fan (shuffled numbering)", 3, {"cube", "quad grid", "fan"},
          faces_of_each, GFXLAB_EXPECTS([](const std::string& name, const IndexedMesh& mesh) {
            Values out;
            for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
              out.push_back({name + ": " + at("face", f) + " size", double(mesh.faces[f].size())});
              for (std::size_t k = 0; k < mesh.faces[f].size(); ++k)
                out.push_back({name + ": " + at(at("face", f), k), double(mesh.faces[f][k])});
            }
            return out;
          })),
      traversal_check("boundary_loops: a grid with three holes, a fan, a closed cube", 5,
                      {"grid with holes", "fan", "cube", "two pieces"},
                      GFXLAB_RUNS([](const std::string& name, const HalfEdgeMesh& m) {
                        return loop_values(name, boundary_loops(m));
                      }),
                      GFXLAB_EXPECTS([](const std::string& name, const IndexedMesh& mesh) {
                        return loop_values(name, reference_boundary_loops(mesh));
                      })),
      traversal_check("topology: chi and genus of a sphere, a torus, a two-holed torus, a disk, two pieces",
                      6, topologies, GFXLAB_RUNS([](const std::string& name, const HalfEdgeMesh& m) {
                        return topology_values(name, topology(m));
                      }),
                      GFXLAB_EXPECTS([](const std::string& name, const IndexedMesh& mesh) {
                        return topology_values(name, reference_topology(mesh));
                      })),
      traversal_check("vertex_normals: angle-weighted from the one-ring; back-to-back and thin faces", 5,
                      {"icosphere", "grid with holes", "cube", "pillow", "thin"}, normals_of_each,
                      GFXLAB_EXPECTS([](const std::string& name, const IndexedMesh& mesh) {
                        Values out;
                        const std::vector<Vec3> normals = reference_vertex_normals(mesh);
                        out.push_back({name + ": normals", double(normals.size())});
                        for (std::size_t v = 0; v < normals.size(); ++v)
                          add_vec(out, name + ": " + at("normal", v), normals[v]);
                        return out;
                      }),
                      {1e-9, 0.0}),
  };
}

/// Module 11's image checks: the whole pipeline (11.1-11.3, and the CPU version's 02-04 rasterizer)
/// against each version's golden.
ImageCheckTable image_table(const std::string& folder) {
  return {scenes_folder(folder),
          {2, 0.002},
          {2, 0.004},
          {
              {"11.3",
               1,
               "a uv sphere welded shut: no red seam, smooth normals (cpu)",
               "cpu",
               "uv_sphere",
               {},
               "uv_sphere-cpu"},
              {"11.3",
               1,
               "an open grid with holes and a vertex's one-ring (cpu)",
               "cpu",
               "open_grid",
               {"ring_vertex=17"},
               "open_grid-cpu"},
              {"11.3", 1, "a uv sphere welded shut (gl)", "gl", "uv_sphere", {}, "uv_sphere-gl"},
              {"11.3", 1, "a tube's two boundary loops (gl)", "gl", "tube", {}, "tube-gl"},
              {"11.3",
               1,
               "a torus welded at both seams (cpu)",
               "cpu",
               "torus",
               {},
               "torus-cpu",
               Visibility::Hidden},
          }};
}

std::vector<Check> all_checks(const std::string& folder) {
  std::vector<Check> checks = weld_checks();
  append(checks, build_checks());
  append(checks, traversal_checks());
  append(checks, image_checks(image_table(folder)));
  return in_task_order(std::move(checks));
}

}  // namespace

}  // namespace gfxlab::meshes

namespace gfxlab {

std::vector<Check> meshes_checks(const ModuleName& name) {
  return meshes::all_checks(name.folder());
}

}  // namespace gfxlab
