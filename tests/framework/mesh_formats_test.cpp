// PLY and STL meshes through Assimp (issue 31): ASCII and binary files the test writes itself load
// as the same triangles; an STL's corners are shared (its facet normals dropped), a PLY's normals
// kept; a scene object takes either; a missing file names both places it was looked for, an unknown
// extension the formats gfxlab reads, and a broken file Assimp's reason.
#include "scene/assimp_mesh.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "core/errors.h"
#include "scene/objects.h"
#include "scene/scene.h"
#include "support/build_paths.h"

namespace gfxlab {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

fs::path folder() {
  const fs::path dir = fs::path(testing::test_tmp()) / "mesh_formats";
  fs::create_directories(dir);
  return dir;
}

/// A unit square in z = 0 as two triangles (corners 0 1 2 and 0 2 3), and its +z normal.
const std::vector<glm::vec3> kCorners = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
const std::vector<std::uint32_t> kTriangles = {0, 1, 2, 0, 2, 3};

fs::path write_text(const std::string& name, const std::string& text) {
  std::ofstream(folder() / name, std::ios::binary) << text;
  return folder() / name;
}

fs::path ascii_ply() {
  return write_text("square.ply",
                    "ply\nformat ascii 1.0\ncomment written by the test\nelement vertex 4\n"
                    "property float x\nproperty float y\nproperty float z\n"
                    "property float nx\nproperty float ny\nproperty float nz\n"
                    "element face 2\nproperty list uchar int vertex_indices\nend_header\n"
                    "0 0 0 0 0 1\n1 0 0 0 0 1\n1 1 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n3 0 2 3\n");
}

/// The same square as a little-endian binary PLY, one quad face (triangulated on reading), with
/// vertex colours (noted as not read).
fs::path binary_ply() {
  std::string bytes =
      "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  for (const glm::vec3& c : kCorners) {
    bytes.append(reinterpret_cast<const char*>(&c[0]), 12);
    bytes.append("\x80\x40\x20", 3);
  }
  bytes.push_back(4);
  for (std::int32_t i : {0, 1, 2, 3}) bytes.append(reinterpret_cast<const char*>(&i), 4);
  return write_text("square_binary.ply", bytes);
}

fs::path ascii_stl() {
  std::string text = "solid square\n";
  for (std::size_t t = 0; t < kTriangles.size(); t += 3) {
    text += " facet normal 0 0 1\n  outer loop\n";
    for (std::size_t k = 0; k < 3; ++k) {
      const glm::vec3& c = kCorners[kTriangles[t + k]];
      text +=
          "   vertex " + std::to_string(c.x) + " " + std::to_string(c.y) + " " + std::to_string(c.z) + "\n";
    }
    text += "  endloop\n endfacet\n";
  }
  return write_text("square.stl", text + "endsolid square\n");
}

fs::path binary_stl() {
  std::string bytes(80, ' ');
  const std::uint32_t count = 2;
  bytes.append(reinterpret_cast<const char*>(&count), 4);
  for (std::size_t t = 0; t < kTriangles.size(); t += 3) {
    const float normal[3] = {0, 0, 1};
    bytes.append(reinterpret_cast<const char*>(normal), 12);
    for (std::size_t k = 0; k < 3; ++k)
      bytes.append(reinterpret_cast<const char*>(&kCorners[kTriangles[t + k]][0]), 12);
    bytes.append(2, '\0');
  }
  return write_text("square_binary.stl", bytes);
}

/// The triangles of `parts` as corner positions, three a triangle.
std::vector<glm::vec3> triangle_corners(const std::vector<MeshFilePart>& parts) {
  std::vector<glm::vec3> out;
  for (const MeshFilePart& part : parts)
    for (std::uint32_t i : part.mesh.indices) out.push_back(part.mesh.positions[i]);
  return out;
}

TEST(MeshFormats, AsciiAndBinaryPlyAndStlLoadAsTheSameTwoTriangles) {
  std::vector<glm::vec3> expected;
  for (std::uint32_t i : kTriangles) expected.push_back(kCorners[i]);
  for (const fs::path& path : {ascii_ply(), binary_ply(), ascii_stl(), binary_stl()}) {
    ASSERT_TRUE(is_assimp_path(path)) << path;
    const std::vector<MeshFilePart> parts = load_assimp_parts(path);
    ASSERT_EQ(parts.size(), 1u) << path;
    const Mesh& mesh = parts[0].mesh;
    EXPECT_EQ(mesh.positions.size(), 4u) << path << ": the corners are shared";
    EXPECT_FALSE(parts[0].material) << path;
    // Each triangle's corners in the file's order, from whichever corner the reader starts at.
    const std::vector<glm::vec3> got = triangle_corners(parts);
    ASSERT_EQ(got.size(), 6u) << path;
    for (std::size_t t = 0; t < 6; t += 3) {
      bool same_cycle = false;
      for (std::size_t s = 0; s < 3; ++s)
        same_cycle = same_cycle || (got[t] == expected[t + s] && got[t + 1] == expected[t + (s + 1) % 3] &&
                                    got[t + 2] == expected[t + (s + 2) % 3]);
      EXPECT_TRUE(same_cycle) << path << ": triangle " << t / 3 << " keeps its corners and winding";
    }
  }
  EXPECT_TRUE(load_assimp_parts(ascii_ply())[0].mesh.has_normals()) << "a PLY's normals are kept";
  EXPECT_FALSE(load_assimp_parts(ascii_stl())[0].mesh.has_normals()) << "an STL's facet normals are dropped";
  const std::vector<MeshFilePart> coloured = load_assimp_parts(binary_ply());
  ASSERT_EQ(coloured[0].notes.size(), 1u);
  EXPECT_THAT(coloured[0].notes[0], HasSubstr("square_binary.ply: vertex colours ignored"));
}

TEST(MeshFormats, BrokenFilesAreErrorsNamingTheFile) {
  for (const fs::path& path :
       {write_text("broken.ply", "ply\nformat ascii 1.0\nelement vertex 4\n"),
        write_text("broken.stl", "solid nothing\nendsolid\n"), folder() / "absent.stl"}) {
    try {
      load_assimp_parts(path);
      ADD_FAILURE() << path << " must be an error";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr(path.string() + ": ")) << e.what();
    }
  }
}

/// The message loading `scene_text` (written beside the meshes) throws, or "loaded".
std::string scene_error(const std::string& scene_text) {
  try {
    const Scene scene = load_scene(write_text("scene.json", scene_text).string());
    scene_objects(scene);
  } catch (const InputError& e) {
    return e.what();
  }
  return "loaded";
}

TEST(MeshFormats, ASceneObjectTakesAPlyOrAnStlAndAMissingOrUnknownFileIsNamed) {
  ascii_ply();
  binary_stl();
  for (const char* mesh : {"square.ply", "square_binary.stl"}) {
    const Scene scene = load_scene(
        write_text("scene.json", std::string(R"({"objects": [{"mesh": ")") + mesh + "\"}]}").string());
    const std::vector<SceneObject> objects = scene_objects(scene);
    ASSERT_EQ(objects.size(), 1u) << mesh;
    EXPECT_EQ(objects[0].mesh.indices.size(), 6u) << mesh;
  }
  const std::string missing = scene_error(R"({"objects": [{"name": "a", "mesh": "nowhere/bunny.ply"}]})");
  EXPECT_THAT(missing, HasSubstr("scene.json"));
  EXPECT_THAT(missing, HasSubstr("objects[0].mesh"));
  EXPECT_THAT(missing,
              HasSubstr("looked for " + (folder() / "nowhere/bunny.ply").string() + " (beside the scene)"));
  EXPECT_THAT(missing, HasSubstr("(from the project root)"));
  write_text("model.fbx", "not read");
  const std::string unknown = scene_error(R"({"objects": [{"mesh": "model.fbx"}]})");
  EXPECT_THAT(unknown, HasSubstr("objects[0].mesh"));
  EXPECT_THAT(unknown,
              HasSubstr("unknown mesh format \".fbx\" (gfxlab reads .obj, .gltf, .glb, .ply, .stl)"));
}

}  // namespace
}  // namespace gfxlab
