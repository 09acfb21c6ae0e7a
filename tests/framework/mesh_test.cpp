#include "scene/mesh.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "core/errors.h"
#include "scene/shapes.h"

namespace gfxlab {
namespace {

using ::testing::HasSubstr;

// One triangle in the XY plane facing +Z.
Mesh one_triangle() {
  Mesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  mesh.uvs = {{0, 0}, {1, 0}, {0, 1}};
  mesh.indices = {0, 1, 2};
  return mesh;
}

// The message validate_mesh throws for `mesh`, or "" when it accepts it.
std::string validation_error(const Mesh& mesh) {
  try {
    validate_mesh(mesh, "test mesh");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Mesh, CountsAndAttributes) {
  Mesh mesh = one_triangle();
  EXPECT_TRUE(mesh.has_normals());
  EXPECT_TRUE(mesh.has_uvs());
  EXPECT_EQ(mesh.triangle_count(), 1u);
  mesh.normals.clear();
  mesh.uvs.clear();
  EXPECT_FALSE(mesh.has_normals());
  EXPECT_FALSE(mesh.has_uvs());
  EXPECT_FALSE(Mesh{}.has_normals());
  EXPECT_EQ(Mesh{}.triangle_count(), 0u);
}

TEST(Mesh, ValidateAcceptsGoodAndEmptyMeshes) {
  EXPECT_EQ(validation_error(one_triangle()), "");
  EXPECT_EQ(validation_error(Mesh{}), "");
  Mesh positions_only = one_triangle();
  positions_only.normals.clear();
  positions_only.uvs.clear();
  EXPECT_EQ(validation_error(positions_only), "");
}

TEST(Mesh, ValidateNamesTheMeshAndTheFirstBadItem) {
  Mesh mesh = one_triangle();
  mesh.indices = {0, 1, 2, 2, 1, 7};
  std::string message = validation_error(mesh);
  EXPECT_THAT(message, HasSubstr("test mesh"));
  EXPECT_THAT(message, HasSubstr("index 5 (triangle 1) is 7"));
  EXPECT_THAT(message, HasSubstr("only 3 vertices"));

  mesh = one_triangle();
  mesh.indices.push_back(0);
  EXPECT_THAT(validation_error(mesh), HasSubstr("index count 4 is not a multiple of 3"));

  mesh = one_triangle();
  mesh.positions[2].y = std::numeric_limits<float>::quiet_NaN();
  message = validation_error(mesh);
  EXPECT_THAT(message, HasSubstr("test mesh: vertex 2"));
  EXPECT_THAT(message, HasSubstr("non-finite position"));

  mesh = one_triangle();
  mesh.positions[1].x = std::numeric_limits<float>::infinity();
  EXPECT_THAT(validation_error(mesh), HasSubstr("vertex 1 has a non-finite position"));

  mesh = one_triangle();
  mesh.normals.pop_back();
  EXPECT_THAT(validation_error(mesh), HasSubstr("2 normals for 3 positions"));

  mesh = one_triangle();
  mesh.uvs.push_back({0, 0});
  EXPECT_THAT(validation_error(mesh), HasSubstr("4 uvs for 3 positions"));

  mesh = one_triangle();
  mesh.normals[0].z = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THAT(validation_error(mesh), HasSubstr("vertex 0 has a non-finite normal"));
}

TEST(Mesh, BoundsCoverAllPositions) {
  Mesh mesh = one_triangle();
  mesh.positions.push_back({-2, 5, 0.5f});
  const Aabb box = bounds(mesh);
  EXPECT_FALSE(box.empty());
  EXPECT_EQ(box.min, glm::vec3(-2, 0, 0));
  EXPECT_EQ(box.max, glm::vec3(1, 5, 0.5f));
  EXPECT_EQ(box.center(), glm::vec3(-0.5f, 2.5f, 0.25f));
  EXPECT_EQ(box.size(), glm::vec3(3, 5, 0.5f));
  EXPECT_TRUE(bounds(Mesh{}).empty());
}

// Every stored normal is unit length and perpendicular to its triangles' edges (flat faces), and points
// to the side from which the triangle is CCW.
void expect_flat_normals_fit_faces(const Mesh& mesh) {
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const std::uint32_t i[3] = {mesh.indices[3 * t], mesh.indices[3 * t + 1], mesh.indices[3 * t + 2]};
    const glm::vec3 e1 = mesh.positions[i[1]] - mesh.positions[i[0]];
    const glm::vec3 e2 = mesh.positions[i[2]] - mesh.positions[i[0]];
    const glm::vec3 face = glm::normalize(glm::cross(e1, e2));
    for (std::uint32_t k : i) {
      const glm::vec3 n = mesh.normals[k];
      EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f) << "triangle " << t;
      EXPECT_NEAR(glm::dot(n, glm::normalize(e1)), 0.0f, 1e-5f) << "triangle " << t;
      EXPECT_NEAR(glm::dot(n, glm::normalize(e2)), 0.0f, 1e-5f) << "triangle " << t;
      EXPECT_GT(glm::dot(n, face), 0.99f) << "triangle " << t;
    }
  }
}

TEST(Mesh, TransformedKeepsNormalsPerpendicularUnderNonUniformScale) {
  // Rotate, then squash unevenly: a plain model-matrix transform of the normals would tilt them.
  glm::mat4 model = glm::translate(glm::mat4(1.0f), glm::vec3(1, -2, 3));
  model = glm::scale(model, glm::vec3(3.0f, 0.5f, 1.5f));
  model = glm::rotate(model, 0.7f, glm::normalize(glm::vec3(1, 1, 0)));
  const Mesh cube = make_cube(2.0f);
  const Mesh moved = transformed(cube, model);
  ASSERT_EQ(moved.positions.size(), cube.positions.size());
  EXPECT_EQ(moved.indices, cube.indices);
  EXPECT_EQ(moved.uvs, cube.uvs);
  for (std::size_t i = 0; i < cube.positions.size(); ++i) {
    const glm::vec3 expected(model * glm::vec4(cube.positions[i], 1.0f));
    EXPECT_NEAR(glm::length(moved.positions[i] - expected), 0.0f, 1e-5f);
  }
  expect_flat_normals_fit_faces(moved);
}

TEST(Mesh, TransformedByAMirrorKeepsFrontFacesCcwAndNormalsOutward) {
  const Mesh cube = make_cube(1.0f);
  const Mesh mirrored = transformed(cube, glm::scale(glm::mat4(1.0f), glm::vec3(-1.0f, 2.0f, 1.0f)));
  expect_flat_normals_fit_faces(mirrored);
  for (std::size_t i = 0; i < mirrored.positions.size(); ++i) {
    EXPECT_GT(glm::dot(mirrored.normals[i], mirrored.positions[i]), 0.0f)
        << "normal " << i << " points inward";
  }
}

TEST(Mesh, TransformedNeverMakesNanNormals) {
  Mesh mesh = one_triangle();
  mesh.normals[1] = glm::vec3(0.0f);  // zero-length normal stays zero
  const Mesh moved = transformed(mesh, glm::scale(glm::mat4(1.0f), glm::vec3(2.0f)));
  EXPECT_EQ(moved.normals[1], glm::vec3(0.0f));
  EXPECT_NEAR(glm::length(moved.normals[0]), 1.0f, 1e-6f);

  // A singular matrix flattens the triangle onto the x axis: its normals collapse to zero, not NaN.
  const Mesh flat = transformed(one_triangle(), glm::scale(glm::mat4(1.0f), glm::vec3(1.0f, 0.0f, 1.0f)));
  for (const glm::vec3& n : flat.normals) {
    EXPECT_TRUE(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z));
  }
  // Flattening the sphere onto the XZ plane leaves finite normals of length 0 or 1.
  const Mesh disc = transformed(make_uv_sphere(1.0f, 8, 4), glm::scale(glm::mat4(1.0f), glm::vec3(1, 0, 1)));
  for (const glm::vec3& n : disc.normals) {
    const float length = glm::length(n);
    EXPECT_TRUE(length == 0.0f || std::abs(length - 1.0f) < 1e-5f) << length;
  }
}

}  // namespace
}  // namespace gfxlab
