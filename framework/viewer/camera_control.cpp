#include "viewer/camera_control.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/trigonometric.hpp>

namespace gfxlab::viewer {

namespace {

constexpr float kMaxElevation = 89.0f;
constexpr float kDollyPerStep = 0.9f;

/// Two unit vectors perpendicular to `up` and to each other: azimuth 0 and azimuth 90 degrees.
std::pair<glm::vec3, glm::vec3> ground_axes(glm::vec3 up) {
  const glm::vec3 helper = std::abs(up.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
  const glm::vec3 first = glm::normalize(helper - glm::dot(helper, up) * up);
  return {first, glm::cross(up, first)};
}

/// The camera's right and upward screen directions in world space.
std::pair<glm::vec3, glm::vec3> screen_axes(const Camera& camera) {
  const glm::vec3 forward = glm::normalize(camera.target - camera.eye);
  const glm::vec3 right = glm::normalize(glm::cross(forward, camera.up));
  return {right, glm::cross(right, forward)};
}

/// World units per screen pixel at `depth` in front of the eye.
float world_per_pixel(const Camera& camera, float depth, float view_height) {
  const float height = camera.projection == Camera::Projection::Orthographic
                           ? camera.ortho_height
                           : 2.0f * depth * std::tan(glm::radians(camera.fov_y_degrees) / 2.0f);
  return height / std::max(1.0f, view_height);
}

}  // namespace

OrbitCamera OrbitCamera::around(const Camera& camera) {
  OrbitCamera orbit;
  orbit.target = camera.target;
  orbit.up = glm::normalize(camera.up);
  const glm::vec3 offset = camera.eye - camera.target;
  orbit.distance = glm::length(offset);
  const auto [first, second] = ground_axes(orbit.up);
  const float height = glm::dot(offset, orbit.up);
  const float across = glm::length(offset - height * orbit.up);
  orbit.elevation_degrees = glm::degrees(std::atan2(height, across));
  orbit.azimuth_degrees = glm::degrees(std::atan2(glm::dot(offset, second), glm::dot(offset, first)));
  return orbit;
}

glm::vec3 OrbitCamera::eye() const {
  const auto [first, second] = ground_axes(up);
  const float azimuth = glm::radians(azimuth_degrees), elevation = glm::radians(elevation_degrees);
  const glm::vec3 ground = std::cos(azimuth) * first + std::sin(azimuth) * second;
  return target + distance * (std::cos(elevation) * ground + std::sin(elevation) * up);
}

void OrbitCamera::orbit(float d_azimuth, float d_elevation) {
  azimuth_degrees = std::remainder(azimuth_degrees + d_azimuth, 360.0f);
  elevation_degrees = std::clamp(elevation_degrees + d_elevation, -kMaxElevation, kMaxElevation);
}

void OrbitCamera::pan(const Camera& camera, float dx, float dy, float view_height) {
  const auto [right, screen_up] = screen_axes(camera);
  const float scale = world_per_pixel(camera, distance, view_height);
  target += scale * (-dx * right + dy * screen_up);
}

void OrbitCamera::dolly(float steps) {
  distance = std::max(1e-3f, distance * std::pow(kDollyPerStep, steps));
}

void OrbitCamera::apply(ViewOverride& view) const {
  view.eye = eye();
  view.target = target;
}

std::optional<LightMove> drag_light(const Light& light, std::size_t index, const Camera& camera, float dx,
                                    float dy, float view_height) {
  if (light.type == LightType::Ambient) return std::nullopt;
  LightMove move;
  move.index = index;
  const auto [right, screen_up] = screen_axes(camera);
  if (light.type == LightType::Point || light.type == LightType::Spot) {
    const float depth = std::max(
        camera.near_plane, glm::dot(light.position - camera.eye, glm::normalize(camera.target - camera.eye)));
    const float scale = world_per_pixel(camera, depth, view_height);
    move.position = light.position + scale * (dx * right - dy * screen_up);
    return move;
  }
  // Directional: turn the way the light travels, azimuth about the screen's up, elevation about its right.
  const float azimuth = glm::radians(dx * kOrbitDegreesPerPixel);
  const float elevation = glm::radians(dy * kOrbitDegreesPerPixel);
  auto rotate = [](glm::vec3 v, glm::vec3 axis, float angle) {
    return v * std::cos(angle) + glm::cross(axis, v) * std::sin(angle) +
           axis * glm::dot(axis, v) * (1.0f - std::cos(angle));
  };
  move.direction = glm::normalize(rotate(rotate(light.direction, screen_up, azimuth), right, elevation));
  return move;
}

std::optional<std::size_t> movable_light(const std::vector<Light>& lights, std::size_t preferred) {
  auto movable = [&](std::size_t i) { return i < lights.size() && lights[i].type != LightType::Ambient; };
  if (movable(preferred)) return preferred;
  for (std::size_t i = 0; i < lights.size(); ++i)
    if (movable(i)) return i;
  return std::nullopt;
}

void set_light_move(ViewOverride& view, const LightMove& move) {
  const auto same = std::find_if(view.lights.begin(), view.lights.end(),
                                 [&](const LightMove& m) { return m.index == move.index; });
  if (same == view.lights.end())
    view.lights.push_back(move);
  else
    *same = move;
}

}  // namespace gfxlab::viewer
