// An OBJ material's map_Kd (issue 17) is module 06's texture for the faces that use it, read through
// stb_image (here a TGA, as tinyrenderer's african_head comes), in both versions; Kd colours the
// untextured faces. A glTF's base colour image (issue 31), in a .glb or a data URI, likewise; only
// module 06 reads it, and what a glTF holds that no module uses is a warning of every render.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "image/image.h"
#include "module_api/gl_session.h"
#include "module_api/render.h"
#include "modules/registry.h"
#include "scene/scene.h"
#include "support/build_paths.h"
#include "support/gltf_fixture.h"

namespace gfxlab {
namespace {

namespace fs = std::filesystem;

/// An uncompressed 24-bit TGA of one colour (rows bottom first), `size` x `size` texels.
void write_tga(const fs::path& path, int size, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  std::ofstream out(path, std::ios::binary);
  const std::uint8_t header[18] = {0,
                                   0,
                                   2,
                                   0,
                                   0,
                                   0,
                                   0,
                                   0,
                                   0,
                                   0,
                                   0,
                                   0,
                                   static_cast<std::uint8_t>(size),
                                   0,
                                   static_cast<std::uint8_t>(size),
                                   0,
                                   24,
                                   0};
  out.write(reinterpret_cast<const char*>(header), sizeof header);
  for (int i = 0; i < size * size; ++i)
    out << static_cast<char>(b) << static_cast<char>(g) << static_cast<char>(r);
}

TEST(TexturingMeshFileMaterial, MapKdTexturesItsFacesAndKdColoursTheOthersInBothVersions) {
  const fs::path dir = fs::path(testing::test_tmp()) / "file_material_06";
  fs::create_directories(dir);
  write_tga(dir / "green.tga", 8, 51, 204, 102);  // (0.2, 0.8, 0.4)
  std::ofstream(dir / "quads.mtl")
      << "newmtl plain\nKd 0.8 0.2 0.2\nnewmtl skin\nKd 1 1 1\nmap_Kd green.tga\n";
  std::ofstream(dir / "quads.obj") << "mtllib quads.mtl\n"
                                      "v -1 -1 0\nv 0 -1 0\nv 0 1 0\nv -1 1 0\nv 1 -1 0\nv 1 1 0\n"
                                      "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                                      "usemtl plain\nf 1/1 2/2 3/3 4/4\nusemtl skin\nf 2/1 5/2 6/3 3/4\n";
  std::ofstream(dir / "scene.json") << R"({"size": [64, 64], "background": [0, 0, 0],
      "objects": [{"mesh": "quads.obj"}],
      "camera": {"eye": [0, 0, 3], "target": [0, 0, 0], "fov_y_degrees": 45, "near": 0.1, "far": 10}})";
  const Scene scene = load_scene((dir / "scene.json").string());
  std::unique_ptr<Module> texturing = find_module("06");
  const ParameterValues params(texturing->info().parameters);
  GlSession gl;
  const RenderOutput cpu = render_cpu(*texturing, scene, 64, 64, params);
  const RenderOutput gpu = render_gl(*texturing, scene, 64, 64, params, gl);
  for (const RenderOutput* out : {&cpu, &gpu}) {
    const Color right = out->image.at(44, 32), left = out->image.at(20, 32);
    EXPECT_EQ(quantize_channel(right.r), 51);
    EXPECT_EQ(quantize_channel(right.g), 204);
    EXPECT_EQ(quantize_channel(right.b), 102);
    EXPECT_EQ(quantize_channel(left.r), quantize_channel(0.8f)) << "Kd, no texture";
    EXPECT_EQ(quantize_channel(left.g), quantize_channel(0.2f));
    EXPECT_TRUE(out->log.mentions("(map_Kd) of material skin")) << "--verbose names the texture";
  }
}

/// A one-colour PNG's bytes, `size` x `size` texels.
std::vector<std::uint8_t> png_of(const fs::path& dir, int size, Color colour) {
  write_png(dir / "colour.png", Image(size, size, colour));
  std::ifstream in(dir / "colour.png", std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::string quad_scene(const std::string& mesh) {
  return R"({"size": [64, 64], "background": [0, 0, 0], "objects": [{"mesh": ")" + mesh +
         R"(", "translate": [-1.5, -0.5, 0]}],
      "camera": {"eye": [0, 0, 4], "target": [0, 0, 0], "fov_y_degrees": 45, "near": 0.1, "far": 10}})";
}

TEST(TexturingMeshFileMaterial, AGlbsEmbeddedImageAndADataUriTextureBothVersionsAndOnlyModule06ReadsThem) {
  const fs::path dir = fs::path(testing::test_tmp()) / "gltf_images_06";
  fs::create_directories(dir);
  std::vector<std::uint8_t> buffer;
  const std::vector<std::uint8_t> green = png_of(dir, 8, Color(0.2f, 0.8f, 0.4f, 1));
  const nlohmann::json in_glb = testing::textured_quad_document(green, false, buffer);  // fills buffer
  testing::write_glb(dir / "textured.glb", in_glb, buffer);
  testing::write_gltf(dir / "textured.gltf", testing::textured_quad_document(green, true, buffer));
  std::unique_ptr<Module> texturing = find_module("06");
  const ParameterValues params(texturing->info().parameters);
  GlSession gl;
  for (const char* mesh : {"textured.glb", "textured.gltf"}) {
    std::ofstream(dir / "scene.json") << quad_scene(mesh);
    const Scene scene = load_scene((dir / "scene.json").string());
    const RenderOutput cpu = render_cpu(*texturing, scene, 64, 64, params);
    const RenderOutput gpu = render_gl(*texturing, scene, 64, 64, params, gl);
    for (const RenderOutput* out : {&cpu, &gpu}) {
      const Color texel = out->image.at(32, 32);  // the first node's quad covers the centre
      EXPECT_EQ(quantize_channel(texel.r), 51) << mesh;
      EXPECT_EQ(quantize_channel(texel.g), 204) << mesh;
      EXPECT_EQ(quantize_channel(texel.b), 102) << mesh;
      EXPECT_TRUE(out->log.mentions(std::string(mesh) + "#images[0]")) << "--verbose names the texture";
    }
  }
  // Bytes that are no image: module 06 says so naming the image; module 05 draws no texture and
  // never decodes them.
  const nlohmann::json broken = testing::textured_quad_document({1, 2, 3, 4, 5}, false, buffer);
  testing::write_glb(dir / "broken.glb", broken, buffer);
  std::ofstream(dir / "scene.json") << quad_scene("broken.glb");
  const Scene scene = load_scene((dir / "scene.json").string());
  try {
    render_cpu(*texturing, scene, 64, 64, params);
    ADD_FAILURE() << "module 06 must refuse an image it cannot decode";
  } catch (const InputError& e) {
    EXPECT_TRUE(std::string(e.what()).find("broken.glb#images[0]: cannot decode the embedded image") !=
                std::string::npos)
        << e.what();
  }
  std::unique_ptr<Module> shading = find_module("05");
  const RenderOutput lit = render_cpu(*shading, scene, 64, 64, ParameterValues(shading->info().parameters));
  EXPECT_EQ(lit.image.width(), 64) << "module 05 drew the scene (it throws if it decodes the image)";
}

TEST(TexturingMeshFileMaterial, AMissingTextureFileIsNamedWithItsMaterialWhenModule06DrawsIt) {
  const fs::path dir = fs::path(testing::test_tmp()) / "gltf_lost_image_06";
  fs::create_directories(dir);
  nlohmann::json doc = testing::quad_document();
  doc["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
  doc["textures"] = nlohmann::json::parse(R"([{"source": 0}])");
  doc["images"] = nlohmann::json::parse(R"([{"uri": "lost.png"}])");
  testing::write_gltf(dir / "lost.gltf", doc);
  std::ofstream(dir / "scene.json") << quad_scene("lost.gltf");
  const Scene scene = load_scene((dir / "scene.json").string());
  std::unique_ptr<Module> texturing = find_module("06");
  try {
    render_cpu(*texturing, scene, 64, 64, ParameterValues(texturing->info().parameters));
    ADD_FAILURE() << "a missing texture must be an error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("lost.png: no such file (the base colour texture of material paint ("),
              std::string::npos)
        << what;
  }
}

TEST(TexturingMeshFileMaterial, WhatAGltfHoldsThatNoModuleUsesIsAWarningOfEveryRender) {
  const fs::path dir = fs::path(testing::test_tmp()) / "gltf_notes";
  fs::create_directories(dir);
  nlohmann::json doc = testing::quad_document();
  doc["skins"] = nlohmann::json::parse(R"([{"joints": [0, 1], "inverseBindMatrices": 0}])");
  testing::write_gltf(dir / "skinned.gltf", doc);
  nlohmann::json scene_json = nlohmann::json::parse(quad_scene("skinned.gltf"));
  scene_json["lights"] = nlohmann::json::parse(R"([{"type": "ambient", "intensity": 1}])");
  std::ofstream(dir / "scene.json") << scene_json.dump();
  const Scene scene = load_scene((dir / "scene.json").string());
  const auto warned = [](const RenderOutput& out, const std::string& text) {
    for (const StageEntry& e : out.log.entries())
      if (e.kind == "warning" && e.detail.find(text) != std::string::npos) return true;
    return false;
  };
  for (const char* number : {"04", "05", "06"}) {
    std::unique_ptr<Module> module = find_module(number);
    const RenderOutput out = render_cpu(*module, scene, 32, 32, ParameterValues(module->info().parameters));
    EXPECT_TRUE(warned(out, "skinned.gltf: skins[0] (2 joints) ignored")) << "module " << number;
    EXPECT_EQ(warned(out, "light(s) ignored: module 06 draws textures unlit"), std::string(number) == "06")
        << "module " << number << ": only 06 leaves the lights out";
  }
}

}  // namespace
}  // namespace gfxlab
