// Module 09's graded checks: which task each tests, its points, what it runs (GFXLAB_RUNS: the
// check runner's side) and what it expects (GFXLAB_EXPECTS: the grader's side); see module_api/check.h.
//
// The grader never links student code, so what it expects comes from the framework's own references
// (truth.h: double-precision camera rays, intersections and brute-force nearest hits) or is a
// property every right answer has (a valid tree: 1). The traversal checks run on a BVH the check
// gives (given_bvh, not 09.3's build: the runner holds no reference), so 09.4 is graded apart from 09.3.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>

#include <glm/geometric.hpp>

#include "contracts/ray_tracing.h"
#include "geometry/ray.h"
#include "module_api/check_kinds.h"
#include "module_api/module.h"
#include "modules/09_ray_tracing/truth.h"
#include "scene/shapes.h"
#if defined(GFXLAB_CHECK_RUNNER)
#include "gl/render_target.h"
#include "module_api/gl_session.h"
#include "modules/09_ray_tracing/gl.h"
#endif

namespace gfxlab::ray_tracing {

namespace {

using Values = NamedValues;

const float kNan = std::numeric_limits<float>::quiet_NaN();

Check values_check(const CheckHeader& h, std::function<Values()> compute, Values expected,
                   ValueTolerance tolerance = {1e-5, 1e-5}) {
  return named_values_check(h, std::move(compute), std::move(expected), tolerance);
}

/// A float result as it is reported: -1 for "none" (kInfinity).
[[maybe_unused]] double reported(float t) {
  return t < kInfinity ? static_cast<double>(t) : -1.0;
}

// ---- The test geometry: meshes in world space, and rays the same on both sides.

std::vector<Triangle> triangles_of(const Mesh& mesh, glm::vec3 offset) {
  std::vector<Triangle> out;
  for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3)
    out.push_back({mesh.positions[mesh.indices[i]] + offset, mesh.positions[mesh.indices[i + 1]] + offset,
                   mesh.positions[mesh.indices[i + 2]] + offset});
  return out;
}

/// An icosphere, a torus beside it and a large floor: 1,300 triangles of three sizes.
std::vector<Triangle> test_triangles() {
  std::vector<Triangle> out = triangles_of(make_icosphere(0.8f, 3), {-0.9f, 0.2f, 0.0f});
  const std::vector<Triangle> torus = triangles_of(make_torus(0.6f, 0.2f, 24, 12), {1.0f, 0.0f, 0.3f});
  out.insert(out.end(), torus.begin(), torus.end());
  out.push_back({{-6, -1, -6}, {6, -1, -6}, {6, -1, 6}});
  out.push_back({{-6, -1, -6}, {6, -1, 6}, {-6, -1, 6}});
  return out;
}

[[maybe_unused]] std::vector<Aabb> boxes_of(const std::vector<Triangle>& triangles) {
  std::vector<Aabb> boxes;
  for (const Triangle& t : triangles) boxes.push_back(enclose(enclose(enclose(Aabb{}, t.a), t.b), t.c));
  return boxes;
}

/// splitmix64 in [0, 1): the same numbers in the grader and in the child.
class Numbers {
 public:
  float next() {
    state_ += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = state_;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return static_cast<float>(static_cast<double>(z ^ (z >> 31)) / 18446744073709551616.0);
  }
  /// Three numbers drawn x, then y, then z. (Never `vec3(next(), next(), next())`: the order a
  /// compiler evaluates arguments in is its own, and GCC's and clang's differ, so the runner built by
  /// one and the expectations written by another would see different rays.)
  glm::vec3 next3() {
    const float x = next(), y = next();
    return {x, y, next()};
  }

 private:
  std::uint64_t state_ = 42;
};

/// `count` rays from points around the scene towards random points inside it, plus rays aimed at
/// triangle centroids (their nearest hit is unambiguous) and the odd ones: axis-parallel, from inside
/// the sphere, NaN and zero directions.
std::vector<Ray> test_rays(const std::vector<Triangle>& triangles, int count) {
  Numbers n;
  std::vector<Ray> rays;
  for (int i = 0; i < count; ++i) {
    Ray r;
    r.origin = glm::vec3(8, 3, 8) * n.next3() - glm::vec3(4, -0.5f, 4);
    const glm::vec3 target = glm::vec3(3, 2, 2) * n.next3() - glm::vec3(1.5f, 1.2f, 1);
    r.direction = glm::normalize(target - r.origin);
    rays.push_back(r);
  }
  for (std::size_t k = 0; k < triangles.size(); k += 37) {
    const Triangle& t = triangles[k];
    Ray r;
    r.origin = {0.3f, 4.0f, 5.0f};
    r.direction = glm::normalize((t.a + t.b + t.c) / 3.0f - r.origin);
    rays.push_back(r);
  }
  rays.push_back({{-0.9f, 0.2f, 0.0f}, {1, 0, 0}, 0.0f, kInfinity});  // from inside the sphere
  rays.push_back({{-5.0f, 0.2f, 0.0f}, {1, 0, 0}, 0.0f, kInfinity});  // along x, in a slab plane of some box
  rays.push_back({{0.0f, 5.0f, 0.0f}, {0, -1, 0}, 0.0f, 3.0f});       // straight down, stopped short
  rays.push_back({{0.0f, 5.0f, 0.0f}, {kNan, -1, 0}, 0.0f, kInfinity});  // NaN direction
  rays.push_back({{0.0f, 5.0f, 0.0f}, {0, 0, 0}, 0.0f, kInfinity});      // zero direction
  return rays;
}

std::string ray_name(std::size_t i) {
  return "ray " + std::to_string(i);
}

#if !defined(GFXLAB_CHECK_RUNNER)
/// The reference's t (or -1) for each ray, and the primitive for the rays aimed at centroids.
Values expected_hits(const std::vector<Triangle>& triangles, const std::vector<Ray>& rays,
                     const std::string& function, int random_rays) {
  Values out;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const Ray& r = rays[i];
    const bool valid = glm::dot(r.direction, r.direction) > 0.0f && std::isfinite(r.direction.x);
    const ReferenceHit h =
        valid ? reference_nearest_triangle(triangles, glm::dvec3(r.origin), glm::dvec3(r.direction), r.t_min,
                                           r.t_max < kInfinity ? double{r.t_max} : 1e300)
              : ReferenceHit{};
    out.push_back({function + "(" + ray_name(i) + ").t", h.primitive >= 0 ? h.t : -1.0});
    if (static_cast<int>(i) >= random_rays && h.primitive >= 0)
      out.push_back({function + "(" + ray_name(i) + ").primitive", h.primitive});
  }
  return out;
}
#endif

/// What a traversal reported, named as expected_hits names it (only the names `expected` has are graded).
[[maybe_unused]] Values reported_hits(const std::vector<Ray>& rays, const std::string& function,
                                      int random_rays, const std::function<Hit(const Ray&)>& nearest) {
  Values out;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const Hit h = nearest(rays[i]);
    out.push_back({function + "(" + ray_name(i) + ").t", h.found() ? static_cast<double>(h.t) : -1.0});
    if (static_cast<int>(i) >= random_rays)
      out.push_back({function + "(" + ray_name(i) + ").primitive", h.primitive});
  }
  return out;
}

/// `triangles` with a decoy for each ray appended, just in front of its origin: no tree built over
/// (or given) boxes of `triangles` holds them, so only a traversal that ignores the tree hits them.
[[maybe_unused]] std::vector<Triangle> with_decoys(std::vector<Triangle> triangles,
                                                   const std::vector<Ray>& rays) {
  for (const Ray& r : rays) {
    if (!(std::isfinite(r.direction.x) && glm::length(r.direction) > 0)) continue;
    const glm::vec3 d = glm::normalize(r.direction);
    const glm::vec3 side =
        glm::normalize(glm::cross(d, std::abs(d.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0)));
    const glm::vec3 up = glm::cross(side, d), p = r.origin + 1e-2f * d;
    triangles.push_back({p - side - up, p + side - up, p + 2.0f * up});
  }
  return triangles;
}

// ---- 09.1

Check camera_check(double points) {
  struct Case {
    std::string label;
    RayCamera camera;
    int width, height;
  };
  RayCamera perspective;
  perspective.eye = {1, 2, 5};
  perspective.forward = glm::normalize(glm::vec3(-1, -2, -5));
  perspective.right = glm::normalize(glm::cross(perspective.forward, glm::vec3(0, 1, 0)));
  perspective.up = glm::cross(perspective.right, perspective.forward);
  perspective.tan_half_fov_y = std::tan(0.4f);
  perspective.near_plane = 0.25f;
  RayCamera orthographic = perspective;
  orthographic.orthographic = true;
  orthographic.half_height = 1.5f;
  const std::vector<Case> cases = {{"perspective 64x48", perspective, 64, 48},
                                   {"perspective 7x13", perspective, 7, 13},
                                   {"orthographic 64x48", orthographic, 64, 48}};
  const std::vector<std::pair<int, int>> pixels = {{0, 0}, {63, 47}, {31, 23}, {6, 12}, {3, 40}};
  const auto name = [](const Case& c, int x, int y) {
    return "camera_ray(" + c.label + ", pixel (" + std::to_string(x) + ", " + std::to_string(y) + "))";
  };
  Values expected;
  GFXLAB_EXPECTS({
    for (const Case& c : cases)
      for (auto [x, y] : pixels) {
        if (x >= c.width || y >= c.height) continue;
        glm::dvec3 o, d;
        double t_min = 0;
        reference_camera_ray(c.camera, x, y, c.width, c.height, o, d, t_min);
        for (int k = 0; k < 3; ++k) {
          expected.push_back({name(c, x, y) + ".origin[" + std::to_string(k) + "]", o[k]});
          expected.push_back({name(c, x, y) + ".direction[" + std::to_string(k) + "]", d[k]});
        }
        expected.push_back({name(c, x, y) + ".t_min", t_min});
      }
  });
  return values_check(
      check_header("09.1", points, "camera_ray: pixel centres, perspective and orthographic"),
      GFXLAB_RUNS([cases, pixels, name] {
        Values out;
        for (const Case& c : cases)
          for (auto [x, y] : pixels) {
            if (x >= c.width || y >= c.height) continue;
            const Ray r = camera_ray(c.camera, static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f,
                                     c.width, c.height);
            for (int k = 0; k < 3; ++k) {
              out.push_back({name(c, x, y) + ".origin[" + std::to_string(k) + "]", r.origin[k]});
              out.push_back({name(c, x, y) + ".direction[" + std::to_string(k) + "]", r.direction[k]});
            }
            out.push_back({name(c, x, y) + ".t_min", r.t_min});
          }
        return out;
      }),
      expected);
}

// ---- 09.2

struct SphereCase {
  std::string label;
  Ray ray;
  RtSphere sphere;
};

/// Spheres small and far, huge, from inside, tangent, behind, and rays that cannot hit.
std::vector<SphereCase> sphere_cases() {
  const glm::vec3 down(0, 0, -1);
  return {
      {"unit sphere ahead", {{0, 0, 5}, down, 0, kInfinity}, {{0, 0, 0}, 1, 0}},
      {"from inside", {{0, 0, 0.2f}, down, 0, kInfinity}, {{0, 0, 0}, 1, 0}},
      {"behind the origin", {{0, 0, -5}, down, 0, kInfinity}, {{0, 0, 0}, 1, 0}},
      {"off to the side", {{2, 0, 5}, down, 0, kInfinity}, {{0, 0, 0}, 1, 0}},
      {"radius 1e-3 at 1e4", {{0, 0, 0}, {0, 0, -1}, 0, kInfinity}, {{0, 2e-4f, -1e4f}, 1e-3f, 0}},
      {"radius 1e3", {{0, 0, 5e3f}, down, 0, kInfinity}, {{0, 300, 0}, 1e3f, 0}},
      {"unnormalised direction", {{0, 0, 5}, {0, 0, -4}, 0, kInfinity}, {{0, 0, 0}, 1, 0}},
      {"t_max before it", {{0, 0, 5}, down, 0, 3.5f}, {{0, 0, 0}, 1, 0}},
      {"NaN direction", {{0, 0, 5}, {kNan, 0, -1}, 0, kInfinity}, {{0, 0, 0}, 1, 0}},
      {"zero direction", {{0, 0, 5}, {0, 0, 0}, 0, kInfinity}, {{0, 0, 0}, 1, 0}},
  };
}

struct PlaneCase {
  std::string label;
  Ray ray;
  RtPlane plane;
};

std::vector<PlaneCase> plane_cases() {
  return {
      {"floor from above",
       {{0, 3, 0}, glm::normalize(glm::vec3(1, -1, 0)), 0, kInfinity},
       {{0, -1, 0}, {0, 1, 0}, 0}},
      {"floor from below", {{0, -3, 0}, {0, 1, 0}, 0, kInfinity}, {{0, -1, 0}, {0, 1, 0}, 0}},
      {"parallel", {{0, 3, 0}, {1, 0, 0}, 0, kInfinity}, {{0, -1, 0}, {0, 1, 0}, 0}},
      {"in the plane", {{0, -1, 0}, {1, 0, 0}, 0, kInfinity}, {{0, -1, 0}, {0, 1, 0}, 0}},
      {"tilted, far",
       {{1e5f, 1e5f, 0}, glm::normalize(glm::vec3(-1, -1, -0.5f)), 0, kInfinity},
       {{0, 0, 0}, glm::normalize(glm::vec3(1, 2, 3)), 0}},
      {"pointing away", {{0, 3, 0}, {0, 1, 0}, 0, kInfinity}, {{0, -1, 0}, {0, 1, 0}, 0}},
  };
}

Check plane_sphere_check(double points) {
  const std::vector<SphereCase> spheres = sphere_cases();
  const std::vector<PlaneCase> planes = plane_cases();
  Values expected;
  GFXLAB_EXPECTS({
    for (const SphereCase& c : spheres) {
      const bool valid = glm::dot(c.ray.direction, c.ray.direction) > 0 && std::isfinite(c.ray.direction.x);
      expected.push_back(
          {"intersect_sphere(" + c.label + ")",
           valid ? reference_sphere_t(c.sphere, glm::dvec3(c.ray.origin), glm::dvec3(c.ray.direction),
                                      c.ray.t_min, c.ray.t_max < kInfinity ? c.ray.t_max : 1e300)
                 : -1.0});
    }
    for (const PlaneCase& c : planes)
      expected.push_back({"intersect_plane(" + c.label + ")",
                          reference_plane_t(c.plane, glm::dvec3(c.ray.origin), glm::dvec3(c.ray.direction),
                                            c.ray.t_min, 1e300)});
  });
  return values_check(
      check_header("09.2", points,
                   "intersect_sphere (stable at radius 1e-3 from 1e4 away) and intersect_plane"),
      GFXLAB_RUNS([spheres, planes] {
        Values out;
        for (const SphereCase& c : spheres)
          out.push_back({"intersect_sphere(" + c.label + ")",
                         reported(intersect_sphere(c.ray, c.sphere.center, c.sphere.radius))});
        for (const PlaneCase& c : planes)
          out.push_back({"intersect_plane(" + c.label + ")",
                         reported(intersect_plane(c.ray, c.plane.point, c.plane.normal))});
        return out;
      }),
      expected, {1e-4, 2e-5});
}

struct TriangleCase {
  std::string label;
  Ray ray;
  Triangle triangle;
};

/// Hits inside, misses outside, through a corner and an edge, parallel, edge-on, degenerate, far
/// from the origin, behind, with NaN and zero directions.
std::vector<TriangleCase> triangle_cases() {
  const Triangle t{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const glm::vec3 down(0, 0, -1);
  const float far = 1e5f;
  return {
      {"inside", {{0.2f, 0.3f, 2}, down, 0, kInfinity}, t},
      {"inside, from behind", {{0.2f, 0.3f, -2}, {0, 0, 1}, 0, kInfinity}, t},
      {"oblique", {{-1, -1, 3}, glm::normalize(glm::vec3(1.3f, 1.4f, -3)), 0, kInfinity}, t},
      {"outside", {{0.8f, 0.8f, 2}, down, 0, kInfinity}, t},
      {"through corner b", {{1, 0, 2}, down, 0, kInfinity}, t},
      {"through the middle of edge bc", {{0.5f, 0.5f, 2}, down, 0, kInfinity}, t},
      {"parallel, in the plane", {{-1, 0.2f, 0}, {1, 0, 0}, 0, kInfinity}, t},
      {"edge-on", {{0.3f, -2, 1e-3f}, {0, 1, 0}, 0, kInfinity}, t},
      {"degenerate (a line)", {{0.5f, 0, 2}, down, 0, kInfinity}, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}},
      {"behind the origin", {{0.2f, 0.3f, -2}, down, 0, kInfinity}, t},
      {"t_min past it", {{0.2f, 0.3f, 2}, down, 2.5f, kInfinity}, t},
      {"1e5 from the origin",
       {{far + 0.25f, far + 0.25f, 3}, down, 0, kInfinity},
       {{far, far, 0}, {far + 1, far, 0}, {far, far + 1, 0}}},
      {"NaN direction", {{0.2f, 0.3f, 2}, {0, kNan, -1}, 0, kInfinity}, t},
      {"zero direction", {{0.2f, 0.3f, 2}, {0, 0, 0}, 0, kInfinity}, t},
  };
}

#if !defined(GFXLAB_CHECK_RUNNER)
/// The reference for a triangle case: t, b1, b2 (or -1 for a miss).
void expect_triangle(Values& out, const std::string& name, const TriangleCase& c) {
  const bool valid = glm::dot(c.ray.direction, c.ray.direction) > 0 && std::isfinite(c.ray.direction.y);
  const ReferenceHit h = valid ? reference_nearest_triangle({c.triangle}, glm::dvec3(c.ray.origin),
                                                            glm::dvec3(c.ray.direction), c.ray.t_min, 1e300)
                               : ReferenceHit{};
  out.push_back({name + ".t", h.primitive >= 0 ? h.t : -1.0});
  if (h.primitive < 0) return;
  const std::optional<RayHit> r = gfxlab::intersect_triangle(
      glm::dvec3(c.ray.origin), glm::dvec3(c.ray.direction), glm::dvec3(c.triangle.a),
      glm::dvec3(c.triangle.b), glm::dvec3(c.triangle.c));
  out.push_back({name + ".b1", r->b1});
  out.push_back({name + ".b2", r->b2});
}
#endif

[[maybe_unused]] void report_triangle(Values& out, const std::string& name, const TriangleHit& h) {
  out.push_back({name + ".t", h.hit ? static_cast<double>(h.t) : -1.0});
  out.push_back({name + ".b1", h.b1});
  out.push_back({name + ".b2", h.b2});
}

Check triangle_check(double points, bool watertight) {
  const std::vector<TriangleCase> cases = triangle_cases();
  const std::string function = watertight ? "intersect_triangle_watertight" : "intersect_triangle";
  Values expected;
  GFXLAB_EXPECTS({
    for (const TriangleCase& c : cases)
      if (c.label.rfind("edge-on", 0) != 0 || watertight)
        expect_triangle(expected, function + "(" + c.label + ")", c);
  });
  return values_check(
      check_header("09.2", points,
                   function + ": t and barycentrics; corners, edges, parallel, degenerate, far, NaN"),
      GFXLAB_RUNS([cases, function, watertight] {
        Values out;
        for (const TriangleCase& c : cases) {
          const TriangleHit h =
              watertight ? intersect_triangle_watertight(c.ray, c.triangle.a, c.triangle.b, c.triangle.c)
                         : intersect_triangle(c.ray, c.triangle.a, c.triangle.b, c.triangle.c);
          report_triangle(out, function + "(" + c.label + ")", h);
        }
        return out;
      }),
      expected, {1e-5, 2e-5});
}

/// Rays from inside a closed icosphere through every vertex and every edge's midpoint: with the
/// watertight test every one hits the mesh (no leaks).
Check leak_check(double points) {
  const std::vector<Triangle> mesh = triangles_of(make_icosphere(1.0f, 2), {0.3f, -0.2f, 0.1f});
  Values expected;
  GFXLAB_EXPECTS({ expected.push_back({"rays through vertices and edges that leak (watertight)", 0}); });
  return values_check(
      check_header("09.2", points, "watertight: rays through a closed mesh's edges and vertices never leak"),
      GFXLAB_RUNS([mesh] {
        std::size_t leaks = 0;
        const glm::vec3 inside(0.3f, -0.2f, 0.1f);
        for (const Triangle& t : mesh)
          for (const glm::vec3 target : {t.a, 0.5f * (t.a + t.b), 0.5f * (t.b + t.c)}) {
            const Ray ray{inside, target - inside, 0.0f, kInfinity};
            bool hit = false;
            for (const Triangle& u : mesh) hit = hit || intersect_triangle_watertight(ray, u.a, u.b, u.c).hit;
            leaks += hit ? 0 : 1;
          }
        return Values{{"rays through vertices and edges that leak (watertight)", static_cast<double>(leaks)}};
      }),
      expected, {0, 0});
}

// ---- 09.3

/// Whether `bvh` is a valid flattened BVH over `boxes` (every rule of BvhNode and build_bvh), with
/// its depth, largest leaf and SAH cost; `problem` says what is wrong.
struct BvhReport {
  bool valid = true;
  std::string problem;
  int depth = 0;
  int largest_leaf = 0;
  double sah_cost = 0;
};

[[maybe_unused]] bool contains(const Aabb& outer, const Aabb& inner) {
  return outer.lo.x <= inner.lo.x && outer.lo.y <= inner.lo.y && outer.lo.z <= inner.lo.z &&
         outer.hi.x >= inner.hi.x && outer.hi.y >= inner.hi.y && outer.hi.z >= inner.hi.z;
}

[[maybe_unused]] BvhReport inspect(const Bvh& bvh, const std::vector<Aabb>& boxes, float traversal_cost) {
  BvhReport r;
  const auto fail = [&r](const std::string& why) {
    if (r.valid) r.problem = why;
    r.valid = false;
  };
  if (boxes.empty()) {
    if (!bvh.nodes.empty() || !bvh.order.empty()) fail("zero primitives must give no nodes");
    return r;
  }
  if (bvh.nodes.empty()) return fail("no nodes"), r;
  std::vector<int> seen(boxes.size(), 0);
  if (bvh.order.size() != boxes.size()) fail("order does not hold every primitive once");
  for (int p : bvh.order)
    if (p < 0 || static_cast<std::size_t>(p) >= boxes.size() || seen[static_cast<std::size_t>(p)]++)
      fail("order does not hold every primitive once");
  const double root_area = std::max(1e-30, static_cast<double>(surface_area(bvh.nodes[0].bounds)));
  std::vector<int> visits(bvh.nodes.size(), 0);
  std::vector<std::pair<int, int>> stack = {{0, 0}};
  std::size_t covered = 0;
  while (!stack.empty() && r.valid) {
    const auto [index, depth] = stack.back();
    stack.pop_back();
    if (index < 0 || static_cast<std::size_t>(index) >= bvh.nodes.size() ||
        visits[static_cast<std::size_t>(index)]++)
      return fail("a child index outside the nodes, or a node reached twice"), r;
    const BvhNode& node = bvh.nodes[static_cast<std::size_t>(index)];
    r.depth = std::max(r.depth, depth);
    const double share = surface_area(node.bounds) / root_area;
    if (node.count > 0) {
      if (node.first < 0 ||
          static_cast<std::size_t>(node.first) + static_cast<std::size_t>(node.count) > bvh.order.size())
        return fail("a leaf's primitives reach past order"), r;
      for (int k = node.first; k < node.first + node.count; ++k)
        if (static_cast<std::size_t>(bvh.order[static_cast<std::size_t>(k)]) < boxes.size() &&
            !contains(node.bounds, boxes[static_cast<std::size_t>(bvh.order[static_cast<std::size_t>(k)])]))
          fail("a leaf's box does not contain its primitives' boxes");
      covered += static_cast<std::size_t>(node.count);
      r.largest_leaf = std::max(r.largest_leaf, node.count);
      r.sah_cost += share * node.count;
      continue;
    }
    if (node.count < 0) return fail("a negative count"), r;
    const int second = node.first;
    if (second <= index + 1) return fail("an interior node's second child is not after its first"), r;
    for (int child : {index + 1, second})
      if (static_cast<std::size_t>(child) < bvh.nodes.size() &&
          !contains(node.bounds, bvh.nodes[static_cast<std::size_t>(child)].bounds))
        fail("a node's box does not contain its children's");
    r.sah_cost += share * traversal_cost;
    stack.push_back({second, depth + 1});
    stack.push_back({index + 1, depth + 1});
  }
  if (r.valid && covered != boxes.size()) fail("the leaves do not hold every primitive exactly once");
  if (r.valid && std::count(visits.begin(), visits.end(), 0) > 0) fail("nodes no path from the root reaches");
  if (r.depth > kMaxBvhDepth) fail("deeper than kMaxBvhDepth");
  return r;
}

/// The primitives under `index` (a valid tree: inspect), appended to `out`.
[[maybe_unused]] void primitives_under(const Bvh& bvh, int index, std::vector<int>& out) {
  const BvhNode& node = bvh.nodes[static_cast<std::size_t>(index)];
  if (node.count > 0) {
    for (int k = node.first; k < node.first + node.count; ++k)
      out.push_back(bvh.order[static_cast<std::size_t>(k)]);
    return;
  }
  primitives_under(bvh, index + 1, out);
  primitives_under(bvh, node.first, out);
}

/// The inner nodes of a valid tree whose split breaks the median rule (build_bvh's contract): the
/// first child holds the first n / 2 primitives in centroid order along the axis of the node's
/// largest centroid extent (x before y before z on a tie).
[[maybe_unused]] int median_rule_breaks(const Bvh& bvh, const std::vector<Aabb>& boxes) {
  int breaks = 0;
  for (std::size_t index = 0; index < bvh.nodes.size(); ++index) {
    const BvhNode& node = bvh.nodes[index];
    if (node.count > 0) continue;
    std::vector<int> first, second;
    primitives_under(bvh, static_cast<int>(index) + 1, first);
    primitives_under(bvh, node.first, second);
    Aabb centers;
    for (const std::vector<int>* side : {&first, &second})
      for (int p : *side) centers = enclose(centers, centroid(boxes[static_cast<std::size_t>(p)]));
    const glm::vec3 e = centers.hi - centers.lo;
    const int axis = e.x >= e.y && e.x >= e.z ? 0 : (e.y >= e.z ? 1 : 2);
    float first_max = -kInfinity, second_min = kInfinity;
    for (int p : first) first_max = std::max(first_max, centroid(boxes[static_cast<std::size_t>(p)])[axis]);
    for (int p : second)
      second_min = std::min(second_min, centroid(boxes[static_cast<std::size_t>(p)])[axis]);
    if (first.size() != (first.size() + second.size()) / 2 || first_max > second_min) ++breaks;
  }
  return breaks;
}

/// 09.3's build settings: 16 bins, leaves of at most 4, a box test as dear as a triangle test.
[[maybe_unused]] const BvhSettings kSahSettings{BvhSplit::Sah, 16, 4, 1.0f};
/// The same with a box test four times as dear as a triangle test.
[[maybe_unused]] const BvhSettings kDearBoxSettings{BvhSplit::Sah, 16, 4, 4.0f};

/// How far a built tree's SAH cost may be from the contract's tree's (relative): float rounding in a
/// tie between two planes may pick the other, no more.
constexpr double kSahCostTolerance = 1e-3;

Check bvh_build_check(double points, BvhSplit split) {
  const std::vector<Aabb> boxes = boxes_of(test_triangles());
  const std::string label = split == BvhSplit::Median ? "median" : "sah";
  Values expected;
  GFXLAB_EXPECTS({
    expected.push_back({"build_bvh(" + label + ").valid", 1});
    expected.push_back({"build_bvh(" + label + ").leaves hold at most max_leaf (4)", 1});
    if (split == BvhSplit::Median) {
      expected.push_back({"build_bvh(median).depth is ceil(log2(n / 4)) at most", 1});
      expected.push_back({"build_bvh(median).splits breaking the median rule", 0});
    } else {
      expected.push_back({"build_bvh(sah).cost below 0.9 times the median tree's", 1});
      expected.push_back(
          {"build_bvh(sah).SAH cost (the contract's tree's)", reference_bvh_cost(boxes, kSahSettings)});
      expected.push_back({"build_bvh(sah, traversal_cost 4).valid", 1});
      expected.push_back({"build_bvh(sah, traversal_cost 4).SAH cost (the contract's tree's)",
                          reference_bvh_cost(boxes, kDearBoxSettings)});
    }
  });
  return values_check(
      check_header("09.3", points,
                   "build_bvh (" + label + "): a valid flattened tree" +
                       (split == BvhSplit::Sah ? ", cheaper by SAH than a median split" : ", balanced")),
      GFXLAB_RUNS([boxes, split, label] {
        const BvhSettings settings{split, 16, 4, 1.0f};
        const Bvh bvh = build_bvh(boxes, settings);
        const BvhReport r = inspect(bvh, boxes, 1.0f);
        Values out = {
            {"build_bvh(" + label + ").valid", r.valid ? 1 : 0},
            {"build_bvh(" + label + ").leaves hold at most max_leaf (4)", r.largest_leaf <= 4 ? 1 : 0}};
        if (split == BvhSplit::Median) {
          const int balanced =
              static_cast<int>(std::ceil(std::log2(static_cast<double>(boxes.size()) / 4.0)));
          out.push_back(
              {"build_bvh(median).depth is ceil(log2(n / 4)) at most", r.depth <= balanced ? 1 : 0});
          out.push_back({"build_bvh(median).splits breaking the median rule",
                         r.valid ? median_rule_breaks(bvh, boxes) : -1});
        } else {
          const BvhReport median = inspect(build_bvh(boxes, {BvhSplit::Median, 16, 4, 1.0f}), boxes, 1.0f);
          out.push_back({"build_bvh(sah).cost below 0.9 times the median tree's",
                         r.sah_cost < 0.9 * median.sah_cost ? 1 : 0});
          out.push_back({"build_bvh(sah).SAH cost (the contract's tree's)", r.valid ? r.sah_cost : -1});
          // Box tests four times as dear: the leaf rule (cost not below N) now makes leaves of up to 16.
          const BvhReport dear =
              inspect(build_bvh(boxes, kDearBoxSettings), boxes, kDearBoxSettings.traversal_cost);
          out.push_back({"build_bvh(sah, traversal_cost 4).valid", dear.valid ? 1 : 0});
          out.push_back({"build_bvh(sah, traversal_cost 4).SAH cost (the contract's tree's)",
                         dear.valid ? dear.sah_cost : -1});
        }
        if (!r.valid) out.push_back({"problem: " + r.problem, 1});
        return out;
      }),
      expected, {0, kSahCostTolerance});
}

/// Zero, one, a thousand identical and 200,000 nearly coincident primitives: valid trees that end.
Check bvh_guard_check(double points) {
  Values expected;
  const std::vector<std::string> cases = {"zero primitives", "one primitive", "1000 identical boxes",
                                          "200000 nearly coincident boxes"};
  GFXLAB_EXPECTS({
    for (const std::string& c : cases)
      for (const char* split : {"median", "sah"})
        expected.push_back({"build_bvh(" + std::string(split) + ", " + c + ").valid", 1});
    // The centroids differ (by 1e-6): the tree must still split them, to leaves of at most 16.
    for (const char* split : {"median", "sah"})
      expected.push_back(
          {"build_bvh(" + std::string(split) + ", " + cases[3] + ").largest leaf <= 4 max_leaf", 1});
  });
  return values_check(
      check_header("09.3", points,
                   "build_bvh: zero, one, identical and 200,000 nearly coincident primitives (split, to "
                   "small leaves)"),
      GFXLAB_RUNS([cases] {
        Numbers n;
        const Aabb unit{{0, 0, 0}, {1, 1, 1}};
        std::vector<std::vector<Aabb>> inputs = {{}, {unit}, std::vector<Aabb>(1000, unit), {}};
        for (int i = 0; i < 200000; ++i) {
          const glm::vec3 p = 1e-6f * n.next3();
          inputs[3].push_back({p, p + 1e-3f});
        }
        Values out;
        for (std::size_t k = 0; k < cases.size(); ++k)
          for (BvhSplit split : {BvhSplit::Median, BvhSplit::Sah}) {
            const BvhReport r = inspect(build_bvh(inputs[k], {split, 16, 4, 1.0f}), inputs[k], 1.0f);
            const std::string name = "build_bvh(" +
                                     std::string(split == BvhSplit::Median ? "median" : "sah") + ", " +
                                     cases[k] + ")";
            out.push_back({name + ".valid", r.valid ? 1 : 0});
            out.push_back({name + ".largest leaf <= 4 max_leaf", r.largest_leaf <= 16 ? 1 : 0});
          }
        return out;
      }),
      expected, {0, 0});
}

// ---- 09.4 (on a BVH the check gives)

/// The BVH the traversal checks walk: the primitives in their own order, each node's range halved
/// (no spatial split, so boxes overlap: a traversal must test every child its ray enters), each
/// node's axis its depth mod 3. Not 09.3's build: the check runner holds no reference (issue 29).
[[maybe_unused]] Bvh given_bvh(const std::vector<Aabb>& boxes, int max_leaf) {
  Bvh bvh;
  for (std::size_t i = 0; i < boxes.size(); ++i) bvh.order.push_back(static_cast<int>(i));
  const auto build = [&](auto&& self, std::size_t begin, std::size_t end, int depth) -> void {
    const std::size_t index = bvh.nodes.size();
    bvh.nodes.emplace_back();
    for (std::size_t i = begin; i < end; ++i)
      bvh.nodes[index].bounds = enclose(bvh.nodes[index].bounds, boxes[i]);
    if (end - begin <= static_cast<std::size_t>(max_leaf) || depth >= kMaxBvhDepth) {
      bvh.nodes[index].first = static_cast<int>(begin);
      bvh.nodes[index].count = static_cast<int>(end - begin);
      return;
    }
    const std::size_t mid = begin + (end - begin) / 2;
    bvh.nodes[index].axis = depth % 3;
    self(self, begin, mid, depth + 1);
    bvh.nodes[index].first = static_cast<int>(bvh.nodes.size());
    self(self, mid, end, depth + 1);
  };
  if (!boxes.empty()) build(build, 0, boxes.size(), 0);
  return bvh;
}

constexpr int kRandomRays = 240;

Check bvh_nearest_check(double points) {
  const std::vector<Triangle> triangles = test_triangles();
  const std::vector<Ray> rays = test_rays(triangles, kRandomRays);
  Values expected;
  GFXLAB_EXPECTS({ expected = expected_hits(triangles, rays, "bvh_closest_hit", kRandomRays); });
  return values_check(
      check_header("09.4", points, "bvh_closest_hit: the nearest hit of 280 rays through a given BVH"),
      GFXLAB_RUNS([triangles, rays] {
        const Bvh bvh = given_bvh(boxes_of(triangles), 4);
        const std::vector<Triangle> decoyed = with_decoys(triangles, rays);
        return reported_hits(rays, "bvh_closest_hit", kRandomRays,
                             [&](const Ray& r) { return bvh_closest_hit(bvh, decoyed, r, true, nullptr); });
      }),
      expected, {1e-4, 1e-5});
}

Check bvh_any_hit_check(double points) {
  const std::vector<Triangle> triangles = test_triangles();
  std::vector<Ray> rays = test_rays(triangles, kRandomRays);
  for (Ray& r : rays) r.t_max = std::min(r.t_max, 4.0f);  // segments: some reach a surface, some not
  Values expected;
  GFXLAB_EXPECTS({
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const Ray& r = rays[i];
      const bool valid = glm::dot(r.direction, r.direction) > 0.0f && std::isfinite(r.direction.x);
      const bool hit = valid && reference_nearest_triangle(triangles, glm::dvec3(r.origin),
                                                           glm::dvec3(r.direction), r.t_min, r.t_max)
                                        .primitive >= 0;
      expected.push_back({"bvh_any_hit(" + ray_name(i) + ", t_max 4)", hit ? 1 : 0});
    }
  });
  return values_check(
      check_header("09.4", points, "bvh_any_hit: shadow segments of 280 rays through a given BVH"),
      GFXLAB_RUNS([triangles, rays] {
        const Bvh bvh = given_bvh(boxes_of(triangles), 4);
        Values out;
        for (std::size_t i = 0; i < rays.size(); ++i)
          out.push_back({"bvh_any_hit(" + ray_name(i) + ", t_max 4)",
                         bvh_any_hit(bvh, triangles, rays[i], true, nullptr) ? 1 : 0});
        return out;
      }),
      expected, {0, 0});
}

/// A BVH that lies, to tell a pruned near-first traversal from one that is not without trusting the
/// student's own counts: the root's first child holds triangle 0 (hit at t = 5 by a ray down -z from
/// the origin); its second child claims a box at z in [-9, -8] (entered at t = 8) but holds triangle
/// 1, which lies nearer (t = 3). Near first and pruned, the second box is entered beyond the nearest
/// hit and skipped: triangle 0. Far first, unpruned or brute force: triangle 1. Triangle 2, which no
/// leaf holds, lies nearer still (t = 2): only a traversal that ignores the tree finds it.
/// A triangle in the plane z = `z` covering (0, 0): the lying trees' primitives.
[[maybe_unused]] Triangle square_at(float z) {
  return {{-1, -1, z}, {2, -1, z}, {-1, 2, z}};
}

struct LyingBvh {
  Bvh bvh;
  std::vector<Triangle> triangles;
  std::vector<int> materials;  ///< per triangle, for the GLSL probes (empty: triangle k has k + 1)
};

[[maybe_unused]] LyingBvh lying_bvh() {
  LyingBvh out;
  out.triangles = {square_at(-5), square_at(-3), square_at(-2)};
  const Aabb all{{-1, -1, -9}, {2, 2, -2}};
  const Aabb near_box{{-1, -1, -5}, {2, 2, -5}}, claimed{{-1, -1, -9}, {2, 2, -8}};
  out.bvh.nodes = {{all, 2, 0, 2}, {near_box, 0, 1, 0}, {claimed, 1, 1, 0}};
  out.bvh.order = {0, 1};
  return out;
}

/// The same lie with the children the other way round: the claimed far box is the first child, the
/// near one the second. Near first, the second child is visited first (triangle 0 at t = 5) and the
/// first pruned; first child first finds triangle 1 (t = 3) and prunes the near box.
[[maybe_unused]] LyingBvh lying_bvh_near_second() {
  LyingBvh out = lying_bvh();
  std::swap(out.bvh.nodes[1], out.bvh.nodes[2]);
  out.bvh.nodes[1].first = 0;
  out.bvh.nodes[2].first = 1;
  out.bvh.order = {1, 0};
  return out;
}

Check bvh_pruning_check(double points) {
  const std::string down = "bvh_closest_hit(ray down -z, the far box pruned)";
  const std::string up = "bvh_closest_hit(ray up +z, behind everything)";
  const std::string second = "bvh_closest_hit(ray down -z, the near box the second child)";
  Values expected;
  GFXLAB_EXPECTS({
    expected = {{down + ".primitive", 0},
                {down + ".t", 5},
                {up + ".primitive", -1},
                {second + ".primitive", 0},
                {second + ".t", 5}};
  });
  return values_check(
      check_header(
          "09.4", points,
          "bvh_closest_hit: near child first, a box entered beyond the nearest hit skipped, only the "
          "tree's triangles"),
      GFXLAB_RUNS([down, up, second] {
        const LyingBvh lying = lying_bvh(), swapped = lying_bvh_near_second();
        const Ray ray_down{{0, 0, 0}, {0, 0, -1}, 0, kInfinity};
        const Hit d = bvh_closest_hit(lying.bvh, lying.triangles, ray_down, true, nullptr);
        const Hit u =
            bvh_closest_hit(lying.bvh, lying.triangles, {{0, 0, 0}, {0, 0, 1}, 0, kInfinity}, true, nullptr);
        const Hit s = bvh_closest_hit(swapped.bvh, swapped.triangles, ray_down, true, nullptr);
        return Values{{down + ".primitive", d.primitive},
                      {down + ".t", d.found() ? static_cast<double>(d.t) : -1.0},
                      {up + ".primitive", u.primitive},
                      {second + ".primitive", s.primitive},
                      {second + ".t", s.found() ? static_cast<double>(s.t) : -1.0}};
      }),
      expected, {1e-6, 0});
}

// ---- 09.7 (the GLSL traversal on the lying trees)

/// A chain of `depth` interior nodes (for a ray down -z from the origin): each one's first child is
/// the next (its box entered at t = 1) and its second a leaf claiming a box entered at 10 + 0.1 i
/// but holding a square at t = 5 + 0.01 i; the chain ends in a leaf holding a square at t = 30. Near
/// first, the traversal goes down the chain with a far leaf waiting on the stack at each level (the
/// stack holds `depth` of them), finds t = 30 at the end, then pops the deepest far leaf (entered at
/// 10 + 0.1 (depth - 1) < 30): its square, t below 10, prunes every other. Its triangle alone has
/// material 1; a stack that drops far children shows another's (material 2).
[[maybe_unused]] LyingBvh deep_lying_bvh(int depth) {
  LyingBvh out;
  const auto d = static_cast<std::size_t>(depth);
  const Aabb chain_end{{-1, -1, -30}, {2, 2, -1}};
  const auto far_box = [](int i) {
    const float z = -(10.0f + 0.1f * static_cast<float>(i));
    return Aabb{{-1, -1, z}, {2, 2, z}};
  };
  out.bvh.nodes.resize(2 * d + 1);
  Aabb below = chain_end;  // the box of the chain from level i down
  for (int i = depth - 1; i >= 0; --i) {
    below = enclose(below, far_box(i));
    out.bvh.nodes[static_cast<std::size_t>(i)] = {below, 2 * depth - i, 0, 2};
  }
  out.bvh.nodes[d] = {chain_end, 0, 1, 0};
  out.triangles.push_back(square_at(-30));
  out.materials.push_back(3);
  for (int i = depth - 1; i >= 0; --i) {  // far leaf i at index 2 depth - i, after the chain's end
    const int leaf = 2 * depth - i;
    out.bvh.nodes[static_cast<std::size_t>(leaf)] = {far_box(i), static_cast<int>(out.triangles.size()), 1,
                                                     0};
    out.triangles.push_back(square_at(-(5.0f + 0.01f * static_cast<float>(i))));
    out.materials.push_back(i == depth - 1 ? 1 : 2);
  }
  for (std::size_t k = 0; k < out.triangles.size(); ++k) out.bvh.order.push_back(static_cast<int>(k));
  return out;
}

/// The GLSL probes' trees.
enum class ProbeTree { Lying, NearSecond, Deep };

/// One look through the student's shader at a lying tree: the camera at `eye` looking along
/// `direction`, each triangle in its material's colour, the triangle test `watertight` or
/// Moller-Trumbore. The material the centre pixel shows names what the traversal found.
struct GlProbe {
  std::string label;
  ProbeTree tree;
  glm::vec3 eye, direction;
  bool watertight;
  int expected;  ///< the material seen: -1 the background, 0 the veil, else the triangle's
};

/// The probes: the far box pruned with the near child second (a first-child-first traversal sees
/// triangle 1, material 2), the same through the watertight test, the squares seen from behind
/// (their normals face +z: a Moller-Trumbore that culls back faces sees the background), and the
/// chain 40 deep (a stack that holds fewer far children sees material 2).
std::vector<GlProbe> gl_probes() {
  return {{"ray down -z, the near box the second child, moller_trumbore",
           ProbeTree::NearSecond,
           {0, 0, 0},
           {0, 0, -1},
           false,
           1},
          {"ray down -z, the near box the second child, watertight",
           ProbeTree::NearSecond,
           {0, 0, 0},
           {0, 0, -1},
           true,
           1},
          {"ray up +z from below, back faces, moller_trumbore",
           ProbeTree::Lying,
           {0, 0, -10},
           {0, 0, 1},
           false,
           1},
          {"ray up +z from below, back faces, watertight", ProbeTree::Lying, {0, 0, -10}, {0, 0, 1}, true, 1},
          {"ray down -z, a chain 40 deep, the nearest hit in the deepest far leaf",
           ProbeTree::Deep,
           {0, 0, 0},
           {0, 0, -1},
           true,
           1}};
}

/// The probes' materials' colours: 0 is the veil's (gl.cpp's with_veil: a shader that ignores the
/// tree sees it), 1, 2, 3 the triangles'.
[[maybe_unused]] const std::vector<glm::vec3>& probe_colors() {
  static const std::vector<glm::vec3> colors = {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  return colors;
}

#if defined(GFXLAB_CHECK_RUNNER)
/// The material whose colour the image's centre pixel is nearest, or -1 for the black background.
int material_seen(const Image& image) {
  const glm::vec3 c(image.at(image.width() / 2, image.height() / 2));
  int best = -1;
  float best_distance = glm::dot(c, c);
  for (std::size_t m = 0; m < probe_colors().size(); ++m) {
    const glm::vec3 d = c - probe_colors()[m];
    if (glm::dot(d, d) < best_distance) {
      best_distance = glm::dot(d, d);
      best = static_cast<int>(m);
    }
  }
  return best;
}

/// The probe's scene: the lying tree's triangles in their materials, lit by white ambient light only.
TracedScene probe_scene(const GlProbe& probe, const LyingBvh& tree) {
  TracedScene scene;
  scene.triangles = tree.triangles;
  for (std::size_t i = 0; i < tree.triangles.size(); ++i) {
    scene.normals.push_back({glm::vec3(0, 0, 1), glm::vec3(0, 0, 1), glm::vec3(0, 0, 1)});
    scene.triangle_material.push_back(i < tree.materials.size() ? tree.materials[i]
                                                                : static_cast<int>(i) + 1);
  }
  for (const glm::vec3& kd : probe_colors()) scene.materials.push_back({kd, glm::vec3(0.0f), 32.0f, 0.0f});
  Light ambient;
  ambient.type = LightType::Ambient;
  scene.lights = {ambient};
  scene.camera.eye = probe.eye;
  scene.camera.target = probe.eye + probe.direction;
  scene.camera.fov_y_degrees = 10;
  return scene;
}

LyingBvh probe_tree(ProbeTree tree) {
  if (tree == ProbeTree::Deep) return deep_lying_bvh(40);
  return tree == ProbeTree::NearSecond ? lying_bvh_near_second() : lying_bvh();
}
#endif

Check gl_traversal_check(double points) {
  const std::vector<GlProbe> probes = gl_probes();
  Values expected;
  GFXLAB_EXPECTS({
    for (const GlProbe& p : probes)
      expected.push_back({"ray_tracing.frag(" + p.label + ").material seen", p.expected});
  });
  return named_values_check(
      check_header("09.7", points,
                   "GLSL traversal on lying trees: near child first, a box beyond the nearest hit skipped, "
                   "back faces hit, a stack 40 deep"),
      "gl", GFXLAB_RUNS([probes](ProduceContext& context) {
        GlSession& gl = context.gl();  // first: the context the render targets need
        Values out;
        for (const GlProbe& p : probes) {
          const LyingBvh lying = probe_tree(p.tree);
          const TracedScene scene = probe_scene(p, lying);
          GlTraceInput input;
          input.leaf = lying.bvh;  // no accelerator: the tree as given
          RayTracingSetup setup;
          setup.watertight = p.watertight;
          setup.checked_reads = true;
          RenderTarget target(RenderTargetSpec{3, 3});
          target.bind();
          StageLog quiet;
          draw_gl(scene, input, setup, 3, 3, false, gl, context.module().info().folder(), quiet);
          out.push_back(
              {"ray_tracing.frag(" + p.label + ").material seen", material_seen(target.read_color())});
        }
        return out;
      }),
      expected, {0, 0});
}

// ---- 09.5

Check kdtree_check(double points) {
  const std::vector<Triangle> triangles = test_triangles();
  const std::vector<Ray> rays = test_rays(triangles, kRandomRays);
  Values expected;
  GFXLAB_EXPECTS({ expected = expected_hits(triangles, rays, "kdtree_closest_hit", kRandomRays); });
  return values_check(
      check_header("09.5", points, "build_kdtree + kdtree_closest_hit: the nearest hit of 280 rays"),
      GFXLAB_RUNS([triangles, rays] {
        const KdTree tree = build_kdtree(boxes_of(triangles), KdSettings{});
        const std::vector<Triangle> decoyed = with_decoys(triangles, rays);
        return reported_hits(rays, "kdtree_closest_hit", kRandomRays, [&](const Ray& r) {
          return kdtree_closest_hit(tree, decoyed, r, true, nullptr);
        });
      }),
      expected, {1e-4, 1e-5});
}

/// A k-d tree that lies: its root splits z at -6; the near cell (z > -6, for a ray down -z from the
/// origin) holds triangle 0 (t = 5), the far cell claims triangle 1, which lies at t = 3. Front to
/// back with the early exit (t = 5 is within the near cell), the answer is triangle 0; back to
/// front, without the exit, or brute force, triangle 1.
[[maybe_unused]] KdTree lying_kdtree() {
  KdTree tree;
  tree.bounds = {{-1, -1, -9}, {2, 2, -2}};
  tree.nodes = {{2, -6.0f, 2, 0}, {3, 0.0f, 0, 1}, {3, 0.0f, 1, 1}};
  tree.indices = {1, 0};
  return tree;
}

Check kdtree_guard_check(double points) {
  Values expected;
  GFXLAB_EXPECTS({
    expected.push_back({"kdtree_closest_hit(a given tree, ray down -z): the near cell's triangle", 0});
    expected.push_back({"k-d tree over zero primitives: no hit", -1});
    expected.push_back({"k-d tree over 1000 identical boxes: the nearest of them", 0});
  });
  return values_check(
      check_header("09.5", points,
                   "k-d tree: front to back with the early exit; zero and 1000 identical primitives"),
      GFXLAB_RUNS([] {
        const std::vector<Triangle> lying = {square_at(-5), square_at(-3)};
        const Ray origin_down{{0, 0, 0}, {0, 0, -1}, 0, kInfinity};
        const Ray down{{0.2f, 0.2f, 3}, {0, 0, -1}, 0, kInfinity};
        const KdTree empty = build_kdtree({}, KdSettings{});
        const std::vector<Triangle> same(1000, Triangle{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
        const KdTree stacked = build_kdtree(boxes_of(same), KdSettings{});
        return Values{{"kdtree_closest_hit(a given tree, ray down -z): the near cell's triangle",
                       kdtree_closest_hit(lying_kdtree(), lying, origin_down, true, nullptr).primitive},
                      {"k-d tree over zero primitives: no hit",
                       kdtree_closest_hit(empty, {}, down, true, nullptr).primitive},
                      {"k-d tree over 1000 identical boxes: the nearest of them",
                       kdtree_closest_hit(stacked, same, down, true, nullptr).primitive}};
      }),
      expected, {0, 0});
}

// ---- 09.6

Check secondary_ray_check(double points) {
  SurfaceHit s;
  s.found = true;
  s.point = {1, 2, 3};
  s.normal = glm::normalize(glm::vec3(0, 1, 1));
  struct Case {
    std::string label;
    glm::vec3 direction;
    float t_max;
    SelfIntersection guard;
  };
  const glm::vec3 up = glm::normalize(glm::vec3(0.3f, 1, 0.2f));
  const std::vector<Case> cases = {{"offset, towards the light", up, 5, SelfIntersection::Offset},
                                   {"offset, into the surface", -up, kInfinity, SelfIntersection::Offset},
                                   {"t_min", up, 5, SelfIntersection::TMin},
                                   {"none", up, 5, SelfIntersection::None}};
  const float eps = 0.01f;
  Values expected;
  GFXLAB_EXPECTS({
    for (const Case& c : cases) {
      const glm::dvec3 n(glm::dot(s.normal, c.direction) >= 0 ? s.normal : -s.normal);
      const bool offset = c.guard == SelfIntersection::Offset;
      const glm::dvec3 o = glm::dvec3(s.point) + (offset ? double{eps} * n : glm::dvec3(0.0));
      const std::string name = "secondary_ray(" + c.label + ")";
      for (int k = 0; k < 3; ++k) expected.push_back({name + ".origin[" + std::to_string(k) + "]", o[k]});
      expected.push_back({name + ".t_min", c.guard == SelfIntersection::TMin ? eps : 0.0});
      expected.push_back({name + ".t_max", c.t_max < kInfinity ? c.t_max - (offset ? eps : 0.0f) : -1.0});
    }
  });
  return values_check(
      check_header("09.6", points, "secondary_ray: offset along the facing normal, t_min, none"),
      GFXLAB_RUNS([s, cases, eps] {
        Values out;
        for (const Case& c : cases) {
          TraceSettings settings;
          settings.guard = c.guard;
          settings.epsilon = eps;
          const Ray r = secondary_ray(s, c.direction, c.t_max, settings);
          const std::string name = "secondary_ray(" + c.label + ")";
          for (int k = 0; k < 3; ++k)
            out.push_back({name + ".origin[" + std::to_string(k) + "]", r.origin[k]});
          out.push_back({name + ".t_min", r.t_min});
          out.push_back({name + ".t_max", reported(r.t_max)});
        }
        return out;
      }),
      expected, {1e-6, 1e-6});
}

/// Module 09's image checks: each version against its golden.
ImageCheckTable image_table(const std::string& folder) {
  return {scenes_folder(folder),
          {2, 0.002},
          {2, 0.01},
          {
              {"09.6",
               2,
               "torus knot, 10000 triangles, through your BVH (cpu)",
               "cpu",
               "torus_knot",
               {"triangles=10000"},
               "torus_knot-cpu-10000"},
              {"09.6",
               2,
               "Whitted: spheres, shadows and a mirror (cpu)",
               "cpu",
               "whitted_spheres",
               {},
               "whitted_spheres-cpu"},
              {"09.6",
               2,
               "mirrors facing each other, stopped at max_depth (cpu)",
               "cpu",
               "mirror_corridor",
               {},
               "mirror_corridor-cpu"},
              {"09.6", 2, "Cornell box through your BVH (cpu)", "cpu", "cornell_box", {}, "cornell_box-cpu"},
              {"09.7",
               6,
               "Whitted: spheres, shadows and a mirror (gl)",
               "gl",
               "whitted_spheres",
               {},
               "whitted_spheres-gl"},
              {"09.7", 6, "Cornell box through the BVH (gl)", "gl", "cornell_box", {}, "cornell_box-gl"},
              {"09.7",
               5,
               "torus knot, 10000 triangles, through the BVH (gl)",
               "gl",
               "torus_knot",
               {"triangles=10000"},
               "torus_knot-gl-10000"},
          }};
}

/// Every check of module 09 (the module in `folder`), in task order.
std::vector<Check> all_checks(const std::string& folder) {
  std::vector<Check> checks = {
      camera_check(10),
      plane_sphere_check(6),
      triangle_check(5, false),
      triangle_check(5, true),
      leak_check(4),
      bvh_build_check(5, BvhSplit::Median),
      bvh_build_check(6, BvhSplit::Sah),
      bvh_guard_check(4),
      bvh_nearest_check(8),
      bvh_any_hit_check(4),
      bvh_pruning_check(3),
      gl_traversal_check(3),
      kdtree_check(6),
      kdtree_guard_check(4),
      secondary_ray_check(2),
  };
  append(checks, image_checks(image_table(folder)));
  return in_task_order(std::move(checks));
}

}  // namespace

}  // namespace gfxlab::ray_tracing

namespace gfxlab {

std::vector<Check> ray_tracing_checks(const ModuleName& name) {
  return ray_tracing::all_checks(name.folder());
}

}  // namespace gfxlab
