// 10.4 — Collisions with planes and spheres: restitution, Coulomb friction, no tunnelling (the
// reference solution).
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "contracts/particles.h"

namespace gfxlab::particles {

namespace {

/// Where a path first meets a collider's surface, and the outward normal there.
struct Contact {
  bool found = false;
  Vec3 point{0.0};
  Vec3 normal{0.0, 1.0, 0.0};
};

/// The signed distance of p from the collider's surface (negative inside).
double signed_distance(const Collider& c, Vec3 p) {
  if (c.shape == Collider::Shape::Plane) return glm::dot(p - c.point, c.normal);
  return glm::length(p - c.point) - c.radius;
}

/// The outward normal of a sphere at p (its "up" at the centre itself).
Vec3 sphere_normal(const Collider& c, Vec3 p) {
  const Vec3 d = p - c.point;
  const double l = glm::length(d);
  return l > 0.0 ? d / l : Vec3(0.0, 1.0, 0.0);
}

/// The contact of the path from p0 to p1 with a plane.
Contact plane_contact(const Collider& c, Vec3 p0, Vec3 p1) {
  const double d1 = signed_distance(c, p1);
  if (!(d1 < 0.0)) return {};
  const double d0 = signed_distance(c, p0);
  if (d0 < 0.0) return {true, p1 - d1 * c.normal, c.normal};  // started inside: the nearest point
  const double s = d0 / (d0 - d1);
  return {true, p0 + s * (p1 - p0), c.normal};
}

/// The contact of the path from p0 to p1 with a sphere: the entering root of |p0 + s (p1 - p0) - c| = r
/// in [0, 1], also when p1 is outside again (the path passed through).
Contact sphere_contact(const Collider& c, Vec3 p0, Vec3 p1) {
  if (signed_distance(c, p0) < 0.0) {
    if (!(signed_distance(c, p1) < 0.0)) return {};
    const Vec3 n = sphere_normal(c, p1);
    return {true, c.point + c.radius * n, n};
  }
  const Vec3 d = p1 - p0, oc = p0 - c.point;
  const double a = glm::dot(d, d);
  if (!(a > 0.0)) return {};
  const double b = glm::dot(oc, d);
  const Vec3 closest = oc - (b / a) * d;
  const double discriminant = a * (c.radius * c.radius - glm::dot(closest, closest));
  if (!(discriminant >= 0.0) || b > 0.0) return {};  // misses, or moves away
  const double q = -(b - std::sqrt(discriminant));   // b <= 0: no cancellation
  const double s = (glm::dot(oc, oc) - c.radius * c.radius) / q;
  if (!(s >= 0.0 && s <= 1.0)) return {};
  const Vec3 point = p0 + s * d;
  return {true, point, sphere_normal(c, point)};
}

/// The velocity after a contact with normal n: the normal part reversed times e, the tangential part
/// shortened by Coulomb friction.
Vec3 respond(Vec3 v, Vec3 n, double restitution, double friction) {
  const double vn = glm::dot(v, n);
  if (!(vn < 0.0)) return v;
  const Vec3 vt = v - vn * n;
  const double vt_length = glm::length(vt);
  const double slowed = std::max(0.0, vt_length - friction * (1.0 + restitution) * -vn);
  const Vec3 tangential = vt_length > 0.0 ? vt * (slowed / vt_length) : Vec3(0.0);
  return tangential - restitution * vn * n;
}

}  // namespace

void resolve_collisions(const std::vector<Collider>& colliders, const System& system,
                        const std::vector<Vec3>& previous, State& state) {
  for (const Collider& c : colliders)
    for (std::size_t i = 0; i < state.x.size(); ++i) {
      if (!system.pinned.empty() && system.pinned[i]) continue;
      const Contact contact = c.shape == Collider::Shape::Plane ? plane_contact(c, previous[i], state.x[i])
                                                                : sphere_contact(c, previous[i], state.x[i]);
      if (!contact.found) continue;
      state.x[i] = contact.point;
      state.v[i] = respond(state.v[i], contact.normal, c.restitution, c.friction);
    }
}

}  // namespace gfxlab::particles
