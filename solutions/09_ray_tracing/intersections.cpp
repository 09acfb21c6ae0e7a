// 09.2 — Ray-plane, ray-sphere (the stable quadratic) and ray-triangle (Möller-Trumbore, and the
// watertight test of Woop, Benthin and Wald).
#include <algorithm>
#include <cmath>
#include <utility>

#include <glm/geometric.hpp>

#include "contracts/ray_tracing.h"

namespace gfxlab::ray_tracing {

namespace {

/// Whether t lies in the ray's open interval (false for NaN).
bool in_range(const Ray& ray, float t) {
  return t > ray.t_min && t < ray.t_max;
}

TriangleHit miss() {
  return {};
}

TriangleHit hit_at(float t, float b1, float b2) {
  return {true, t, b1, b2};
}

}  // namespace

float intersect_plane(const Ray& ray, glm::vec3 point, glm::vec3 normal) {
  const float d_dot_n = glm::dot(ray.direction, normal);
  const float limit = 1e-12f * glm::length(ray.direction) * glm::length(normal);
  if (!(std::abs(d_dot_n) > limit)) return kInfinity;  // parallel (or NaN)
  const float t = glm::dot(point - ray.origin, normal) / d_dot_n;
  return in_range(ray, t) ? t : kInfinity;
}

float intersect_sphere(const Ray& ray, glm::vec3 center, float radius) {
  const glm::vec3 d = ray.direction;
  const glm::vec3 oc = ray.origin - center;
  const float a = glm::dot(d, d);
  if (!(a > 0.0f) || !(radius > 0.0f)) return kInfinity;
  const float b = glm::dot(d, oc);
  const float c = glm::dot(oc, oc) - radius * radius;
  const glm::vec3 l = oc - (b / a) * d;  // from the centre to the point of the line nearest it
  const float discriminant = a * (radius * radius - glm::dot(l, l));
  if (!(discriminant >= 0.0f)) return kInfinity;
  const float q = -(b + std::copysign(std::sqrt(discriminant), b));
  float t0 = q / a, t1 = q != 0.0f ? c / q : t0;
  if (t0 > t1) std::swap(t0, t1);
  if (in_range(ray, t0)) return t0;
  return in_range(ray, t1) ? t1 : kInfinity;
}

TriangleHit intersect_triangle(const Ray& ray, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  const glm::vec3 e1 = b - a, e2 = c - a;
  const glm::vec3 p = glm::cross(ray.direction, e2);
  const float det = glm::dot(e1, p);
  if (!(std::abs(det) > 1e-12f)) return miss();  // parallel, degenerate or NaN
  const float inverse = 1.0f / det;
  const glm::vec3 s = ray.origin - a;
  const float b1 = glm::dot(s, p) * inverse;
  if (!(b1 >= 0.0f && b1 <= 1.0f)) return miss();
  const glm::vec3 q = glm::cross(s, e1);
  const float b2 = glm::dot(ray.direction, q) * inverse;
  if (!(b2 >= 0.0f && b1 + b2 <= 1.0f)) return miss();
  const float t = glm::dot(e2, q) * inverse;
  return in_range(ray, t) ? hit_at(t, b1, b2) : miss();
}

namespace {

/// The axis along which |d| is largest (ties to the lower axis).
int dominant_axis(glm::vec3 d) {
  const glm::vec3 m = glm::abs(d);
  if (m.x >= m.y && m.x >= m.z) return 0;
  return m.y >= m.z ? 1 : 2;
}

/// The 2D edge function x1 y2 - y1 x2 of two sheared corners, in double when it rounds to 0.
float edge(float x1, float y1, float x2, float y2) {
  const float e = x1 * y2 - y1 * x2;
  if (e != 0.0f) return e;
  return static_cast<float>(static_cast<double>(x1) * y2 - static_cast<double>(y1) * x2);
}

}  // namespace

TriangleHit intersect_triangle_watertight(const Ray& ray, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  const glm::vec3 d = ray.direction;
  if (!(glm::dot(d, d) > 0.0f)) return miss();  // zero or NaN direction
  const int kz = dominant_axis(d);
  int kx = (kz + 1) % 3, ky = (kx + 1) % 3;
  if (d[kz] < 0.0f) std::swap(kx, ky);  // keep the winding
  const float sx = d[kx] / d[kz], sy = d[ky] / d[kz], sz = 1.0f / d[kz];
  const glm::vec3 A = a - ray.origin, B = b - ray.origin, C = c - ray.origin;
  // Shear and scale so the ray runs along +z through the origin of the (x, y) plane.
  const float ax = A[kx] - sx * A[kz], ay = A[ky] - sy * A[kz];
  const float bx = B[kx] - sx * B[kz], by = B[ky] - sy * B[kz];
  const float cx = C[kx] - sx * C[kz], cy = C[ky] - sy * C[kz];
  const float u = edge(cx, cy, bx, by);  // the weight of a
  const float v = edge(ax, ay, cx, cy);  // of b
  const float w = edge(bx, by, ax, ay);  // of c
  if ((u < 0.0f || v < 0.0f || w < 0.0f) && (u > 0.0f || v > 0.0f || w > 0.0f)) return miss();
  const float det = u + v + w;
  if (!(det != 0.0f) || !std::isfinite(det)) return miss();
  const float t = (u * sz * A[kz] + v * sz * B[kz] + w * sz * C[kz]) / det;
  return in_range(ray, t) ? hit_at(t, v / det, w / det) : miss();
}

}  // namespace gfxlab::ray_tracing
