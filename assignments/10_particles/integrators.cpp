// 10.2 — Explicit integrators: one step of the whole state. Your code goes here; see
// framework/contracts/particles.h for the contract.
#include "contracts/particles.h"

namespace gfxlab::particles {

namespace {
// Put helper functions here, inside this anonymous namespace.
}  // namespace

void explicit_euler_step(const Acceleration& acceleration, State& state, double h) {
  // TODO(10.2): x' = x + h v, v' = v + h a(x, v), both from the old state.
  (void)acceleration, (void)state, (void)h;
}

void symplectic_euler_step(const Acceleration& acceleration, State& state, double h) {
  // TODO(10.2): v' = v + h a(x, v), then x' = x + h v' (the new velocity).
  (void)acceleration, (void)state, (void)h;
}

void velocity_verlet_step(const Acceleration& acceleration, State& state, double h) {
  // TODO(10.2): the half-step velocity, the new positions, then the second half step at (x', v_half).
  (void)acceleration, (void)state, (void)h;
}

void rk4_step(const Acceleration& acceleration, State& state, double h) {
  // TODO(10.2): classic RK4 on y = (x, v): four evaluations, weights 1, 2, 2, 1.
  (void)acceleration, (void)state, (void)h;
}

}  // namespace gfxlab::particles
