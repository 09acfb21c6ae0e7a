// Module 11 on extreme and degenerate input (reference solutions): valences 3 and 1000, one
// triangle, isolated vertices, zero-area and needle faces, coordinates of 1e15 and 1e-15, a million
// faces, NaN vertices and a student mesh that breaks its invariants: no crash, no hang, no NaN, a
// clear error naming the input.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "module_api/render.h"
#include "modules/11_meshes/cases.h"
#include "modules/11_meshes/truth.h"
#include "modules/registry.h"
#include "scene/scene.h"

namespace gfxlab::meshes {
namespace {

bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

TEST(MeshesStability, ExtremeValencesOneTriangleAndIsolatedVertices) {
  for (const int spokes : {3, 1000}) {
    const HalfEdgeMesh m = build_half_edge(fan_disk(spokes));
    ASSERT_TRUE(validate(m).empty()) << spokes;
    EXPECT_EQ(one_ring(m, 0).size(), static_cast<std::size_t>(spokes));
    const Topology t = topology(m);
    EXPECT_EQ(t.euler_characteristic, 1);
    EXPECT_EQ(t.boundary_loops, 1);
    const std::vector<std::vector<int>> loops = boundary_loops(m);
    ASSERT_EQ(loops.size(), 1u) << spokes;
    EXPECT_EQ(loops.front().size(), static_cast<std::size_t>(spokes));
  }
  IndexedMesh one = face_list({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 5, 5}, {6, 6, 6}}, {{0, 1, 2}});
  const HalfEdgeMesh m = build_half_edge(one);
  ASSERT_TRUE(validate(m).empty());
  EXPECT_EQ(m.halfedges.size(), 6u) << "three face half-edges and three boundary ones";
  EXPECT_EQ(m.vertices[3].halfedge, -1);
  const Topology t = topology(m);
  EXPECT_EQ(t.vertices, 3);
  EXPECT_EQ(t.isolated_vertices, 2);
  EXPECT_EQ(t.genus, 0);
  EXPECT_TRUE(one_ring(m, 4).empty());
  const std::vector<Vec3> normals = vertex_normals(m);
  ASSERT_EQ(normals.size(), 5u);
  for (const Vec3& n : normals) EXPECT_TRUE(finite(n));
  EXPECT_EQ(normals[4], Vec3(0, 0, 1));
}

TEST(MeshesStability, ZeroAreaAndNeedleFacesGiveFiniteUnitNormals) {
  // A triangle of zero area beside a proper one, a needle 1e-12 wide, and a vertex whose only
  // corners are degenerate.
  const IndexedMesh mesh = face_list({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {1, 1, 0}, {1, 1e-12, 0}, {3, 0, 0}},
                                     {{0, 1, 3}, {1, 2, 3}, {0, 4, 1}, {2, 5, 3}});
  const HalfEdgeMesh m = build_half_edge(mesh);
  ASSERT_TRUE(validate(m).empty());
  const std::vector<Vec3> normals = vertex_normals(m), reference = reference_vertex_normals(mesh);
  ASSERT_EQ(normals.size(), mesh.positions.size());
  for (std::size_t v = 0; v < normals.size(); ++v) {
    EXPECT_TRUE(finite(normals[v])) << v;
    EXPECT_NEAR(glm::length(normals[v]), 1.0, 1e-12) << v;
    EXPECT_LT(glm::length(normals[v] - reference[v]), 1e-12) << v;
  }
  // The weld keeps a zero-area triangle whose corners are three distinct vertices, and drops one
  // whose corners weld together.
  std::vector<Corner> soup = soup_of(mesh, 0);
  soup.push_back({{7, 7, 7}, {}, {}, {}});
  soup.push_back({{7, 7, 7}, {}, {}, {}});
  soup.push_back({{8, 8, 8}, {}, {}, {}});
  EXPECT_EQ(weld(soup, 0.0).faces.size(), 4u);
}

TEST(MeshesStability, HugeAndTinyCoordinatesWeldAtTheirScale) {
  for (const double scale : {1e15, 1e-15}) {
    IndexedMesh mesh = icosphere(1);
    for (Vec3& p : mesh.positions) p *= scale;
    const std::vector<Corner> soup = soup_of(mesh, 3);
    const IndexedMesh exact = weld(soup, 0.0);
    const IndexedMesh tolerant = weld(soup, 1e-9 * scale);
    EXPECT_EQ(exact.positions.size(), mesh.positions.size()) << scale;
    EXPECT_EQ(tolerant.positions.size(), mesh.positions.size()) << scale;
    EXPECT_EQ(tolerant.faces, reference_weld(soup, 1e-9 * scale).faces) << scale;
    const HalfEdgeMesh m = build_half_edge(exact);
    EXPECT_EQ(topology(m).euler_characteristic, 2) << scale;
    for (const Vec3& n : vertex_normals(m)) EXPECT_NEAR(glm::length(n), 1.0, 1e-12) << scale;
  }
}

TEST(MeshesStability, AMillionFacesBuildValidAndWalk) {
#if defined(GFXLAB_SANITIZER_BUILD)
  const int side = 200;  // 80,000 faces: the sanitizers run several times slower
#else
  const int side = 708;  // 1,002,528 faces
#endif
  const IndexedMesh mesh = grid(side, side, {{side / 3, side / 3}}, false);
  const IndexedMesh welded = weld(soup_of(mesh, 1), 0.0);
  ASSERT_EQ(welded.faces.size(), mesh.faces.size());
  const HalfEdgeMesh m = build_half_edge(welded);
  EXPECT_TRUE(validate(m).empty());
  const Topology t = topology(m);
  EXPECT_EQ(t.boundary_loops, 2);
  EXPECT_EQ(t.euler_characteristic, 0);
  std::cout << mesh.faces.size() << " faces: " << m.halfedges.size() << " half-edges, " << m.edges.size()
            << " edges, chi " << t.euler_characteristic << "\n";
}

TEST(MeshesStability, ANanVertexIsAnErrorNamingTheSceneAndTheVertex) {
  nlohmann::json doc = {{"objects",
                         {{{"shape", "triangles"},
                           {"positions", {{0, 0, 0}, {1, 0, 0}, {0, std::nan(""), 0}}},
                           {"indices", {0, 1, 2}}}}}};
  try {
    const Scene scene = parse_scene(doc, "bad_vertex.json");
    const auto module = find_module("11");
    render_cpu(*module, scene, 32, 32, ParameterValues(module->info().parameters));
    ADD_FAILURE() << "rendered a NaN vertex";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad_vertex.json"), std::string::npos) << what;
    EXPECT_NE(what.find("positions[2]"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace gfxlab::meshes
