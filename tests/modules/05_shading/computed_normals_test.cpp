// Real-world assets in module 05 (issue 17): the bunny case, an OBJ of positions and faces only, lit
// by a directional light, renders lit in both versions (its normals computed at load,
// scene/normals.h) and --verbose says so; a glTF mesh renders lit with its base colour.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "module_api/gl_session.h"
#include "module_api/render.h"
#include "modules/registry.h"
#include "scene/scene.h"
#include "scene/shapes.h"
#include "support/build_paths.h"
#include "support/gltf_fixture.h"

namespace gfxlab {
namespace {

namespace fs = std::filesystem;

const char* kSunAndAmbient =
    R"([{"type": "ambient", "intensity": 0.1}, {"type": "directional", "direction": [-0.3, -0.4, -1], "intensity": 1}])";

TEST(ComputedNormals, ALitObjWithoutNormalsIsLitInBothVersions) {
  // The bunny case: an OBJ of positions and faces only, under a directional light.
  const fs::path dir = fs::path(testing::test_tmp()) / "computed_normals";
  fs::create_directories(dir);
  const Mesh sphere = make_icosphere(1, 3);
  {
    std::ofstream obj(dir / "faces_only.obj");
    for (const glm::vec3& p : sphere.positions) obj << "v " << p.x << ' ' << p.y << ' ' << p.z << '\n';
    for (std::size_t i = 0; i + 2 < sphere.indices.size(); i += 3)
      obj << "f " << sphere.indices[i] + 1 << ' ' << sphere.indices[i + 1] + 1 << ' '
          << sphere.indices[i + 2] + 1 << '\n';
  }
  nlohmann::json doc = nlohmann::json::parse(R"({"size": [64, 64], "background": [0, 0, 0],
      "camera": {"eye": [0, 0, 3], "target": [0, 0, 0], "fov_y_degrees": 50, "near": 0.5, "far": 10}})");
  doc["lights"] = nlohmann::json::parse(kSunAndAmbient);
  doc["objects"] = {{{"mesh", "faces_only.obj"}, {"color", {0.9, 0.9, 0.9}}}};
  const fs::path file = dir / "faces_only.json";
  std::ofstream(file) << doc.dump();
  const Scene scene = load_scene(file.string());

  std::unique_ptr<Module> shading = find_module("05");
  const ParameterValues params(shading->info().parameters);
  GlSession gl;
  const RenderOutput cpu = render_cpu(*shading, scene, 64, 64, params);
  const RenderOutput gpu = render_gl(*shading, scene, 64, 64, params, gl);
  for (const RenderOutput* out : {&cpu, &gpu}) {
    std::size_t above_ambient = 0;
    for (const Color& c : out->image.pixels()) above_ambient += quantize_channel(c.r) > 60 ? 1 : 0;
    EXPECT_GT(above_ambient, 800u) << "lit, not a silhouette at ambient 0.1 (0.09 -> 23)";
    EXPECT_TRUE(out->log.mentions("scene objects[0]: normals computed (angle-weighted)"))
        << "--verbose says normals computed";
  }
}

TEST(ComputedNormals, AGltfMeshRendersLitWithItsBaseColourInBothVersions) {
  const fs::path dir = fs::path(testing::test_tmp()) / "gltf_05";
  fs::create_directories(dir);
  testing::write_gltf(dir / "quads.gltf", testing::quad_document());
  nlohmann::json doc = nlohmann::json::parse(R"({"size": [64, 64], "background": [0, 0, 0],
      "camera": {"eye": [2, 1.5, 4], "target": [2, 1.5, 0], "fov_y_degrees": 50, "near": 0.5, "far": 10},
      "objects": [{"mesh": "quads.gltf"}]})");
  doc["lights"] =
      nlohmann::json::parse(R"([{"type": "directional", "direction": [0, 0, -1], "intensity": 1}])");
  const fs::path file = dir / "quads.json";
  std::ofstream(file) << doc.dump();
  const Scene scene = load_scene(file.string());
  std::unique_ptr<Module> shading = find_module("05");
  const ParameterValues params(shading->info().parameters);
  GlSession gl;
  for (const RenderOutput& out :
       {render_cpu(*shading, scene, 64, 64, params), render_gl(*shading, scene, 64, 64, params, gl)}) {
    std::size_t base_colour = 0;  // the light straight on: kd (0.2, 0.4, 0.6)
    for (const Color& c : out.image.pixels())
      base_colour +=
          quantize_channel(c.g) == quantize_channel(0.4f) && quantize_channel(c.b) == quantize_channel(0.6f);
    EXPECT_GT(base_colour, 400u);
    EXPECT_TRUE(out.log.mentions("scene objects[0]/paint: material paint"));
  }
}

}  // namespace
}  // namespace gfxlab
