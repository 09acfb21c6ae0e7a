// The bunny case (issue 17): an OBJ of positions and faces only, lit by a directional light, renders
// lit in both versions (its normals computed at load, scene/normals.h), and --verbose says so.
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

}  // namespace
}  // namespace gfxlab
