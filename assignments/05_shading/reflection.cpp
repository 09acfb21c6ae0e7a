// 05.1, 05.2, 05.3 — The reflection model: Lambertian diffuse, Phong and Blinn-Phong specular, and
// the sum over the lights at one surface point. Your code goes here; see
// framework/contracts/shading.h for the contract (and its edge-case rules).
#include <cmath>

#include <glm/geometric.hpp>

#include "contracts/shading.h"

namespace gfxlab::shading {

namespace {
// Put helper functions here, inside this anonymous namespace, so their names never clash
// with another file's ("duplicate symbol" errors).
}  // namespace

glm::vec3 diffuse(glm::vec3 kd, glm::vec3 n, glm::vec3 l, glm::vec3 radiance) {
  // TODO(05.1): Lambertian diffuse, as contracts/shading.h says for diffuse.
  (void)kd, (void)n, (void)l, (void)radiance;
  return glm::vec3(0.0f);
}

glm::vec3 phong_specular(glm::vec3 ks, float shininess, glm::vec3 n, glm::vec3 l, glm::vec3 v,
                         glm::vec3 radiance) {
  // TODO(05.2): Phong specular, R = L reflected about N, as contracts/shading.h says for phong_specular.
  (void)ks, (void)shininess, (void)n, (void)l, (void)v, (void)radiance;
  return glm::vec3(0.0f);
}

glm::vec3 blinn_phong_specular(glm::vec3 ks, float shininess, glm::vec3 n, glm::vec3 l, glm::vec3 v,
                               glm::vec3 radiance) {
  // TODO(05.3): Blinn-Phong specular with the half vector H, as contracts/shading.h says.
  (void)ks, (void)shininess, (void)n, (void)l, (void)v, (void)radiance;
  return glm::vec3(0.0f);
}

glm::vec3 shade_point(const SurfacePoint& surface, glm::vec3 eye, const std::vector<Light>& lights,
                      SpecularModel model) {
  // TODO(05.3): the sum over the lights, as contracts/shading.h says for shade_point; placeholder: kd.
  (void)eye, (void)lights, (void)model;
  return surface.kd;
}

}  // namespace gfxlab::shading
