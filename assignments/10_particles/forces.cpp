// 10.1 — Forces: gravity, linear drag and damped springs. Your code goes here; see
// framework/contracts/particles.h for the contract.
#include <glm/geometric.hpp>

#include "contracts/particles.h"

namespace gfxlab::particles {

namespace {
// Put helper functions here, inside this anonymous namespace.
}  // namespace

Vec3 spring_force(const Spring& spring, Vec3 xa, Vec3 xb, Vec3 va, Vec3 vb) {
  // TODO(10.1): Hooke's law plus damping along the spring, zero when the ends are closer than
  // kCoincident (contracts/particles.h, spring_force).
  (void)spring, (void)xa, (void)xb, (void)va, (void)vb;
  return Vec3(0.0);
}

void accumulate_forces(const System& system, const State& state, std::vector<Vec3>& forces) {
  // TODO(10.1): every particle's m g - b v plus each spring's force on both of its ends.
  (void)state;
  forces.assign(system.mass.size(), Vec3(0.0));
}

}  // namespace gfxlab::particles
