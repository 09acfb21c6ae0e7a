#pragma once
// Module 10's own references, in double precision, for the grader, the sweep and the tests. They use
// none of the student's code (the grader links none): the forces, the four explicit integrators and
// a dense backward Euler written again here, and the closed-form motions. (The integrators' table and
// the energy, which the simulation uses too, are in integrators.h.)

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "contracts/particles.h"
#include "modules/10_particles/integrators.h"

namespace gfxlab::particles {

/// The framework's forces (as 10.1 states them) and accelerations (pinned: zero).
std::vector<Vec3> reference_forces(const System& system, const State& state);
std::vector<Vec3> reference_accelerations(const System& system, const State& state);

/// The framework's spring Jacobian (as 10.3 states it).
SpringJacobian reference_spring_jacobian(const Spring& spring, Vec3 xa, Vec3 xb, Vec3 va = Vec3(0.0),
                                         Vec3 vb = Vec3(0.0));

/// Accelerations of a state, as the framework's explicit integrators take them.
using ReferenceAcceleration = std::function<std::vector<Vec3>(const State& state)>;

/// One step of an explicit `integrator` by the framework's code on `acceleration` (a check's given
/// force law); throws UsageError for backward Euler.
void reference_explicit_step(Integrator integrator, const ReferenceAcceleration& acceleration, State& state,
                             double h);

/// One step of `integrator` by the framework's code: the explicit ones on reference_accelerations,
/// backward Euler by a dense Cholesky solve of the 10.3 system (exact, no iteration).
void reference_step(Integrator integrator, const System& system, State& state, double h);

/// The framework's vertex normals (as 10.5 states them), in double.
std::vector<Vec3> reference_vertex_normals(const std::vector<Vec3>& x, const std::vector<int>& triangles);

/// A motion the framework knows in closed form, when the system is one of:
///  - particles under gravity and linear drag only (no springs): the projectile with drag;
///  - one free particle on one spring to a pinned one, no gravity, no drag, moving along the spring
///    (velocity parallel to it): the (damped) harmonic oscillator along the spring's line.
/// The closed form holds as long as the spring stays longer than kCoincident (no collider may act:
/// the caller checks that).
struct AnalyticMotion {
  std::string name;  ///< "projectile with drag", "harmonic oscillator", "damped oscillator"
  /// The state at time t.
  std::function<State(double t)> at;
};

/// The closed-form motion of `system` from `start`, or nothing when it is none of the above.
std::optional<AnalyticMotion> analytic_motion(const System& system, const State& start);

/// The state at `time` from `start` by the framework's RK4 in double at step h (the cloth's
/// reference is this at the scene's h / 64), with colliders resolved after each step as 10.4 says.
State reference_trajectory(const System& system, const std::vector<Collider>& colliders, const State& start,
                           double h, double time);

/// The framework's collision response (as 10.4 states it).
void reference_collisions(const std::vector<Collider>& colliders, const System& system,
                          const std::vector<Vec3>& previous, State& state);

}  // namespace gfxlab::particles
