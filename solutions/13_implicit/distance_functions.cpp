// 13.1 — Signed distance functions: the five shapes, a placed primitive, its analytic gradient and
// the gradient by central differences. Your code goes here; see framework/contracts/implicit.h for
// the contract.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "contracts/implicit.h"

namespace gfxlab::implicit {

namespace {

/// The nearest point of segment a b to p, as the parameter h in [0, 1].
double segment_parameter(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double length2 = glm::dot(ab, ab);
  return length2 > 0 ? std::clamp(glm::dot(p - a, ab) / length2, 0.0, 1.0) : 0.0;
}

/// -1 for a negative number, +1 otherwise.
double sign_of(double v) {
  return v < 0 ? -1.0 : 1.0;
}

}  // namespace

double sphere_distance(const Vec3& p, double radius) {
  return glm::length(p) - radius;
}

double box_distance(const Vec3& p, const Vec3& half_size) {
  const Vec3 q = glm::abs(p) - half_size;
  return glm::length(glm::max(q, Vec3(0.0))) + std::min(std::max(q.x, std::max(q.y, q.z)), 0.0);
}

double torus_distance(const Vec3& p, double major, double minor) {
  const double ring = std::hypot(p.x, p.z) - major;
  return std::hypot(ring, p.y) - minor;
}

double plane_distance(const Vec3& p, const Vec3& normal, double offset) {
  return glm::dot(p, normal) - offset;
}

double capsule_distance(const Vec3& p, const Vec3& a, const Vec3& b, double radius) {
  const double h = segment_parameter(p, a, b);
  return glm::length(p - a - h * (b - a)) - radius;
}

double primitive_distance(const Primitive& primitive, const Vec3& p) {
  Vec3 q = p - primitive.center;
  if (primitive.twist != 0) q = twisted(q, primitive.twist);
  double d = 0;
  switch (primitive.shape) {
    case Shape::Sphere:
      d = sphere_distance(q, primitive.radius);
      break;
    case Shape::Box:
      d = box_distance(q, primitive.half_size);
      break;
    case Shape::Torus:
      d = torus_distance(q, primitive.radius, primitive.minor);
      break;
    case Shape::Plane:
      d = plane_distance(q, primitive.normal, primitive.radius);
      break;
    case Shape::Capsule:
      d = capsule_distance(q, primitive.end_a, primitive.end_b, primitive.radius);
      break;
  }
  if (primitive.displace != 0) d += displacement(q, primitive.displace, primitive.frequency);
  return d;
}

Vec3 primitive_gradient(const Primitive& primitive, const Vec3& p) {
  const Vec3 q = p - primitive.center;
  switch (primitive.shape) {
    case Shape::Sphere: {
      const double length = glm::length(q);
      return length > 0 ? q / length : Vec3(0, 1, 0);
    }
    case Shape::Box: {
      const Vec3 d = glm::abs(q) - primitive.half_size;
      const Vec3 signs(sign_of(q.x), sign_of(q.y), sign_of(q.z));
      const Vec3 outside = glm::max(d, Vec3(0.0));
      const double length = glm::length(outside);
      if (length > 0) return signs * outside / length;
      const int axis = d.x >= d.y && d.x >= d.z ? 0 : (d.y >= d.z ? 1 : 2);
      Vec3 g(0.0);
      g[axis] = signs[axis];
      return g;
    }
    case Shape::Torus: {
      const double radial = std::hypot(q.x, q.z);
      const double wx = radial > 0 ? q.x / radial : 1.0, wz = radial > 0 ? q.z / radial : 0.0;
      const double rx = radial - primitive.radius, ry = q.y, length = std::hypot(rx, ry);
      if (!(length > 0)) return Vec3(wx, 0.0, wz);
      return Vec3(wx * rx, ry, wz * rx) / length;
    }
    case Shape::Plane:
      return primitive.normal;
    case Shape::Capsule: {
      const double h = segment_parameter(q, primitive.end_a, primitive.end_b);
      const Vec3 away = q - primitive.end_a - h * (primitive.end_b - primitive.end_a);
      const double length = glm::length(away);
      return length > 0 ? away / length : Vec3(0, 1, 0);
    }
  }
  return Vec3(0.0);
}

Vec3 central_difference_gradient(const Sdf& f, const Vec3& p, double h) {
  Vec3 g(0.0);
  for (int k = 0; k < 3; ++k) {
    Vec3 step(0.0);
    step[k] = h;
    const double plus = f(p + step);
    const double minus = f(p - step);
    g[k] = (plus - minus) / (2.0 * h);
  }
  return g;
}

}  // namespace gfxlab::implicit
