#include "scene/shapes.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <string>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include "core/errors.h"

namespace gfxlab {
namespace {

using ::testing::HasSubstr;

// The properties every procedural shape promises (shapes.h): valid indices, unit normals, uvs in [0, 1],
// triangles CCW seen from the normals' side in 3D and CCW in uv space; for a shape that wraps around in u,
// no triangle stretched back across the texture seam.
enum class Wrap { None, AroundU };
void expect_well_formed_shape(const Mesh& mesh, const std::string& name, Wrap wrap) {
  SCOPED_TRACE(name);
  ASSERT_NO_THROW(validate_mesh(mesh, name));
  ASSERT_TRUE(mesh.has_normals());
  ASSERT_TRUE(mesh.has_uvs());
  ASSERT_GT(mesh.triangle_count(), 0u);
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    ASSERT_NEAR(glm::length(mesh.normals[i]), 1.0f, 1e-5f) << "vertex " << i;
    ASSERT_GE(mesh.uvs[i].x, 0.0f) << "vertex " << i;
    ASSERT_LE(mesh.uvs[i].x, 1.0f) << "vertex " << i;
    ASSERT_GE(mesh.uvs[i].y, 0.0f) << "vertex " << i;
    ASSERT_LE(mesh.uvs[i].y, 1.0f) << "vertex " << i;
  }
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const std::array<std::uint32_t, 3> i{mesh.indices[3 * t], mesh.indices[3 * t + 1],
                                         mesh.indices[3 * t + 2]};
    const glm::vec3 face =
        glm::cross(mesh.positions[i[1]] - mesh.positions[i[0]], mesh.positions[i[2]] - mesh.positions[i[0]]);
    ASSERT_GT(glm::length(face), 0.0f) << "triangle " << t << " is degenerate";
    for (std::uint32_t k : i) {
      ASSERT_GT(glm::dot(glm::normalize(face), mesh.normals[k]), 0.0f)
          << "triangle " << t << " is not CCW outward";
    }
    const glm::vec2 d1 = mesh.uvs[i[1]] - mesh.uvs[i[0]], d2 = mesh.uvs[i[2]] - mesh.uvs[i[0]];
    ASSERT_GT(d1.x * d2.y - d1.y * d2.x, 0.0f) << "triangle " << t << " is not CCW in uv space";
    const auto [u_min, u_max] = std::minmax({mesh.uvs[i[0]].x, mesh.uvs[i[1]].x, mesh.uvs[i[2]].x});
    if (wrap == Wrap::AroundU) {
      ASSERT_LE(u_max - u_min, 0.5f) << "triangle " << t << " spans the u seam";
    }
  }
}

// A closed, consistently oriented surface: after welding vertices at the same position, every edge a->b
// of a triangle is met by exactly one edge b->a of another.
void expect_closed_surface(const Mesh& mesh, const std::string& name) {
  SCOPED_TRACE(name);
  std::map<std::array<long, 3>, int> welded;
  std::vector<int> id(mesh.positions.size());
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::vec3 p = mesh.positions[i] * 1e4f;
    const std::array<long, 3> key{std::lround(p.x), std::lround(p.y), std::lround(p.z)};
    id[i] = welded.try_emplace(key, static_cast<int>(welded.size())).first->second;
  }
  std::map<std::pair<int, int>, int> directed_edges;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int a = id[mesh.indices[3 * t + static_cast<std::size_t>(k)]];
      const int b = id[mesh.indices[3 * t + static_cast<std::size_t>((k + 1) % 3)]];
      ++directed_edges[{a, b}];
    }
  }
  for (const auto& [edge, count] : directed_edges) {
    ASSERT_EQ(count, 1) << "edge " << edge.first << "->" << edge.second << " used twice in one direction";
    ASSERT_EQ(directed_edges.count({edge.second, edge.first}), 1u)
        << "edge " << edge.first << "->" << edge.second << " is on a hole";
  }
}

template <typename Make>
std::string error_of(Make make) {
  try {
    make();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Shapes, PlaneCountsNormalsAndWinding) {
  for (int n : {1, 2, 5}) {
    const Mesh plane = make_plane(3.0f, n);
    expect_well_formed_shape(plane, "plane " + std::to_string(n), Wrap::None);
    EXPECT_EQ(plane.positions.size(), static_cast<std::size_t>((n + 1) * (n + 1)));
    EXPECT_EQ(plane.triangle_count(), static_cast<std::size_t>(2 * n * n));
    for (std::size_t i = 0; i < plane.positions.size(); ++i) {
      EXPECT_EQ(plane.normals[i], glm::vec3(0, 1, 0));
      EXPECT_EQ(plane.positions[i].y, 0.0f);
    }
    const Aabb box = bounds(plane);
    EXPECT_EQ(box.min, glm::vec3(-1.5f, 0.0f, -1.5f));
    EXPECT_EQ(box.max, glm::vec3(1.5f, 0.0f, 1.5f));
  }
}

TEST(Shapes, CubeHasFlatFacesAndIsClosed) {
  const Mesh cube = make_cube(2.0f);
  expect_well_formed_shape(cube, "cube", Wrap::None);
  expect_closed_surface(cube, "cube");
  EXPECT_EQ(cube.positions.size(), 24u);
  EXPECT_EQ(cube.triangle_count(), 12u);
  for (std::size_t i = 0; i < cube.positions.size(); ++i) {
    // The normal is the axis the vertex lies furthest along, and points outward.
    EXPECT_FLOAT_EQ(glm::dot(cube.positions[i], cube.normals[i]), 1.0f) << i;
  }
  EXPECT_EQ(bounds(cube).min, glm::vec3(-1.0f));
  EXPECT_EQ(bounds(cube).max, glm::vec3(1.0f));
}

TEST(Shapes, UvSphereNormalsAreRadialAndCountsMatch) {
  for (auto [slices, stacks] : {std::pair{3, 2}, std::pair{8, 4}, std::pair{32, 16}}) {
    const std::string name = "uv sphere " + std::to_string(slices) + "x" + std::to_string(stacks);
    const Mesh sphere = make_uv_sphere(2.0f, slices, stacks);
    expect_well_formed_shape(sphere, name, Wrap::AroundU);
    expect_closed_surface(sphere, name);
    EXPECT_EQ(sphere.positions.size(), static_cast<std::size_t>((stacks - 1) * (slices + 1) + 2 * slices));
    EXPECT_EQ(sphere.triangle_count(), static_cast<std::size_t>(2 * slices * (stacks - 1)));
    for (std::size_t i = 0; i < sphere.positions.size(); ++i) {
      EXPECT_NEAR(glm::length(sphere.positions[i]), 2.0f, 1e-5f);
      EXPECT_NEAR(glm::length(sphere.positions[i] / 2.0f - sphere.normals[i]), 0.0f, 1e-5f);
    }
  }
}

TEST(Shapes, IcosphereNormalsAreRadialAndCountsMatch) {
  for (int s = 0; s <= 4; ++s) {
    const std::string name = "icosphere " + std::to_string(s);
    const Mesh sphere = make_icosphere(0.5f, s);
    expect_well_formed_shape(sphere, name, Wrap::AroundU);
    expect_closed_surface(sphere, name);
    const std::size_t four_to_s = std::size_t{1} << (2 * s), two_to_s = std::size_t{1} << s;
    EXPECT_EQ(sphere.triangle_count(), 22 * four_to_s);
    EXPECT_EQ(sphere.positions.size(), 11 * four_to_s + 3 * two_to_s + 10);
    for (std::size_t i = 0; i < sphere.positions.size(); ++i) {
      EXPECT_NEAR(glm::length(sphere.positions[i]), 0.5f, 1e-5f);
      EXPECT_NEAR(glm::length(sphere.positions[i] / 0.5f - sphere.normals[i]), 0.0f, 1e-5f);
      // Spherical v is latitude: v = asin(y) / pi + 1/2.
      EXPECT_NEAR(sphere.uvs[i].y, std::asin(sphere.normals[i].y) / glm::pi<float>() + 0.5f, 1e-5f);
    }
  }
}

TEST(Shapes, TorusNormalsPointAwayFromTheTubeCentre) {
  const float major = 2.0f, minor = 0.5f;
  for (auto [around, tube] : {std::pair{3, 3}, std::pair{24, 12}}) {
    const std::string name = "torus " + std::to_string(around) + "x" + std::to_string(tube);
    const Mesh torus = make_torus(major, minor, around, tube);
    expect_well_formed_shape(torus, name, Wrap::AroundU);
    expect_closed_surface(torus, name);
    EXPECT_EQ(torus.positions.size(), static_cast<std::size_t>((around + 1) * (tube + 1)));
    EXPECT_EQ(torus.triangle_count(), static_cast<std::size_t>(2 * around * tube));
    for (std::size_t i = 0; i < torus.positions.size(); ++i) {
      const glm::vec3 p = torus.positions[i];
      const glm::vec3 tube_centre = major * glm::normalize(glm::vec3(p.x, 0.0f, p.z));
      EXPECT_NEAR(glm::length(p - tube_centre), minor, 1e-5f);
      EXPECT_NEAR(glm::length((p - tube_centre) / minor - torus.normals[i]), 0.0f, 1e-4f);
    }
  }
}

TEST(Shapes, BadArgumentsNameTheShapeAndArgument) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THAT(error_of([] { make_plane(0.0f, 1); }), HasSubstr("plane: size must be positive"));
  EXPECT_THAT(error_of([&] { make_plane(nan, 1); }), HasSubstr("plane: size"));
  EXPECT_THAT(error_of([] { make_plane(1.0f, 0); }), HasSubstr("plane: subdivisions must be at least 1"));
  EXPECT_THAT(error_of([] { make_cube(-1.0f); }), HasSubstr("cube: size"));
  EXPECT_THAT(error_of([] { make_cube(std::numeric_limits<float>::infinity()); }), HasSubstr("cube: size"));
  EXPECT_THAT(error_of([] { make_uv_sphere(1.0f, 2, 4); }),
              HasSubstr("uv sphere: slices must be at least 3"));
  EXPECT_THAT(error_of([] { make_uv_sphere(1.0f, 8, 1); }),
              HasSubstr("uv sphere: stacks must be at least 2"));
  EXPECT_THAT(error_of([] { make_uv_sphere(0.0f, 8, 4); }), HasSubstr("uv sphere: radius"));
  EXPECT_THAT(error_of([] { make_icosphere(1.0f, -1); }),
              HasSubstr("icosphere: subdivisions must be at least 0"));
  EXPECT_THAT(error_of([] { make_icosphere(-2.0f, 1); }), HasSubstr("icosphere: radius"));
  EXPECT_THAT(error_of([] { make_torus(1.0f, 1.5f, 8, 8); }), HasSubstr("less than major_radius"));
  EXPECT_THAT(error_of([] { make_torus(1.0f, 0.0f, 8, 8); }), HasSubstr("torus: minor_radius"));
  EXPECT_THAT(error_of([] { make_torus(1.0f, 0.5f, 2, 8); }), HasSubstr("torus: major_segments"));
  EXPECT_THAT(error_of([] { make_torus(1.0f, 0.5f, 8, 2); }), HasSubstr("torus: minor_segments"));
}

TEST(Shapes, HugeCountsAreRefusedBeforeAllocating) {
  EXPECT_THAT(error_of([] { make_plane(1.0f, 10'000); }), HasSubstr("more than 50000000"));
  EXPECT_THAT(error_of([] { make_plane(1.0f, std::numeric_limits<int>::max()); }), HasSubstr("plane:"));
  EXPECT_THAT(error_of([] { make_uv_sphere(1.0f, 100'000, 1'000); }), HasSubstr("uv sphere:"));
  EXPECT_THAT(error_of([] {
                make_uv_sphere(1.0f, std::numeric_limits<int>::max(), std::numeric_limits<int>::max());
              }),
              HasSubstr("more than"));
  EXPECT_THAT(error_of([] { make_icosphere(1.0f, 12); }), HasSubstr("icosphere:"));
  EXPECT_THAT(error_of([] { make_icosphere(1.0f, 1000); }), HasSubstr("icosphere:"));
  EXPECT_THAT(error_of([] { make_torus(2.0f, 1.0f, 10'000, 10'000); }), HasSubstr("torus:"));
}

}  // namespace
}  // namespace gfxlab
