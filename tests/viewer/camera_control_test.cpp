// The viewer's orbit camera and light handles (viewer/camera_control.h) as math, and through the
// viewer session on a headless context: an orbit changes both versions' images, the reset restores
// them pixel for pixel.
#include "viewer/camera_control.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "image/compare.h"
#include "modules/registry.h"
#include "scene/objects.h"
#include "viewer/viewer_session.h"

namespace gfxlab {
namespace {

using viewer::OrbitCamera;

Camera camera_at(glm::vec3 eye, glm::vec3 target) {
  Camera camera;
  camera.eye = eye;
  camera.target = target;
  return camera;
}

void expect_near(glm::vec3 a, glm::vec3 b, float tolerance) {
  EXPECT_LE(glm::length(a - b), tolerance)
      << "(" << a.x << ", " << a.y << ", " << a.z << ") vs (" << b.x << ", " << b.y << ", " << b.z << ")";
}

TEST(ViewerCamera, AnOrbitAroundACameraPutsTheEyeWhereTheCameraHasIt) {
  for (const glm::vec3 eye : {glm::vec3(0, 0.4f, 3.2f), glm::vec3(-2, 5, 1), glm::vec3(3, -1, -4)}) {
    const OrbitCamera orbit = OrbitCamera::around(camera_at(eye, glm::vec3(0.5f, 0, 0)));
    expect_near(orbit.eye(), eye, 1e-5f);
    EXPECT_NEAR(orbit.distance, glm::length(eye - glm::vec3(0.5f, 0, 0)), 1e-5f);
  }
}

TEST(ViewerCamera, OrbitKeepsTheDistanceAndAFullTurnComesBack) {
  OrbitCamera orbit = OrbitCamera::around(camera_at(glm::vec3(0, 1, 3), glm::vec3(0)));
  const glm::vec3 start = orbit.eye();
  orbit.orbit(90, 0);
  EXPECT_NEAR(glm::length(orbit.eye()), glm::length(start), 1e-5f);
  EXPECT_NEAR(orbit.eye().y, start.y, 1e-5f) << "azimuth turns about up";
  EXPECT_GT(glm::length(orbit.eye() - start), 1.0f);
  orbit.orbit(270, 0);
  expect_near(orbit.eye(), start, 1e-4f);
}

TEST(ViewerCamera, ElevationStopsShortOfThePoles) {
  OrbitCamera orbit = OrbitCamera::around(camera_at(glm::vec3(0, 0, 3), glm::vec3(0)));
  orbit.orbit(0, 500);
  EXPECT_FLOAT_EQ(orbit.elevation_degrees, 89.0f);
  Camera camera = camera_at(orbit.eye(), orbit.target);
  EXPECT_NO_THROW(validate_camera(camera));
  orbit.orbit(0, -1000);
  EXPECT_FLOAT_EQ(orbit.elevation_degrees, -89.0f);
}

TEST(ViewerCamera, DollyAndPan) {
  const Camera camera = camera_at(glm::vec3(0, 0, 4), glm::vec3(0));
  OrbitCamera orbit = OrbitCamera::around(camera);
  orbit.dolly(1);
  EXPECT_NEAR(orbit.distance, 3.6f, 1e-5f);
  orbit.dolly(-1);
  EXPECT_NEAR(orbit.distance, 4.0f, 1e-5f);
  orbit.dolly(1e6f);
  EXPECT_GT(orbit.distance, 0.0f) << "never onto the target";

  OrbitCamera panned = OrbitCamera::around(camera);
  // A drag of half the view's height moves the target by half the visible height at its distance.
  panned.pan(camera, 0, 50, 100);
  const float half_height = 4.0f * std::tan(glm::radians(camera.fov_y_degrees) / 2.0f);
  expect_near(panned.target, glm::vec3(0, half_height, 0), 1e-4f);
  expect_near(panned.eye(), glm::vec3(0, half_height, 4), 1e-4f);
}

TEST(ViewerCamera, ALightFollowsTheMouseAtItsDepthAndADirectionalLightTurns) {
  const Camera camera = camera_at(glm::vec3(0, 0, 4), glm::vec3(0));
  Light point;
  point.type = LightType::Point;
  point.position = glm::vec3(0, 0, 2);
  const auto moved = viewer::drag_light(point, 3, camera, 100, 0, 200);
  ASSERT_TRUE(moved && moved->position);
  EXPECT_EQ(moved->index, 3u);
  const float half_height = 2.0f * std::tan(glm::radians(camera.fov_y_degrees) / 2.0f);
  expect_near(*moved->position, glm::vec3(half_height, 0, 2), 1e-4f);

  Light sun;
  sun.type = LightType::Directional;
  sun.direction = glm::vec3(0, -1, 0);
  const auto turned = viewer::drag_light(sun, 0, camera, 0, 100, 200);
  ASSERT_TRUE(turned && turned->direction);
  EXPECT_NEAR(glm::length(*turned->direction), 1.0f, 1e-5f);
  EXPECT_NEAR(glm::degrees(std::acos(glm::dot(*turned->direction, sun.direction))),
              100 * viewer::kOrbitDegreesPerPixel, 1e-2f);

  Light ambient;
  ambient.type = LightType::Ambient;
  EXPECT_FALSE(viewer::drag_light(ambient, 0, camera, 10, 10, 200));
}

TEST(ViewerCamera, TheLightADragMovesIsTheChosenOneUnlessItIsAmbient) {
  std::vector<Light> lights(3);
  lights[0].type = LightType::Ambient;
  lights[1].type = LightType::Point;
  lights[2].type = LightType::Directional;
  EXPECT_EQ(viewer::movable_light(lights, 0), 1u);
  EXPECT_EQ(viewer::movable_light(lights, 2), 2u);
  EXPECT_EQ(viewer::movable_light(lights, 9), 1u);
  EXPECT_FALSE(viewer::movable_light({lights[0]}, 0).has_value());
}

TEST(ViewerCamera, SessionOrbitChangesBothImagesAndResetRestoresThemPixelForPixel) {
  GlSession gl;
  viewer::ViewerSession session(all_modules());
  std::size_t shading = session.module_count();
  for (std::size_t i = 0; i < session.module_count(); ++i)
    if (session.info(i).slug == "shading") shading = i;
  ASSERT_LT(shading, session.module_count());
  session.select_module(shading);
  session.set_render_size(64, 64);
  session.render(gl);
  ASSERT_TRUE(session.cpu().error.empty()) << session.cpu().error;
  ASSERT_TRUE(session.gl().error.empty()) << session.gl().error;
  const Image cpu = session.cpu().image, gl_image = session.gl().image;

  OrbitCamera orbit = OrbitCamera::around(scene_camera(session.scene()));
  orbit.orbit(40, 15);
  ViewOverride view;
  orbit.apply(view);
  session.set_view(view);
  session.render(gl);
  EXPECT_GT(compare_images(session.cpu().image, cpu).differing_pixels, 100u);
  EXPECT_GT(compare_images(session.gl().image, gl_image).differing_pixels, 100u);
  bool logged = false;
  for (const StageEntry& e : session.cpu().log.entries())
    logged = logged || e.detail.find("camera and lights moved: eye (") != std::string::npos;
  EXPECT_TRUE(logged) << "--verbose names the moved camera";

  session.reset_view();
  session.render(gl);
  EXPECT_EQ(compare_images(session.cpu().image, cpu).max_abs_any(), 0);
  EXPECT_EQ(compare_images(session.gl().image, gl_image).max_abs_any(), 0);
}

}  // namespace
}  // namespace gfxlab
