// Module 05's double-precision references and the exact sphere (see shading_truth.h).
#include "modules/05_shading/truth.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>
#include <nlohmann/json.hpp>

#include "scene/camera.h"
#include "scene/lights.h"
#include "scene/objects.h"

namespace gfxlab::shading {

namespace {

double power(double x, double s) {
  return s == 0.0 ? 1.0 : std::pow(x, s);
}

double output_channel(double c) {
  return c > 0.0 ? std::min(c, 1.0) : 0.0;
}

glm::dvec3 clamp_radiance(glm::dvec3 r) {
  for (int k = 0; k < 3; ++k) r[k] = r[k] > 0.0 ? std::min(r[k], static_cast<double>(kMaxRadiance)) : 0.0;
  return r;
}

}  // namespace

glm::dvec3 reference_normalize(glm::dvec3 v) {
  const double len2 = glm::dot(v, v);
  if (!(len2 > 1e-30) || !std::isfinite(len2)) return glm::dvec3(0.0);
  return v / std::sqrt(len2);
}

glm::dvec3 reference_diffuse(glm::dvec3 kd, glm::dvec3 n, glm::dvec3 l, glm::dvec3 radiance) {
  const double n_dot_l = glm::dot(n, l);
  return n_dot_l > 0.0 ? kd * n_dot_l * radiance : glm::dvec3(0.0);
}

glm::dvec3 reference_phong_specular(glm::dvec3 ks, double shininess, glm::dvec3 n, glm::dvec3 l, glm::dvec3 v,
                                    glm::dvec3 radiance) {
  const double n_dot_l = glm::dot(n, l);
  if (!(n_dot_l > 0.0)) return glm::dvec3(0.0);
  const glm::dvec3 r = 2.0 * n_dot_l * n - l;
  return ks * power(std::max(0.0, glm::dot(r, v)), shininess) * radiance;
}

glm::dvec3 reference_blinn_phong_specular(glm::dvec3 ks, double shininess, glm::dvec3 n, glm::dvec3 l,
                                          glm::dvec3 v, glm::dvec3 radiance) {
  if (!(glm::dot(n, l) > 0.0)) return glm::dvec3(0.0);
  const glm::dvec3 h = reference_normalize(l + v);
  return ks * power(std::max(0.0, glm::dot(n, h)), shininess) * radiance;
}

ReferenceArrival reference_light_arriving(const Light& light, glm::dvec3 point) {
  ReferenceArrival a;
  const glm::dvec3 emitted = glm::dvec3(light.color) * static_cast<double>(light.intensity);
  a.radiance = emitted;
  if (light.type == LightType::Directional) a.to_light = -glm::dvec3(light.direction);
  if (light.type == LightType::Point || light.type == LightType::Spot) {
    const glm::dvec3 d = glm::dvec3(light.position) - point;
    a.to_light = reference_normalize(d);
    a.radiance = emitted / std::max(glm::dot(d, d), static_cast<double>(kMinDistanceSquared));
    if (light.type == LightType::Spot) {
      const double c = glm::dot(-a.to_light, glm::dvec3(light.direction));
      const double c_in = std::cos(glm::radians(static_cast<double>(light.inner_degrees)));
      const double c_out = std::cos(glm::radians(static_cast<double>(light.outer_degrees)));
      double factor = 0;
      if (c_in <= c_out) {
        factor = c >= c_out ? 1.0 : 0.0;
      } else {
        const double t = std::clamp((c - c_out) / (c_in - c_out), 0.0, 1.0);
        factor = t * t * (3.0 - 2.0 * t);
      }
      if (a.to_light == glm::dvec3(0.0)) factor = 0;
      a.radiance *= factor;
    }
  }
  a.radiance = clamp_radiance(a.radiance);
  return a;
}

glm::dvec3 reference_shade_point(const SurfacePoint& surface, glm::dvec3 eye,
                                 const std::vector<Light>& lights, SpecularModel model) {
  const glm::dvec3 p(surface.position);
  const glm::dvec3 n = reference_normalize(glm::dvec3(surface.normal));
  const glm::dvec3 v = reference_normalize(eye - p);
  const glm::dvec3 kd(surface.kd), ka(surface.ka), ks(surface.ks);
  const double s = surface.shininess;
  glm::dvec3 color(0.0);
  for (const Light& light : lights) {
    const ReferenceArrival a = reference_light_arriving(light, p);
    if (light.type == LightType::Ambient) {
      color += ka * a.radiance;
      continue;
    }
    color += reference_diffuse(kd, n, a.to_light, a.radiance);
    color += model == SpecularModel::Phong
                 ? reference_phong_specular(ks, s, n, a.to_light, v, a.radiance)
                 : reference_blinn_phong_specular(ks, s, n, a.to_light, v, a.radiance);
  }
  return {output_channel(color.r), output_channel(color.g), output_channel(color.b)};
}

glm::dmat3 reference_normal_matrix(const glm::dmat4& model) {
  const glm::dmat3 upper(model);
  const double det = glm::determinant(upper);
  if (det == 0.0 || !std::isfinite(det)) return glm::dmat3(0.0);
  return glm::transpose(glm::inverse(upper));
}

std::optional<ExactSphere> exact_sphere(const Scene& scene) {
  if (scene.objects->size() != 1) return std::nullopt;
  const auto& node = (*scene.objects)[0];
  if (!node.is_object() || node.value("shape", std::string()) != "uv_sphere") return std::nullopt;
  const std::vector<SceneObject> objects = scene_objects(scene);
  const SceneObject& object = objects.at(0);
  const glm::dmat4 model(object.model);
  const double sx = glm::length(glm::dvec3(model[0])), sy = glm::length(glm::dvec3(model[1])),
               sz = glm::length(glm::dvec3(model[2]));
  if (std::abs(sx - sy) > 1e-6 * sx || std::abs(sx - sz) > 1e-6 * sx) return std::nullopt;
  for (const Color& c : object.colors)
    if (c != object.colors.front()) return std::nullopt;
  ExactSphere sphere;
  sphere.center = glm::dvec3(model[3]);
  sphere.radius = node.value("radius", 1.0) * sx;
  const Color kd = object.colors.empty() ? Color(1, 1, 1, 1) : object.colors.front();
  sphere.kd = {kd.r, kd.g, kd.b};
  sphere.ka = object.material.has_ambient ? glm::dvec3(object.material.ambient) : sphere.kd;
  sphere.ks = glm::dvec3(object.material.specular);
  sphere.shininess = object.material.shininess;
  return sphere;
}

std::optional<Image> exact_sphere_image(const Scene& scene, int width, int height, SpecularModel model,
                                        std::vector<bool>* covered) {
  const std::optional<ExactSphere> sphere = exact_sphere(scene);
  if (!sphere) return std::nullopt;
  const Camera camera = scene_camera(scene);
  const std::vector<Light> lights = scene_lights(scene);
  const double aspect = static_cast<double>(width) / height;
  const glm::dmat4 inverse = glm::inverse(camera.exact_view_projection(aspect));
  Image image(width, height, scene.background);
  if (covered) covered->assign(static_cast<std::size_t>(width) * height, false);
  SurfacePoint surface;  // the material; position and normal per pixel
  surface.kd = glm::vec3(sphere->kd);
  surface.ka = glm::vec3(sphere->ka);
  surface.ks = glm::vec3(sphere->ks);
  surface.shininess = static_cast<float>(sphere->shininess);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const double nx = 2.0 * (x + 0.5) / width - 1.0, ny = 2.0 * (y + 0.5) / height - 1.0;
      const glm::dvec4 a = inverse * glm::dvec4(nx, ny, -1.0, 1.0),
                       b = inverse * glm::dvec4(nx, ny, 1.0, 1.0);
      const glm::dvec3 origin = glm::dvec3(a) / a.w, dir = glm::normalize(glm::dvec3(b) / b.w - origin);
      const glm::dvec3 oc = origin - sphere->center;
      const double half_b = glm::dot(oc, dir), c = glm::dot(oc, oc) - sphere->radius * sphere->radius;
      const double disc = half_b * half_b - c;
      if (disc < 0) continue;
      const double t = -half_b - std::sqrt(disc);
      if (t < 0) continue;  // the near plane starts the ray; a sphere around the eye is not drawn
      const glm::dvec3 hit = origin + t * dir;
      // The hit point and normal in double; the reference shades in double from these.
      surface.position = glm::vec3(hit);
      surface.normal = glm::vec3(glm::normalize(hit - sphere->center));
      const glm::dvec3 color = reference_shade_point(surface, glm::dvec3(camera.eye), lights, model);
      image.at(x, y) =
          Color(static_cast<float>(color.r), static_cast<float>(color.g), static_cast<float>(color.b), 1);
      if (covered) (*covered)[static_cast<std::size_t>(y) * width + x] = true;
    }
  return image;
}

}  // namespace gfxlab::shading
