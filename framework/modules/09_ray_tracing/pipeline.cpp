// Module 09's CPU side (see pipeline.h).
#include "modules/09_ray_tracing/pipeline.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "core/recent_cache.h"
#include "core/timing.h"
#include "module_api/buffers.h"

namespace gfxlab::ray_tracing {

namespace {

std::vector<Aabb> triangle_boxes(const std::vector<Triangle>& triangles) {
  std::vector<Aabb> boxes(triangles.size());
  for (std::size_t i = 0; i < triangles.size(); ++i)
    boxes[i] = enclose(enclose(enclose(Aabb{}, triangles[i].a), triangles[i].b), triangles[i].c);
  return boxes;
}

TriangleHit triangle_test(const Triangle& t, const Ray& ray, bool watertight) {
  return watertight ? intersect_triangle_watertight(ray, t.a, t.b, t.c)
                    : intersect_triangle(ray, t.a, t.b, t.c);
}

}  // namespace

Accelerator build_accelerator(const TracedScene& scene, const RayTracingSetup& setup) {
  Accelerator out;
  const std::size_t n = scene.triangles.size();
  if (setup.accel == Accel::None || n <= kBruteForceLimit) {
    out.describe =
        n == 0 ? "no acceleration structure (no triangles)"
        : setup.accel == Accel::None
            ? "no acceleration structure (accel=none): brute force over " + std::to_string(n) + " triangles"
            : "no acceleration structure: " + std::to_string(n) + " triangles (at most " +
                  std::to_string(kBruteForceLimit) + " are traced brute force)";
    return out;
  }
  const std::vector<Aabb> boxes = triangle_boxes(scene.triangles);
  Stopwatch watch;
  out.kind = setup.accel;
  std::size_t nodes = 0;
  if (setup.accel == Accel::KdTreeSah) {
    out.kd = build_kdtree(boxes, setup.kd);  // 09.5
    nodes = out.kd.nodes.size();
  } else {
    out.bvh = build_bvh(boxes, setup.bvh);  // 09.3
    nodes = out.bvh.nodes.size();
  }
  out.build_ms = watch.elapsed_ms();
  char ms[32];
  std::snprintf(ms, sizeof ms, "%.3g", out.build_ms);
  out.describe = std::string(accel_name(setup.accel)) + " over " + std::to_string(n) +
                 " triangles: " + std::to_string(nodes) + " nodes, built in " + ms + " ms";
  return out;
}

std::shared_ptr<const Accelerator> cached_accelerator(const std::shared_ptr<const TracedScene>& scene,
                                                      const RayTracingSetup& setup) {
  static RecentCache<Accelerator> cache(6);
  const std::string key = scene->key + "\n" + accel_name(setup.accel) + "/" + std::to_string(setup.bvh.bins) +
                          "/" + std::to_string(setup.bvh.max_leaf);
  return cache.get(key, [&] { return build_accelerator(*scene, setup); });
}

Bvh single_leaf(std::size_t triangles, const Aabb& bounds) {
  Bvh bvh;
  if (triangles == 0) return bvh;
  bvh.nodes.push_back({bounds, 0, static_cast<int>(triangles), 0});
  for (std::size_t i = 0; i < triangles; ++i) bvh.order.push_back(static_cast<int>(i));
  return bvh;
}

Hit nearest_triangle(const TracedScene& scene, const Accelerator& accel, const Ray& ray, bool watertight,
                     TraversalStats* stats) {
  switch (accel.kind) {
    case Accel::BvhMedian:
    case Accel::BvhSah:
      return bvh_closest_hit(accel.bvh, scene.triangles, ray, watertight, stats);  // 09.4
    case Accel::KdTreeSah:
      return kdtree_closest_hit(accel.kd, scene.triangles, ray, watertight, stats);  // 09.5
    case Accel::None:
      break;
  }
  Hit best;
  for (std::size_t i = 0; i < scene.triangles.size(); ++i) {
    const TriangleHit h = triangle_test(scene.triangles[i], ray, watertight);  // 09.2
    if (h.hit && h.t < best.t) best = {h.t, h.b1, h.b2, static_cast<int>(i)};
  }
  if (stats) stats->primitives += scene.triangles.size();
  return best;
}

TracedRayScene::TracedRayScene(const TracedScene& scene, const Accelerator& accel, bool watertight)
    : scene_(scene), accel_(accel), watertight_(watertight) {}

Hit TracedRayScene::nearest(const Ray& ray, TraversalStats* stats) const {
  Hit best = nearest_triangle(scene_, accel_, ray, watertight_, stats);
  const int spheres = static_cast<int>(scene_.triangles.size());
  const int planes = spheres + static_cast<int>(scene_.spheres.size());
  for (std::size_t i = 0; i < scene_.spheres.size(); ++i) {
    const float t = intersect_sphere(ray, scene_.spheres[i].center, scene_.spheres[i].radius);  // 09.2
    if (t < best.t) best = {t, 0, 0, spheres + static_cast<int>(i)};
  }
  for (std::size_t i = 0; i < scene_.planes.size(); ++i) {
    const float t = intersect_plane(ray, scene_.planes[i].point, scene_.planes[i].normal);  // 09.2
    if (t < best.t) best = {t, 0, 0, planes + static_cast<int>(i)};
  }
  return best;
}

SurfaceHit TracedRayScene::surface(const Hit& hit, const Ray& ray) const {
  SurfaceHit s;
  if (!hit.found()) return s;
  s.found = true;
  s.t = hit.t;
  const auto triangles = scene_.triangles.size(), spheres = scene_.spheres.size();
  const auto index = static_cast<std::size_t>(hit.primitive);
  int material = 0;
  if (index < triangles) {
    const Triangle& t = scene_.triangles[index];
    const float b0 = 1.0f - hit.b1 - hit.b2;
    s.point = b0 * t.a + hit.b1 * t.b + hit.b2 * t.c;  // on the triangle, not origin + t d
    const auto& n = scene_.normals[index];
    const glm::vec3 normal = b0 * n[0] + hit.b1 * n[1] + hit.b2 * n[2];
    s.normal = glm::length(normal) > 0.0f ? glm::normalize(normal) : n[0];
    material = scene_.triangle_material[index];
  } else if (index < triangles + spheres) {
    const RtSphere& sphere = scene_.spheres[index - triangles];
    s.point = ray.origin + hit.t * ray.direction;
    s.normal = glm::normalize(s.point - sphere.center);
    material = sphere.material;
  } else {
    const RtPlane& plane = scene_.planes[index - triangles - spheres];
    s.point = ray.origin + hit.t * ray.direction;
    s.normal = plane.normal;
    material = plane.material;
  }
  const RtMaterial& m = scene_.materials[static_cast<std::size_t>(material)];
  s.kd = m.kd;
  s.ks = m.ks;
  s.shininess = m.shininess;
  s.reflectivity = m.reflectivity;
  return s;
}

SurfaceHit TracedRayScene::closest(const Ray& ray) const {
  return surface(nearest(ray, &stats_), ray);
}

bool TracedRayScene::occluded(const Ray& ray) const {
  if (accel_.kind == Accel::BvhMedian || accel_.kind == Accel::BvhSah) {
    if (bvh_any_hit(accel_.bvh, scene_.triangles, ray, watertight_, &stats_)) return true;  // 09.4
    for (const RtSphere& s : scene_.spheres)
      if (intersect_sphere(ray, s.center, s.radius) < kInfinity) return true;
    for (const RtPlane& p : scene_.planes)
      if (intersect_plane(ray, p.point, p.normal) < kInfinity) return true;
    return false;
  }
  return nearest(ray, &stats_).found();  // brute force and the k-d tree: any hit is the nearest one's test
}

namespace {

/// Calls visit(x, y, ray) for each pixel centre's camera ray (09.1), bottom row first.
template <class Visit>
void for_each_camera_ray(const TracedScene& scene, int width, int height, Visit visit) {
  const RayCamera camera = ray_camera(scene.camera);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      visit(x, y,
            camera_ray(camera, static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f, width, height));
}

}  // namespace

CpuTrace render_traced_cpu(const TracedScene& scene, const Accelerator& accel, const RayTracingSetup& setup,
                           Framebuffer& framebuffer, StageLog& log) {
  const int width = framebuffer.width(), height = framebuffer.height();
  TracedRayScene rays(scene, accel, setup.watertight);
  TraceSettings trace_settings = setup.trace;
  trace_settings.epsilon = scene.epsilon;
  CpuTrace out;
  out.nodes.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
  Stopwatch watch;
  for_each_camera_ray(scene, width, height, [&](int x, int y, const Ray& ray) {
    const std::uint64_t before = rays.stats().nodes;
    const glm::vec3 c = trace(rays, ray, 0, trace_settings);  // 09.6
    out.nodes[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)] =
        static_cast<std::uint32_t>(rays.stats().nodes - before);
    framebuffer.set_pixel(x, y, Color(c, 1.0f));
  });
  out.trace_ms = watch.elapsed_ms();
  out.rays = static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height);
  const TraversalStats& s = rays.stats();
  const double n = static_cast<double>(std::max<std::uint64_t>(out.rays, 1));
  char text[160];
  std::snprintf(text, sizeof text,
                "%.1f boxes and %.1f triangle tests per camera ray (with its secondary rays)",
                static_cast<double>(s.nodes) / n, static_cast<double>(s.primitives) / n);
  log.stage("cpu trace: camera_ray (09.1) and trace (09.6) per pixel centre, " + std::to_string(out.rays) +
            " camera rays, " + text);
  return out;
}

PrimaryHits primary_hits(const TracedScene& scene, const Accelerator& accel, bool watertight, int width,
                         int height) {
  PrimaryHits out;
  const TracedRayScene rays(scene, accel, watertight);
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  out.hits.resize(pixels);
  out.nodes.resize(pixels);
  Stopwatch watch;
  for_each_camera_ray(scene, width, height, [&](int x, int y, const Ray& ray) {
    const std::size_t i =
        static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
    TraversalStats stats;
    out.hits[i] = rays.nearest(ray, &stats);
    out.nodes[i] = static_cast<std::uint32_t>(stats.nodes);
    out.stats.nodes += stats.nodes;
    out.stats.primitives += stats.primitives;
  });
  out.ms = watch.elapsed_ms();
  return out;
}

Image nodes_picture(const std::vector<std::uint32_t>& nodes, int width, int height) {
  Image picture(width, height, Color(0, 0, 0, 1));
  const std::uint32_t most = nodes.empty() ? 0 : *std::max_element(nodes.begin(), nodes.end());
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const std::uint32_t n =
          nodes[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)];
      if (n > 0 && most > 0) picture.at(x, y) = ramp_colour(static_cast<float>(n) / static_cast<float>(most));
    }
  return picture;
}

}  // namespace gfxlab::ray_tracing
