// Module 07's references and ray-cast ground truth (see shadow_maps_truth.h).
#include "modules/07_shadow_maps/truth.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include "geometry/ray.h"
#include "modules/05_shading/pipeline.h"
#include "modules/05_shading/truth.h"
#include "modules/07_shadow_maps/bounds.h"
#include "scene/camera.h"
#include "scene/objects.h"

namespace gfxlab::shadow_maps {

namespace {

double spot_half_angle(const Light& light) {
  return glm::radians(std::clamp(static_cast<double>(light.outer_degrees), double{kMinSpotHalfDegrees},
                                 double{kMaxSpotHalfDegrees}));
}

double reference_stored_depth(const ShadowMap& map, long long x, long long y) {
  if (x < 0 || y < 0 || x >= map.size || y >= map.size) return 1.0;
  const std::size_t i = static_cast<std::size_t>(y) * map.size + static_cast<std::size_t>(x);
  return i < map.depth.size() ? map.depth[i] : 1.0;
}

long long reference_texel(double c, int size) {
  const double t = std::floor(c * size);
  if (!(t >= -1.0)) return -1;
  return static_cast<long long>(std::min(t, static_cast<double>(size)));
}

}  // namespace

glm::dmat4 reference_light_view_projection(const Light& light, const ShadowBounds& bounds) {
  const glm::dvec3 up(light_up(light.direction));
  const glm::dvec3 direction(light.direction);
  if (light.type == LightType::Directional) {
    const double r = bounds.radius;
    const glm::dvec3 center(bounds.center);
    return glm::ortho(-r, r, -r, r, r, 3.0 * r) * glm::lookAt(center - 2.0 * r * direction, center, up);
  }
  if (light.type == LightType::Spot) {
    const glm::dvec3 position(light.position);
    return glm::perspective(2.0 * spot_half_angle(light), 1.0, double{light.shadow_near},
                            double{light.shadow_far}) *
           glm::lookAt(position, position + direction, up);
  }
  return glm::dmat4(1.0);
}

glm::dvec4 reference_to_light_space(const glm::dmat4& view_projection, glm::dvec3 p) {
  const glm::dvec4 clip = view_projection * glm::dvec4(p, 1.0);
  const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
  return {ndc.x * 0.5 + 0.5, ndc.y * 0.5 + 0.5, ndc.z * 0.5 + 0.5, clip.w};
}

double reference_shadow_bias(BiasMode mode, double amount, double n_dot_l) {
  if (mode == BiasMode::Constant) return amount;
  if (mode != BiasMode::SlopeScaled) return 0.0;
  if (!(n_dot_l > 0.0)) return amount * kMaxSlopeScale;
  const double c = std::min(n_dot_l, 1.0);
  return amount * std::clamp(std::sqrt(1.0 - c * c) / c, 1.0, double{kMaxSlopeScale});
}

double reference_texel_world_size(const Light& light, const ShadowBounds& bounds, glm::dvec3 p, int size) {
  if (size < 1) return 0.0;
  if (light.type == LightType::Directional) return 2.0 * bounds.radius / size;
  if (light.type != LightType::Spot) return 0.0;
  const double along = std::max(glm::dot(p - glm::dvec3(light.position), glm::dvec3(light.direction)),
                                double{light.shadow_near});
  return 2.0 * along * std::tan(spot_half_angle(light)) / size;
}

double reference_pcf_visibility(const ShadowMap& map, glm::dvec2 uv, double depth, double bias, int radius) {
  const int r = std::clamp(radius, 0, kMaxPcfRadius);
  const long long cx = reference_texel(uv.x, map.size), cy = reference_texel(uv.y, map.size);
  int lit = 0;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx)
      if (depth - bias <= reference_stored_depth(map, cx + dx, cy + dy)) ++lit;
  return static_cast<double>(lit) / ((2.0 * r + 1) * (2.0 * r + 1));
}

bool reference_inside_light_frustum(glm::dvec4 s) {
  for (int k = 0; k < 4; ++k)
    if (!std::isfinite(s[k])) return false;
  return s.w > 0 && s.x >= 0 && s.x <= 1 && s.y >= 0 && s.y <= 1 && s.z >= 0 && s.z <= 1;
}

double reference_shadow_visibility(const ShadowCaster& caster, glm::dvec3 p, glm::dvec3 n,
                                   const ShadowSettings& settings) {
  const Light& light = caster.light;
  const glm::dvec3 normal = shading::reference_normalize(n);
  const glm::dvec3 to_light = light.type == LightType::Spot
                                  ? shading::reference_normalize(glm::dvec3(light.position) - p)
                                  : -glm::dvec3(light.direction);
  const double bias = reference_shadow_bias(settings.bias, settings.bias_amount, glm::dot(normal, to_light));
  if (settings.bias == BiasMode::NormalOffset)
    p += normal * (double{settings.normal_offset_texels} *
                   reference_texel_world_size(light, caster.bounds, p, caster.map.size));
  const glm::dvec4 s = reference_to_light_space(glm::dmat4(caster.view_projection), p);
  if (!reference_inside_light_frustum(s)) return 1.0;
  return reference_pcf_visibility(caster.map, glm::dvec2(s), s.z, bias, settings.pcf_radius);
}

Color truth_color(TruthClass c) {
  switch (c) {
    case TruthClass::Lit:
      return {1, 1, 1, 1};
    case TruthClass::Shadowed:
      return {0, 0, 0, 1};
    case TruthClass::Unlit:
      return {0.2f, 0.2f, 0.6f, 1};
    case TruthClass::Background:
      break;
  }
  return {0.6f, 0, 0.6f, 1};
}

TruthClass truth_class(const Color& c) {
  TruthClass best = TruthClass::Background;
  float best_d = std::numeric_limits<float>::max();
  for (TruthClass t : {TruthClass::Background, TruthClass::Unlit, TruthClass::Lit, TruthClass::Shadowed}) {
    const Color e = truth_color(t);
    const float d = std::abs(c.r - e.r) + std::abs(c.g - e.g) + std::abs(c.b - e.b);
    if (d < best_d) best_d = d, best = t;
  }
  return best;
}

namespace {

struct WorldTriangle {
  glm::dvec3 a, b, c;
  glm::dvec3 normal;  ///< unit, CCW front
};

/// The ray parameter of the hit on `t` (geometry/ray.h), or -1 for a miss.
double intersect(const WorldTriangle& t, glm::dvec3 origin, glm::dvec3 direction) {
  const std::optional<RayHit> hit = intersect_triangle(origin, direction, t.a, t.b, t.c);
  return hit ? hit->t : -1.0;
}

std::vector<WorldTriangle> world_triangles(const Scene& scene) {
  std::vector<WorldTriangle> out;
  for (const SceneObject& object : *cached_scene_objects(scene)) {
    const glm::dmat4 model(object.model);
    std::vector<glm::dvec3> world;
    for (const glm::vec3& p : object.mesh.positions) world.push_back(glm::dvec3(model * glm::dvec4(p, 1.0)));
    for (std::size_t i = 0; i + 2 < object.mesh.indices.size(); i += 3) {
      WorldTriangle t{world[object.mesh.indices[i]], world[object.mesh.indices[i + 1]],
                      world[object.mesh.indices[i + 2]], glm::dvec3(0)};
      t.normal = shading::reference_normalize(glm::cross(t.b - t.a, t.c - t.a));
      if (t.normal != glm::dvec3(0)) out.push_back(t);
    }
  }
  return out;
}

bool occluded(const std::vector<WorldTriangle>& triangles, glm::dvec3 origin, glm::dvec3 direction,
              double max_t) {
  for (const WorldTriangle& t : triangles) {
    const double h = intersect(t, origin, direction);
    if (h > 0 && h < max_t) return true;
  }
  return false;
}

TruthClass classify(const std::vector<WorldTriangle>& triangles, const Light& light, glm::dvec3 origin,
                    glm::dvec3 direction, double offset) {
  double nearest = std::numeric_limits<double>::infinity();
  const WorldTriangle* hit = nullptr;
  for (const WorldTriangle& t : triangles) {
    if (glm::dot(t.normal, direction) >= 0) continue;  // back faces are culled
    const double h = intersect(t, origin, direction);
    if (h > 0 && h < nearest) nearest = h, hit = &t;
  }
  if (!hit) return TruthClass::Background;
  const glm::dvec3 p = origin + nearest * direction;
  glm::dvec3 to_light = -glm::dvec3(light.direction);
  double max_t = std::numeric_limits<double>::infinity();
  if (light.type == LightType::Spot) {
    const glm::dvec3 d = glm::dvec3(light.position) - p;
    max_t = glm::length(d);
    to_light = d / max_t;
    const double c = glm::dot(-to_light, glm::dvec3(light.direction));
    if (!(c > std::cos(glm::radians(double{light.outer_degrees})))) return TruthClass::Unlit;
  }
  if (!(glm::dot(hit->normal, to_light) > 1e-9)) return TruthClass::Unlit;
  const glm::dvec3 start = p + hit->normal * offset;
  return occluded(triangles, start, to_light, max_t) ? TruthClass::Shadowed : TruthClass::Lit;
}

}  // namespace

ReferenceDepthMap reference_depth_map(const std::vector<glm::vec3>& world_positions,
                                      const std::vector<std::uint32_t>& indices,
                                      const glm::dmat4& view_projection, int size) {
  std::vector<WorldTriangle> triangles;
  for (std::size_t i = 0; i + 2 < indices.size(); i += 3)
    triangles.push_back({glm::dvec3(world_positions[indices[i]]), glm::dvec3(world_positions[indices[i + 1]]),
                         glm::dvec3(world_positions[indices[i + 2]]), glm::dvec3(0)});
  const glm::dmat4 inverse = glm::inverse(view_projection);
  ReferenceDepthMap map;
  map.size = size;
  map.depth.assign(static_cast<std::size_t>(size) * size, 1.0);
  map.triangle.assign(map.depth.size(), -1);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const double nx = (x + 0.5) / size * 2.0 - 1.0, ny = (y + 0.5) / size * 2.0 - 1.0;
      const glm::dvec4 near = inverse * glm::dvec4(nx, ny, -1.0, 1.0);
      const glm::dvec4 far = inverse * glm::dvec4(nx, ny, 1.0, 1.0);
      const glm::dvec3 origin = glm::dvec3(near) / near.w;
      const glm::dvec3 direction = glm::dvec3(far) / far.w - origin;
      double nearest = 1.0;  // the far plane
      for (std::size_t t = 0; t < triangles.size(); ++t) {
        const double h = intersect(triangles[t], origin, direction);
        if (h >= 0 && h < nearest) {
          nearest = h;
          map.triangle[static_cast<std::size_t>(y) * size + x] = static_cast<int>(t);
        }
      }
      if (map.triangle[static_cast<std::size_t>(y) * size + x] >= 0)
        map.depth[static_cast<std::size_t>(y) * size + x] =
            reference_to_light_space(view_projection, origin + nearest * direction).z;
    }
  return map;
}

std::optional<Image> shadow_truth_image(const Scene& scene, int width, int height) {
  const std::vector<Light> lights = scene_lights(scene);
  const Light* light = nullptr;
  for (const Light& l : lights)
    if (l.casts_shadows) {
      light = &l;
      break;
    }
  if (!light || width < 1 || height < 1) return std::nullopt;
  const std::vector<WorldTriangle> triangles = world_triangles(scene);
  std::vector<glm::vec3> corners;
  for (const WorldTriangle& t : triangles)
    for (const glm::dvec3& p : {t.a, t.b, t.c}) corners.push_back(glm::vec3(p));
  const double offset = 1e-6 * shadow_bounds(corners).radius;
  const Camera camera = scene_camera(scene);
  const glm::dmat4 inverse =
      glm::inverse(camera.exact_view_projection(static_cast<double>(width) / static_cast<double>(height)));
  Image image(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const double nx = (x + 0.5) / width * 2.0 - 1.0, ny = (y + 0.5) / height * 2.0 - 1.0;
      const glm::dvec4 near = inverse * glm::dvec4(nx, ny, -1.0, 1.0);
      const glm::dvec4 far = inverse * glm::dvec4(nx, ny, 1.0, 1.0);
      const glm::dvec3 origin = glm::dvec3(near) / near.w;
      const glm::dvec3 direction = glm::dvec3(far) / far.w - origin;
      image.at(x, y) = truth_color(classify(triangles, *light, origin, direction, offset));
    }
  return image;
}

ShadowErrors shadow_errors(const Image& image, const Image& truth, const Color& background) {
  ShadowErrors e;
  const auto is_background = [&background](const Color& c) {
    for (int k = 0; k < 3; ++k)
      if (quantize_channel(c[k]) != quantize_channel(background[k])) return false;
    return true;
  };
  const int w = std::min(image.width(), truth.width()), h = std::min(image.height(), truth.height());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const TruthClass t = truth_class(truth.at(x, y));
      if (t != TruthClass::Lit && t != TruthClass::Shadowed) continue;
      if (is_background(image.at(x, y))) continue;
      ++e.counted;
      const bool lit = image.at(x, y).r >= 0.5f;
      if (t == TruthClass::Shadowed && lit) ++e.wrongly_lit;
      if (t == TruthClass::Lit && !lit) ++e.wrongly_shadowed;
    }
  return e;
}

}  // namespace gfxlab::shadow_maps
