// Module 09's ground truth (see truth.h).
#include "modules/09_ray_tracing/truth.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

#include <glm/geometric.hpp>

#include "contracts/ray_tracing.h"
#include "geometry/ray.h"

namespace gfxlab::ray_tracing {

double reference_sphere_t(const RtSphere& s, const glm::dvec3& o, const glm::dvec3& d, double t_min,
                          double t_max) {
  const glm::dvec3 oc = o - glm::dvec3(s.center);
  const double a = glm::dot(d, d), b = glm::dot(d, oc), r = s.radius;
  const double c = glm::dot(oc, oc) - r * r;
  const glm::dvec3 l = oc - (b / a) * d;
  const double discriminant = a * (r * r - glm::dot(l, l));
  if (!(discriminant >= 0) || !(a > 0)) return -1;
  const double q = -(b + std::copysign(std::sqrt(discriminant), b));
  double t0 = q / a, t1 = q != 0 ? c / q : t0;
  if (t0 > t1) std::swap(t0, t1);
  if (t0 > t_min && t0 < t_max) return t0;
  return t1 > t_min && t1 < t_max ? t1 : -1;
}

double reference_plane_t(const RtPlane& p, const glm::dvec3& o, const glm::dvec3& d, double t_min,
                         double t_max) {
  const glm::dvec3 n(p.normal);
  const double d_dot_n = glm::dot(d, n);
  if (!(std::abs(d_dot_n) > 1e-12 * glm::length(d))) return -1;
  const double t = glm::dot(glm::dvec3(p.point) - o, n) / d_dot_n;
  return t > t_min && t < t_max ? t : -1;
}

namespace {

/// The surface at a reference hit, for light_sample (given) and the mirror direction.
SurfaceHit reference_surface(const TracedScene& scene, const ReferenceHit& hit, const glm::dvec3& o,
                             const glm::dvec3& d) {
  SurfaceHit s;
  s.found = true;
  const glm::dvec3 point = o + hit.t * d;
  const std::size_t i = static_cast<std::size_t>(hit.primitive);
  const std::size_t triangles = scene.triangles.size(), spheres = scene.spheres.size();
  int material = 0;
  glm::dvec3 normal;
  if (i < triangles) {
    const Triangle& t = scene.triangles[i];
    const std::optional<RayHit> h = gfxlab::intersect_triangle(o, d, t.a, t.b, t.c);
    const double b1 = h ? h->b1 : 0, b2 = h ? h->b2 : 0;
    const auto& n = scene.normals[i];
    normal = (1 - b1 - b2) * glm::dvec3(n[0]) + b1 * glm::dvec3(n[1]) + b2 * glm::dvec3(n[2]);
    material = scene.triangle_material[i];
  } else if (i < triangles + spheres) {
    normal = point - glm::dvec3(scene.spheres[i - triangles].center);
    material = scene.spheres[i - triangles].material;
  } else {
    normal = glm::dvec3(scene.planes[i - triangles - spheres].normal);
    material = scene.planes[i - triangles - spheres].material;
  }
  s.point = glm::vec3(point);
  s.normal = glm::vec3(glm::length(normal) > 0 ? glm::normalize(normal) : glm::dvec3(0, 0, 1));
  const RtMaterial& m = scene.materials[static_cast<std::size_t>(material)];
  s.kd = m.kd;
  s.ks = m.ks;
  s.shininess = m.shininess;
  s.reflectivity = m.reflectivity;
  return s;
}

glm::dvec3 reference_trace(const TracedScene& scene, const glm::dvec3& o, const glm::dvec3& d, double t_min,
                           int depth, int max_depth) {
  const ReferenceHit hit = reference_nearest(scene, o, d, t_min, 1e300);
  if (hit.primitive < 0) return glm::clamp(glm::dvec3(scene.background), 0.0, 1.0);
  const SurfaceHit s = reference_surface(scene, hit, o, d);
  const glm::dvec3 to_eye = -glm::normalize(d);
  const double eps = scene.epsilon;
  glm::dvec3 local(0.0);
  for (const Light& light : scene.lights) {
    const LightSample sample = light_sample(light, s, glm::vec3(to_eye));
    const glm::dvec3 l(sample.to_light);
    if (l == glm::dvec3(0.0)) {
      local += glm::dvec3(sample.color);
      continue;
    }
    const glm::dvec3 n(glm::dot(glm::dvec3(s.normal), l) >= 0 ? s.normal : -s.normal);
    const double reach = std::isinf(sample.distance) ? 1e300 : double{sample.distance} - eps;
    if (reference_nearest(scene, glm::dvec3(s.point) + eps * n, l, 0, reach).primitive < 0)
      local += glm::dvec3(sample.color);
  }
  const double k = std::min(double{s.reflectivity}, 1.0);
  if (!(k > 0) || depth >= max_depth) return glm::clamp(local, 0.0, 1.0);
  const glm::dvec3 u = glm::normalize(d), n(s.normal);
  const glm::dvec3 r = u - 2 * glm::dot(u, n) * n;
  const glm::dvec3 nf = glm::dot(n, r) >= 0 ? n : -n;
  const glm::dvec3 mirrored =
      reference_trace(scene, glm::dvec3(s.point) + eps * nf, r, 0, depth + 1, max_depth);
  return glm::clamp((1 - k) * local + k * mirrored, 0.0, 1.0);
}

}  // namespace

void reference_camera_ray(const RayCamera& c, int x, int y, int width, int height, glm::dvec3& o,
                          glm::dvec3& d, double& t_min) {
  const double s = 2.0 * (x + 0.5) / width - 1, r = 2.0 * (y + 0.5) / height - 1;
  const double aspect = static_cast<double>(width) / height;
  if (c.orthographic) {
    o = glm::dvec3(c.eye) + s * aspect * c.half_height * glm::dvec3(c.right) +
        r * c.half_height * glm::dvec3(c.up);
    d = glm::dvec3(c.forward);
    t_min = c.near_plane;
    return;
  }
  const double h = c.tan_half_fov_y;
  o = glm::dvec3(c.eye);
  d = glm::normalize(glm::dvec3(c.forward) + s * aspect * h * glm::dvec3(c.right) + r * h * glm::dvec3(c.up));
  t_min = c.near_plane / glm::dot(d, glm::dvec3(c.forward));
}

ReferenceHit reference_nearest_triangle(const std::vector<Triangle>& triangles, const glm::dvec3& origin,
                                        const glm::dvec3& direction, double t_min, double t_max) {
  ReferenceHit best{-1, t_max};
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    const Triangle& t = triangles[i];
    const std::optional<RayHit> h = gfxlab::intersect_triangle(origin, direction, t.a, t.b, t.c);
    if (h && h->t > t_min && h->t < best.t) best = {static_cast<int>(i), h->t};
  }
  return best;
}

ReferenceHit reference_nearest(const TracedScene& scene, const glm::dvec3& origin,
                               const glm::dvec3& direction, double t_min, double t_max) {
  ReferenceHit best = reference_nearest_triangle(scene.triangles, origin, direction, t_min, t_max);
  const int first_sphere = static_cast<int>(scene.triangles.size());
  for (std::size_t i = 0; i < scene.spheres.size(); ++i) {
    const double t = reference_sphere_t(scene.spheres[i], origin, direction, t_min, best.t);
    if (t > t_min) best = {first_sphere + static_cast<int>(i), t};
  }
  const int first_plane = first_sphere + static_cast<int>(scene.spheres.size());
  for (std::size_t i = 0; i < scene.planes.size(); ++i) {
    const double t = reference_plane_t(scene.planes[i], origin, direction, t_min, best.t);
    if (t > t_min) best = {first_plane + static_cast<int>(i), t};
  }
  return best;
}

std::vector<ReferenceHit> reference_primary_hits(const TracedScene& scene, int width, int height) {
  const RayCamera camera = ray_camera(scene.camera);
  std::vector<ReferenceHit> hits;
  hits.reserve(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      glm::dvec3 o, d;
      double t_min = 0;
      reference_camera_ray(camera, x, y, width, height, o, d, t_min);
      hits.push_back(reference_nearest(scene, o, d, t_min, 1e300));
    }
  return hits;
}

Image reference_image(const TracedScene& scene, int width, int height, int max_depth) {
  const RayCamera camera = ray_camera(scene.camera);
  Image image(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      glm::dvec3 o, d;
      double t_min = 0;
      reference_camera_ray(camera, x, y, width, height, o, d, t_min);
      image.at(x, y) = Color(glm::vec3(reference_trace(scene, o, d, t_min, 0, max_depth)), 1.0f);
    }
  return image;
}

// ---- The contract's BVH, for 09.3's cost

namespace {

struct BuildItem {
  int primitive;
  Aabb box;
  glm::vec3 center;
};

int widest_axis(glm::vec3 extent) {
  if (extent.x >= extent.y && extent.x >= extent.z) return 0;
  return extent.y >= extent.z ? 1 : 2;
}

int bin_index(float center, float lo, float extent, int bins) {
  return std::clamp(static_cast<int>(static_cast<float>(bins) * (center - lo) / extent), 0, bins - 1);
}

/// The contract's split of `items`: reorders them so that the first child's come first and returns
/// how many they are (0: a leaf).
std::size_t split_items(std::vector<BuildItem>& items, const Aabb& bounds, const Aabb& centers,
                        const BvhSettings& settings) {
  const auto median = [&] {
    const int axis = widest_axis(centers.hi - centers.lo);
    std::sort(items.begin(), items.end(), [axis](const BuildItem& a, const BuildItem& b) {
      return a.center[axis] < b.center[axis] ||
             (a.center[axis] == b.center[axis] && a.primitive < b.primitive);
    });
    return items.size() / 2;
  };
  if (settings.split == BvhSplit::Median) return median();
  const int bins = std::clamp(settings.bins, 2, 64);
  float best_cost = std::numeric_limits<float>::infinity();
  int best_axis = -1, best_plane = 0;
  for (int axis = 0; axis < 3; ++axis) {
    const float lo = centers.lo[axis], extent = centers.hi[axis] - lo;
    if (!(extent > 0.0f)) continue;
    for (int plane = 1; plane < bins; ++plane) {
      Aabb left, right;
      int m = 0, k = 0;
      for (const BuildItem& item : items) {
        const bool first = bin_index(item.center[axis], lo, extent, bins) < plane;
        (first ? left : right) = enclose(first ? left : right, item.box);
        ++(first ? m : k);
      }
      if (m == 0 || k == 0) continue;
      const float cost = settings.traversal_cost + (surface_area(left) * static_cast<float>(m) +
                                                    surface_area(right) * static_cast<float>(k)) /
                                                       surface_area(bounds);
      if (cost < best_cost) {
        best_cost = cost;
        best_axis = axis;
        best_plane = plane;
      }
    }
  }
  if (best_axis < 0) return median();
  const std::size_t n = items.size();
  if (best_cost >= static_cast<float>(n) && n <= 4 * static_cast<std::size_t>(std::max(settings.max_leaf, 1)))
    return 0;
  const float lo = centers.lo[best_axis], extent = centers.hi[best_axis] - lo;
  const auto second = std::partition(items.begin(), items.end(), [&](const BuildItem& item) {
    return bin_index(item.center[best_axis], lo, extent, bins) < best_plane;
  });
  return static_cast<std::size_t>(second - items.begin());
}

/// The contract's subtree over `items` at `depth`: its cost, in units of the root's area.
double subtree_cost(std::vector<BuildItem> items, int depth, double root_area, const BvhSettings& settings) {
  Aabb bounds, centers;
  for (const BuildItem& item : items) {
    bounds = enclose(bounds, item.box);
    centers = enclose(centers, item.center);
  }
  const double share = surface_area(bounds) / root_area;
  const auto leaf_cost = share * static_cast<double>(items.size());
  if (items.size() <= static_cast<std::size_t>(std::max(settings.max_leaf, 1)) || centers.lo == centers.hi ||
      depth >= kMaxBvhDepth)
    return leaf_cost;
  const std::size_t split = split_items(items, bounds, centers, settings);
  if (split == 0 || split == items.size()) return leaf_cost;
  const auto middle = items.begin() + static_cast<std::ptrdiff_t>(split);
  std::vector<BuildItem> first(items.begin(), middle), second(middle, items.end());
  return share * settings.traversal_cost + subtree_cost(std::move(first), depth + 1, root_area, settings) +
         subtree_cost(std::move(second), depth + 1, root_area, settings);
}

}  // namespace

double reference_bvh_cost(const std::vector<Aabb>& boxes, const BvhSettings& settings) {
  if (boxes.empty()) return 0;
  std::vector<BuildItem> items;
  Aabb root;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    items.push_back({static_cast<int>(i), boxes[i], centroid(boxes[i])});
    root = enclose(root, boxes[i]);
  }
  const double root_area = std::max(1e-30, static_cast<double>(surface_area(root)));
  return subtree_cost(std::move(items), 0, root_area, settings);
}

}  // namespace gfxlab::ray_tracing
