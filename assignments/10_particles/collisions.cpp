// 10.4 — Collisions with planes and spheres: restitution, Coulomb friction, no tunnelling. Your
// code goes here; see framework/contracts/particles.h for the contract.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "contracts/particles.h"

namespace gfxlab::particles {

namespace {
// Put helper functions here, inside this anonymous namespace.
}  // namespace

void resolve_collisions(const std::vector<Collider>& colliders, const System& system,
                        const std::vector<Vec3>& previous, State& state) {
  // TODO(10.4): for each collider and free particle, find where the path previous[i] -> x[i] first
  // meets the surface (a sphere also when the path passes through), put the particle there, and
  // reflect the normal velocity with restitution and slow the tangential one by Coulomb friction.
  (void)colliders, (void)system, (void)previous, (void)state;
}

}  // namespace gfxlab::particles
