#include "scene/camera.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include <functional>
#include <limits>
#include <string>

#include <glm/geometric.hpp>

#include "core/errors.h"

namespace gfxlab {
namespace {

using ::testing::HasSubstr;

// A camera looking from (1, 2, 5) at (1, 2, -3): the view direction is -Z, 8 units to the target.
Camera test_camera() {
  Camera camera;
  camera.eye = {1, 2, 5};
  camera.target = {1, 2, -3};
  camera.up = {0, 1, 0};
  camera.near_plane = 0.5f;
  camera.far_plane = 20.0f;
  return camera;
}

// An oblique camera, so that the view matrix is not just a translation.
Camera oblique_camera() {
  Camera camera;
  camera.eye = {4, 3, -2};
  camera.target = {-1, 0.5f, 1};
  camera.up = {0, 0, 1};
  camera.near_plane = 0.25f;
  camera.far_plane = 50.0f;
  return camera;
}

glm::vec3 apply(const glm::mat4& m, glm::vec3 p) {
  const glm::vec4 q = m * glm::vec4(p, 1.0f);
  return glm::vec3(q) / q.w;
}

void expect_near(glm::vec3 actual, glm::vec3 expected, float tolerance) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

std::string validation_error(const Camera& camera) {
  try {
    validate_camera(camera, "scene.json camera");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Camera, ViewMapsEyeToOriginAndTargetOntoMinusZ) {
  for (const Camera& camera : {test_camera(), oblique_camera()}) {
    const glm::mat4 view = camera.view();
    const float distance = glm::length(camera.target - camera.eye);
    expect_near(apply(view, camera.eye), glm::vec3(0.0f), 1e-5f);
    expect_near(apply(view, camera.target), glm::vec3(0.0f, 0.0f, -distance), 1e-5f);
    // The up vector ends up in the YZ plane, pointing up.
    const glm::vec3 up = apply(view, camera.eye + camera.up) - apply(view, camera.eye);
    EXPECT_NEAR(up.x, 0.0f, 1e-5f);
    EXPECT_GT(up.y, 0.0f);
  }
}

TEST(Camera, PerspectiveMapsNearAndFarToMinusOneAndOne) {
  for (const Camera& camera : {test_camera(), oblique_camera()}) {
    ASSERT_NO_THROW(validate_camera(camera));
    const glm::mat4 vp = camera.view_projection(16.0f / 9.0f);
    const glm::vec3 forward = glm::normalize(camera.target - camera.eye);
    expect_near(apply(vp, camera.eye + camera.near_plane * forward), glm::vec3(0, 0, -1), 1e-4f);
    expect_near(apply(vp, camera.eye + camera.far_plane * forward), glm::vec3(0, 0, 1), 1e-3f);
  }
  // The top edge of the field of view maps to y_ndc = 1, the right edge to x_ndc = 1.
  Camera camera = test_camera();
  camera.fov_y_degrees = 90.0f;
  const glm::mat4 projection = camera.projection_matrix(2.0f);
  EXPECT_NEAR(apply(projection, glm::vec3(0, 3, -3)).y, 1.0f, 1e-5f);
  EXPECT_NEAR(apply(projection, glm::vec3(6, 0, -3)).x, 1.0f, 1e-5f);
}

TEST(Camera, OrthographicMapsTheBoxOntoTheNdcCube) {
  Camera camera = test_camera();
  camera.projection = Camera::Projection::Orthographic;
  camera.ortho_height = 4.0f;
  camera.near_plane = -1.0f;  // behind the eye is allowed for orthographic views
  ASSERT_NO_THROW(validate_camera(camera));
  const glm::mat4 projection = camera.projection_matrix(1.5f);
  expect_near(apply(projection, glm::vec3(0, 0, 1)), glm::vec3(0, 0, -1), 1e-5f);   // near
  expect_near(apply(projection, glm::vec3(0, 0, -20)), glm::vec3(0, 0, 1), 1e-5f);  // far
  expect_near(apply(projection, glm::vec3(3, 2, 1)), glm::vec3(1, 1, -1), 1e-5f);   // half width 2 x 1.5
  expect_near(apply(projection, glm::vec3(-3, -2, -20)), glm::vec3(-1, -1, 1), 1e-5f);
  // No perspective: w stays 1.
  EXPECT_FLOAT_EQ((projection * glm::vec4(1, 1, -7, 1)).w, 1.0f);
}

TEST(Camera, ProjectToWindowPutsTheViewCentreAtTheViewportCentre) {
  const Camera camera = oblique_camera();
  const int width = 320, height = 200;
  const glm::mat4 vp = camera.view_projection(static_cast<float>(width) / static_cast<float>(height));
  const glm::vec3 forward = glm::normalize(camera.target - camera.eye);
  const glm::vec3 centre = project_to_window(vp, camera.target, width, height);
  EXPECT_NEAR(centre.x, 160.0f, 1e-3f);
  EXPECT_NEAR(centre.y, 100.0f, 1e-3f);
  EXPECT_GT(centre.z, 0.0f);
  EXPECT_LT(centre.z, 1.0f);
  EXPECT_NEAR(project_to_window(vp, camera.eye + camera.near_plane * forward, width, height).z, 0.0f, 1e-5f);
  EXPECT_NEAR(project_to_window(vp, camera.eye + camera.far_plane * forward, width, height).z, 1.0f, 1e-3f);
}

TEST(Camera, ProjectToWindowHasABottomLeftOrigin) {
  // The NDC corners land on the viewport's corners; pixel centres are at +0.5.
  const glm::mat4 identity(1.0f);
  expect_near(project_to_window(identity, {-1, -1, -1}, 8, 4), glm::vec3(0, 0, 0), 1e-6f);
  expect_near(project_to_window(identity, {1, 1, 1}, 8, 4), glm::vec3(8, 4, 1), 1e-6f);
  // NDC x of pixel 0's centre is -1 + 1/width.
  expect_near(project_to_window(identity, {-1.0f + 1.0f / 8.0f, 1.0f - 1.0f / 4.0f, 0.0f}, 8, 4),
              glm::vec3(0.5f, 3.5f, 0.5f), 1e-6f);
  EXPECT_THROW(project_to_window(identity, {0, 0, 0}, 0, 4), InputError);
}

TEST(Camera, ValidateRejectsBadCamerasNamingTheValue) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const auto error_for = [](const std::function<void(Camera&)>& change) {
    Camera camera = test_camera();
    change(camera);
    return validation_error(camera);
  };
  EXPECT_EQ(error_for([](Camera&) {}), "");
  EXPECT_EQ(validation_error(Camera{}), "");

  EXPECT_THAT(error_for([](Camera& c) { c.target = c.eye; }), HasSubstr("scene.json camera: eye and target"));
  EXPECT_THAT(error_for([](Camera& c) { c.up = glm::vec3(0, 0, 2); }),
              HasSubstr("parallel to the view direction"));
  EXPECT_THAT(error_for([](Camera& c) { c.up = glm::vec3(0, 0, -1); }), HasSubstr("parallel"));
  EXPECT_THAT(error_for([](Camera& c) { c.up = glm::vec3(0); }), HasSubstr("up (0, 0, 0) is zero"));
  EXPECT_THAT(error_for([](Camera& c) { c.near_plane = 0.0f; }), HasSubstr("near_plane 0 must be positive"));
  EXPECT_THAT(error_for([](Camera& c) { c.near_plane = -1.0f; }), HasSubstr("near_plane"));
  EXPECT_THAT(error_for([](Camera& c) { c.far_plane = 0.5f; }),
              HasSubstr("far_plane 0.5 must be greater than near_plane 0.5"));
  EXPECT_THAT(error_for([](Camera& c) { c.fov_y_degrees = 0.0f; }),
              HasSubstr("fov_y_degrees 0 must be in (0, 180)"));
  EXPECT_THAT(error_for([](Camera& c) { c.fov_y_degrees = 180.0f; }), HasSubstr("fov_y_degrees 180"));
  EXPECT_THAT(error_for([&](Camera& c) { c.eye.x = nan; }), HasSubstr("eye (nan, 2, 5) is not finite"));
  EXPECT_THAT(error_for([&](Camera& c) { c.target.z = inf; }), HasSubstr("target"));
  EXPECT_THAT(error_for([&](Camera& c) { c.far_plane = inf; }), HasSubstr("far_plane inf is not finite"));
  EXPECT_THAT(error_for([&](Camera& c) { c.fov_y_degrees = nan; }), HasSubstr("fov_y_degrees"));
  EXPECT_THAT(error_for([](Camera& c) {
                c.projection = Camera::Projection::Orthographic;
                c.ortho_height = 0.0f;
              }),
              HasSubstr("ortho_height 0 must be positive"));
  EXPECT_THAT(error_for([](Camera& c) {
                c.projection = Camera::Projection::Orthographic;
                c.near_plane = 3.0f;
                c.far_plane = -3.0f;
              }),
              HasSubstr("far_plane"));
  EXPECT_THROW(test_camera().projection_matrix(0.0f), InputError);
  EXPECT_THROW(test_camera().projection_matrix(nan), InputError);
}

TEST(Camera, ExactViewProjectionIsTheFloatOneInDouble) {
  for (bool reversed : {false, true})
    for (Camera::Projection projection :
         {Camera::Projection::Perspective, Camera::Projection::Orthographic}) {
      Camera camera = test_camera();
      camera.projection = projection;
      const glm::mat4 single =
          reversed ? camera.reversed_view_projection(1.5f) : camera.view_projection(1.5f);
      const glm::dmat4 exact = camera.exact_view_projection(1.5, reversed);
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
          EXPECT_NEAR(exact[c][r], single[c][r], 1e-5 * (1 + std::abs(exact[c][r])))
              << "reversed " << reversed << " column " << c << " row " << r;
    }
}

}  // namespace
}  // namespace gfxlab
