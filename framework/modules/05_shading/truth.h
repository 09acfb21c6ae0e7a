#pragma once
// Module 05's references, in double precision and independent of the student's code: the lighting
// model of shading.h (for the value checks and tests) and the ground truth of the sweep, per-pixel
// shading of the EXACT sphere (ray-sphere intersection at each pixel centre, the exact normal).

#include <optional>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "contracts/shading.h"
#include "image/image.h"
#include "scene/scene.h"

namespace gfxlab::shading {

/// safe_normalize in double (the same threshold on the squared length, 1e-30).
glm::dvec3 reference_normalize(glm::dvec3 v);
/// 05.1 in double.
glm::dvec3 reference_diffuse(glm::dvec3 kd, glm::dvec3 n, glm::dvec3 l, glm::dvec3 radiance);
/// 05.2 in double.
glm::dvec3 reference_phong_specular(glm::dvec3 ks, double shininess, glm::dvec3 n, glm::dvec3 l, glm::dvec3 v,
                                    glm::dvec3 radiance);
/// 05.3 in double.
glm::dvec3 reference_blinn_phong_specular(glm::dvec3 ks, double shininess, glm::dvec3 n, glm::dvec3 l,
                                          glm::dvec3 v, glm::dvec3 radiance);

/// 05.4 in double.
struct ReferenceArrival {
  glm::dvec3 to_light{0};
  glm::dvec3 radiance{0};
};
ReferenceArrival reference_light_arriving(const Light& light, glm::dvec3 point);

/// 05.3's shade_point in double (the output rule included).
glm::dvec3 reference_shade_point(const SurfacePoint& surface, glm::dvec3 eye,
                                 const std::vector<Light>& lights, SpecularModel model);

/// 05.5's normal_matrix in double (zero for a singular upper 3x3).
glm::dmat3 reference_normal_matrix(const glm::dmat4& model);

/// The scene's one object when it is a single uv_sphere with a uniform scale and one colour: its
/// world centre and radius; nothing otherwise (then the module has no ground truth).
struct ExactSphere {
  glm::dvec3 center{0};
  double radius = 1;
  glm::dvec3 kd{1}, ka{1}, ks{0};
  double shininess = 32;
};
std::optional<ExactSphere> exact_sphere(const Scene& scene);

/// The exact sphere shaded per pixel: at each pixel centre the nearest ray-sphere hit, with the exact
/// normal and reference_shade_point; the background where the ray misses. `covered` (when given)
/// gets one flag a pixel (row-major, bottom row first): the ray hits the sphere.
std::optional<Image> exact_sphere_image(const Scene& scene, int width, int height, SpecularModel model,
                                        std::vector<bool>* covered = nullptr);

}  // namespace gfxlab::shading
