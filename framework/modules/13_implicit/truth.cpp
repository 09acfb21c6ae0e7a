// Module 13's references (see truth.h).
#include "modules/13_implicit/truth.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <glm/geometric.hpp>

namespace gfxlab::implicit {

namespace {

/// A loop's triangles: a fan from its first vertex for up to kFanLimit vertices, else a fan from
/// its centre (a vertex more), so no triangle edge crosses a cube face.
void fan(const std::vector<int>& loop, TriangleMesh& mesh) {
  if (loop.size() <= kFanLimit) {
    for (std::size_t i = 1; i + 1 < loop.size(); ++i)
      mesh.triangles.push_back({loop[0], loop[i], loop[i + 1]});
    return;
  }
  Vec3 centre(0.0);
  for (const int v : loop) centre += mesh.vertices[static_cast<std::size_t>(v)];
  const int c = static_cast<int>(mesh.vertices.size());
  mesh.vertices.push_back(centre / static_cast<double>(loop.size()));
  for (std::size_t i = 0; i < loop.size(); ++i)
    mesh.triangles.push_back({c, loop[i], loop[(i + 1) % loop.size()]});
}

struct V {
  Real x = 0, y = 0, z = 0;
};
V of(const Vec3& p) {
  return {p.x, p.y, p.z};
}
V operator-(V a, V b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
V operator*(Real s, V a) {
  return {s * a.x, s * a.y, s * a.z};
}
Real dot(V a, V b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
Real norm(V a) {
  return std::sqrt(dot(a, a));
}

Real shape_value(const Primitive& p, V q) {
  switch (p.shape) {
    case Shape::Sphere:
      return norm(q) - p.radius;
    case Shape::Box: {
      const V d{std::fabs(q.x) - p.half_size.x, std::fabs(q.y) - p.half_size.y,
                std::fabs(q.z) - p.half_size.z};
      const V outside{std::max<Real>(d.x, 0), std::max<Real>(d.y, 0), std::max<Real>(d.z, 0)};
      return norm(outside) + std::min<Real>(std::max(d.x, std::max(d.y, d.z)), 0);
    }
    case Shape::Torus: {
      const Real ring = std::sqrt(q.x * q.x + q.z * q.z) - p.radius;
      return std::sqrt(ring * ring + q.y * q.y) - p.minor;
    }
    case Shape::Plane:
      return dot(q, of(p.normal)) - p.radius;
    case Shape::Capsule: {
      const V a = of(p.end_a), ab = of(p.end_b) - a;
      const Real l2 = dot(ab, ab);
      const Real h = l2 > 0 ? std::clamp(dot(q - a, ab) / l2, Real(0), Real(1)) : Real(0);
      return norm(q - a - h * ab) - p.radius;
    }
  }
  return 1e30;
}

Real node_value(const CsgTree& tree, int node, const Vec3& p) {
  if (node < 0) return 1e30;
  const CsgNode& n = tree.nodes[static_cast<std::size_t>(node)];
  if (n.op == Operation::Primitive)
    return reference_primitive(tree.primitives[static_cast<std::size_t>(n.primitive)], p);
  const Real a = node_value(tree, n.left, p), b = node_value(tree, n.right, p);
  switch (n.op) {
    case Operation::Union:
      return std::min(a, b);
    case Operation::Intersection:
      return std::max(a, b);
    case Operation::Difference:
      return std::max(a, -b);
    case Operation::SmoothUnion:
      return reference_smooth_union(static_cast<double>(a), static_cast<double>(b), n.smoothness);
    case Operation::Primitive:
      break;
  }
  return 1e30;
}

}  // namespace

double reference_primitive(const Primitive& primitive, const Vec3& p) {
  V q = of(p) - of(primitive.center);
  if (primitive.twist != 0) {
    const Real angle = primitive.twist * q.y, c = std::cos(angle), s = std::sin(angle);
    q = {c * q.x - s * q.z, q.y, s * q.x + c * q.z};
  }
  Real d = shape_value(primitive, q);
  if (primitive.displace != 0)
    d += primitive.displace * std::sin(primitive.frequency * q.x) * std::sin(primitive.frequency * q.y) *
         std::sin(primitive.frequency * q.z);
  return static_cast<double>(d);
}

double reference_distance(const CsgTree& tree, const Vec3& p) {
  return static_cast<double>(node_value(tree, tree.root, p));
}

Vec3 reference_gradient(const Primitive& p, const Vec3& point) {
  const Vec3 q = point - p.center;
  const auto sign = [](double v) { return v < 0 ? -1.0 : 1.0; };
  switch (p.shape) {
    case Shape::Sphere:
      return glm::length(q) > 0 ? q / glm::length(q) : Vec3(0, 1, 0);
    case Shape::Box: {
      const Vec3 d = glm::abs(q) - p.half_size, o = glm::max(d, Vec3(0.0));
      if (glm::length(o) > 0) return Vec3(sign(q.x), sign(q.y), sign(q.z)) * o / glm::length(o);
      int axis = 0;
      for (int k = 1; k < 3; ++k)
        if (d[k] > d[axis]) axis = k;
      Vec3 g(0.0);
      g[axis] = sign(q[axis]);
      return g;
    }
    case Shape::Torus: {
      const double radial = std::sqrt(q.x * q.x + q.z * q.z);
      const double wx = radial > 0 ? q.x / radial : 1, wz = radial > 0 ? q.z / radial : 0;
      const double rx = radial - p.radius, l = std::sqrt(rx * rx + q.y * q.y);
      return l > 0 ? Vec3(wx * rx / l, q.y / l, wz * rx / l) : Vec3(wx, 0, wz);
    }
    case Shape::Plane:
      return p.normal;
    case Shape::Capsule: {
      const Vec3 ab = p.end_b - p.end_a;
      const double l2 = glm::dot(ab, ab);
      const double h = l2 > 0 ? std::clamp(glm::dot(q - p.end_a, ab) / l2, 0.0, 1.0) : 0.0;
      const Vec3 away = q - (p.end_a + h * ab);
      return glm::length(away) > 0 ? away / glm::length(away) : Vec3(0, 1, 0);
    }
  }
  return Vec3(0.0);
}

double reference_smooth_union(double a, double b, double k) {
  if (!(k > 0)) return std::min(a, b);
  const Real h = std::clamp(Real(0.5) + (Real(b) - a) / (2 * Real(k)), Real(0), Real(1));
  return static_cast<double>((1 - h) * b + h * a - Real(k) * h * (1 - h));
}

DistanceKind reference_distance_kind(Operation op, double a, double b, double k) {
  if (op == Operation::SmoothUnion && std::fabs(a - b) < k) return DistanceKind::Bound;
  if (op == Operation::Union || op == Operation::SmoothUnion)
    return std::min(a, b) >= 0 ? DistanceKind::Exact : DistanceKind::Bound;
  const double v = op == Operation::Intersection ? std::max(a, b) : std::max(a, -b);
  return v <= 0 ? DistanceKind::Exact : DistanceKind::Bound;
}

MarchResult reference_sphere_trace(const Sdf& f, const Ray& ray, const MarchSettings& s) {
  double t = ray.t_min;
  int step = 0;
  while (step < s.max_steps) {
    const double d = f(ray.origin + t * ray.direction);
    ++step;
    if (step == 1 && d < 0) return {MarchStatus::Inside, ray.t_min, step};
    if (d < s.tolerance) return {MarchStatus::Hit, t, step};
    t += s.safety * d;
    if (t > ray.t_max) return {MarchStatus::Miss, t, step};
  }
  return {MarchStatus::StepLimit, t, step};
}

double reference_soft_shadow(const Sdf& f, const Vec3& point, const Vec3& to_light, double t_min,
                             double t_max, double k, int max_steps) {
  double res = 1, t = t_min;
  for (int i = 0; i < max_steps; ++i) {
    const double h = f(point + t * to_light);
    if (h < 1e-6) return 0;
    res = std::min(res, k * h / t);
    t += h;
    if (t >= t_max) break;
  }
  return std::clamp(res, 0.0, 1.0);
}

std::optional<double> analytic_sphere_hit(const Ray& ray, const Vec3& center, double radius) {
  const V oc = of(ray.origin) - of(center), d = of(ray.direction);
  const Real a = dot(d, d), b = dot(oc, d), c = dot(oc, oc) - Real(radius) * radius;
  if (c < 0) return std::nullopt;  // inside
  const Real disc = b * b - a * c;
  if (disc < 0) return std::nullopt;
  const Real t = (-b - std::sqrt(disc)) / a;
  if (t < ray.t_min || t > ray.t_max) return std::nullopt;
  return static_cast<double>(t);
}

std::optional<double> analytic_plane_hit(const Ray& ray, const Vec3& normal, double offset) {
  const Real start = dot(of(ray.origin), of(normal)) - offset, along = dot(of(ray.direction), of(normal));
  if (start < 0 || along >= 0) return std::nullopt;
  const Real t = -start / along;
  if (t < ray.t_min || t > ray.t_max) return std::nullopt;
  return static_cast<double>(t);
}

std::optional<double> analytic_box_hit(const Ray& ray, const Vec3& center, const Vec3& half_size) {
  Real t_in = -1e300L, t_out = 1e300L;
  bool inside = true;
  for (int k = 0; k < 3; ++k) {
    const Real o = Real(ray.origin[k]) - center[k], d = ray.direction[k], h = half_size[k];
    if (std::fabs(o) > h) inside = false;
    if (d == 0) {
      if (std::fabs(o) > h) return std::nullopt;
      continue;
    }
    Real a = (-h - o) / d, b = (h - o) / d;
    if (a > b) std::swap(a, b);
    t_in = std::max(t_in, a);
    t_out = std::min(t_out, b);
  }
  if (inside || t_in > t_out || t_in < ray.t_min || t_in > ray.t_max) return std::nullopt;
  return static_cast<double>(t_in);
}

std::optional<double> reference_first_hit(const CsgTree& tree, const Ray& ray, double lipschitz) {
  const auto f = [&](Real t) {
    return node_value(tree, tree.root, ray.origin + static_cast<double>(t) * ray.direction);
  };
  Real t = ray.t_min;
  if (f(t) < 0) return std::nullopt;
  for (int step = 0; step < 200000 && t <= ray.t_max; ++step) {
    const Real d = f(t);
    if (d < 1e-12L) {
      // The sign change lies within a few tolerances past t: bisect [t, t + 1e-9] if it is there.
      Real lo = t, hi = t + 1e-9L;
      if (f(hi) > 0) return static_cast<double>(t);
      for (int i = 0; i < 60; ++i) {
        const Real mid = (lo + hi) / 2;
        (f(mid) > 0 ? lo : hi) = mid;
      }
      return static_cast<double>(lo);
    }
    t += d / lipschitz;
  }
  return std::nullopt;
}

std::vector<FaceSegment> reference_face_contour(const std::array<double, 4>& v, double iso) {
  const auto in = [&](int k) { return v[static_cast<std::size_t>(k % 4)] < iso; };
  std::vector<int> enters, leaves;
  for (int k = 0; k < 4; ++k) {
    if (!in(k) && in(k + 1)) enters.push_back(k);
    if (in(k) && !in(k + 1)) leaves.push_back(k);
  }
  if (enters.size() == 1) return {{enters[0], leaves[0]}};
  if (enters.size() != 2) return {};
  const double saddle = (v[0] * v[2] - v[1] * v[3]) / (v[0] + v[2] - v[1] - v[3]);
  std::vector<FaceSegment> out;
  for (const int e : enters) out.push_back({e, saddle < iso ? (e + 3) % 4 : (e + 1) % 4});
  return out;
}

TriangleMesh reference_marching_cubes(const Grid& g, double iso) {
  TriangleMesh mesh;
  std::map<std::array<int, 4>, int> made;  // (x, y, z, axis) of a grid edge -> vertex
  const auto corner = [](int c) { return std::array<int, 3>{c & 1, (c >> 1) & 1, (c >> 2) & 1}; };
  for (int z = 0; z + 1 < g.nz; ++z)
    for (int y = 0; y + 1 < g.ny; ++y)
      for (int x = 0; x + 1 < g.nx; ++x) {
        std::array<double, 8> v{};
        for (int c = 0; c < 8; ++c) {
          const auto o = corner(c);
          v[static_cast<std::size_t>(c)] = g.at(x + o[0], y + o[1], z + o[2]);
        }
        std::array<int, 12> next;
        next.fill(-1);
        for (const CubeFace& face : kCubeFaces) {
          std::array<double, 4> fv{};
          for (std::size_t k = 0; k < 4; ++k) fv[k] = v[static_cast<std::size_t>(face.corners[k])];
          for (const FaceSegment& s : reference_face_contour(fv, iso))
            next[static_cast<std::size_t>(face.edges[static_cast<std::size_t>(s.from)])] =
                face.edges[static_cast<std::size_t>(s.to)];
        }
        std::array<bool, 12> seen{};
        for (int start = 0; start < 12; ++start) {
          if (next[static_cast<std::size_t>(start)] < 0 || seen[static_cast<std::size_t>(start)]) continue;
          std::vector<int> loop;
          for (int e = start; !seen[static_cast<std::size_t>(e)]; e = next[static_cast<std::size_t>(e)]) {
            seen[static_cast<std::size_t>(e)] = true;
            const auto a = corner(kCubeEdges[static_cast<std::size_t>(e)][0]);
            const auto b = corner(kCubeEdges[static_cast<std::size_t>(e)][1]);
            const std::array<int, 4> key{x + a[0], y + a[1], z + a[2], e / 4};
            auto it = made.find(key);
            if (it == made.end()) {
              const double fa = g.at(x + a[0], y + a[1], z + a[2]), fb = g.at(x + b[0], y + b[1], z + b[2]);
              const Vec3 pa = g.point(x + a[0], y + a[1], z + a[2]),
                         pb = g.point(x + b[0], y + b[1], z + b[2]);
              const double s = fa == fb ? 0.5 : std::clamp((iso - fa) / (fb - fa), 0.0, 1.0);
              it = made.emplace(key, static_cast<int>(mesh.vertices.size())).first;
              mesh.vertices.push_back(pa + s * (pb - pa));
            }
            loop.push_back(it->second);
          }
          fan(loop, mesh);
        }
      }
  return mesh;
}

Grid reference_grid(const CsgTree& tree, const Vec3& lo, const Vec3& hi, int n) {
  Grid g;
  g.origin = lo;
  g.spacing = (hi - lo) / static_cast<double>(n - 1);
  g.nx = g.ny = g.nz = n;
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) g.values.push_back(reference_distance(tree, g.point(x, y, z)));
  return g;
}

}  // namespace gfxlab::implicit
