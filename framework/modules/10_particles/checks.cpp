// Module 10's graded checks: which task each tests, its points, what it runs (GFXLAB_RUNS: the
// check runner's side) and what it expects (GFXLAB_EXPECTS: the grader's side); see module_api/check.h.
//
// The grader never links student code, so what it expects comes from the framework's own references
// (truth.h: the forces, the integrators, a dense backward Euler, the collision response, all in
// double). The integrator checks (10.2) run the student's integrators on the framework's
// accelerations, so 10.2 is graded apart from 10.1; the GL checks (10.6) compare the student's
// transform feedback run with the framework's double-precision run of the same integrator.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>

#include <glm/geometric.hpp>

#include "contracts/particles.h"
#include "module_api/check_kinds.h"
#include "module_api/module.h"
#include "modules/10_particles/gl.h"
#include "modules/10_particles/truth.h"

namespace gfxlab::particles {

namespace {

using Values = NamedValues;

Check values_check(const CheckHeader& h, std::function<Values()> compute, Values expected,
                   ValueTolerance tolerance = {1e-9, 1e-9}) {
  return named_values_check(h, std::move(compute), std::move(expected), tolerance);
}

std::string index_text(std::size_t i) {
  return std::string("[").append(std::to_string(i)).append("]");
}

/// Adds name.x / .y / .z of v.
void add_vec(Values& out, const std::string& name, Vec3 v) {
  out.push_back({name + ".x", v.x});
  out.push_back({name + ".y", v.y});
  out.push_back({name + ".z", v.z});
}

/// Every particle's position and velocity, named.
Values state_values(const std::string& name, const State& s) {
  Values out;
  for (std::size_t i = 0; i < s.x.size() && i < s.v.size(); ++i) {
    add_vec(out, name + ".x" + index_text(i), s.x[i]);
    add_vec(out, name + ".v" + index_text(i), s.v[i]);
  }
  return out;
}

// ---- The test systems: the same on both sides.

/// A chain of five particles hanging from a pinned one, with drag, a zero-length spring and a
/// spring whose ends start coincident, moving: the integrators' test system.
System chain_system() {
  System s;
  s.mass = {1.0, 0.5, 0.8, 1.2, 0.3};
  s.pinned = {1, 0, 0, 0, 0};
  s.springs = {{0, 1, 0.5, 120.0, 0.8}, {1, 2, 0.5, 90.0, 0.5}, {2, 3, 0.4, 150.0, 0.0},
               {3, 4, 0.0, 60.0, 0.3},  {1, 3, 0.9, 40.0, 0.2}, {2, 4, 0.3, 30.0, 0.1}};
  s.gravity = {0.0, -9.81, 0.3};
  s.drag = 0.15;
  return s;
}

State chain_state() {
  State s;
  s.x = {{0, 0, 0}, {0.1, -0.6, 0.05}, {0.3, -1.0, -0.1}, {0.2, -1.5, 0.2}, {0.2, -1.5, 0.2}};
  s.v = {{0, 0, 0}, {0.5, 0.1, -0.2}, {-0.3, 0.4, 0.1}, {0.2, -0.1, 0.3}, {-0.4, 0.2, 0.0}};
  return s;
}

/// The integrator checks' force law, given by the check (not 10.1's springs: the check runner holds
/// no reference, issue 29): each particle not pinned is pulled towards its neighbours in the chain
/// (k = 40 per unit of distance, no rest length), damped (c = 0.6 per unit of speed) and falls under
/// gravity, a = (k sum_j (x_j - x_i) - c v_i) / m_i + g.
[[maybe_unused]] void chain_field(const State& state, std::vector<Vec3>& a) {
  static const System system = chain_system();
  const std::size_t n = state.x.size();
  a.assign(n, Vec3(0.0));
  for (std::size_t i = 0; i < n; ++i) {
    if (i < system.pinned.size() && system.pinned[i]) continue;
    Vec3 pull(0.0);
    if (i > 0) pull += state.x[i - 1] - state.x[i];
    if (i + 1 < n) pull += state.x[i + 1] - state.x[i];
    a[i] = (40.0 * pull - 0.6 * state.v[i]) / system.mass[i] + system.gravity;
  }
}

/// The harmonic oscillator's force law: particle 1 pulled towards x = (1, 0, 0) by x'' = -(x - 1)
/// (omega = 1); particle 0 pinned.
[[maybe_unused]] void oscillator_field(const State& state, std::vector<Vec3>& a) {
  a.assign(state.x.size(), Vec3(0.0));
  if (state.x.size() > 1) a[1] = Vec3(1.0, 0.0, 0.0) - state.x[1];
}

#if !defined(GFXLAB_CHECK_RUNNER)
/// `field` as the framework's explicit integrators take it (the grader's side).
ReferenceAcceleration reference_field(void (*field)(const State&, std::vector<Vec3>&)) {
  return [field](const State& state) {
    std::vector<Vec3> a;
    field(state, a);
    return a;
  };
}
#endif

// ---- 10.1

Check spring_force_check(double points) {
  struct Case {
    std::string label;
    Spring spring;
    Vec3 xa, xb, va, vb;
  };
  const std::vector<Case> cases = {
      {"stretched", {0, 1, 1.0, 50.0, 0.0}, {0, 0, 0}, {1.5, 0.4, -0.2}, {}, {}},
      {"compressed, damped", {0, 1, 2.0, 80.0, 3.0}, {1, 1, 1}, {1.2, 0.1, 1.3}, {0.3, 0, 0}, {-0.2, 0.5, 0}},
      {"zero rest length", {0, 1, 0.0, 10.0, 0.5}, {0, 0, 0}, {0.3, -0.4, 0.0}, {0, 1, 0}, {0, 0, 1}},
      {"coincident ends", {0, 1, 1.0, 100.0, 2.0}, {2, 3, 4}, {2, 3, 4}, {1, 0, 0}, {0, 1, 0}},
      {"coincident, zero rest length", {0, 1, 0.0, 100.0, 2.0}, {-1, 0, 5}, {-1, 0, 5}, {0, 0, 0}, {3, 0, 0}},
      {"ends 1e-12 apart", {0, 1, 0.5, 100.0, 0.0}, {0, 0, 0}, {1e-12, 0, 0}, {}, {}},
      {"ends 1e150 apart", {0, 1, 1.0, 1e-200, 0.0}, {0, 0, 0}, {1e150, 0, 0}, {}, {}},
  };
  Values expected;
  GFXLAB_EXPECTS({
    for (const Case& c : cases) {
      System system;
      system.mass = {1, 1};
      system.gravity = Vec3(0.0);
      system.springs = {c.spring};
      add_vec(expected, "spring_force(" + c.label + ")",
              reference_forces(system, {{c.xa, c.xb}, {c.va, c.vb}})[0]);
    }
  });
  return values_check(
      check_header("10.1", points,
                   "spring_force: Hooke plus damping along the spring; coincident ends: zero"),
      GFXLAB_RUNS([cases] {
        Values out;
        for (const Case& c : cases)
          add_vec(out, "spring_force(" + c.label + ")", spring_force(c.spring, c.xa, c.xb, c.va, c.vb));
        return out;
      }),
      expected, {1e-12, 1e-9});
}

Check accumulate_check(double points) {
  Values expected;
  GFXLAB_EXPECTS({
    expected.push_back({"particle count", 5.0});
    const std::vector<Vec3> f = reference_forces(chain_system(), chain_state());
    for (std::size_t i = 0; i < f.size(); ++i) add_vec(expected, "accumulate_forces" + index_text(i), f[i]);
  });
  return values_check(
      check_header("10.1", points,
                   "accumulate_forces: gravity, drag and six springs (one zero-length, one coincident)"),
      GFXLAB_RUNS([] {
        const System system = chain_system();
        std::vector<Vec3> f(2, Vec3(7.0));  // stale contents and the wrong size: to be replaced
        accumulate_forces(system, chain_state(), f);
        Values out;
        out.push_back({"particle count", static_cast<double>(f.size())});
        for (std::size_t i = 0; i < f.size(); ++i) add_vec(out, "accumulate_forces" + index_text(i), f[i]);
        return out;
      }),
      expected, {1e-12, 1e-9});
}

// ---- 10.2

Check one_step_check(Integrator integrator, double points) {
  const std::string name = integrator_name(integrator);
  constexpr int kSteps = 3;
  constexpr double kH = 0.01;
  Values expected;
  GFXLAB_EXPECTS({
    State s = chain_state();
    for (int k = 0; k < kSteps; ++k) reference_explicit_step(integrator, reference_field(chain_field), s, kH);
    expected = state_values(name + " after 3 steps", s);
  });
  return values_check(check_header("10.2", points, name + ": three steps of a damped chain, one end pinned"),
                      GFXLAB_RUNS([integrator, name] {
                        const Acceleration a = chain_field;
                        State s = chain_state();
                        for (int k = 0; k < kSteps; ++k) explicit_step(integrator)(a, s, kH);
                        return state_values(name + " after 3 steps", s);
                      }),
                      expected, {1e-10, 1e-9});
}

/// The harmonic oscillator of the convergence check (oscillator_field), from x = 2 at rest: the
/// error against x(t) = 1 + cos t at t = 2 s.
[[maybe_unused]] double oscillator_error(ExplicitStep step, double h) {
  State s{{Vec3(0.0), Vec3(2.0, 0.0, 0.0)}, {Vec3(0.0), Vec3(0.0)}};
  const Acceleration a = oscillator_field;
  const auto steps = static_cast<int>(std::lround(2.0 / h));
  for (int k = 0; k < steps; ++k) step(a, s, h);
  return std::abs(s.x[1].x - (1.0 + std::cos(2.0)));
}

Check order_check(double points) {
  const std::vector<Integrator> integrators = {Integrator::ExplicitEuler, Integrator::SymplecticEuler,
                                               Integrator::VelocityVerlet, Integrator::Rk4};
  Values expected;
  GFXLAB_EXPECTS({
    for (Integrator i : integrators)
      expected.push_back({std::string("fitted order of ") + integrator_name(i), expected_order(i)});
  });
  return values_check(
      check_header("10.2", points,
                   "convergence orders 1, 1, 2, 4: error at t = 2 s against h = 1/20 .. 1/160"),
      GFXLAB_RUNS([integrators] {
        Values out;
        for (Integrator i : integrators) {
          // The slope of log error against log h over four halvings (least squares).
          double sx = 0, sy = 0, sxx = 0, sxy = 0;
          const int n = 4;
          for (int k = 0; k < n; ++k) {
            const double h = 0.05 / std::ldexp(1.0, k);
            const double x = std::log(h),
                         y = std::log(std::max(oscillator_error(explicit_step(i), h), 1e-300));
            sx += x, sy += y, sxx += x * x, sxy += x * y;
          }
          out.push_back({std::string("fitted order of ") + integrator_name(i),
                         (n * sxy - sx * sy) / (n * sxx - sx * sx)});
        }
        return out;
      }),
      expected, {0.2, 0.0});
}

// ---- 10.3

Check jacobian_check(double points) {
  struct Case {
    std::string label;
    Spring spring;
    Vec3 xa, xb;
  };
  const std::vector<Case> cases = {
      {"stretched", {0, 1, 1.0, 50.0, 2.0}, {0, 0, 0}, {1.5, 0.4, -0.2}},
      {"compressed", {0, 1, 2.0, 80.0, 3.0}, {1, 1, 1}, {1.2, 0.1, 1.3}},
      {"zero rest length", {0, 1, 0.0, 10.0, 0.5}, {0, 0, 0}, {0.3, -0.4, 0.0}},
      {"coincident ends", {0, 1, 1.0, 100.0, 2.0}, {2, 3, 4}, {2, 3, 4}},
  };
  const auto add_matrix = [](Values& out, const std::string& name, const glm::dmat3& m) {
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r)
        out.push_back(
            {name + index_text(static_cast<std::size_t>(r)) + index_text(static_cast<std::size_t>(c)),
             m[c][r]});
  };
  Values expected;
  GFXLAB_EXPECTS({
    for (const Case& c : cases) {
      const SpringJacobian J = reference_spring_jacobian(c.spring, c.xa, c.xb);
      add_matrix(expected, "spring_jacobian(" + c.label + ").dfdx", J.dfdx);
      add_matrix(expected, "spring_jacobian(" + c.label + ").dfdv", J.dfdv);
    }
  });
  return values_check(
      check_header("10.3", points,
                   "spring_jacobian: dfdx with the compressed rule, dfdv; zero when coincident"),
      GFXLAB_RUNS([cases, add_matrix] {
        Values out;
        for (const Case& c : cases) {
          const SpringJacobian J = spring_jacobian(c.spring, c.xa, c.xb, Vec3(0.1, 0, 0), Vec3(0, 0.2, 0));
          add_matrix(out, "spring_jacobian(" + c.label + ").dfdx", J.dfdx);
          add_matrix(out, "spring_jacobian(" + c.label + ").dfdv", J.dfdv);
        }
        return out;
      }),
      expected, {1e-10, 1e-10});
}

/// A symmetric positive definite 3n x 3n matrix (the framework's, fixed): tridiagonal blocks.
[[maybe_unused]] void spd_apply(const std::vector<Vec3>& x, std::vector<Vec3>& y) {
  y.assign(x.size(), Vec3(0.0));
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double d = 4.0 + 0.5 * static_cast<double>(i % 3);
    y[i] += Vec3(d, d + 1.0, d + 2.0) * x[i];
    if (i > 0) y[i] -= x[i - 1];
    if (i + 1 < x.size()) y[i] -= x[i + 1];
  }
}

std::vector<Vec3> cg_rhs() {
  std::vector<Vec3> b;
  for (int i = 0; i < 12; ++i) b.push_back({std::sin(i + 1.0), std::cos(2.0 * i), 0.5 - 0.1 * i});
  return b;
}

Check cg_check(double points) {
  Values expected;
  GFXLAB_EXPECTS({
    // The exact solution by the framework's own sweep: block tridiagonal, component by component.
    const std::vector<Vec3> b = cg_rhs();
    const std::size_t n = b.size();
    for (int k = 0; k < 3; ++k) {
      std::vector<double> diag(n), rhs(n), x(n);
      for (std::size_t i = 0; i < n; ++i) {
        diag[i] = 4.0 + 0.5 * static_cast<double>(i % 3) + k;
        rhs[i] = b[i][k];
      }
      for (std::size_t i = 1; i < n; ++i) {  // Thomas algorithm (off-diagonals -1)
        const double w = -1.0 / diag[i - 1];
        diag[i] -= w * -1.0;
        rhs[i] -= w * rhs[i - 1];
      }
      x[n - 1] = rhs[n - 1] / diag[n - 1];
      for (std::size_t i = n - 1; i-- > 0;) x[i] = (rhs[i] + x[i + 1]) / diag[i];
      for (std::size_t i = 0; i < n; ++i)
        expected.push_back(
            {std::string("x").append(index_text(i)).append(index_text(static_cast<std::size_t>(k))), x[i]});
    }
    expected.push_back({"converged", 1});
    // Three steps of the method from x = 0: its iterate is the best in the Krylov space K_3 (the
    // A-norm of the error least), which no other descent (steepest descent, say) reaches in three.
    const auto dot = [](const std::vector<Vec3>& u, const std::vector<Vec3>& v) {
      double sum = 0.0;
      for (std::size_t i = 0; i < u.size(); ++i) sum += glm::dot(u[i], v[i]);
      return sum;
    };
    std::vector<Vec3> x3(n, Vec3(0.0)), r = b, p = b, Ap;
    double rr = dot(r, r);
    for (int step = 0; step < 3; ++step) {
      spd_apply(p, Ap);
      const double alpha = rr / dot(p, Ap);
      for (std::size_t i = 0; i < n; ++i) x3[i] += alpha * p[i], r[i] -= alpha * Ap[i];
      const double rr_next = dot(r, r);
      for (std::size_t i = 0; i < n; ++i) p[i] = r[i] + (rr_next / rr) * p[i];
      rr = rr_next;
    }
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k)
        expected.push_back({std::string("capped at 3: x")
                                .append(index_text(i))
                                .append(index_text(static_cast<std::size_t>(k))),
                            x3[i][k]});
    expected.push_back({"capped at 3: iterations", 3});
    expected.push_back({"capped at 3: converged", 0});
    expected.push_back({"b = 0: iterations", 0});
    expected.push_back({"b = 0: |x|", 0});
  });
  return values_check(
      check_header("10.3", points, "conjugate_gradient: a 36 x 36 SPD system, the iteration cap, b = 0"),
      GFXLAB_RUNS([] {
        const std::vector<Vec3> b = cg_rhs();
        Values out;
        std::vector<Vec3> x;
        const CgResult r = conjugate_gradient(spd_apply, b, x, {1e-13, 100});
        for (std::size_t i = 0; i < b.size(); ++i)
          for (int k = 0; k < 3; ++k)
            out.push_back(
                {std::string("x").append(index_text(i)).append(index_text(static_cast<std::size_t>(k))),
                 i < x.size() ? x[i][k] : 0.0});
        out.push_back({"converged", r.converged ? 1.0 : 0.0});
        std::vector<Vec3> capped;
        const CgResult c = conjugate_gradient(spd_apply, b, capped, {1e-13, 3});
        for (std::size_t i = 0; i < b.size(); ++i)
          for (int k = 0; k < 3; ++k)
            out.push_back({std::string("capped at 3: x")
                               .append(index_text(i))
                               .append(index_text(static_cast<std::size_t>(k))),
                           i < capped.size() ? capped[i][k] : 0.0});
        out.push_back({"capped at 3: iterations", c.iterations});
        out.push_back({"capped at 3: converged", c.converged ? 1.0 : 0.0});
        std::vector<Vec3> zero(b.size(), Vec3(5.0));
        const CgResult z =
            conjugate_gradient(spd_apply, std::vector<Vec3>(b.size(), Vec3(0.0)), zero, {1e-13, 100});
        double length = 0;
        for (const Vec3& v : zero) length += glm::length(v);
        out.push_back({"b = 0: iterations", z.iterations});
        out.push_back({"b = 0: |x|", length});
        return out;
      }),
      expected, {1e-9, 1e-9});
}

/// A stiff spring: 1e7 N/m on 1 kg at h = 1/60 (omega h = 53), and the damped chain at h = 0.05.
Check backward_euler_check(double points) {
  constexpr int kStiffSteps = 120;
  const auto stiff = [] {
    System s;
    s.mass = {1.0, 1.0};
    s.pinned = {1, 0};
    s.springs = {{0, 1, 1.0, 1e7, 0.0}};
    s.gravity = Vec3(0.0, -9.81, 0.0);
    return s;
  };
  const State stiff_start{{Vec3(0.0), Vec3(1.1, 0.2, 0.0)}, {Vec3(0.0), Vec3(0.0, 0.0, 3.0)}};
  Values expected;
  GFXLAB_EXPECTS({
    State chain = chain_state();
    for (int k = 0; k < 3; ++k) reference_step(Integrator::BackwardEuler, chain_system(), chain, 0.05);
    expected = state_values("chain after 3 steps", chain);
    State s = stiff_start;
    const System system = stiff();
    for (int k = 0; k < kStiffSteps; ++k) reference_step(Integrator::BackwardEuler, system, s, 1.0 / 60.0);
    for (const auto& [name, value] : state_values("stiff spring after 120 steps", s))
      expected.push_back({name, value});
  });
  return values_check(
      check_header("10.3", points,
                   "backward_euler_step: the damped chain, and a 1e7 N/m spring at h = 1/60 (omega h = 53)"),
      GFXLAB_RUNS([stiff, stiff_start] {
        State chain = chain_state();
        const System system = chain_system();
        for (int k = 0; k < 3; ++k) backward_euler_step(system, chain, 0.05, {1e-13, 200});
        Values out = state_values("chain after 3 steps", chain);
        const System spring = stiff();
        State s = stiff_start;
        for (int k = 0; k < kStiffSteps; ++k) backward_euler_step(spring, s, 1.0 / 60.0, {1e-13, 200});
        for (const auto& [name, value] : state_values("stiff spring after 120 steps", s))
          out.push_back({name, value});
        return out;
      }),
      expected, {1e-7, 1e-6});
}

// ---- 10.4

struct CollisionCase {
  std::string label;
  Collider collider;
  Vec3 from, to, v;
  bool pinned = false;
};

std::vector<CollisionCase> collision_cases() {
  Collider ground;
  ground.shape = Collider::Shape::Plane;
  ground.point = {0, -1, 0};
  ground.normal = {0, 1, 0};
  ground.restitution = 0.5;
  ground.friction = 0.2;
  Collider slope = ground;
  slope.normal = glm::normalize(Vec3(0.3, 1.0, -0.2));
  slope.friction = 2.0;
  Collider ball;
  ball.shape = Collider::Shape::Sphere;
  ball.point = {0, 0, 0};
  ball.radius = 0.1;
  ball.restitution = 0.8;
  ball.friction = 0.1;
  return {
      {"plane: falling through", ground, {0.2, -0.5, 0}, {0.4, -1.5, 0.1}, {2, -10, 1}},
      {"plane: friction stops the slide", slope, {0, -0.9, 0}, {1, -1.2, 0}, {10, -1, 0}},
      {"plane: started below", ground, {0, -1.5, 0}, {0.1, -1.4, 0}, {0, 1, 0}},
      {"plane: stays above", ground, {0, 0, 0}, {0, -0.9, 0}, {0, -5, 0}},
      {"sphere: 50 m/s straight through in one step", ball, {-0.5, 0.01, 0}, {0.5, 0.01, 0}, {50, 0, 0}},
      {"sphere: ends inside", ball, {0, 0.3, 0}, {0, 0.05, 0.01}, {0, -2, 0.5}},
      {"sphere: started inside", ball, {0.02, 0.01, 0}, {0.03, 0.02, 0}, {1, 1, 0}},
      {"sphere: passes beside", ball, {-0.5, 0.2, 0}, {0.5, 0.2, 0}, {10, 0, 0}},
      {"sphere: pinned inside", ball, {0, 0, 0.05}, {0, 0, 0.05}, {0, 0, 0}, true},
  };
}

Check collision_check(double points) {
  const std::vector<CollisionCase> cases = collision_cases();
  Values expected;
  GFXLAB_EXPECTS({
    for (const CollisionCase& c : cases) {
      System system;
      system.mass = {1.0};
      system.pinned = {c.pinned ? char{1} : char{0}};
      State s{{c.to}, {c.v}};
      reference_collisions({c.collider}, system, {c.from}, s);
      for (const auto& [name, value] : state_values(c.label, s)) expected.push_back({name, value});
    }
  });
  return values_check(
      check_header("10.4", points,
                   "resolve_collisions: planes and spheres, restitution, friction, no tunnelling"),
      GFXLAB_RUNS([cases] {
        Values out;
        for (const CollisionCase& c : cases) {
          System system;
          system.mass = {1.0};
          system.pinned = {c.pinned ? char{1} : char{0}};
          State s{{c.to}, {c.v}};
          resolve_collisions({c.collider}, system, {c.from}, s);
          for (const auto& [name, value] : state_values(c.label, s)) out.push_back({name, value});
        }
        return out;
      }),
      expected, {1e-12, 1e-9});
}

// ---- 10.5

std::vector<Vec3> rest_grid(int columns, int rows) {
  std::vector<Vec3> rest;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c) rest.push_back({0.25 * c, 0.2 * r + 0.01 * c * c, 0.05 * r * c});
  return rest;
}

/// A spring's name independent of its direction and place in the list.
std::string spring_name(const Spring& s) {
  return "spring " + std::to_string(std::min(s.a, s.b)) + "-" + std::to_string(std::max(s.a, s.b));
}

Check cloth_springs_check(double points) {
  constexpr int kColumns = 5, kRows = 4;
  const ClothSettings settings{1000.0, 500.0, 100.0, 1.5};
  Values expected;
  GFXLAB_EXPECTS({
    const std::vector<Vec3> rest = rest_grid(kColumns, kRows);
    int count = 0;
    const auto add = [&](int a, int b, double k) {
      const Spring s{a, b, glm::length(rest[static_cast<std::size_t>(b)] - rest[static_cast<std::size_t>(a)]),
                     k, settings.damping};
      expected.push_back({spring_name(s) + " stiffness", s.stiffness});
      expected.push_back({spring_name(s) + " rest_length", s.rest_length});
      expected.push_back({spring_name(s) + " damping", s.damping});
      ++count;
    };
    for (int r = 0; r < kRows; ++r)
      for (int c = 0; c < kColumns; ++c) {
        const int i = r * kColumns + c;
        if (c + 1 < kColumns) add(i, i + 1, settings.structural);
        if (r + 1 < kRows) add(i, i + kColumns, settings.structural);
        if (c + 1 < kColumns && r + 1 < kRows) {
          add(i, i + kColumns + 1, settings.shear);
          add(i + 1, i + kColumns, settings.shear);
        }
        if (c + 2 < kColumns) add(i, i + 2, settings.bend);
        if (r + 2 < kRows) add(i, i + 2 * kColumns, settings.bend);
      }
    expected.push_back({"springs in all (each once)", count});
  });
  return values_check(
      check_header("10.5", points, "cloth_springs: structural, shear and bend springs of a 5 x 4 grid"),
      GFXLAB_RUNS([settings] {
        const std::vector<Spring> springs =
            cloth_springs(kColumns, kRows, rest_grid(kColumns, kRows), settings);
        std::map<std::string, int> seen;
        Values out;
        for (const Spring& s : springs) {
          if (++seen[spring_name(s)] > 1) continue;
          out.push_back({spring_name(s) + " stiffness", s.stiffness});
          out.push_back({spring_name(s) + " rest_length", s.rest_length});
          out.push_back({spring_name(s) + " damping", s.damping});
        }
        out.push_back(
            {"springs in all (each once)", seen.size() == springs.size() ? double(springs.size()) : -1.0});
        return out;
      }),
      expected, {1e-12, 1e-9});
}

Check normals_check(double points) {
  constexpr int kColumns = 4, kRows = 3;
  const auto bent = [] {
    std::vector<Vec3> x = rest_grid(kColumns, kRows);
    for (Vec3& p : x) p.z += 0.3 * std::sin(3.0 * p.x) + 0.2 * p.y * p.y;
    x[5] = x[6];  // one collapsed edge
    return x;
  };
  const std::vector<Vec3> flat_line = [] {
    std::vector<Vec3> x;
    for (int i = 0; i < kColumns * kRows; ++i) x.push_back({0.1 * i, 0.0, 0.0});  // every triangle degenerate
    return x;
  }();
  Values expected;
  GFXLAB_EXPECTS({
    const std::vector<int> triangles = cloth_triangles(kColumns, kRows);
    for (const auto& [label, x] :
         {std::pair{std::string("bent grid"), bent()}, std::pair{std::string("collapsed grid"), flat_line}}) {
      const std::vector<Vec3> normals = reference_vertex_normals(x, triangles);
      for (std::size_t i = 0; i < normals.size(); ++i)
        add_vec(expected, "vertex_normals(" + label + ")" + index_text(i), normals[i]);
    }
  });
  return values_check(
      check_header("10.5", points,
                   "vertex_normals: area-weighted over a bent grid; (0, 0, 1) where all collapse"),
      GFXLAB_RUNS([bent, flat_line] {
        const std::vector<int> triangles = cloth_triangles(kColumns, kRows);
        Values out;
        for (const auto& [label, x] : {std::pair{std::string("bent grid"), bent()},
                                       std::pair{std::string("collapsed grid"), flat_line}}) {
          const std::vector<glm::vec3> n = vertex_normals(x, triangles);
          for (std::size_t i = 0; i < n.size(); ++i)
            add_vec(out, "vertex_normals(" + label + ")" + index_text(i), Vec3(n[i]));
        }
        return out;
      }),
      expected, {2e-6, 0.0});
}

// ---- 10.6

/// The GL test scene: the damped chain over a tilted plane and a sphere in its path.
SimScene gl_scene() {
  SimScene s;
  s.system = chain_system();
  s.start = chain_state();
  s.start.x[4] += Vec3(0.05, 0.02, 0.0);  // float has no direction for ends 1e-9 apart
  SceneCollider plane;
  plane.collider.shape = Collider::Shape::Plane;
  plane.collider.point = {0, -1.6, 0};
  plane.collider.normal = glm::normalize(Vec3(0.2, 1.0, 0.1));
  SceneCollider ball;
  ball.collider.shape = Collider::Shape::Sphere;
  ball.collider.point = {0.4, -1.3, 0.1};
  ball.collider.radius = 0.15;
  ball.collider.restitution = 0.7;
  s.colliders = {plane, ball};
  s.h = 0.005;
  s.end_time = 1.0;
  return s;
}

Check gl_run_check(Integrator integrator, double points) {
  const std::string name = integrator_name(integrator);
  constexpr long long kSteps = 60;
  Values expected;
  GFXLAB_EXPECTS({
    const SimScene scene = gl_scene();
    const std::vector<Collider> colliders = scene.contract_colliders();
    State s = scene.start;
    for (long long k = 0; k < kSteps; ++k) {
      const std::vector<Vec3> previous = s.x;
      reference_step(integrator, scene.system, s, scene.h);
      reference_collisions(colliders, scene.system, previous, s);
    }
    expected = state_values("gl " + name + " after 60 steps", s);
  });
  Check check = named_values_check(
      check_header("10.6", points, "GL " + name + ": 60 steps by transform feedback, against double"), "gl",
      GFXLAB_RUNS([integrator, name](ProduceContext& context) {
        const SimScene scene = gl_scene();
        const Trajectory run = run_gl(scene, integrator, scene.h, kSteps, nullptr, context.gl(),
                                      context.module().info().folder());
        return state_values("gl " + name + " after 60 steps", run.state);
      }),
      expected, {2e-4, 0.0});
  return check;
}

/// Module 10's image checks: each version against its golden.
ImageCheckTable image_table(const std::string& folder) {
  return {scenes_folder(folder),
          {2, 0.002},
          {2, 0.01},
          {
              {"10.4",
               5,
               "particles bouncing on a plane and a sphere (cpu)",
               "cpu",
               "bouncing_particles",
               {},
               "bouncing_particles-cpu"},
              {"10.5",
               3,
               "a cloth hung from two pins falls on a sphere (cpu)",
               "cpu",
               "cloth_drape",
               {"integrator=symplectic_euler"},
               "cloth_drape-cpu"},
              {"10.6",
               4,
               "a cloth hung from two pins falls on a sphere (gl)",
               "gl",
               "cloth_drape",
               {"integrator=symplectic_euler"},
               "cloth_drape-gl"},
              {"10.6",
               4,
               "the stiff chain at h / 8: symplectic Euler beside RK4 (gl)",
               "gl",
               "stiff_chain",
               {"integrator=symplectic_euler", "beside=rk4", "h_halvings=3"},
               "stiff_chain-gl"},
          }};
}

/// Module 10's checks (the module in `folder`) in task order.
std::vector<Check> all_checks(const std::string& folder) {
  std::vector<Check> checks = {
      spring_force_check(8),
      accumulate_check(7),
      one_step_check(Integrator::ExplicitEuler, 4),
      one_step_check(Integrator::SymplecticEuler, 4),
      one_step_check(Integrator::VelocityVerlet, 4),
      one_step_check(Integrator::Rk4, 4),
      order_check(4),
      jacobian_check(6),
      cg_check(6),
      backward_euler_check(8),
      collision_check(10),
      cloth_springs_check(4),
      normals_check(3),
      gl_run_check(Integrator::ExplicitEuler, 3),
      gl_run_check(Integrator::SymplecticEuler, 3),
      gl_run_check(Integrator::VelocityVerlet, 3),
      gl_run_check(Integrator::Rk4, 3),
  };
  append(checks, image_checks(image_table(folder)));
  return in_task_order(std::move(checks));
}

}  // namespace

}  // namespace gfxlab::particles

namespace gfxlab {

std::vector<Check> particles_checks(const ModuleName& name) {
  return particles::all_checks(name.folder());
}

}  // namespace gfxlab
