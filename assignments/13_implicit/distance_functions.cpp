// 13.1 — Signed distance functions: the five shapes, a placed primitive, its analytic gradient and
// the gradient by central differences. Your code goes here; see framework/contracts/implicit.h for
// the contract.
#include "contracts/implicit.h"

namespace gfxlab::implicit {

namespace {
// Put helper functions here, inside this anonymous namespace.
}  // namespace

double sphere_distance(const Vec3& p, double radius) {
  // TODO(13.1): |p| - radius.
  (void)p, (void)radius;
  return 0.0;
}

double box_distance(const Vec3& p, const Vec3& half_size) {
  // TODO(13.1): q = |p| - half_size per axis; |max(q, 0)| + min(max(q.x, q.y, q.z), 0).
  (void)p, (void)half_size;
  return 0.0;
}

double torus_distance(const Vec3& p, double major, double minor) {
  // TODO(13.1): the distance to the ring |p.xz| = major in y = 0, minus minor.
  (void)p, (void)major, (void)minor;
  return 0.0;
}

double plane_distance(const Vec3& p, const Vec3& normal, double offset) {
  // TODO(13.1): dot(p, normal) - offset.
  (void)p, (void)normal, (void)offset;
  return 0.0;
}

double capsule_distance(const Vec3& p, const Vec3& a, const Vec3& b, double radius) {
  // TODO(13.1): the distance to the nearest point of segment a b (h clamped to [0, 1], 0 when
  // a = b), minus radius.
  (void)p, (void)a, (void)b, (void)radius;
  return 0.0;
}

double primitive_distance(const Primitive& primitive, const Vec3& p) {
  // TODO(13.1): q = p - center, twisted when twist != 0; the shape's function at q (a switch on
  // primitive.shape), plus displacement(q, ...) when displace != 0.
  (void)primitive, (void)p;
  return 0.0;
}

Vec3 primitive_gradient(const Primitive& primitive, const Vec3& p) {
  // TODO(13.1): the unit gradient of the plain shape at p, with the contract's choice at its
  // centre, axis, segment and ties.
  (void)primitive, (void)p;
  return Vec3(0.0);
}

Vec3 central_difference_gradient(const Sdf& f, const Vec3& p, double h) {
  // TODO(13.1): (f(p + h e_k) - f(p - h e_k)) / (2 h) for k = x, y, z: six evaluations.
  (void)f, (void)p, (void)h;
  return Vec3(0.0);
}

}  // namespace gfxlab::implicit
