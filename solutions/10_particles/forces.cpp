// 10.1 — Forces: gravity, linear drag and damped springs (the reference solution).
#include <glm/geometric.hpp>

#include "contracts/particles.h"

namespace gfxlab::particles {

Vec3 spring_force(const Spring& spring, Vec3 xa, Vec3 xb, Vec3 va, Vec3 vb) {
  const Vec3 d = xb - xa;
  const double l = glm::length(d);
  if (!(l > kCoincident)) return Vec3(0.0);  // coincident ends: no direction, no force
  const Vec3 u = d / l;
  const double elastic = spring.stiffness * (l - spring.rest_length);
  const double damping = spring.damping * glm::dot(vb - va, u);
  return (elastic + damping) * u;
}

void accumulate_forces(const System& system, const State& state, std::vector<Vec3>& forces) {
  forces.assign(system.mass.size(), Vec3(0.0));
  for (std::size_t i = 0; i < forces.size(); ++i)
    forces[i] = system.mass[i] * system.gravity - system.drag * state.v[i];
  for (const Spring& s : system.springs) {
    const auto a = static_cast<std::size_t>(s.a), b = static_cast<std::size_t>(s.b);
    const Vec3 f = spring_force(s, state.x[a], state.x[b], state.v[a], state.v[b]);
    forces[a] += f;
    forces[b] -= f;
  }
}

}  // namespace gfxlab::particles
