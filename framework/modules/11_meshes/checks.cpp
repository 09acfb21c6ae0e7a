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
#include "modules/11_meshes/loop_gl.h"
#if !defined(GFXLAB_CHECK_RUNNER)
#include "modules/11_meshes/truth.h"
#endif

namespace gfxlab::meshes {

namespace {

using Values = NamedValues;

constexpr ValueTolerance kExact{0.0, 0.0};
constexpr ValueTolerance kPositions{1e-12, 1e-12};
/// The GL Loop step computes in float: 2e-6 plus 2e-6 of the value (the measured error is under a
/// quarter of that: README).
constexpr ValueTolerance kGlPositions{2e-6, 2e-6};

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
      weld_check("exact weld: a cube's 12 shuffled triangles into 8 vertices", 3, cube, 0.0, false),
      weld_check("exact weld: -0.0 is 0.0; a triangle whose corners weld into two is left out", 2,
                 signed_zero_soup, 0.0, false),
      weld_check("tolerance: each corner joins the lowest vertex within it (a chain does not merge)", 2,
                 chain_soup, 1.0, false),
      weld_check(
          "attributes: each vertex keeps its first corner's normal, uv and colour", 2,
          [] {
            return soup_with_own_attributes(grid(4, 3, {{1, 1}}, false), 3);
          },
          0.0, true),
      weld_check(
          "tolerance: an icosphere's corners moved by 1e-7 weld within 1e-5", 2,
          [] { return jittered(soup_of(icosphere(2), 9), 1e-7, 4); }, 1e-5, false),
      big_weld_check(2),
      big_tolerance_weld_check(2),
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
      build_check("a tetrahedron: pairs, face loops and one-rings", 1, tetrahedron),
      build_check("a cube of six quads (faces of four)", 2,
                  [] {
                    return voxel_surface({{0, 0, 0}});
                  }),
      build_check("an icosphere: 80 faces, valences 5 and 6", 2, [] { return icosphere(1); }),
      build_check("an open grid with two holes: boundary half-edges and their loops", 2,
                  [] {
                    return grid(5, 4, {{1, 1}, {3, 2}}, false);
                  }),
      build_check("a 100-spoke fan and three isolated vertices", 1,
                  [] {
                    IndexedMesh m = fan_disk(100);
                    m.positions.insert(m.positions.end(), {{5, 5, 5}, {6, 6, 6}, {7, 7, 7}});
                    return m;
                  }),
      build_check("two pieces: a torus of quads and a lone triangle", 1,
                  [] {
                    return disjoint_union(holed_slab(3, 3, {{1, 1}}),
                                          face_list({{9, 0, 0}, {10, 0, 0}, {9, 1, 0}}, {{0, 1, 2}}));
                  }),
      defect_check("each defect refused, naming its face, edge or vertex", 2, false),
      defect_check("the first defect in the contract's order is the one named", 2, true),
      big_build_check(2),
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
                      2, {"icosphere", "grid with holes", "fan"}, ring_of_each,
                      GFXLAB_EXPECTS([](const std::string& name, const IndexedMesh& mesh) {
                        Values out;
                        for (int v = 0; v < static_cast<int>(mesh.positions.size()); ++v)
                          add_ring(out, name + ": " + at("vertex", v), reference_one_ring(mesh, v));
                        return out;
                      })),
      traversal_check(
          "face_vertices: quads, triangles and a fan (shuffled numbering)", 1, {"cube", "quad grid", "fan"},
          faces_of_each, GFXLAB_EXPECTS([](const std::string& name, const IndexedMesh& mesh) {
            Values out;
            for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
              out.push_back({name + ": " + at("face", f) + " size", double(mesh.faces[f].size())});
              for (std::size_t k = 0; k < mesh.faces[f].size(); ++k)
                out.push_back({name + ": " + at(at("face", f), k), double(mesh.faces[f][k])});
            }
            return out;
          })),
      traversal_check("boundary_loops: a grid with three holes, a fan, a closed cube", 2,
                      {"grid with holes", "fan", "cube", "two pieces"},
                      GFXLAB_RUNS([](const std::string& name, const HalfEdgeMesh& m) {
                        return loop_values(name, boundary_loops(m));
                      }),
                      GFXLAB_EXPECTS([](const std::string& name, const IndexedMesh& mesh) {
                        return loop_values(name, reference_boundary_loops(mesh));
                      })),
      traversal_check("topology: chi and genus of a sphere, a torus, a two-holed torus, a disk, two pieces",
                      3, topologies, GFXLAB_RUNS([](const std::string& name, const HalfEdgeMesh& m) {
                        return topology_values(name, topology(m));
                      }),
                      GFXLAB_EXPECTS([](const std::string& name, const IndexedMesh& mesh) {
                        return topology_values(name, reference_topology(mesh));
                      })),
      traversal_check("vertex_normals: angle-weighted from the one-ring; back-to-back and thin faces", 2,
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

// ---- 11.4: local operations, on the check's own half-edge meshes ---------------------------------

/// The meshes the operation checks run on, by name (the same on both sides).
IndexedMesh operation_mesh(const std::string& name) {
  if (name == "icosphere") return icosphere(1);
  if (name == "grid") return grid(4, 3, {{1, 1}}, false);
  if (name == "two triangles") return grid(1, 1, {}, false);
  if (name == "cube of quads") return voxel_surface({{0, 0, 0}});
  if (name == "tetrahedron") return tetrahedron();
  if (name == "pillow") return face_list({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 1}});
  if (name == "triangle") return face_list({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}});
  if (name == "starred icosahedron") return starred_icosahedron();
  return IndexedMesh{};
}

/// One operation of a check: what, on the edge whose half-edge h runs a -> b.
struct Step {
  Operation op;
  int a, b;
};

std::string step_name(std::size_t k, const Step& s) {
  static const char* const kOps[] = {"flip", "split", "collapse"};
  return "op " + std::to_string(k) + " (" + kOps[static_cast<int>(s.op)] + " " + std::to_string(s.a) +
         " -> " + std::to_string(s.b) + ")";
}

/// A face loop rotated to start at its smallest vertex (the student may name any of its half-edges).
std::vector<int> canonical_loop(std::vector<int> loop) {
  if (!loop.empty()) std::rotate(loop.begin(), std::min_element(loop.begin(), loop.end()), loop.end());
  return loop;
}

/// A surface as values: each face's loop (empty when removed), each vertex in a face and its
/// position (a vertex in no face has none).
Values surface_values(const std::string& name, const std::vector<std::vector<int>>& loops,
                      const std::vector<char>& in_face, const std::vector<Vec3>& positions) {
  Values out = {{name + ": faces", double(loops.size())}, {name + ": vertices", double(positions.size())}};
  for (std::size_t f = 0; f < loops.size(); ++f) {
    const std::vector<int> loop = canonical_loop(loops[f]);
    out.push_back({name + ": " + at("face", f) + " size", double(loop.size())});
    for (std::size_t k = 0; k < loop.size(); ++k)
      out.push_back({name + ": " + at(at("face", f), k), double(loop[k])});
  }
  for (std::size_t v = 0; v < positions.size(); ++v) {
    out.push_back({name + ": " + at("vertex", v) + " in a face", in_face[v] ? 1.0 : 0.0});
    if (in_face[v]) add_vec(out, name + ": " + at("position", v), positions[v]);
  }
  return out;
}

/// What one operation did, on either side.
struct StepOutcome {
  bool edge = false;  ///< the step's a-b is an edge of the mesh
  bool done = false;
  double returned = 0;
  bool local = true;  ///< the records it changed are within a local operation's bound
  double vertices_added = 0, edges_added = 0, faces_added = 0, halfedges_added = 0;
  double problems = 0;  ///< validate()'s count after it
};

/// A step's outcome as values (only whether it is an edge when it is not).
Values outcome_values(const std::string& name, const StepOutcome& o) {
  Values out = {{name + ": is an edge", o.edge ? 1.0 : 0.0}};
  if (!o.edge) return out;
  out.insert(out.end(), {{name + ": done", o.done ? 1.0 : 0.0},
                         {name + ": returned", o.returned},
                         {name + ": records changed within a local bound", o.local ? 1.0 : 0.0},
                         {name + ": vertices added", o.vertices_added},
                         {name + ": edges added", o.edges_added},
                         {name + ": faces added", o.faces_added},
                         {name + ": half-edges added", o.halfedges_added},
                         {name + ": validate() problems", o.problems}});
  return out;
}

#if defined(GFXLAB_CHECK_RUNNER)
/// The student's mesh as a surface: validate()'s count, then (when it validates) each face's loop by
/// next from its halfedge and each vertex's position where its halfedge is not -1.
Values walked_surface(const std::string& name, const HalfEdgeMesh& m) {
  const std::vector<std::string> problems = validate(m);
  Values out = {{name + ": validate() problems", double(problems.size())}};
  if (!problems.empty()) return out;
  const std::vector<std::vector<int>> loops = face_loops(m);
  std::vector<char> in_face(m.vertices.size());
  std::vector<Vec3> positions(m.vertices.size());
  for (std::size_t v = 0; v < m.vertices.size(); ++v) {
    in_face[v] = m.vertices[v].halfedge >= 0;
    positions[v] = m.vertices[v].position;
  }
  const Values surface = surface_values(name, loops, in_face, positions);
  out.insert(out.end(), surface.begin(), surface.end());
  return out;
}

/// Points edges[e].halfedge of the edge a-b at its half-edge a -> b, so that the operation's h runs
/// a -> b (or, when that is a boundary half-edge, b -> a); returns e, or -1 when a-b is no edge.
int aim_edge(HalfEdgeMesh& m, int a, int b) {
  for (int h = 0; h < static_cast<int>(m.halfedges.size()); ++h)
    if (m.halfedges[h].origin == a && m.destination(h) == b) {
      m.edges[m.halfedges[h].edge].halfedge = h;
      return m.halfedges[h].edge;
    }
  return -1;
}

/// How many of `before`'s records (vertices, edges, faces, half-edges) differ in `after`.
std::size_t records_changed(const HalfEdgeMesh& before, const HalfEdgeMesh& after) {
  std::size_t changed = 0;
  const auto count = [&](const auto& old, const auto& now, auto same) {
    for (std::size_t i = 0; i < old.size(); ++i) changed += i >= now.size() || !same(old[i], now[i]) ? 1 : 0;
  };
  count(before.vertices, after.vertices, [](const Vertex& x, const Vertex& y) {
    return x.position == y.position && x.halfedge == y.halfedge;
  });
  count(before.edges, after.edges, [](const Edge& x, const Edge& y) { return x.halfedge == y.halfedge; });
  count(before.faces, after.faces, [](const Face& x, const Face& y) { return x.halfedge == y.halfedge; });
  count(before.halfedges, after.halfedges, [](const HalfEdge& x, const HalfEdge& y) {
    return x.pair == y.pair && x.next == y.next && x.prev == y.prev && x.face == y.face &&
           x.origin == y.origin && x.edge == y.edge;
  });
  return changed;
}

/// v's valence on a valid mesh (its walk).
int valence(const HalfEdgeMesh& m, int v) {
  const int start = m.vertices[v].halfedge;
  int n = 0, h = start;
  if (start >= 0) do {
      ++n;
      h = m.next(m.pair(h));
    } while (h != start);
  return n;
}

/// The student's operation on edge e; true when it was done, and its return value in `returned`.
bool run_operation(HalfEdgeMesh& m, Operation op, int e, double& returned) {
  if (op == Operation::Flip) {
    const bool done = flip_edge(m, e);
    returned = done ? 1 : 0;
    return done;
  }
  const int result = op == Operation::Split ? split_edge(m, e) : collapse_edge(m, e);
  returned = result;
  return result >= 0;
}

/// One step on the student's mesh: done, returned, whether the records it changed are within a
/// local operation's bound (none when refused; 12 + 2 (valence(a) + valence(b)) when done), the
/// records it added, and validate()'s count after it.
StepOutcome student_step(HalfEdgeMesh& m, const Step& s) {
  StepOutcome o;
  const int e = aim_edge(m, s.a, s.b);
  o.edge = e >= 0;
  if (!o.edge) return o;
  const HalfEdgeMesh before = m;
  const std::size_t bound = 12 + 2 * static_cast<std::size_t>(valence(m, s.a) + valence(m, s.b));
  o.done = run_operation(m, s.op, e, o.returned);
  const std::size_t changed = records_changed(before, m);
  o.local = o.done ? changed <= bound : changed == 0;
  o.vertices_added = double(m.vertices.size()) - double(before.vertices.size());
  o.edges_added = double(m.edges.size()) - double(before.edges.size());
  o.faces_added = double(m.faces.size()) - double(before.faces.size());
  o.halfedges_added = double(m.halfedges.size()) - double(before.halfedges.size());
  o.problems = double(validate(m).size());
  return o;
}

/// One step's values; false when the mesh no longer validates (the walks of later steps would not end).
bool step_values(HalfEdgeMesh& m, const Step& s, const std::string& name, Values& out) {
  const StepOutcome o = student_step(m, s);
  const Values v = outcome_values(name, o);
  out.insert(out.end(), v.begin(), v.end());
  return o.problems == 0;
}

/// The steps on the check's own half-edge mesh of `mesh`, in turn, then the surface (each value
/// named after `label`).
Values run_steps(const std::string& label, const std::string& mesh, const std::vector<Step>& steps,
                 std::uint32_t seed) {
  HalfEdgeMesh m = given_half_edge(operation_mesh(mesh), seed);
  Values out;
  for (std::size_t k = 0; k < steps.size(); ++k)
    if (!step_values(m, steps[k], label + " " + step_name(k, steps[k]), out)) return out;
  const Values surface = walked_surface(label, m);
  out.insert(out.end(), surface.begin(), surface.end());
  return out;
}
#else
/// The references' surface of a face list (a removed face empty, a vertex in no face removed).
Values expected_surface(const std::string& name, const IndexedMesh& m) {
  std::vector<char> in_face(m.positions.size(), 0);
  for (const std::vector<int>& f : m.faces)
    for (const int v : f) in_face[v] = 1;
  Values out = {{name + ": validate() problems", 0.0}};
  const Values surface = surface_values(name, m.faces, in_face, m.positions);
  out.insert(out.end(), surface.begin(), surface.end());
  return out;
}

/// What one step gives by the references (the student's return value: flip 1 or 0, split the new
/// vertex, collapse the kept one: the one a -> b starts at, or b -> a when a -> b is a boundary
/// half-edge; a split adds one edge more than faces, and two half-edges an edge).
StepOutcome reference_step(IndexedMesh& m, const Step& s) {
  StepOutcome o;
  const IndexedMesh before = m;
  const int refused = reference_operation(m, s.op, s.a, s.b);
  o.edge = refused >= 0;
  if (!o.edge) return o;
  o.done = refused == 0;
  bool a_runs_to_b = false;
  for (const std::vector<int>& f : before.faces)
    for (std::size_t k = 0; k < f.size(); ++k) a_runs_to_b |= f[k] == s.a && f[(k + 1) % f.size()] == s.b;
  o.returned = o.done ? 1 : 0;
  if (s.op == Operation::Split) o.returned = o.done ? double(before.positions.size()) : -1;
  if (s.op == Operation::Collapse) o.returned = o.done ? (a_runs_to_b ? s.a : s.b) : -1;
  o.vertices_added = double(m.positions.size()) - double(before.positions.size());
  o.faces_added = double(m.faces.size()) - double(before.faces.size());
  o.edges_added = o.faces_added > 0 ? o.faces_added + 1 : 0;
  o.halfedges_added = 2 * o.edges_added;
  return o;
}

void expected_step(IndexedMesh& m, const Step& s, const std::string& name, Values& out) {
  const Values v = outcome_values(name, reference_step(m, s));
  out.insert(out.end(), v.begin(), v.end());
}

Values expected_steps(const std::string& label, const std::string& mesh, const std::vector<Step>& steps) {
  IndexedMesh m = operation_mesh(mesh);
  Values out;
  for (std::size_t k = 0; k < steps.size(); ++k)
    expected_step(m, steps[k], label + " " + step_name(k, steps[k]), out);
  const Values surface = expected_surface(label, m);
  out.insert(out.end(), surface.begin(), surface.end());
  return out;
}
#endif

/// The operations on a mesh: each case's steps in turn on a fresh copy of the check's own
/// half-edge mesh of it (shuffled numbering), then its surface.
struct OperationCase {
  std::string mesh;
  std::vector<Step> steps;
};

std::string case_label(std::size_t k, const OperationCase& c) {
  return "case " + std::to_string(k) + " (" + c.mesh + ")";
}

Check operation_check(const std::string& what, double points, std::vector<OperationCase> cases,
                      Visibility visibility = Visibility::Visible) {
  return named_values_check(check_header("11.4", points, what, visibility), GFXLAB_RUNS([cases] {
                              Values out;
                              std::uint32_t seed = 41;
                              for (std::size_t k = 0; k < cases.size(); ++k) {
                                const OperationCase& c = cases[k];
                                const Values v = run_steps(case_label(k, c), c.mesh, c.steps, seed++);
                                out.insert(out.end(), v.begin(), v.end());
                              }
                              return out;
                            }),
                            GFXLAB_EXPECTS([cases] {
                              Values out;
                              for (std::size_t k = 0; k < cases.size(); ++k) {
                                const OperationCase& c = cases[k];
                                const Values v = expected_steps(case_label(k, c), c.mesh, c.steps);
                                out.insert(out.end(), v.begin(), v.end());
                              }
                              return out;
                            }()),
                            kPositions);
}

/// The edges of a surface as sorted pairs (u < v): the same list on both sides when the student's
/// mesh is right, so that a random choice from it picks the same edge.
std::vector<std::pair<int, int>> sorted_edges(const std::vector<std::vector<int>>& loops) {
  std::vector<std::pair<int, int>> edges;
  for (const std::vector<int>& f : loops)
    for (std::size_t k = 0; k < f.size(); ++k) edges.push_back(std::minmax(f[k], f[(k + 1) % f.size()]));
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

/// The next random step of a fuzz run: an edge of the list, a direction and an operation.
Step random_step(std::mt19937& rng, const std::vector<std::pair<int, int>>& edges) {
  const auto [u, v] = edges[rng() % edges.size()];
  const bool forward = rng() % 2 == 0;
  const Operation op = static_cast<Operation>(rng() % 3);
  return {op, forward ? u : v, forward ? v : u};
}

/// What a fuzz run adds up besides each operation's return value.
struct FuzzTally {
  double beyond_local_bound = 0, vertices_added = 0, edges_added = 0, faces_added = 0, halfedges_added = 0;
  double first_invalid = -1;  ///< the operation after which the mesh no longer validated

  void add(const StepOutcome& o) {
    beyond_local_bound += o.local ? 0 : 1;
    vertices_added += o.vertices_added;
    edges_added += o.edges_added;
    faces_added += o.faces_added;
    halfedges_added += o.halfedges_added;
  }

  void add_to(Values& out, const std::string& name) const {
    out.insert(out.end(), {{name + ": operations beyond a local bound", beyond_local_bound},
                           {name + ": vertices added", vertices_added},
                           {name + ": edges added", edges_added},
                           {name + ": faces added", faces_added},
                           {name + ": half-edges added", halfedges_added},
                           {name + ": first operation after which it does not validate", first_invalid}});
  }
};

#if defined(GFXLAB_CHECK_RUNNER)
/// The fuzz run on the student's functions: each operation's return value, the tally, the surface.
Values student_fuzz(const std::string& mesh, int count, std::uint32_t seed) {
  HalfEdgeMesh m = given_half_edge(operation_mesh(mesh), seed);
  std::mt19937 rng(seed);
  Values out;
  FuzzTally tally;
  for (int k = 0; k < count && tally.first_invalid < 0; ++k) {
    const Step s = random_step(rng, sorted_edges(face_loops(m)));
    const StepOutcome o = student_step(m, s);
    tally.add(o);
    if (o.problems > 0) tally.first_invalid = k;
    out.push_back({mesh + " " + step_name(k, s) + ": returned", o.returned});
  }
  tally.add_to(out, mesh);
  if (tally.first_invalid < 0) {
    const Values surface = walked_surface(mesh, m);
    out.insert(out.end(), surface.begin(), surface.end());
  }
  return out;
}
#else
/// The same run on the references.
Values reference_fuzz(const std::string& mesh, int count, std::uint32_t seed) {
  IndexedMesh m = operation_mesh(mesh);
  std::mt19937 rng(seed);
  Values out;
  FuzzTally tally;
  for (int k = 0; k < count; ++k) {
    const Step s = random_step(rng, sorted_edges(m.faces));
    const StepOutcome o = reference_step(m, s);
    tally.add(o);
    out.push_back({mesh + " " + step_name(k, s) + ": returned", o.returned});
  }
  tally.add_to(out, mesh);
  const Values surface = expected_surface(mesh, m);
  out.insert(out.end(), surface.begin(), surface.end());
  return out;
}
#endif

/// `count` random flips, splits and collapses on `mesh` (each on an edge picked from the sorted
/// edge list, so the same edge on both sides), each followed by validate(): each one's return
/// value, the records it changed, what it added, and the surface at the end.
Check fuzz_check(const std::string& what, double points, const std::string& mesh, int count,
                 Visibility visibility = Visibility::Visible) {
  const std::uint32_t seed = 1000 + static_cast<std::uint32_t>(count);
  return named_values_check(check_header("11.4", points, what, visibility),
                            GFXLAB_RUNS([mesh, count, seed] { return student_fuzz(mesh, count, seed); }),
                            GFXLAB_EXPECTS(reference_fuzz(mesh, count, seed)), kPositions);
}

#if defined(GFXLAB_CHECK_RUNNER)
/// The number of boundary loops of a valid mesh (each walked once).
int boundary_loop_count(const HalfEdgeMesh& m) {
  std::vector<char> seen(m.halfedges.size(), 0);
  int loops = 0;
  for (int h = 0; h < static_cast<int>(m.halfedges.size()); ++h) {
    if (seen[h] || m.halfedges[h].face != -1 || m.halfedges[h].origin < 0) continue;
    ++loops;
    for (int x = h; !seen[x]; x = m.next(x)) seen[x] = 1;
  }
  return loops;
}
#endif

/// 60,000 random operations on the edges of a 405,000-face grid, by edge number: a local
/// operation takes a few steps each, one that scans the mesh (every half-edge out of b found by a
/// search) some 10^10 in all.
Check big_operations_check(double points) {
  Check check = named_values_check(
      check_header("11.4", points, "60,000 random operations on a 405,000-face grid, each local",
                   Visibility::Hidden),
      GFXLAB_RUNS([] {
        HalfEdgeMesh m = given_half_edge(grid(450, 450, {}, false), 77);
        std::mt19937 rng(78);
        std::array<int, 3> tried{}, done{};
        for (int k = 0; k < 60000; ++k) {
          const int e = static_cast<int>(rng() % m.edges.size());
          const int op = static_cast<int>(rng() % 3);
          if (m.edges[e].halfedge < 0) continue;
          double returned = 0;
          ++tried[op];
          done[op] += run_operation(m, static_cast<Operation>(op), e, returned) ? 1 : 0;
        }
        const std::size_t problems = validate(m).size();
        Values out = {{"validate() problems", double(problems)}};
        if (problems > 0) return out;
        double chi = 0;
        for (const Vertex& v : m.vertices) chi += v.halfedge >= 0 ? 1 : 0;
        for (const Edge& e : m.edges) chi -= e.halfedge >= 0 ? 1 : 0;
        for (const Face& f : m.faces) chi += f.halfedge >= 0 ? 1 : 0;
        out.insert(out.end(), {{"chi", chi},
                               {"boundary loops", double(boundary_loop_count(m))},
                               {"a quarter of the flips done", 4 * done[0] >= tried[0] ? 1.0 : 0.0},
                               {"a quarter of the splits done", 4 * done[1] >= tried[1] ? 1.0 : 0.0},
                               {"a quarter of the collapses done", 4 * done[2] >= tried[2] ? 1.0 : 0.0}});
        return out;
      }),
      GFXLAB_EXPECTS(Values{{"validate() problems", 0.0},
                            {"chi", 1.0},
                            {"boundary loops", 1.0},
                            {"a quarter of the flips done", 1.0},
                            {"a quarter of the splits done", 1.0},
                            {"a quarter of the collapses done", 1.0}}),
      kExact);
  check.timeout_seconds = 10;
  return check;
}

std::vector<Check> operation_checks() {
  constexpr Operation kFlip = Operation::Flip, kSplit = Operation::Split, kCollapse = Operation::Collapse;
  return {
      operation_check(
          "flip: f0 = (d, c, a), f1 = (c, d, b); on an icosphere, a grid, beside a valence-3 vertex", 2,
          {{"icosphere", {{kFlip, 0, 12}}},
           {"icosphere", {{kFlip, 14, 0}}},
           {"grid", {{kFlip, 1, 6}}},
           {"starred icosahedron", {{kFlip, 5, 1}}}}),
      operation_check("flip refused, the mesh untouched: a boundary edge, quads, a valence-3 vertex, a "
                      "pillow (then a flip done)",
                      2,
                      {{"grid", {{kFlip, 0, 1}, {kFlip, 1, 6}}},
                       {"cube of quads", {{kFlip, 0, 1}}},
                       {"starred icosahedron", {{kFlip, 11, 12}, {kFlip, 5, 1}}},
                       {"pillow", {{kFlip, 0, 1}}}}),
      operation_check("flip twice gives back the faces (f0 and f1 swapped)", 1,
                      {{"icosphere", {{kFlip, 0, 12}, {kFlip, 20, 14}}}}),
      operation_check("split: an interior edge and a boundary edge (the midpoint, four or two faces)", 3,
                      {{"icosphere", {{kSplit, 0, 12}}},
                       {"grid", {{kSplit, 0, 1}}},
                       {"grid", {{kSplit, 6, 0}}},
                       {"cube of quads", {{kSplit, 0, 1}}}}),
      operation_check("collapse: an interior edge, a boundary edge, a valence-3 vertex merged", 3,
                      {{"icosphere", {{kCollapse, 0, 12}}},
                       {"grid", {{kCollapse, 5, 0}}},
                       {"starred icosahedron", {{kCollapse, 11, 12}}}}),
      operation_check("collapse refused, the mesh untouched: quads, a hanging triangle, a pinch, the link "
                      "condition, a tetrahedron (then a collapse done)",
                      3,
                      {{"cube of quads", {{kCollapse, 0, 1}}},
                       {"grid", {{kCollapse, 9, 3}, {kCollapse, 1, 6}, {kCollapse, 5, 0}}},
                       {"triangle", {{kCollapse, 0, 1}}},
                       {"two triangles", {{kCollapse, 0, 3}}},
                       {"starred icosahedron", {{kCollapse, 0, 11}, {kCollapse, 11, 12}}},
                       {"tetrahedron", {{kCollapse, 0, 1}}},
                       {"pillow", {{kCollapse, 0, 1}}}}),
      operation_check("split then collapse of the new edge gives back the counts", 1,
                      {{"icosphere", {{kSplit, 0, 12}, {kCollapse, 42, 12}}},
                       {"grid", {{kSplit, 0, 1}, {kCollapse, 20, 1}}}}),
      fuzz_check("300 random operations on an icosphere, valid after each", 2, "icosphere", 300),
      fuzz_check("300 random operations on a grid with a hole, valid after each", 1, "grid", 300),
      fuzz_check("1,000 random operations on an icosphere, valid after each", 1, "icosphere", 1000,
                 Visibility::Hidden),
      big_operations_check(1),
  };
}

// ---- 11.5: Loop subdivision, on the check's own half-edge meshes ---------------------------------

/// The meshes the subdivision checks run on, by name (the same on both sides).
IndexedMesh subdivision_mesh(const std::string& name) {
  if (name == "icosahedron") return icosphere(0);
  if (name == "icosphere") return icosphere(1);
  if (name == "grid with a hole") return grid(4, 3, {{1, 1}}, false);
  if (name == "fan") return fan_disk(7);
  if (name == "torus") return triangulated(holed_slab(3, 3, {{1, 1}}));
  if (name == "creased cube") return triangulated(voxel_surface({{0, 0, 0}}));
  if (name == "starred icosahedron") return starred_icosahedron();
  if (name == "creased grid") return grid(6, 6, {}, false);
  if (name == "double cone") {
    // A fan of 10 around vertex 0 lifted into a cone and closed by a second apex (11): valence 10 at
    // the apexes, 4 on the rim.
    IndexedMesh m = fan_disk(10);
    m.positions[0] = {0, 0, 1};
    m.positions.push_back({0, 0, -1});
    for (int i = 0; i < 10; ++i) m.faces.push_back({11, 1 + (i + 1) % 10, 1 + i});
    return m;
  }
  return IndexedMesh{};
}

/// The creases a subdivision case names, by edge number of its half-edge mesh: the cube's twelve
/// edges (where its faces' normals differ) and the grid's middle row.
std::vector<char> case_creases(const std::string& name, const HalfEdgeMesh& m) {
  std::vector<char> creases;
  if (name != "creased cube" && name != "creased grid") return creases;
  const auto normal = [&](int h) {
    const Vec3 a = m.vertices[m.origin(h)].position, b = m.vertices[m.destination(h)].position;
    const Vec3 c = m.vertices[m.origin(m.prev(h))].position;
    return glm::normalize(glm::cross(b - a, c - a));
  };
  for (const Edge& e : m.edges) {
    const int h = e.halfedge, g = m.pair(h);
    if (name == "creased cube") {
      creases.push_back(glm::dot(normal(h), normal(g)) < 0.5 ? 1 : 0);
    } else {
      const Vec3 a = m.vertices[m.origin(h)].position, b = m.vertices[m.origin(g)].position;
      creases.push_back(a.y == 3.0 && b.y == 3.0 ? 1 : 0);
    }
  }
  return creases;
}

#if !defined(GFXLAB_CHECK_RUNNER)
/// Each edge's two vertices in the half-edge mesh's edge order (what the references number odd
/// vertices by).
std::vector<std::pair<int, int>> edge_vertices(const HalfEdgeMesh& m) {
  std::vector<std::pair<int, int>> out;
  for (const Edge& e : m.edges) out.emplace_back(m.origin(e.halfedge), m.destination(e.halfedge));
  return out;
}
#endif

/// A subdivided mesh as values: counts, every face, every position.
Values subdivided_values(const std::string& name, const IndexedMesh& m) {
  Values out = {{name + ": vertices", double(m.positions.size())},
                {name + ": faces", double(m.faces.size())}};
  for (std::size_t f = 0; f < m.faces.size(); ++f)
    for (std::size_t k = 0; k < m.faces[f].size(); ++k)
      out.push_back({name + ": " + at(at("face", f), k), double(m.faces[f][k])});
  for (std::size_t v = 0; v < m.positions.size(); ++v)
    add_vec(out, name + ": " + at("position", v), m.positions[v]);
  return out;
}

/// How many sharp edges (boundary or crease) each vertex has.
std::vector<int> sharp_counts(const HalfEdgeMesh& m, const std::vector<char>& creases) {
  std::vector<int> count(m.vertices.size(), 0);
  for (std::size_t e = 0; e < m.edges.size(); ++e) {
    const int h = m.edges[e].halfedge;
    if (m.is_boundary(h) || m.is_boundary(m.pair(h)) || (e < creases.size() && creases[e]))
      ++count[m.origin(h)], ++count[m.destination(h)];
  }
  return count;
}

/// Limit positions as values, darts (one sharp edge) left out as the contract says.
Values limit_values(const std::string& name, const std::vector<Vec3>& limit, const std::vector<int>& sharp) {
  Values out = {{name + ": limit positions", double(limit.size())}};
  for (std::size_t v = 0; v < limit.size() && v < sharp.size(); ++v)
    if (sharp[v] != 1) add_vec(out, name + ": " + at("limit", v), limit[v]);
  return out;
}

/// A check of loop_subdivide (or, with `limits`, loop_limit_positions) on the check's own half-edge
/// meshes of `meshes`, with `weights`.
Check subdivision_check(const std::string& what, double points, std::vector<std::string> meshes,
                        LoopWeights weights, bool limits, Visibility visibility = Visibility::Visible) {
  return named_values_check(
      check_header("11.5", points, what, visibility), GFXLAB_RUNS([meshes, weights, limits] {
        Values out;
        std::uint32_t seed = 51;
        for (const std::string& name : meshes) {
          const HalfEdgeMesh m = given_half_edge(subdivision_mesh(name), seed++);
          const LoopOptions options{weights, case_creases(name, m)};
          const Values v =
              limits ? limit_values(name, loop_limit_positions(m, options), sharp_counts(m, options.creases))
                     : subdivided_values(name, loop_subdivide(m, options));
          out.insert(out.end(), v.begin(), v.end());
        }
        return out;
      }),
      GFXLAB_EXPECTS([meshes, weights, limits] {
        Values out;
        std::uint32_t seed = 51;
        for (const std::string& name : meshes) {
          const IndexedMesh mesh = subdivision_mesh(name);
          const HalfEdgeMesh m = given_half_edge(mesh, seed++);
          const LoopOptions options{weights, case_creases(name, m)};
          const Values v =
              limits ? limit_values(name, reference_limit_positions(mesh, edge_vertices(m), options),
                                    sharp_counts(m, options.creases))
                     : subdivided_values(name, reference_loop_subdivide(mesh, edge_vertices(m), options));
          out.insert(out.end(), v.begin(), v.end());
        }
        return out;
      }()),
      kPositions);
}

/// A subdivided big mesh's counts and sums: the positions' sum, and each face's corners' positions
/// weighted by their place (which needs the faces' vertices right, not their numbers).
Values subdivided_summary(const IndexedMesh& m) {
  Vec3 sum(0.0), weighted(0.0);
  for (const Vec3& p : m.positions) sum += p;
  for (const std::vector<int>& f : m.faces)
    for (std::size_t k = 0; k < f.size(); ++k) weighted += double(k + 1) * m.positions[f[k]];
  Values out = {{"vertices", double(m.positions.size())}, {"faces", double(m.faces.size())}};
  add_vec(out, "sum of positions", sum);
  add_vec(out, "sum of face corners (weighted)", weighted);
  return out;
}

Check big_subdivision_check(double points) {
  Check check = named_values_check(
      check_header("11.5", points, "one step on a 100,352-face grid in about linear time",
                   Visibility::Hidden),
      GFXLAB_RUNS([] {
        return subdivided_summary(
            loop_subdivide(given_half_edge(grid(224, 224, {}, false), 59), LoopOptions{}));
      }),
      GFXLAB_EXPECTS([] {
        const IndexedMesh mesh = grid(224, 224, {}, false);
        const HalfEdgeMesh m = given_half_edge(mesh, 59);
        return subdivided_summary(reference_loop_subdivide(mesh, edge_vertices(m), LoopOptions{}));
      }()),
      {1e-9, 1e-12});
  check.timeout_seconds = 10;
  return check;
}

std::vector<Check> subdivision_checks() {
  return {
      subdivision_check("one step: V + E vertices, 4F faces in the contract's order (icosphere, torus)", 2,
                        {"icosphere", "torus"}, LoopWeights::Loop, false),
      subdivision_check(
          "smooth vertices with Loop's beta: an icosahedron (valence 5), a double cone (4 and 10)", 3,
          {"icosahedron", "double cone"}, LoopWeights::Loop, false),
      subdivision_check("Warren's beta, valence 3 among them", 2,
                        {"icosahedron", "double cone", "starred icosahedron"}, LoopWeights::Warren, false),
      subdivision_check("the boundary rule: a grid with a hole and a fan", 2, {"grid with a hole", "fan"},
                        LoopWeights::Loop, false),
      subdivision_check("creases and corners: a cube's twelve edges, a grid's middle row", 2,
                        {"creased cube", "creased grid"}, LoopWeights::Loop, false),
      subdivision_check("limit positions: smooth, boundary, crease and corner vertices", 2,
                        {"icosahedron", "double cone", "fan", "creased cube", "creased grid"},
                        LoopWeights::Loop, true),
      big_subdivision_check(1),
  };
}

// ---- 11.7: the GL Loop step, by transform feedback ------------------------------------------------

/// The GL Loop step's positions on the check's own half-edge meshes of `meshes`, against the
/// references' double-precision step (the GPU computes in float).
Check gl_loop_check(const std::string& what, double points, std::vector<std::string> meshes,
                    LoopWeights weights, Visibility visibility = Visibility::Visible) {
  const auto values = [](const std::string& name, const std::vector<Vec3>& positions) {
    Values out = {{name + ": positions", double(positions.size())}};
    for (std::size_t v = 0; v < positions.size(); ++v)
      add_vec(out, name + ": " + at("position", v), positions[v]);
    return out;
  };
  return named_values_check(
      check_header("11.7", points, what, visibility), "gl",
      GFXLAB_RUNS([meshes, weights, values](ProduceContext& context) {
        Values out;
        std::uint32_t seed = 71;
        for (const std::string& name : meshes) {
          const HalfEdgeMesh m = given_half_edge(subdivision_mesh(name), seed++);
          const LoopOptions options{weights, case_creases(name, m)};
          const Values v =
              values(name, loop_step_gl(m, options, context.gl(), context.module().info().folder()));
          out.insert(out.end(), v.begin(), v.end());
        }
        return out;
      }),
      GFXLAB_EXPECTS([meshes, weights, values] {
        Values out;
        std::uint32_t seed = 71;
        for (const std::string& name : meshes) {
          const IndexedMesh mesh = subdivision_mesh(name);
          const HalfEdgeMesh m = given_half_edge(mesh, seed++);
          const LoopOptions options{weights, case_creases(name, m)};
          const Values v = values(name, reference_loop_subdivide(mesh, edge_vertices(m), options).positions);
          out.insert(out.end(), v.begin(), v.end());
        }
        return out;
      }()),
      kGlPositions);
}

std::vector<Check> gl_loop_checks() {
  return {
      gl_loop_check("GL Loop step: smooth vertices with Loop's beta (an icosahedron, a double cone, a torus)",
                    3, {"icosahedron", "double cone", "torus"}, LoopWeights::Loop),
      gl_loop_check("GL Loop step: the boundary, creases and corners; Warren's beta", 4,
                    {"grid with a hole", "fan", "creased cube", "creased grid", "starred icosahedron"},
                    LoopWeights::Warren),
      gl_loop_check("GL Loop step on a 320-face icosphere and a creased cube with Loop's beta", 2,
                    {"icosphere", "creased cube"}, LoopWeights::Loop, Visibility::Hidden),
  };
}

// ---- 11.6: simplification by quadric error, on the check's own half-edge meshes -----------------

/// The meshes the simplification checks run on, by name, with their targets.
IndexedMesh simplification_mesh(const std::string& name) {
  if (name == "icosphere") return icosphere(3);
  if (name == "bumpy grid") return bumpy_grid(24);
  if (name == "flat grid with holes") return grid(16, 12, {{4, 4}, {10, 7}}, false);
  return IndexedMesh{};
}

/// A simplified mesh as values: validate()'s count, whether its live faces are at most the target
/// and within 2 of it (a collapse removes one or two), and its Hausdorff distance to the original
/// (4 sample steps a triangle side).
Values simplified_values(const std::string& name, const IndexedMesh& original, const IndexedMesh& simplified,
                         double problems, int target) {
  const int faces = static_cast<int>(simplified.faces.size());
  return {{name + ": validate() problems", problems},
          {name + ": faces at most the target, within 2 of it",
           faces <= target && faces >= target - 2 ? 1.0 : 0.0},
          {name + ": Hausdorff distance to the original", hausdorff_distance(original, simplified, 4)}};
}

/// A check of simplify on the check's own half-edge meshes: its validity, its face count and its
/// Hausdorff error against the reference's (within half of it either way: the order of equal
/// costs, the sums' rounding and the kept vertex may differ, the error hardly).
Check simplification_check(const std::string& what, double points,
                           std::vector<std::pair<std::string, int>> cases) {
  return named_values_check(
      check_header("11.6", points, what), GFXLAB_RUNS([cases] {
        Values out;
        std::uint32_t seed = 61;
        for (const auto& [name, target] : cases) {
          const IndexedMesh original = simplification_mesh(name);
          const HalfEdgeMesh result = simplify(given_half_edge(original, seed++), target);
          const double problems = double(validate(result).size());
          const Values v = simplified_values(
              name, original, problems == 0 ? live_face_list(result) : IndexedMesh{}, problems, target);
          out.insert(out.end(), v.begin(), v.end());
        }
        return out;
      }),
      GFXLAB_EXPECTS([cases] {
        Values out;
        for (const auto& [name, target] : cases) {
          const IndexedMesh original = simplification_mesh(name);
          IndexedMesh result = reference_simplify(original, target);
          result.faces.erase(std::remove_if(result.faces.begin(), result.faces.end(),
                                            [](const auto& f) { return f.empty(); }),
                             result.faces.end());
          const Values v = simplified_values(name, original, result, 0.0, target);
          out.insert(out.end(), v.begin(), v.end());
        }
        return out;
      }()),
      {1e-9, 0.5});
}

/// 100,352 faces to 5,000 in 10 s: a queue of the edges does it in well under a second, a search
/// of every edge for each of the some 47,000 collapses (about 7 10^9 cost evaluations) does not.
Check big_simplification_check(double points) {
  Check check = named_values_check(
      check_header("11.6", points, "100,352 faces to 5,000 in about n log n time", Visibility::Hidden),
      GFXLAB_RUNS([] {
        const HalfEdgeMesh result = simplify(given_half_edge(bumpy_grid(224), 67), 5000);
        const double problems = double(validate(result).size());
        int faces = 0;
        for (const Face& f : result.faces) faces += f.halfedge >= 0 ? 1 : 0;
        return Values{
            {"validate() problems", problems},
            {"faces at most the target, within 2 of it", faces <= 5000 && faces >= 4998 ? 1.0 : 0.0}};
      }),
      GFXLAB_EXPECTS(Values{{"validate() problems", 0.0}, {"faces at most the target, within 2 of it", 1.0}}),
      kExact);
  check.timeout_seconds = 10;
  return check;
}

std::vector<Check> simplification_checks() {
  return {
      simplification_check(
          "a 1,280-face icosphere to 200 faces: valid, and its Hausdorff error near the reference's", 3,
          {{"icosphere", 200}}),
      simplification_check("a bumpy open grid to 150 faces: its boundary kept by the boundary planes", 3,
                           {{"bumpy grid", 150}}),
      simplification_check("the planar case: a flat grid with two holes to 60 faces stays in its plane", 2,
                           {{"flat grid with holes", 60}}),
      big_simplification_check(1),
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
              {"11.5",
               1,
               "a torus subdivided twice by your loop_subdivide (cpu)",
               "cpu",
               "torus",
               {"subdivision_levels=2"},
               "torus_subdivided-cpu"},
              {"11.7",
               1,
               "a cube subdivided three times by your loop_step.vert (gl)",
               "gl",
               "cube",
               {"subdivision_levels=3"},
               "cube_subdivided-gl"},
              {"11.6",
               1,
               "a uv sphere simplified by your simplify to a quarter of its faces (cpu)",
               "cpu",
               "uv_sphere",
               {"keep_faces=0.25"},
               "uv_sphere_simplified-cpu"},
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
  append(checks, operation_checks());
  append(checks, subdivision_checks());
  append(checks, simplification_checks());
  append(checks, gl_loop_checks());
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
