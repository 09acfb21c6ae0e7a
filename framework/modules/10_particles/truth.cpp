// Module 10's references (truth.h): the lecture's formulas again, in the framework's own code.
#include "modules/10_particles/truth.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "core/errors.h"

namespace gfxlab::particles {

namespace {

bool is_pinned(const System& system, std::size_t i) {
  return i < system.pinned.size() && system.pinned[i];
}

Vec3 force_of(const Spring& s, Vec3 xa, Vec3 xb, Vec3 va, Vec3 vb) {
  const Vec3 d = xb - xa;
  const double l = glm::length(d);
  if (!(l > kCoincident)) return Vec3(0.0);
  const Vec3 u = d / l;
  return (s.stiffness * (l - s.rest_length) + s.damping * glm::dot(vb - va, u)) * u;
}

/// y + s dy over positions and velocities.
State advanced(const State& y, double s, const State& dy) {
  State out = y;
  for (std::size_t i = 0; i < y.x.size(); ++i) {
    out.x[i] += s * dy.x[i];
    out.v[i] += s * dy.v[i];
  }
  return out;
}

/// Solves the symmetric positive definite A x = b in place (A is n x n, row major) by Cholesky;
/// returns false when A is not positive definite.
bool cholesky_solve(std::vector<double>& A, std::vector<double>& b, std::size_t n) {
  for (std::size_t j = 0; j < n; ++j) {
    double d = A[j * n + j];
    for (std::size_t k = 0; k < j; ++k) d -= A[j * n + k] * A[j * n + k];
    if (!(d > 0.0)) return false;
    A[j * n + j] = std::sqrt(d);
    for (std::size_t i = j + 1; i < n; ++i) {
      double s = A[i * n + j];
      for (std::size_t k = 0; k < j; ++k) s -= A[i * n + k] * A[j * n + k];
      A[i * n + j] = s / A[j * n + j];
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < i; ++k) b[i] -= A[i * n + k] * b[k];
    b[i] /= A[i * n + i];
  }
  for (std::size_t i = n; i-- > 0;) {
    for (std::size_t k = i + 1; k < n; ++k) b[i] -= A[k * n + i] * b[k];
    b[i] /= A[i * n + i];
  }
  return true;
}

/// Backward Euler by assembling the 10.3 system (free particles only) and solving it exactly.
void dense_backward_euler(const System& system, State& state, double h) {
  std::vector<std::size_t> row(state.x.size(), 0), free;
  for (std::size_t i = 0; i < state.x.size(); ++i)
    if (!is_pinned(system, i)) {
      row[i] = free.size();
      free.push_back(i);
    }
  const std::size_t n = 3 * free.size();
  std::vector<double> A(n * n, 0.0), b(n, 0.0);
  const std::vector<Vec3> f = reference_forces(system, state);
  for (std::size_t r = 0; r < free.size(); ++r)
    for (int k = 0; k < 3; ++k) {
      A[(3 * r + k) * n + 3 * r + k] = system.mass[free[r]] + h * system.drag;
      b[3 * r + k] = h * f[free[r]][k];
    }
  for (const Spring& s : system.springs) {
    const auto a = static_cast<std::size_t>(s.a), c = static_cast<std::size_t>(s.b);
    const SpringJacobian J = reference_spring_jacobian(s, state.x[a], state.x[c]);
    const glm::dmat3 K = -h * J.dfdv - h * h * J.dfdx;
    const Vec3 hdf = h * h * (J.dfdx * (state.v[a] - state.v[c]));
    const std::array<std::size_t, 2> ends = {a, c};
    for (std::size_t p = 0; p < 2; ++p) {
      if (is_pinned(system, ends[p])) continue;
      for (int k = 0; k < 3; ++k) b[3 * row[ends[p]] + k] += (p == 0 ? 1.0 : -1.0) * hdf[k];
      for (std::size_t q = 0; q < 2; ++q) {
        if (is_pinned(system, ends[q])) continue;
        const double sign = p == q ? 1.0 : -1.0;
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) A[(3 * row[ends[p]] + i) * n + 3 * row[ends[q]] + j] += sign * K[j][i];
      }
    }
  }
  if (!cholesky_solve(A, b, n)) return;
  for (std::size_t r = 0; r < free.size(); ++r) {
    const std::size_t i = free[r];
    state.v[i] += Vec3(b[3 * r], b[3 * r + 1], b[3 * r + 2]);
    state.x[i] += h * state.v[i];
  }
}

double signed_distance(const Collider& c, Vec3 p) {
  if (c.shape == Collider::Shape::Plane) return glm::dot(p - c.point, c.normal);
  return glm::length(p - c.point) - c.radius;
}

Vec3 outward(const Collider& c, Vec3 p) {
  if (c.shape == Collider::Shape::Plane) return c.normal;
  const Vec3 d = p - c.point;
  const double l = glm::length(d);
  return l > 0.0 ? d / l : Vec3(0.0, 1.0, 0.0);
}

/// The path's first contact with the collider (10.4), or false.
bool contact(const Collider& c, Vec3 p0, Vec3 p1, Vec3& point) {
  const double d0 = signed_distance(c, p0), d1 = signed_distance(c, p1);
  if (d0 < 0.0) {
    if (!(d1 < 0.0)) return false;
    point = c.shape == Collider::Shape::Plane ? p1 - d1 * c.normal : c.point + c.radius * outward(c, p1);
    return true;
  }
  if (c.shape == Collider::Shape::Plane) {
    if (!(d1 < 0.0)) return false;
    point = p0 + d0 / (d0 - d1) * (p1 - p0);
    return true;
  }
  const Vec3 d = p1 - p0, oc = p0 - c.point;
  const double a = glm::dot(d, d);
  if (!(a > 0.0)) return false;
  const double b = glm::dot(oc, d);
  const Vec3 closest = oc - (b / a) * d;
  const double disc = a * (c.radius * c.radius - glm::dot(closest, closest));
  if (!(disc >= 0.0) || b > 0.0) return false;
  const double s = (glm::dot(oc, oc) - c.radius * c.radius) / (std::sqrt(disc) - b);
  if (!(s >= 0.0 && s <= 1.0)) return false;
  point = p0 + s * d;
  return true;
}

}  // namespace

std::vector<Vec3> reference_forces(const System& system, const State& state) {
  std::vector<Vec3> f(system.mass.size());
  for (std::size_t i = 0; i < f.size(); ++i)
    f[i] = system.mass[i] * system.gravity - system.drag * state.v[i];
  for (const Spring& s : system.springs) {
    const auto a = static_cast<std::size_t>(s.a), b = static_cast<std::size_t>(s.b);
    const Vec3 fa = force_of(s, state.x[a], state.x[b], state.v[a], state.v[b]);
    f[a] += fa;
    f[b] -= fa;
  }
  return f;
}

std::vector<Vec3> reference_accelerations(const System& system, const State& state) {
  std::vector<Vec3> a = reference_forces(system, state);
  for (std::size_t i = 0; i < a.size(); ++i) a[i] = is_pinned(system, i) ? Vec3(0.0) : a[i] / system.mass[i];
  return a;
}

SpringJacobian reference_spring_jacobian(const Spring& spring, Vec3 xa, Vec3 xb, Vec3 va, Vec3 vb) {
  (void)va, (void)vb;
  const Vec3 d = xb - xa;
  const double l = glm::length(d);
  if (!(l > kCoincident)) return {};
  const glm::dmat3 P = glm::outerProduct(d / l, d / l);
  const double transverse = std::max(0.0, 1.0 - spring.rest_length / l);
  return {-spring.stiffness * (P + transverse * (glm::dmat3(1.0) - P)), -spring.damping * P};
}

void reference_explicit_step(Integrator integrator, const ReferenceAcceleration& acceleration, State& state,
                             double h) {
  const auto derivative_of = [&acceleration](const State& y) { return State{y.v, acceleration(y)}; };
  switch (integrator) {
    case Integrator::ExplicitEuler:
      state = advanced(state, h, derivative_of(state));
      return;
    case Integrator::SymplecticEuler: {
      const std::vector<Vec3> a = acceleration(state);
      for (std::size_t i = 0; i < a.size(); ++i) {
        state.v[i] += h * a[i];
        state.x[i] += h * state.v[i];
      }
      return;
    }
    case Integrator::VelocityVerlet: {
      std::vector<Vec3> a = acceleration(state);
      for (std::size_t i = 0; i < a.size(); ++i) {
        state.v[i] += 0.5 * h * a[i];
        state.x[i] += h * state.v[i];
      }
      a = acceleration(state);
      for (std::size_t i = 0; i < a.size(); ++i) state.v[i] += 0.5 * h * a[i];
      return;
    }
    case Integrator::Rk4: {
      const State k1 = derivative_of(state);
      const State k2 = derivative_of(advanced(state, h / 2, k1));
      const State k3 = derivative_of(advanced(state, h / 2, k2));
      const State k4 = derivative_of(advanced(state, h, k3));
      for (std::size_t i = 0; i < state.x.size(); ++i) {
        state.x[i] += h / 6 * (k1.x[i] + 2.0 * k2.x[i] + 2.0 * k3.x[i] + k4.x[i]);
        state.v[i] += h / 6 * (k1.v[i] + 2.0 * k2.v[i] + 2.0 * k3.v[i] + k4.v[i]);
      }
      return;
    }
    case Integrator::BackwardEuler:
      throw UsageError("reference_explicit_step: backward Euler is not explicit");
  }
}

void reference_step(Integrator integrator, const System& system, State& state, double h) {
  if (integrator == Integrator::BackwardEuler) {
    dense_backward_euler(system, state, h);
    return;
  }
  reference_explicit_step(
      integrator, [&system](const State& y) { return reference_accelerations(system, y); }, state, h);
}

std::vector<Vec3> reference_vertex_normals(const std::vector<Vec3>& x, const std::vector<int>& triangles) {
  std::vector<Vec3> sum(x.size(), Vec3(0.0));
  for (std::size_t t = 0; t + 2 < triangles.size(); t += 3) {
    const auto a = static_cast<std::size_t>(triangles[t]), b = static_cast<std::size_t>(triangles[t + 1]),
               c = static_cast<std::size_t>(triangles[t + 2]);
    const Vec3 face = glm::cross(x[b] - x[a], x[c] - x[a]);
    sum[a] += face, sum[b] += face, sum[c] += face;
  }
  for (Vec3& n : sum) {
    const double l = glm::length(n);
    n = l > 0.0 ? n / l : Vec3(0.0, 0.0, 1.0);
  }
  return sum;
}

namespace {

std::optional<AnalyticMotion> projectile(const System& system, const State& start) {
  if (!system.springs.empty()) return std::nullopt;
  const double b = system.drag;
  return AnalyticMotion{"projectile with drag", [system, start, b](double t) {
                          State s = start;
                          for (std::size_t i = 0; i < s.x.size(); ++i) {
                            if (is_pinned(system, i)) continue;
                            const Vec3 x0 = start.x[i], v0 = start.v[i], g = system.gravity;
                            if (b == 0.0) {
                              s.x[i] = x0 + v0 * t + 0.5 * t * t * g;
                              s.v[i] = v0 + t * g;
                              continue;
                            }
                            const double tau = system.mass[i] / b, decay = std::exp(-t / tau);
                            const Vec3 terminal = tau * g;
                            s.v[i] = terminal + (v0 - terminal) * decay;
                            s.x[i] = x0 + terminal * t + (v0 - terminal) * tau * (1.0 - decay);
                          }
                          return s;
                        }};
}

/// s(t) and s'(t) of m s'' = -k s - c s' from s(0) = s0, s'(0) = w0.
std::array<double, 2> oscillator(double m, double k, double c, double s0, double w0, double t) {
  const double w = std::sqrt(k / m), zeta = c / (2.0 * std::sqrt(k * m));
  if (zeta < 1.0) {
    const double wd = w * std::sqrt(1.0 - zeta * zeta), decay = std::exp(-zeta * w * t);
    const double A = s0, B = (w0 + zeta * w * s0) / wd;
    const double cs = std::cos(wd * t), sn = std::sin(wd * t);
    return {decay * (A * cs + B * sn), decay * ((-zeta * w) * (A * cs + B * sn) + wd * (-A * sn + B * cs))};
  }
  if (zeta == 1.0) {
    const double A = s0, B = w0 + w * s0, decay = std::exp(-w * t);
    return {(A + B * t) * decay, (B - w * (A + B * t)) * decay};
  }
  const double root = std::sqrt(zeta * zeta - 1.0);
  const double r1 = -w * (zeta - root), r2 = -w * (zeta + root);
  const double C1 = (w0 - r2 * s0) / (r1 - r2), C2 = s0 - C1;
  return {C1 * std::exp(r1 * t) + C2 * std::exp(r2 * t),
          r1 * C1 * std::exp(r1 * t) + r2 * C2 * std::exp(r2 * t)};
}

std::optional<AnalyticMotion> spring_oscillator(const System& system, const State& start) {
  if (system.springs.size() != 1 || start.x.size() != 2 || system.drag != 0.0 ||
      glm::dot(system.gravity, system.gravity) != 0.0)
    return std::nullopt;
  const Spring& spring = system.springs.front();
  const auto fixed = static_cast<std::size_t>(is_pinned(system, 0) ? 0 : 1), moving = 1 - fixed;
  if (!is_pinned(system, fixed) || is_pinned(system, moving) || !(spring.stiffness > 0.0))
    return std::nullopt;
  const Vec3 d = start.x[moving] - start.x[fixed];
  const double l = glm::length(d);
  if (!(l > kCoincident)) return std::nullopt;
  const Vec3 u = d / l, v = start.v[moving];
  const double along = glm::dot(v, u);
  if (glm::length(v - along * u) > 1e-12 * (glm::length(v) + 1e-300)) return std::nullopt;
  const double m = system.mass[moving], L = spring.rest_length;
  return AnalyticMotion{spring.damping > 0.0 ? "damped oscillator" : "harmonic oscillator", [=](double t) {
                          const std::array<double, 2> s =
                              oscillator(m, spring.stiffness, spring.damping, l - L, along, t);
                          State out = start;
                          out.x[moving] = start.x[fixed] + (L + s[0]) * u;
                          out.v[moving] = s[1] * u;
                          return out;
                        }};
}

}  // namespace

std::optional<AnalyticMotion> analytic_motion(const System& system, const State& start) {
  if (auto motion = projectile(system, start)) return motion;
  return spring_oscillator(system, start);
}

void reference_collisions(const std::vector<Collider>& colliders, const System& system,
                          const std::vector<Vec3>& previous, State& state) {
  for (const Collider& c : colliders)
    for (std::size_t i = 0; i < state.x.size(); ++i) {
      if (is_pinned(system, i)) continue;
      Vec3 point;
      if (!contact(c, previous[i], state.x[i], point)) continue;
      state.x[i] = point;
      const Vec3 n = outward(c, point);
      const Vec3 v = state.v[i];
      const double vn = glm::dot(v, n);
      if (!(vn < 0.0)) continue;
      const Vec3 vt = v - vn * n;
      const double vt_length = glm::length(vt);
      const double slowed = std::max(0.0, vt_length - c.friction * (1.0 + c.restitution) * -vn);
      state.v[i] = (vt_length > 0.0 ? vt * (slowed / vt_length) : Vec3(0.0)) - c.restitution * vn * n;
    }
}

State reference_trajectory(const System& system, const std::vector<Collider>& colliders, const State& start,
                           double h, double time) {
  State state = start;
  if (!(time > 0.0) || !(h > 0.0)) return state;
  const auto steps = static_cast<long long>(std::ceil(time / h - 1e-9));
  const double step = time / static_cast<double>(steps);
  for (long long n = 0; n < steps; ++n) {
    const std::vector<Vec3> previous = state.x;
    reference_step(Integrator::Rk4, system, state, step);
    if (!colliders.empty()) reference_collisions(colliders, system, previous, state);
  }
  return state;
}

}  // namespace gfxlab::particles
