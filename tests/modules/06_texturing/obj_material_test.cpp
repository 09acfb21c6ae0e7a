// An OBJ material's map_Kd (issue 17) is module 06's texture for the faces that use it, read through
// stb_image (here a TGA, as tinyrenderer's african_head comes), in both versions; Kd colours the
// untextured faces.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "module_api/gl_session.h"
#include "module_api/render.h"
#include "modules/registry.h"
#include "scene/scene.h"
#include "support/build_paths.h"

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

}  // namespace
}  // namespace gfxlab
