// 10.2 — Explicit integrators: one step of the whole state (the reference solution).
#include "contracts/particles.h"

namespace gfxlab::particles {

namespace {

/// y + s dy, component by component, for the positions and the velocities.
State advanced(const State& y, double s, const State& dy) {
  State out = y;
  for (std::size_t i = 0; i < y.x.size(); ++i) {
    out.x[i] += s * dy.x[i];
    out.v[i] += s * dy.v[i];
  }
  return out;
}

/// F(y) = (v, a(x, v)).
State derivative(const Acceleration& acceleration, const State& y) {
  State dy;
  dy.x = y.v;
  acceleration(y, dy.v);
  return dy;
}

}  // namespace

void explicit_euler_step(const Acceleration& acceleration, State& state, double h) {
  state = advanced(state, h, derivative(acceleration, state));
}

void symplectic_euler_step(const Acceleration& acceleration, State& state, double h) {
  std::vector<Vec3> a;
  acceleration(state, a);
  for (std::size_t i = 0; i < state.x.size(); ++i) {
    state.v[i] += h * a[i];
    state.x[i] += h * state.v[i];
  }
}

void velocity_verlet_step(const Acceleration& acceleration, State& state, double h) {
  std::vector<Vec3> a;
  acceleration(state, a);
  for (std::size_t i = 0; i < state.x.size(); ++i) {
    state.v[i] += 0.5 * h * a[i];  // v_half
    state.x[i] += h * state.v[i];
  }
  acceleration(state, a);  // at (x', v_half)
  for (std::size_t i = 0; i < state.x.size(); ++i) state.v[i] += 0.5 * h * a[i];
}

void rk4_step(const Acceleration& acceleration, State& state, double h) {
  const State k1 = derivative(acceleration, state);
  const State k2 = derivative(acceleration, advanced(state, h / 2, k1));
  const State k3 = derivative(acceleration, advanced(state, h / 2, k2));
  const State k4 = derivative(acceleration, advanced(state, h, k3));
  for (std::size_t i = 0; i < state.x.size(); ++i) {
    state.x[i] += h / 6 * (k1.x[i] + 2.0 * k2.x[i] + 2.0 * k3.x[i] + k4.x[i]);
    state.v[i] += h / 6 * (k1.v[i] + 2.0 * k2.v[i] + 2.0 * k3.v[i] + k4.v[i]);
  }
}

}  // namespace gfxlab::particles
