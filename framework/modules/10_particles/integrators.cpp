// Module 10's integrators' orders and stages, and the energy (integrators.h).
#include "modules/10_particles/integrators.h"

#include <array>

#include <glm/geometric.hpp>

namespace gfxlab::particles {

int expected_order(Integrator integrator) {
  constexpr std::array<int, 5> orders = {1, 1, 2, 4, 1};
  return orders[static_cast<std::size_t>(integrator)];
}

int gl_stages(Integrator integrator) {
  constexpr std::array<int, 5> stages = {1, 1, 2, 4, 0};
  return stages[static_cast<std::size_t>(integrator)];
}

double energy(const System& system, const State& state) {
  double e = 0.0;
  for (std::size_t i = 0; i < state.x.size(); ++i)
    e += 0.5 * system.mass[i] * glm::dot(state.v[i], state.v[i]) -
         system.mass[i] * glm::dot(system.gravity, state.x[i]);
  for (const Spring& s : system.springs) {
    const double stretch =
        glm::length(state.x[static_cast<std::size_t>(s.b)] - state.x[static_cast<std::size_t>(s.a)]) -
        s.rest_length;
    e += 0.5 * s.stiffness * stretch * stretch;
  }
  return e;
}

}  // namespace gfxlab::particles
