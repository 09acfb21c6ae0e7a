// OBJ materials (issue 17): mtllib / usemtl with Kd, Ks, Ns and map_Kd become parts with their
// materials (obj.h load_obj_parts) and then scene objects with those colours and materials, which the
// scene's own keys still override; a missing .mtl or texture, or an undefined material, is an error
// naming the OBJ line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "scene/obj.h"
#include "scene/objects.h"
#include "scene/scene.h"
#include "support/build_paths.h"

namespace gfxlab {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

fs::path folder() {
  const fs::path dir = fs::path(testing::test_tmp()) / "file_materials";
  fs::create_directories(dir);
  return dir;
}

fs::path write(const std::string& name, const std::string& text) {
  const fs::path path = folder() / name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// Two quads: one red and shiny, one textured.
const char* kMtl = R"(newmtl shiny_red
Kd 0.8 0.1 0.1
Ks 0.5 0.5 0.5
Ns 64
newmtl textured
Kd 1 1 1
map_Kd checker.tga
)";

const char* kObj = R"(mtllib two.mtl
v -1 -1 0
v 0 -1 0
v 0 1 0
v -1 1 0
v 1 -1 0
v 1 1 0
vt 0 0
vt 1 0
vt 1 1
vt 0 1
usemtl shiny_red
f 1/1 2/2 3/3 4/4
usemtl textured
f 2/1 5/2 6/3 3/4
)";

void write_fixture() {
  write("two.mtl", kMtl);
  write("two.obj", kObj);
  write("checker.tga", "not read by the loader, only looked for");
}

std::string parts_error(const fs::path& path) {
  try {
    load_obj_parts(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(MeshFileMaterials, EachMaterialIsAPartWithItsKdKsNsAndTexture) {
  write_fixture();
  const std::vector<MeshFilePart> parts = load_obj_parts(folder() / "two.obj");
  ASSERT_EQ(parts.size(), 2u);
  ASSERT_TRUE(parts[0].material && parts[1].material);
  const MeshFileMaterial& red = *parts[0].material;
  EXPECT_EQ(red.name, "shiny_red");
  EXPECT_EQ(red.kd, glm::vec3(0.8f, 0.1f, 0.1f));
  EXPECT_TRUE(red.has_ks && red.has_ns);
  EXPECT_EQ(red.ks, glm::vec3(0.5f));
  EXPECT_FLOAT_EQ(red.ns, 64.0f);
  EXPECT_TRUE(red.map_kd.empty());
  EXPECT_THAT(red.used_at, HasSubstr("two.obj:12"));
  const MeshFileMaterial& textured = *parts[1].material;
  EXPECT_FALSE(textured.has_ks || textured.has_ns);
  EXPECT_EQ(textured.map_kd, folder() / "checker.tga");
  for (const MeshFilePart& part : parts) {
    EXPECT_EQ(part.mesh.triangle_count(), 2u) << "one quad each, triangulated";
    EXPECT_TRUE(part.mesh.has_uvs());
  }
  EXPECT_EQ(load_obj(folder() / "two.obj").triangle_count(), 4u) << "load_obj: the whole file, as before";
}

TEST(MeshFileMaterials, AMissingMtlOrTextureOrAnUndefinedMaterialNamesTheObjLine) {
  write_fixture();
  std::string text = kObj;
  write("no_mtl.obj", std::string(text).replace(0, 14, "mtllib gone.mtl"));
  EXPECT_THAT(parts_error(folder() / "no_mtl.obj"), HasSubstr("no_mtl.obj:1: mtllib gone.mtl: no such file"));
  write("unknown.obj", std::string(text).replace(text.find("usemtl textured"), 15, "usemtl velvet"));
  EXPECT_THAT(
      parts_error(folder() / "unknown.obj"),
      HasSubstr("unknown.obj:14: usemtl velvet: no mtllib defines it (defined: shiny_red, textured)"));
  write("lost_texture.mtl", std::string(kMtl).replace(std::string(kMtl).find("checker.tga"), 11, "lost.tga"));
  write("lost_texture.obj", std::string(text).replace(0, 14, "mtllib lost_texture.mtl"));
  EXPECT_THAT(
      parts_error(folder() / "lost_texture.obj"),
      HasSubstr("lost_texture.obj:14: usemtl textured: its map_Kd lost.tga is not found (looked for "));
}

TEST(MeshFileMaterials, AWindowsPathInMapKdIsFound) {
  // As exported on Windows (the issue's SpiderTex case): `map_Kd .\checker.tga`, and a subfolder.
  write_fixture();
  fs::create_directories(folder() / "maps");
  write("maps/checker.tga", "looked for only");
  const std::string mtl = kMtl;
  for (const std::string& written : {std::string(".\\checker.tga"), std::string("maps\\checker.tga")}) {
    write("windows.mtl", std::string(mtl).replace(mtl.find("checker.tga"), 11, written));
    write("windows.obj", std::string(kObj).replace(0, 14, "mtllib windows.mtl"));
    const std::vector<MeshFilePart> parts = load_obj_parts(folder() / "windows.obj");
    ASSERT_EQ(parts.size(), 2u) << written;
    EXPECT_TRUE(fs::is_regular_file(parts[1].material->map_kd))
        << written << ": " << parts[1].material->map_kd;
  }
}

Scene scene_with(const std::string& object) {
  return parse_scene(nlohmann::json::parse(R"({"size": [32, 32], "objects": [)" + object + "]}"),
                     (folder() / "scene.json").string());
}

TEST(MeshFileMaterials, BecomeObjectsWithThoseColoursAndMaterialsThatTheSceneOverrides) {
  write_fixture();
  const std::vector<SceneObject> objects =
      scene_objects(scene_with(R"({"mesh": "two.obj", "name": "quads"})"));
  ASSERT_EQ(objects.size(), 2u);
  EXPECT_EQ(objects[0].name, "quads/shiny_red");
  EXPECT_EQ(objects[1].name, "quads/textured");
  EXPECT_EQ(objects[0].colors[0], Color(0.8f, 0.1f, 0.1f, 1));
  EXPECT_EQ(objects[0].material.specular, glm::vec3(0.5f));
  EXPECT_FLOAT_EQ(objects[0].material.shininess, 64.0f);
  EXPECT_EQ(objects[1].material.texture_file, folder() / "checker.tga");
  EXPECT_FLOAT_EQ(objects[1].material.shininess, 32.0f) << "no Ns: the scene format's default";

  const std::vector<SceneObject> overridden = scene_objects(scene_with(
      R"({"mesh": "two.obj", "color": [0, 0, 1], "material": {"shininess": 5, "texture": "mine"}})"));
  EXPECT_EQ(overridden[0].colors[0], Color(0, 0, 1, 1)) << "color replaces Kd";
  EXPECT_EQ(overridden[0].material.specular, glm::vec3(0.5f)) << "Ks kept: the scene did not set specular";
  EXPECT_FLOAT_EQ(overridden[0].material.shininess, 5.0f);
  EXPECT_EQ(overridden[1].material.texture, "mine") << "a scene texture wins over map_Kd";

  try {
    scene_objects(scene_with(R"({"mesh": "two.obj", "colors": [[1, 0, 0]]})"));
    ADD_FAILURE() << "colors on a split OBJ must be rejected";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("objects[0].colors"));
  }
}

}  // namespace
}  // namespace gfxlab
