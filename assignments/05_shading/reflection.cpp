// 05.1, 05.2, 05.3 — The reflection model: Lambertian diffuse, Phong and Blinn-Phong specular, and
// the sum over the lights at one surface point. Your code goes here; see
// framework/modules/shading.h for the contract (and its edge-case rules).
#include <cmath>

#include <glm/geometric.hpp>

#include "modules/shading.h"

namespace gfxlab::shading {

namespace {
// Put helper functions here, inside this anonymous namespace, so their names never clash
// with another file's ("duplicate symbol" errors).
}  // namespace

glm::vec3 diffuse(glm::vec3 kd, glm::vec3 n, glm::vec3 l, glm::vec3 radiance) {
  // TODO(05.1): kd * max(0, N.L) * radiance; black when N.L <= 0. Replace the placeholder below.
  (void)kd, (void)n, (void)l, (void)radiance;
  return glm::vec3(0.0f);
}

glm::vec3 phong_specular(glm::vec3 ks, float shininess, glm::vec3 n, glm::vec3 l, glm::vec3 v,
                         glm::vec3 radiance) {
  // TODO(05.2): R = 2 (N.L) N - L; ks * max(0, R.V)^shininess * radiance; black when N.L <= 0;
  // x^0 = 1 (test shininess == 0 yourself).
  (void)ks, (void)shininess, (void)n, (void)l, (void)v, (void)radiance;
  return glm::vec3(0.0f);
}

glm::vec3 blinn_phong_specular(glm::vec3 ks, float shininess, glm::vec3 n, glm::vec3 l, glm::vec3 v,
                               glm::vec3 radiance) {
  // TODO(05.3): H = safe_normalize(L + V); ks * max(0, N.H)^shininess * radiance; black when N.L <= 0.
  (void)ks, (void)shininess, (void)n, (void)l, (void)v, (void)radiance;
  return glm::vec3(0.0f);
}

glm::vec3 shade_point(const SurfacePoint& surface, glm::vec3 eye, const std::vector<Light>& lights,
                      SpecularModel model) {
  // TODO(05.3): N = safe_normalize(normal), V = safe_normalize(eye - position); for each light,
  // light_arriving (05.4): ambient lights add ka * radiance, the others diffuse + the `model`
  // specular; then clamp each channel to [0, 1] (NaN to 0). The placeholder is the diffuse colour.
  (void)eye, (void)lights, (void)model;
  return surface.kd;
}

}  // namespace gfxlab::shading
