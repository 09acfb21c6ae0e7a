#pragma once
// Module 10's integrators as the simulation, the GL version, the sweep and the checks name them, and
// the energy both versions plot: the lecture's facts about each integrator, no reference of a task.

#include <optional>
#include <string>

#include "contracts/particles.h"
#include "core/enum_names.h"

namespace gfxlab::particles {

/// The integrators, in the order of the `integrator` parameter and of the GL version's u_integrator.
enum class Integrator {
  ExplicitEuler = 0,
  SymplecticEuler = 1,
  VelocityVerlet = 2,
  Rk4 = 3,
  BackwardEuler = 4
};

/// The integrators' names, in the enum's order (the `integrator` parameter's choices).
inline constexpr EnumName<Integrator> kIntegratorNames[] = {{Integrator::ExplicitEuler, "explicit_euler"},
                                                            {Integrator::SymplecticEuler, "symplectic_euler"},
                                                            {Integrator::VelocityVerlet, "velocity_verlet"},
                                                            {Integrator::Rk4, "rk4"},
                                                            {Integrator::BackwardEuler, "backward_euler"}};
static_assert(one_to_one(kIntegratorNames));

/// "explicit_euler", "symplectic_euler", "velocity_verlet", "rk4", "backward_euler" (kIntegratorNames).
inline const char* integrator_name(Integrator integrator) {
  return name_of(kIntegratorNames, integrator);
}

/// The integrator named `name`, or nothing (kIntegratorNames).
inline std::optional<Integrator> parse_integrator(const std::string& name) {
  return parse_name(kIntegratorNames, name);
}

/// The order of accuracy the lecture states: 1, 1, 2, 4, 1.
int expected_order(Integrator integrator);

/// Draws of the GL version for one step (1, 1, 2, 4; 0 for backward Euler: CPU only).
int gl_stages(Integrator integrator);

/// The total energy: kinetic, gravitational (-m g.x) and elastic (k (l - L)^2 / 2 a spring).
double energy(const System& system, const State& state);

}  // namespace gfxlab::particles
