// 09.1 — Camera rays: one ray through each pixel sample, from the rasterizing modules' camera.
#include <glm/geometric.hpp>

#include "contracts/ray_tracing.h"

namespace gfxlab::ray_tracing {

Ray camera_ray(const RayCamera& camera, float x, float y, int width, int height) {
  const float s = 2.0f * x / static_cast<float>(width) - 1.0f;   // -1 at the left edge, +1 at the right
  const float r = 2.0f * y / static_cast<float>(height) - 1.0f;  // -1 at the bottom, +1 at the top
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  Ray ray;
  if (camera.orthographic) {
    ray.origin =
        camera.eye + s * aspect * camera.half_height * camera.right + r * camera.half_height * camera.up;
    ray.direction = camera.forward;
    ray.t_min = camera.near_plane;
    return ray;
  }
  const float h = camera.tan_half_fov_y;
  ray.origin = camera.eye;
  ray.direction = glm::normalize(camera.forward + s * aspect * h * camera.right + r * h * camera.up);
  ray.t_min = camera.near_plane / glm::dot(ray.direction, camera.forward);  // the near plane, not a sphere
  return ray;
}

}  // namespace gfxlab::ray_tracing
