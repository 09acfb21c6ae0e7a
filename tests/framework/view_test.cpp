// Moving a scene's camera and lights (scene/view.h): named views, --eye / --target and light moves
// become the scene every version renders, and each bad request is a clear error.
#include "scene/view.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "scene/lights.h"
#include "scene/objects.h"

namespace gfxlab {
namespace {

using nlohmann::json;

/// A lit 3D scene with a named view, a point, a directional and an ambient light.
json lit_scene() {
  return {{"camera", {{"eye", {0, 0, 3}}, {"target", {0, 0, 0}}, {"fov_y_degrees", 40}}},
          {"views", {{"top", {{"eye", {0, 5, 0.01}}, {"up", {0, 0, -1}}}}, {"side", {{"eye", {3, 0, 0}}}}}},
          {"lights",
           {{{"name", "fill"}, {"type", "ambient"}, {"intensity", 0.1}},
            {{"name", "key"}, {"type", "point"}, {"position", {1, 2, 3}}},
            {{"name", "sun"}, {"type", "directional"}, {"direction", {0, -1, 0}}}}},
          {"objects", {{{"shape", "cube"}}}}};
}

std::string usage_error(const Scene& scene, const ViewOverride& view) {
  try {
    staged_scene(scene, view);
  } catch (const UsageError& e) {
    return e.what();
  }
  ADD_FAILURE() << "staged_scene accepted " << view.describe();
  return "";
}

std::string input_error(const Scene& scene, const ViewOverride& view) {
  try {
    staged_scene(scene, view);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "staged_scene accepted " << view.describe();
  return "";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(SceneView, AnEmptyOverrideIsTheSceneAsLoaded) {
  const Scene scene = parse_scene(lit_scene(), "lit.json");
  const Scene staged = staged_scene(scene, ViewOverride());
  EXPECT_TRUE(ViewOverride().empty());
  EXPECT_EQ(staged.camera->dump(), scene.camera->dump());
  EXPECT_EQ(staged.lights->dump(), scene.lights->dump());
  EXPECT_TRUE(staged.staging.empty());
}

TEST(SceneView, EyeAndTargetReplaceTheFilesAndKeepTheRestOfTheCamera) {
  const Scene scene = parse_scene(lit_scene(), "lit.json");
  ViewOverride view;
  view.eye = glm::vec3(1, 2, 4);
  view.target = glm::vec3(0, 1, 0);
  const Scene staged = staged_scene(scene, view);
  const Camera camera = scene_camera(staged);
  EXPECT_EQ(camera.eye, glm::vec3(1, 2, 4));
  EXPECT_EQ(camera.target, glm::vec3(0, 1, 0));
  EXPECT_EQ(camera.fov_y_degrees, 40.0f);
  EXPECT_EQ(scene_camera(scene).eye, glm::vec3(0, 0, 3)) << "the loaded scene is unchanged";
  EXPECT_TRUE(contains(staged.staging, "eye (1, 2, 4)")) << staged.staging;
}

TEST(SceneView, ANamedViewReplacesOnlyTheKeysItGivesAndEyeComesAfterIt) {
  const Scene scene = parse_scene(lit_scene(), "lit.json");
  EXPECT_EQ(view_names(scene), (std::vector<std::string>{"side", "top"}));
  ViewOverride view;
  view.view = "top";
  Camera camera = scene_camera(staged_scene(scene, view));
  EXPECT_EQ(camera.eye, glm::vec3(0, 5, 0.01f));
  EXPECT_EQ(camera.up, glm::vec3(0, 0, -1));
  EXPECT_EQ(camera.fov_y_degrees, 40.0f);
  view.eye = glm::vec3(0, 7, 0.01f);
  camera = scene_camera(staged_scene(scene, view));
  EXPECT_EQ(camera.eye, glm::vec3(0, 7, 0.01f));
  EXPECT_EQ(camera.up, glm::vec3(0, 0, -1));
}

TEST(SceneView, LightsMoveByTheirTypes) {
  const Scene scene = parse_scene(lit_scene(), "lit.json");
  ViewOverride view;
  view.lights.push_back({1, glm::vec3(-1, 4, 0), std::nullopt});
  view.lights.push_back({2, std::nullopt, glm::vec3(1, -1, 0)});
  const std::vector<Light> lights = scene_lights(staged_scene(scene, view));
  EXPECT_EQ(lights[1].position, glm::vec3(-1, 4, 0));
  EXPECT_NEAR(lights[2].direction.x, 0.70710678f, 1e-6f);
  EXPECT_NEAR(lights[2].direction.y, -0.70710678f, 1e-6f);
}

TEST(SceneView, BadRequestsAreClearErrors) {
  const Scene scene = parse_scene(lit_scene(), "lit.json");
  ViewOverride unknown;
  unknown.view = "bottom";
  const std::string named = usage_error(scene, unknown);
  EXPECT_TRUE(contains(named, "bottom") && contains(named, "side, top")) << named;

  ViewOverride on_target;
  on_target.eye = glm::vec3(0, 0, 0);
  EXPECT_TRUE(contains(input_error(scene, on_target), "lit.json"));

  ViewOverride far_light;
  far_light.lights.push_back({7, glm::vec3(0), std::nullopt});
  EXPECT_TRUE(contains(usage_error(scene, far_light), "light 7"));
  ViewOverride ambient;
  ambient.lights.push_back({0, glm::vec3(0), std::nullopt});
  EXPECT_TRUE(contains(usage_error(scene, ambient), "no position"));
  ViewOverride sun_position;
  sun_position.lights.push_back({2, glm::vec3(0), std::nullopt});
  EXPECT_TRUE(contains(usage_error(scene, sun_position), "no position"));
  ViewOverride zero_direction;
  zero_direction.lights.push_back({2, std::nullopt, glm::vec3(0)});
  EXPECT_TRUE(contains(input_error(scene, zero_direction), "zero vector"));

  const Scene flat = parse_scene(json{{"lines", {{{"from", {0, 0}}, {"to", {5, 5}}}}}}, "flat.json");
  ViewOverride eye;
  eye.eye = glm::vec3(1, 1, 1);
  EXPECT_TRUE(contains(usage_error(flat, eye), "no 3D objects"));
}

TEST(SceneView, ViewsAreCheckedOnLoad) {
  json bad_key = lit_scene();
  bad_key["views"]["top"]["colour"] = 1;
  json bad_camera = lit_scene();
  bad_camera["views"]["side"]["eye"] = {0, 0, 0};
  json flat = {{"lines", json::array()}, {"views", {{"top", {{"eye", {0, 1, 0}}}}}}};
  for (const json& document : {bad_key, bad_camera, flat}) {
    try {
      parse_scene(document, "views.json");
      ADD_FAILURE() << "accepted " << document.dump();
    } catch (const InputError& e) {
      EXPECT_TRUE(contains(e.what(), "views")) << e.what();
    }
  }
}

}  // namespace
}  // namespace gfxlab
