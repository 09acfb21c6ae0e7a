// glTF 2.0 meshes (issue 17): small files the test writes itself (JSON with a base64 buffer, and the
// same as a .glb) load with their node transforms, normals, uvs and base colour; bad files are
// errors naming the file and the element. Issue 31: images a .glb or a data URI holds are kept
// encoded for module 06, required extensions are refused by name, and what a file holds that gfxlab
// does not use is noted.
#include "scene/gltf.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "image/image.h"
#include "scene/objects.h"
#include "scene/scene.h"
#include "support/build_paths.h"
#include "support/gltf_fixture.h"

namespace gfxlab {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using json = nlohmann::json;
using testing::quad_document;
using testing::write_glb;
using testing::write_gltf;

fs::path folder() {
  const fs::path dir = fs::path(testing::test_tmp()) / "gltf";
  fs::create_directories(dir);
  return dir;
}

void expect_quad_parts(const std::vector<MeshFilePart>& parts) {
  ASSERT_EQ(parts.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    const Mesh& mesh = parts[static_cast<std::size_t>(k)].mesh;
    const float size = k == 0 ? 1.0f : 2.0f;  // node 1 is node 0's child, scaled 2
    ASSERT_EQ(mesh.positions.size(), 4u);
    EXPECT_EQ(mesh.positions[2], glm::vec3(1 + size, size, 0)) << "part " << k;
    ASSERT_TRUE(mesh.has_normals() && mesh.has_uvs());
    EXPECT_EQ(mesh.normals[0], glm::vec3(0, 0, 1)) << "unit after the scale";
    EXPECT_EQ(mesh.uvs[0], glm::vec2(0, 1)) << "glTF's v runs down the image: flipped";
    EXPECT_EQ(mesh.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
    ASSERT_TRUE(parts[static_cast<std::size_t>(k)].material.has_value());
    EXPECT_EQ(parts[static_cast<std::size_t>(k)].material->name, "paint");
    EXPECT_EQ(parts[static_cast<std::size_t>(k)].material->kd, glm::vec3(0.2f, 0.4f, 0.6f));
  }
}

TEST(Gltf, LoadsMeshesWithTheirNodeTransformsNormalsUvsAndBaseColour) {
  expect_quad_parts(load_gltf_parts(write_gltf(folder() / "quad.gltf", quad_document())));
  expect_quad_parts(load_gltf_parts(write_glb(folder() / "quad.glb")));
}

TEST(Gltf, ASceneObjectTakesAGltfMeshAsOneObjectAPrimitive) {
  write_gltf(folder() / "scene_quad.gltf", quad_document());
  const Scene scene =
      parse_scene(json::parse(R"({"size": [16, 16], "objects": [{"mesh": "scene_quad.gltf"}]})"),
                  (folder() / "scene.json").string());
  const std::vector<SceneObject> objects = scene_objects(scene);
  ASSERT_EQ(objects.size(), 2u);
  EXPECT_EQ(objects[0].name, "objects[0]/paint");
  EXPECT_EQ(objects[1].name, "objects[0]/paint#1");
  EXPECT_EQ(objects[1].colors[3], Color(0.2f, 0.4f, 0.6f, 1));
}

std::string error_of(const json& doc) {
  try {
    load_gltf_parts(write_gltf(folder() / "bad.gltf", doc));
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Gltf, BadFilesAreErrorsNamingTheFileAndTheElement) {
  json doc = quad_document();
  doc["meshes"][0]["primitives"][0]["indices"] = 9;
  EXPECT_THAT(error_of(doc), HasSubstr("bad.gltf: tinygltf: primitive indices accessor out of bounds"));
  doc = quad_document();
  doc["accessors"][0]["count"] = 40;
  EXPECT_THAT(error_of(doc), HasSubstr("accessors[0]: 40 elements reach byte 480, past the end"));
  doc = quad_document();
  doc["accessors"][2]["componentType"] = 5123;
  EXPECT_THAT(error_of(doc),
              HasSubstr("accessors[2]: meshes[0].primitives[0] TEXCOORD_0 must be VEC2 of FLOAT"));
  doc = quad_document();
  doc["meshes"][0]["primitives"][0]["mode"] = 1;
  EXPECT_THAT(error_of(doc), HasSubstr("meshes[0].primitives[0]: mode 1 is not supported"));
  doc = quad_document();
  doc["extensionsRequired"] = {"KHR_draco_mesh_compression"};
  doc["extensionsUsed"] = {"KHR_draco_mesh_compression"};
  EXPECT_THAT(error_of(doc), HasSubstr("KHR_draco_mesh_compression"));

  json missing = quad_document();
  missing["buffers"][0]["uri"] = "missing.bin";
  const fs::path path = folder() / "missing_buffer.gltf";
  std::ofstream(path) << missing.dump();
  try {
    load_gltf_parts(path);
    ADD_FAILURE() << "a missing buffer must be an error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("missing_buffer.gltf: buffers[0]: no such file " +
                          (folder() / "missing.bin").string() + " (the glTF's buffer \"missing.bin\""));
  }
}

/// An encoded PNG of `width` x 1 texels: red, then blue.
std::vector<std::uint8_t> png_bytes(int width) {
  Image image(width, 1, Color(1, 0, 0, 1));
  for (int x = width / 2; x < width; ++x) image.at(x, 0) = Color(0, 0, 1, 1);
  const fs::path file = folder() / "texels.png";
  write_png(file, image);
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(Gltf, AnImageInAGlbOrADataUriIsKeptEncodedAndDecodesToItsTexels) {
  for (const bool data_uri : {false, true}) {
    std::vector<std::uint8_t> buffer;
    const json doc = testing::textured_quad_document(png_bytes(2), data_uri, buffer);
    const fs::path path = data_uri ? write_gltf(folder() / "embedded.gltf", doc)
                                   : testing::write_glb(folder() / "embedded.glb", doc, buffer);
    const std::vector<MeshFilePart> parts = load_gltf_parts(path);
    ASSERT_EQ(parts.size(), 2u);
    const MeshFileMaterial& material = *parts[0].material;
    ASSERT_TRUE(material.map_kd_bytes) << path << ": the image's bytes are kept";
    EXPECT_EQ(material.map_kd.string(), path.string() + "#images[0]");
    const Image texels = decode_image(*material.map_kd_bytes, material.map_kd.string());
    ASSERT_EQ(texels.width(), 2);
    EXPECT_EQ(texels.at(0, 0), Color(1, 0, 0, 1));
    EXPECT_EQ(texels.at(1, 0), Color(0, 0, 1, 1));
  }
  // An image file beside the glTF is named, not read: a module that draws no texture never opens it.
  json doc = quad_document();
  doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
  doc["textures"] = json::parse(R"([{"source": 0}])");
  doc["images"] = json::parse(R"([{"uri": "lost.png"}])");
  const std::vector<MeshFilePart> parts = load_gltf_parts(write_gltf(folder() / "lost_image.gltf", doc));
  EXPECT_EQ(parts[0].material->map_kd, folder() / "lost.png");
  EXPECT_FALSE(parts[0].material->map_kd_bytes);
  try {
    decode_image({1, 2, 3}, "x.glb#images[0]");
    ADD_FAILURE() << "three bytes are no image";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("x.glb#images[0]: cannot decode the embedded image"));
  }
}

TEST(Gltf, RequiredExtensionsAreRefusedByNameEvenWhereTinygltfFailsFirst) {
  // As a Draco file comes: the position accessor has no buffer view (the extension holds the data).
  json doc = quad_document();
  doc["accessors"][0].erase("bufferView");
  doc["meshes"][0]["primitives"][0]["extensions"] = {
      {"KHR_draco_mesh_compression", {{"bufferView", 0}, {"attributes", {{"POSITION", 0}}}}}};
  doc["extensionsRequired"] = {"KHR_draco_mesh_compression", "KHR_mesh_quantization"};
  doc["extensionsUsed"] = {"KHR_draco_mesh_compression", "KHR_mesh_quantization"};
  for (const fs::path& path : {write_gltf(folder() / "draco.gltf", doc),
                               testing::write_glb(folder() / "draco.glb", doc, testing::quad_buffer())}) {
    try {
      load_gltf_parts(path);
      ADD_FAILURE() << path << ": a required extension must be refused";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr(path.string() + ": extensionsRequired: "));
      EXPECT_THAT(e.what(), HasSubstr("KHR_draco_mesh_compression (Draco-compressed geometry"));
      EXPECT_THAT(e.what(), HasSubstr("KHR_mesh_quantization (quantized vertex attributes"));
    }
  }
}

TEST(Gltf, WhatTheFileHoldsAndGfxlabDoesNotUseIsNotedOnItsFirstPart) {
  json doc = quad_document();
  doc["extensionsUsed"] = {"KHR_materials_emissive_strength", "VENDOR_own_extension"};
  doc["skins"] = json::parse(R"([{"joints": [0, 1], "inverseBindMatrices": 0}])");
  doc["cameras"] = json::parse(R"([{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1}}])");
  doc["meshes"][0]["primitives"][0]["targets"] = json::parse(R"([{"POSITION": 1}])");
  const std::vector<MeshFilePart> parts = load_gltf_parts(write_gltf(folder() / "unused.gltf", doc));
  ASSERT_EQ(parts.size(), 2u);
  const std::string notes = [&] {
    std::string all;
    for (const std::string& n : parts[0].notes) all += n + "\n";
    return all;
  }();
  EXPECT_EQ(parts[0].notes.size(), 5u) << notes;
  EXPECT_THAT(
      notes, HasSubstr("unused.gltf: extension KHR_materials_emissive_strength (emissive strength) ignored"));
  EXPECT_THAT(notes, HasSubstr("extension VENDOR_own_extension ignored"));
  EXPECT_THAT(notes, HasSubstr("skins[0] (2 joints) ignored: the meshes are drawn in their bind pose"));
  EXPECT_THAT(notes, HasSubstr("morph targets of 1 primitive(s) ignored"));
  EXPECT_THAT(notes, HasSubstr("1 camera(s) ignored"));
  EXPECT_TRUE(parts[1].notes.empty()) << "said once a file";
  EXPECT_TRUE(load_gltf_parts(write_gltf(folder() / "plain.gltf", quad_document()))[0].notes.empty());
}

}  // namespace
}  // namespace gfxlab
