// Module 11 with the reference solutions: the weld against the references on shuffled soups, the
// half-edge mesh of every case valid and walking as the references' face lists say, each defect
// named as its case and the references say, validate() catching each broken invariant, random face
// lists (built or refused, never invalid), the traversals on the check's shuffled meshes, the
// topology of known surfaces, vertex normals against the framework's own, and the module's
// pictures and --verbose.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <set>

#include "core/paths.h"
#include "image/compare.h"
#include "module_api/render.h"
#include "modules/11_meshes/cases.h"
#include "modules/11_meshes/pipeline.h"
#include "modules/11_meshes/truth.h"
#include "modules/registry.h"
#include "scene/normals.h"

namespace gfxlab::meshes {
namespace {

const std::string kDir = "data/scenes/11_meshes/";

/// A vertex's ring rotated to start at its smallest neighbour.
std::vector<int> rotated(std::vector<int> ring) {
  if (!ring.empty()) std::rotate(ring.begin(), std::min_element(ring.begin(), ring.end()), ring.end());
  return ring;
}

/// Every mesh of known topology the tests walk, by name.
std::vector<std::pair<std::string, IndexedMesh>> known_meshes() {
  IndexedMesh pieces = disjoint_union(icosphere(0), grid(2, 2, {}, false));
  pieces.positions.push_back({4, 4, 4});
  return {{"tetrahedron", tetrahedron()},
          {"cube", voxel_surface({{0, 0, 0}})},
          {"icosphere", icosphere(2)},
          {"torus", holed_slab(3, 3, {{1, 1}})},
          {"two-holed torus", holed_slab(3, 5, {{1, 1}, {1, 3}})},
          {"three-holed torus", holed_slab(7, 3, {{1, 1}, {3, 1}, {5, 1}})},
          {"fan", fan_disk(100)},
          {"single triangle", face_list({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}})},
          {"grid with holes", grid(6, 5, {{1, 1}, {4, 1}, {2, 3}}, false)},
          {"quad grid", grid(4, 3, {{1, 1}}, true)},
          {"two pieces", pieces}};
}

TEST(MeshesWeld, MatchesTheReferenceOnShuffledSoupsExactAndWithinATolerance) {
  int cases = 0;
  for (const auto& [name, mesh] : known_meshes())
    for (const std::uint32_t seed : {0u, 3u, 17u})
      for (const double tolerance : {0.0, 1e-6, 0.3}) {
        const std::vector<Corner> soup = soup_of(mesh, seed);
        const IndexedMesh got = weld(soup, tolerance), want = reference_weld(soup, tolerance);
        ASSERT_EQ(got.positions, want.positions) << name << " seed " << seed << " tolerance " << tolerance;
        ASSERT_EQ(got.faces, want.faces) << name << " seed " << seed << " tolerance " << tolerance;
        ASSERT_EQ(got.colors, want.colors) << name;
        ++cases;
      }
  EXPECT_EQ(cases, 99);
}

TEST(MeshesWeld, ASoupOfAClosedMeshWeldsBackIntoItsVerticesAndFaces) {
  // Shuffled triangles, rotated corners: the same surface, vertices numbered by first use.
  const IndexedMesh sphere = icosphere(2);
  const IndexedMesh welded = weld(soup_of(sphere, 5), 0.0);
  EXPECT_EQ(welded.positions.size(), sphere.positions.size());
  EXPECT_EQ(welded.faces.size(), sphere.faces.size());
  EXPECT_TRUE(validate(build_half_edge(welded)).empty());
  EXPECT_EQ(topology(build_half_edge(welded)).euler_characteristic, 2);
}

/// What walking `m` gives for each face and vertex, to compare with the references' face list.
void expect_walks_as_the_face_list_says(const HalfEdgeMesh& m, const IndexedMesh& mesh,
                                        const std::string& name) {
  ASSERT_EQ(m.faces.size(), mesh.faces.size()) << name;
  ASSERT_EQ(m.vertices.size(), mesh.positions.size()) << name;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    EXPECT_EQ(face_vertices(m, static_cast<int>(f)), mesh.faces[f]) << name;
  for (int v = 0; v < static_cast<int>(mesh.positions.size()); ++v) {
    const std::vector<int> ring = one_ring(m, v);
    const bool interior = m.vertices[v].halfedge >= 0 && !m.is_boundary(m.vertices[v].halfedge);
    EXPECT_EQ(interior ? rotated(ring) : ring, reference_one_ring(mesh, v)) << name << " vertex " << v;
  }
}

TEST(MeshesHalfEdge, EveryCaseBuildsAValidMeshThatWalksAsItsFaceListSays) {
  for (const auto& [name, mesh] : known_meshes()) {
    const HalfEdgeMesh m = build_half_edge(mesh);
    EXPECT_EQ(validate(m), std::vector<std::string>{}) << name;
    expect_walks_as_the_face_list_says(m, mesh, name);
    const HalfEdgeMesh given = given_half_edge(mesh, 99);
    EXPECT_EQ(validate(given), std::vector<std::string>{}) << name << " (the check's own builder)";
    expect_walks_as_the_face_list_says(given, mesh, name + " (the check's own builder)");
  }
}

TEST(MeshesHalfEdge, EachDefectCaseIsRefusedAsTheCaseAndTheReferenceSay) {
  for (const DefectCase& c : defect_cases()) {
    const std::optional<ReferenceDefect> reference = reference_defect(c.mesh);
    ASSERT_TRUE(reference) << c.name;
    EXPECT_EQ(reference->defect, c.defect) << c.name;
    EXPECT_EQ(reference->face, c.face) << c.name;
    EXPECT_EQ(reference->vertex_a, c.vertex_a) << c.name;
    EXPECT_EQ(reference->vertex_b, c.vertex_b) << c.name;
    try {
      build_half_edge(c.mesh);
      ADD_FAILURE() << c.name << ": built";
    } catch (const MeshError& e) {
      EXPECT_EQ(e.defect, c.defect) << c.name << ": " << e.what();
      EXPECT_EQ(e.face, c.face) << c.name << ": " << e.what();
      EXPECT_EQ(e.vertex_a, c.vertex_a) << c.name << ": " << e.what();
      EXPECT_EQ(e.vertex_b, c.vertex_b) << c.name << ": " << e.what();
    }
  }
}

TEST(MeshesHalfEdge, RandomFaceListsAreBuiltValidOrRefusedAsTheReferenceSays) {
  std::mt19937 rng(2026);
  int built = 0, refused = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    // A few faces on a few vertices: every defect turns up, and some lists are manifold.
    const int vertices = 4 + static_cast<int>(rng() % 6), faces = 1 + static_cast<int>(rng() % 7);
    IndexedMesh mesh;
    for (int v = 0; v < vertices; ++v)
      mesh.positions.push_back({double(rng() % 100), double(rng() % 100), 0.0});
    for (int f = 0; f < faces; ++f) {
      std::vector<int> face;
      const int n = 3 + (rng() % 5 == 0 ? 1 : 0);
      for (int k = 0; k < n; ++k)
        face.push_back(static_cast<int>(rng() % static_cast<unsigned>(vertices + (rng() % 50 == 0))));
      mesh.faces.push_back(face);
    }
    const std::optional<ReferenceDefect> reference = reference_defect(mesh);
    try {
      const HalfEdgeMesh m = build_half_edge(mesh);
      ++built;
      ASSERT_FALSE(reference) << "trial " << trial << ": built, the reference says defect "
                              << static_cast<int>(reference->defect);
      ASSERT_EQ(validate(m), std::vector<std::string>{}) << "trial " << trial;
      expect_walks_as_the_face_list_says(m, mesh, "trial " + std::to_string(trial));
      EXPECT_EQ(topology(m).euler_characteristic, reference_topology(mesh).euler_characteristic);
    } catch (const MeshError& e) {
      ++refused;
      ASSERT_TRUE(reference) << "trial " << trial << ": refused (" << e.what()
                             << "), the reference builds it";
      EXPECT_EQ(e.defect, reference->defect) << "trial " << trial << ": " << e.what();
      EXPECT_EQ(e.face, reference->face) << "trial " << trial;
      EXPECT_EQ(e.vertex_a, reference->vertex_a) << "trial " << trial;
      EXPECT_EQ(e.vertex_b, reference->vertex_b) << "trial " << trial;
    }
  }
  std::cout << "random face lists: " << built << " built, " << refused << " refused\n";
  EXPECT_GT(built, 100);
  EXPECT_GT(refused, 1000);
}

/// `m` with one field of one element changed by `edit`: validate() must name a problem.
template <class Edit>
void expect_caught(const HalfEdgeMesh& m, const std::string& what, Edit edit) {
  HalfEdgeMesh broken = m;
  edit(broken);
  const std::vector<std::string> problems = validate(broken);
  EXPECT_FALSE(problems.empty()) << what;
  EXPECT_LE(problems.size(), 20u) << what;
}

TEST(MeshesValidate, CatchesEachBrokenInvariantAndNeverReadsOutOfRange) {
  const HalfEdgeMesh m = given_half_edge(grid(3, 3, {{1, 1}}, false), 4);
  ASSERT_TRUE(validate(m).empty());
  int interior_out_of_0 = -1;
  for (int k = 0; k < static_cast<int>(m.halfedges.size()); ++k)
    if (m.origin(k) == 0 && !m.is_boundary(k)) interior_out_of_0 = k;
  const int h = m.faces[2].halfedge;
  expect_caught(m, "pair out of range", [&](HalfEdgeMesh& b) { b.halfedges[h].pair = 10000; });
  expect_caught(m, "next out of range", [&](HalfEdgeMesh& b) { b.halfedges[h].next = -5; });
  expect_caught(m, "own pair", [&](HalfEdgeMesh& b) { b.halfedges[h].pair = h; });
  expect_caught(m, "pair not mutual", [&](HalfEdgeMesh& b) { b.halfedges[h].pair = m.next(m.pair(h)); });
  expect_caught(m, "prev not inverse", [&](HalfEdgeMesh& b) { b.halfedges[h].prev = m.next(h); });
  expect_caught(m, "next into another face",
                [&](HalfEdgeMesh& b) { b.halfedges[h].next = m.faces[5].halfedge; });
  expect_caught(m, "wrong origin", [&](HalfEdgeMesh& b) { b.halfedges[h].origin = m.destination(h); });
  expect_caught(m, "edge mismatch",
                [&](HalfEdgeMesh& b) { b.halfedges[h].edge = (m.halfedges[h].edge + 1) % 20; });
  expect_caught(m, "face out of range", [&](HalfEdgeMesh& b) { b.halfedges[h].face = 999; });
  expect_caught(m, "a boundary vertex whose halfedge is interior",
                [&](HalfEdgeMesh& b) { b.vertices[0].halfedge = interior_out_of_0; });
  expect_caught(m, "a face's halfedge elsewhere",
                [&](HalfEdgeMesh& b) { b.faces[0].halfedge = m.faces[1].halfedge; });
  expect_caught(m, "a non-finite position",
                [&](HalfEdgeMesh& b) { b.vertices[3].position.x = std::nan(""); });
  expect_caught(m, "an orphan half-edge", [&](HalfEdgeMesh& b) {
    b.halfedges.push_back({static_cast<int>(b.halfedges.size()), static_cast<int>(b.halfedges.size()),
                           static_cast<int>(b.halfedges.size()), 0, 0, 0});
  });
  // A next cycle that never returns to its start (a lasso) ends the walk, named.
  HalfEdgeMesh lasso = m;
  lasso.halfedges[m.next(m.next(h))].next = m.next(h);
  EXPECT_FALSE(validate(lasso).empty());
}

TEST(MeshesTraversal, TopologyOfKnownSurfaces) {
  struct Known {
    const char* name;
    int chi, genus, boundary_loops, components, isolated;
  };
  const Known known[] = {{"tetrahedron", 2, 0, 0, 1, 0},
                         {"cube", 2, 0, 0, 1, 0},
                         {"icosphere", 2, 0, 0, 1, 0},
                         {"torus", 0, 1, 0, 1, 0},
                         {"two-holed torus", -2, 2, 0, 1, 0},
                         {"three-holed torus", -4, 3, 0, 1, 0},
                         {"fan", 1, 0, 1, 1, 0},
                         {"single triangle", 1, 0, 1, 1, 0},
                         {"grid with holes", -2, 0, 4, 1, 0},
                         {"two pieces", 3, 0, 1, 2, 1}};
  for (const auto& [name, mesh] : known_meshes())
    for (const Known& k : known) {
      if (name != k.name) continue;
      for (const Topology& t : {topology(given_half_edge(mesh, 5)), reference_topology(mesh)}) {
        EXPECT_EQ(t.euler_characteristic, k.chi) << name;
        EXPECT_EQ(t.genus, k.genus) << name;
        EXPECT_EQ(t.boundary_loops, k.boundary_loops) << name;
        EXPECT_EQ(t.components, k.components) << name;
        EXPECT_EQ(t.isolated_vertices, k.isolated) << name;
      }
    }
}

TEST(MeshesTraversal, VertexNormalsMatchTheFrameworksComputedNormalsOfTheSameMesh) {
  double worst = 0;
  for (const auto& [name, mesh] : known_meshes()) {
    bool triangles = true;
    for (const std::vector<int>& f : mesh.faces) triangles = triangles && f.size() == 3;
    if (!triangles) continue;
    Mesh framework;
    for (const Vec3& p : mesh.positions) framework.positions.push_back(glm::vec3(p));
    for (const std::vector<int>& f : mesh.faces)
      for (const int v : f) framework.indices.push_back(static_cast<std::uint32_t>(v));
    compute_normals(framework, NormalOptions{});
    const std::vector<Vec3> normals = vertex_normals(given_half_edge(mesh, 8));
    const std::vector<Vec3> reference = reference_vertex_normals(mesh);
    ASSERT_EQ(normals.size(), framework.normals.size()) << name;
    for (std::size_t v = 0; v < normals.size(); ++v) {
      if (glm::length(Vec3(framework.normals[v])) == 0) continue;
      worst = std::max(worst, glm::length(normals[v] - Vec3(framework.normals[v])));
      EXPECT_LT(glm::length(normals[v] - Vec3(framework.normals[v])), 1e-6) << name << " vertex " << v;
      EXPECT_LT(glm::length(normals[v] - reference[v]), 1e-12) << name << " vertex " << v;
    }
  }
  std::cout << "vertex normals against compute_normals: largest difference " << worst << "\n";
}

TEST(MeshesTraversal, TheChecksOwnMeshesAreShuffledSoAnOrderedShortcutFails) {
  // A traversal that assumed pair(h) == h ^ 1, or boundary half-edges last, would pass on a
  // builder's natural order: on the check's own meshes it must not.
  const HalfEdgeMesh m = given_half_edge(grid(4, 4, {{1, 1}}, false), 21);
  int xor_pairs = 0, boundary_before_interior = 0;
  bool seen_interior = false;
  for (int h = static_cast<int>(m.halfedges.size()) - 1; h >= 0; --h) {
    xor_pairs += m.pair(h) == (h ^ 1);
    seen_interior = seen_interior || !m.is_boundary(h);
    boundary_before_interior += m.is_boundary(h) && seen_interior;
  }
  EXPECT_LT(xor_pairs, static_cast<int>(m.halfedges.size()) / 4);
  EXPECT_GT(boundary_before_interior, 0);
}

// ---- the module: pictures, the log, refusals -------------------------------------------------------

ParameterValues params_with(const Module& module, const std::vector<std::string>& sets) {
  ParameterValues p(module.info().parameters);
  for (const std::string& s : sets) p.set_assignment(s);
  return p;
}

TEST(MeshesModule, EveryBundledSceneDrawsInBothVersionsAndTheyAgree) {
  const auto module = find_module("11");
  GlSession gl;
  for (const std::string& file : module->info().scenes) {
    const Scene scene = load_scene(resolve_path(file));
    const ParameterValues p = params_with(*module, {"ring_vertex=17"});
    const RenderOutput cpu = render_cpu(*module, scene, scene.width, scene.height, p);
    const RenderOutput glr = render_gl(*module, scene, scene.width, scene.height, p, gl);
    const ImageDiff diff = compare_images(cpu.image, glr.image, 2);
    const double share =
        static_cast<double>(diff.differing_pixels) / static_cast<double>(cpu.image.pixels().size());
    std::cout << file << ": CPU " << cpu.milliseconds << " ms, GL " << glr.milliseconds << " ms, "
              << diff.differing_pixels << " pixels over 2 steps, max " << diff.max_abs_any() << " steps\n";
    EXPECT_LT(share, 0.01) << file;
  }
}

TEST(MeshesModule, VerboseNamesTheStagesAndARefusalNamesItsFaceAndEdge) {
  const auto module = find_module("11");
  const Scene grid_scene = load_scene(resolve_path(kDir + "open_grid.json"));
  const RenderOutput out = render_cpu(*module, grid_scene, 64, 48, params_with(*module, {}));
  std::string log;
  for (const StageEntry& e : out.log.entries()) log += e.kind + ": " + e.detail + "\n";
  EXPECT_NE(log.find("weld (11.1): grid: 162 corners -> 42 vertices, 54 faces"), std::string::npos) << log;
  EXPECT_NE(log.find("half-edge (11.2): grid:"), std::string::npos) << log;
  EXPECT_NE(log.find("boundary loops 4"), std::string::npos) << log;
  EXPECT_NE(log.find("skip: one-ring (11.3): left out (ring_vertex -1)"), std::string::npos) << log;

  const Scene book = load_scene(resolve_path(kDir + "non_manifold.json"));
  const RenderOutput refused = render_cpu(*module, book, 64, 48, params_with(*module, {}));
  std::string warnings;
  for (const StageEntry& e : refused.log.entries())
    if (e.kind == "warning") warnings += e.detail + "\n";
  EXPECT_NE(warnings.find("book: not a manifold surface: edge 0 -> 1 of face 2 has a third face"),
            std::string::npos)
      << warnings;
}

/// The render's log, one "kind: detail" line an entry.
std::string log_of(const RenderOutput& out) {
  std::string log;
  for (const StageEntry& e : out.log.entries()) log += e.kind + ": " + e.detail + "\n";
  return log;
}

/// The lecturer's tools: every half-edge as an arrow (a boundary one outside, red), the one-ring and
/// face-loop walks step by step (the last step cyan), the same in both versions; off, nothing of them
/// is drawn or logged; too many half-edges are left out with a warning.
TEST(MeshesModule, HalfEdgeArrowsAndTheWalksStepByStepInBothVersions) {
  const auto module = find_module("11");
  const Scene scene = load_scene(resolve_path(kDir + "open_grid.json"));
  GlSession gl;
  const std::vector<std::string> sets = {"halfedge_arrows=true", "ring_vertex=17", "walk_face=5",
                                         "walk_steps=2"};
  const RenderOutput plain = render_cpu(*module, scene, 160, 120, params_with(*module, {"ring_vertex=17"}));
  const RenderOutput cpu = render_cpu(*module, scene, 160, 120, params_with(*module, sets));
  const RenderOutput glr = render_gl(*module, scene, 160, 120, params_with(*module, sets), gl);
  const std::string log = log_of(cpu);
  EXPECT_NE(log.find("half-edge arrows: grid: 196 arrows"), std::string::npos) << log;
  EXPECT_NE(log.find("face loop (11.3): grid: face 5, 3 vertices"), std::string::npos) << log;
  EXPECT_NE(log.find("walk arrows: grid: 2 of the one-ring's 5 steps, 2 of the face loop's 3"),
            std::string::npos)
      << log;
  EXPECT_EQ(log_of(plain).find("arrows"), std::string::npos) << log_of(plain);
  EXPECT_NE(log_of(plain).find("skip: face loop (11.3): left out (walk_face -1)"), std::string::npos);
  const ImageDiff drawn = compare_images(plain.image, cpu.image, 2);
  EXPECT_GT(drawn.differing_pixels, 2000u) << "the arrows change the picture";
  const ImageDiff versions = compare_images(cpu.image, glr.image, 2);
  EXPECT_LT(versions.differing_pixels, 60u) << "CPU and GL draw the same arrows";
  // The last step is cyan (shaded), red arrows run outside the boundary beside its red edges.
  const auto counts = [](const Image& image) {
    std::size_t cyan = 0, red = 0;
    for (const Color& c : image.pixels()) {
      cyan += c.g > 0.25f && c.b > 0.25f && c.g > 3 * c.r && c.b > 3 * c.r ? 1 : 0;
      red += c.r > 0.25f && c.r > 3 * (c.g + c.b) ? 1 : 0;
    }
    return std::pair(cyan, red);
  };
  const auto [cyan, red] = counts(cpu.image);
  const auto [plain_cyan, plain_red] = counts(plain.image);
  EXPECT_EQ(plain_cyan, 0u);
  EXPECT_GT(cyan, 5u);
  EXPECT_GT(red, plain_red + 100) << plain_red;

  const Scene sphere = load_scene(resolve_path(kDir + "uv_sphere.json"));
  const RenderOutput many = render_cpu(
      *module, sphere, 64, 48, params_with(*module, {"halfedge_arrows=true", "subdivision_levels=3"}));
  EXPECT_NE(log_of(many).find("warning: ball: half-edge arrows left out (43008 half-edges, more than 20000)"),
            std::string::npos)
      << log_of(many);
}

/// crease_angle keeps a cube a cube: its edges turn by 90 degrees, so at 45 every edge is a crease,
/// every corner (three sharp edges) stays, and every new vertex stays on the cube's faces (edges
/// by the B-spline rule, faces by the smooth rule in their plane). At 0 the cube rounds off.
TEST(MeshesModule, ACreaseAngleKeepsTheCubesEdgesAndCornersSharp) {
  const auto module = find_module("11");
  const Scene scene = load_scene(resolve_path(kDir + "cube.json"));
  for (const double angle : {45.0, 0.0}) {
    LabSettings settings = lab_settings(params_with(*module, {"subdivision_levels=2"}));
    settings.crease_angle = angle;
    StageLog log;
    const auto lab = subdivide_lab(prepare_lab(scene, settings, log), scene, settings, nullptr, "", log);
    const IndexedMesh& m = lab->objects.at(0).welded;
    ASSERT_EQ(m.faces.size(), 12u * 16u);
    const double half = static_cast<double>(0.6f);  // the scene's size 1.2, a float
    double off_surface = 0, corner_moved = 0;
    for (std::size_t v = 0; v < m.positions.size(); ++v) {
      const Vec3 p = m.positions[v];
      const double largest = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)});
      off_surface = std::max(off_surface, std::abs(largest - half));
      if (v < 8)
        corner_moved =
            std::max(corner_moved, std::abs(std::abs(p.x) - half) + std::abs(std::abs(p.y) - half) +
                                       std::abs(std::abs(p.z) - half));
    }
    if (angle > 0) {
      EXPECT_LT(off_surface, 1e-12);
      EXPECT_LT(corner_moved, 1e-12);
      std::string text;
      for (const StageEntry& e : log.entries()) text += e.detail + "\n";
      EXPECT_NE(text.find("level 1: 12 faces -> 48 faces, 26 vertices, 12 crease edges"), std::string::npos)
          << text;
    } else {
      EXPECT_GT(off_surface, 0.05);
      EXPECT_GT(corner_moved, 0.1);
    }
  }
}

}  // namespace
}  // namespace gfxlab::meshes
