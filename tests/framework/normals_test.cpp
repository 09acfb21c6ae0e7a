// Vertex normals computed for meshes that have none (scene/normals.h): against the analytic normals
// of spheres, the tessellation-independence that angle weights give, creases, degenerate input, and
// the scene rule (computed when the scene is lit or asks, errors naming the key).
#include "scene/normals.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "scene/objects.h"
#include "scene/scene.h"
#include "scene/shapes.h"

namespace gfxlab {
namespace {

constexpr double kPi = 3.14159265358979323846;

double angle_degrees(glm::vec3 a, glm::vec3 b) {
  const double c = glm::dot(glm::dvec3(glm::normalize(a)), glm::dvec3(glm::normalize(b)));
  return std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / kPi;
}

struct AngularError {
  double max = 0, mean = 0;
};

/// Strips a sphere's normals, computes them again, and measures them against p / |p|.
AngularError sphere_error(Mesh sphere) {
  sphere.normals.clear();
  compute_normals(sphere);
  AngularError e;
  for (std::size_t v = 0; v < sphere.positions.size(); ++v) {
    EXPECT_NEAR(glm::length(sphere.normals[v]), 1.0f, 1e-6f);
    const double a = angle_degrees(sphere.normals[v], sphere.positions[v]);
    e.max = std::max(e.max, a);
    e.mean += a / static_cast<double>(sphere.positions.size());
  }
  return e;
}

TEST(ComputedNormals, MatchASpheresAnalyticNormalsWithinAStatedAngle) {
  // Measured: uv sphere 32x16 max 0.34, mean 0.19 degrees; 128x64 max 0.028, mean 0.007; icosphere (3)
  // max 0.86, mean 0.14. The bounds leave a margin over those.
  const struct {
    const char* name;
    Mesh mesh;
    double max_degrees;
  } cases[] = {{"uv_sphere 32x16", make_uv_sphere(1, 32, 16), 0.5},
               {"uv_sphere 128x64", make_uv_sphere(1, 128, 64), 0.05},
               {"icosphere 3", make_icosphere(2.5f, 3), 1.0}};
  for (const auto& c : cases) {
    const AngularError e = sphere_error(c.mesh);
    std::printf("[ normals  ] %s: max %.3f, mean %.3f degrees from the analytic normal\n", c.name, e.max,
                e.mean);
    EXPECT_LT(e.max, c.max_degrees) << c.name;
    EXPECT_GT(e.max, 0.0) << c.name << ": the test can fail (a faceted sphere is not exact)";
  }
}

TEST(ComputedNormals, AngleWeightsDoNotDependOnHowAFaceIsCut) {
  // A corner where a big face meets a small one at 90 degrees; cutting the big face into a fan of
  // eight changes neither the angle at the corner nor the normal (area weights would lean to it).
  Mesh one;
  one.positions = {{0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {0, 0, 1}};
  one.indices = {0, 1, 2, 0, 3, 1};  // big face in z = 0 (normal +z), small face in y = 0 (normal +y)
  compute_normals(one);
  Mesh fan;
  fan.positions = {{0, 0, 0}, {0, 0, 1}};
  const int cuts = 8;
  for (int i = 0; i <= cuts; ++i) {
    const double t = (kPi / 2) * i / cuts;
    fan.positions.push_back(glm::vec3(4 * std::cos(t), 4 * std::sin(t), 0));
  }
  for (std::uint32_t i = 0; i < cuts; ++i) fan.indices.insert(fan.indices.end(), {0, 2 + i, 3 + i});
  fan.indices.insert(fan.indices.end(), {0, 1, 2});  // the small face, the fan's first spoke at (4, 0, 0)
  compute_normals(fan);
  EXPECT_LT(angle_degrees(one.normals[0], fan.normals[0]), 1e-4);
  EXPECT_LT(angle_degrees(one.normals[0], glm::vec3(0, 1, 1)), 1e-4) << "two right angles, equal weights";
}

TEST(ComputedNormals, ACreaseSplitsACubesCornersAndNoCreaseRoundsThem) {
  Mesh cube = make_cube(2);
  ASSERT_EQ(cube.positions.size(), 24u);  // the shape's own: split faces
  Mesh smooth = cube;
  compute_normals(smooth);
  for (std::size_t v = 0; v < smooth.positions.size(); ++v)
    EXPECT_LT(angle_degrees(smooth.normals[v], smooth.positions[v]), 1e-4)
        << "a corner's three faces, equal angles";
  Mesh creased = cube;
  const NormalReport report = compute_normals(creased, {30});
  EXPECT_TRUE(report.copy_of.empty()) << "already split at every edge";
  for (std::size_t v = 0; v < creased.positions.size(); ++v)
    EXPECT_LT(angle_degrees(creased.normals[v], cube.normals[v]), 1e-4) << "the faces' own normals";

  // Welded (8 corners): the crease makes three copies of each corner, one a face.
  Mesh welded;
  for (int i = 0; i < 8; ++i)
    welded.positions.push_back(glm::vec3(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1));
  welded.indices = {0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6, 0, 1, 5, 0, 5, 4,
                    2, 6, 7, 2, 7, 3, 0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5};
  Mesh split = welded;
  const NormalReport r = compute_normals(split, {30});
  EXPECT_EQ(split.positions.size(), 24u);
  EXPECT_EQ(r.copy_of.size(), 16u);
  EXPECT_NE(r.describe().find("crease 30 degrees: 16 vertices added"), std::string::npos) << r.describe();
  for (std::size_t c = 0; c < split.indices.size(); ++c) {
    const glm::vec3 n = split.normals[split.indices[c]];
    EXPECT_NEAR(std::abs(n.x) + std::abs(n.y) + std::abs(n.z), 1.0f, 1e-6f) << "an axis: a face normal";
  }
}

TEST(ComputedNormals, DegenerateFacesIsolatedVerticesAndCancellingFacesGiveNoNan) {
  Mesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0},   // a zero-area face
                    {5, 5, 5},                         // on no face
                    {0, 0, 1}, {1, 0, 1}, {0, 1, 1}};  // a face and the same face turned over
  mesh.indices = {0, 1, 2, 4, 5, 6, 4, 6, 5};
  const NormalReport report = compute_normals(mesh);
  for (const glm::vec3& n : mesh.normals) {
    ASSERT_TRUE(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z));
    EXPECT_NEAR(glm::length(n), 1.0f, 1e-6f);
  }
  EXPECT_EQ(report.degenerate_faces, 1u);
  EXPECT_EQ(report.untouched_vertices, 4u) << "the degenerate face's three and the lone one";
  EXPECT_EQ(mesh.normals[3], glm::vec3(0, 0, 1));
  EXPECT_NEAR(std::abs(mesh.normals[4].z), 1.0f, 1e-6f) << "back to back: one face's normal";
}

Scene lit_scene(const std::string& object, const std::string& lights) {
  return parse_scene(nlohmann::json::parse(R"({"size": [64, 64], "background": [0, 0, 0],
      "camera": {"eye": [0, 0, 3], "target": [0, 0, 0], "fov_y_degrees": 50, "near": 0.5, "far": 10},
      "lights": )" + lights + R"(, "objects": [)" +
                                           object + "]}"),
                     "normals_test.json");
}

const char* kSunAndAmbient =
    R"([{"type": "ambient", "intensity": 0.1}, {"type": "directional", "direction": [-0.3, -0.4, -1], "intensity": 1}])";

TEST(ComputedNormals, AreComputedWhenTheSceneIsLitOrAsksAndSaySo) {
  const std::string triangle = R"({"shape": "triangles", "positions": [[-1, -1, 0], [1, -1, 0], [0, 1, 0]])";
  const auto objects = [](const Scene& scene) { return scene_objects(scene); };
  const std::vector<SceneObject> lit = objects(lit_scene(triangle + "}", kSunAndAmbient));
  ASSERT_TRUE(lit[0].mesh.has_normals());
  EXPECT_EQ(lit[0].mesh.normals[0], glm::vec3(0, 0, 1));
  EXPECT_EQ(lit[0].normals_computed, "normals computed (angle-weighted)");
  const std::vector<SceneObject> unlit = objects(lit_scene(triangle + "}", "[]"));
  EXPECT_FALSE(unlit[0].mesh.has_normals()) << "an unlit scene does not need them";
  EXPECT_TRUE(objects(lit_scene(triangle + R"(, "normals": "computed"})", "[]"))[0].mesh.has_normals());
  EXPECT_TRUE(objects(lit_scene(triangle + R"(, "color_by": "normal"})", "[]"))[0].mesh.has_normals());

  const auto error_of = [&](const std::string& object) {
    try {
      objects(lit_scene(object, kSunAndAmbient));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of(R"({"shape": "uv_sphere", "crease_degrees": 30})").find("objects[0].crease_degrees"),
            std::string::npos);
  EXPECT_NE(error_of(triangle + R"(, "crease_degrees": 0})").find("(0, 180]"), std::string::npos);
  EXPECT_NE(error_of(triangle + R"(, "normals": "smooth"})").find("objects[0].normals"), std::string::npos);
  EXPECT_EQ(error_of(R"({"shape": "uv_sphere", "normals": "computed", "crease_degrees": 30})"), "no error");
}

}  // namespace
}  // namespace gfxlab
