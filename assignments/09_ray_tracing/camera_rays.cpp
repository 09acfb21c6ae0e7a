// 09.1 — Camera rays. Your code goes here; see framework/contracts/ray_tracing.h for the contract.
#include <glm/geometric.hpp>

#include "contracts/ray_tracing.h"

namespace gfxlab::ray_tracing {

namespace {
// Put helper functions here, inside this anonymous namespace.
}  // namespace

Ray camera_ray(const RayCamera& camera, float x, float y, int width, int height) {
  // TODO(09.1): the ray through window position (x, y), as contracts/ray_tracing.h says for camera_ray.
  (void)x, (void)y, (void)width, (void)height;
  Ray ray;
  ray.origin = camera.eye;
  ray.direction = camera.forward;  // every pixel looks straight ahead: one colour for the whole image
  return ray;
}

}  // namespace gfxlab::ray_tracing
