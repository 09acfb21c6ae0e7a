// Module 10 on stiff and extreme cases, with the reference solutions: the five integrators' orders of
// convergence and stability limits on the harmonic oscillator, a stiffness sweep from 1e1 to 1e7 N/m,
// energy drift over 1e5 steps, backward Euler's numerical damping, degenerate springs (coincident
// ends, zero rest length, ends 1e150 apart), stiff backward Euler, a pendulum made of a stiff spring,
// the conjugate-gradient solve, and collisions without tunnelling. The framework's truth.h is the
// independent reference; each test prints what it measured in one line.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <iostream>
#include <limits>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "contracts/particles.h"
#include "modules/10_particles/truth.h"

namespace gfxlab::particles {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

constexpr std::array<Integrator, 5> kIntegrators = {Integrator::ExplicitEuler, Integrator::SymplecticEuler,
                                                    Integrator::VelocityVerlet, Integrator::Rk4,
                                                    Integrator::BackwardEuler};

const CgSettings kTightCg{1e-12, 200};

/// One pinned particle at the origin and a free one of mass 1 kg on a spring of stiffness k and rest
/// length 1 m; no gravity, no drag: omega = sqrt(k).
System oscillator(double k) {
  System system;
  system.mass = {1.0, 1.0};
  system.pinned = {1, 0};
  system.springs = {Spring{0, 1, 1.0, k, 0.0}};
  system.gravity = Vec3(0.0);
  system.drag = 0.0;
  return system;
}

/// The oscillator's start: the free particle at rest, the spring stretched to `length` along x.
State stretched(double length = 1.2) {
  return {{Vec3(0.0), Vec3(length, 0.0, 0.0)}, {Vec3(0.0), Vec3(0.0)}};
}

/// One step of `integrator` by the student's code (the explicit ones through `acceleration`).
void step(Integrator integrator, const System& system, const Acceleration& acceleration, State& state,
          double h) {
  switch (integrator) {
    case Integrator::ExplicitEuler:
      explicit_euler_step(acceleration, state, h);
      return;
    case Integrator::SymplecticEuler:
      symplectic_euler_step(acceleration, state, h);
      return;
    case Integrator::VelocityVerlet:
      velocity_verlet_step(acceleration, state, h);
      return;
    case Integrator::Rk4:
      rk4_step(acceleration, state, h);
      return;
    case Integrator::BackwardEuler:
      backward_euler_step(system, state, h, kTightCg);
      return;
  }
}

/// The oscillator's distance from rest in phase space, sqrt(|x - (1, 0, 0)|^2 + |v / omega|^2): the
/// exact motion keeps it (for every integrator here the discrete orbit is an ellipse or a spiral).
double phase_radius(const State& state, double omega) {
  const Vec3 d = state.x[1] - Vec3(1.0, 0.0, 0.0), u = state.v[1] / omega;
  return std::sqrt(glm::dot(d, d) + glm::dot(u, u));
}

bool finite(Vec3 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool finite(const glm::dmat3& m) {
  return finite(m[0]) && finite(m[1]) && finite(m[2]);
}

bool is_zero(Vec3 v) {
  return v.x == 0.0 && v.y == 0.0 && v.z == 0.0;
}

bool is_zero(const glm::dmat3& m) {
  return is_zero(m[0]) && is_zero(m[1]) && is_zero(m[2]);
}

/// |a - b| over |b| (the absolute difference when b is 0).
double relative(Vec3 a, Vec3 b) {
  const double scale = glm::length(b);
  return glm::length(a - b) / (scale > 0.0 ? scale : 1.0);
}

double relative(const glm::dmat3& a, const glm::dmat3& b) {
  double difference = 0.0, scale = 0.0;
  for (int c = 0; c < 3; ++c) {
    difference = std::max(difference, glm::length(a[c] - b[c]));
    scale = std::max(scale, glm::length(b[c]));
  }
  return difference / (scale > 0.0 ? scale : 1.0);
}

/// The least-squares slope of y against x.
double fitted_slope(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sx += x[i];
    sy += y[i];
    sxx += x[i] * x[i];
    sxy += x[i] * y[i];
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

std::string fixed(double value, int digits) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << value;
  return out.str();
}

std::string scientific(double value, int digits = 2) {
  std::ostringstream out;
  out << std::scientific << std::setprecision(digits) << value;
  return out.str();
}

TEST(ParticlesStability, EachIntegratorConvergesAtItsOrderOnTheHarmonicOscillator) {
  // k = 100 (omega = 10), stretched by 0.2, to T = 1 s at h = 1/100 halved five times. RK4's error at
  // 1/3200 would be 1e-12, near round-off over 3200 steps: it starts at 1/50 and halves four times.
  const System system = oscillator(100.0);
  const Acceleration acceleration = system_acceleration(system);
  const State start = stretched();
  const std::optional<AnalyticMotion> motion = analytic_motion(system, start);
  ASSERT_TRUE(motion.has_value());
  const Vec3 exact = motion->at(1.0).x[1];
  std::string line = "fitted orders (expected 1 1 2 4 1):";
  for (Integrator integrator : kIntegrators) {
    const bool rk4 = integrator == Integrator::Rk4;
    const int coarsest = rk4 ? 50 : 100, halvings = rk4 ? 4 : 5;
    std::vector<double> log_h, log_error;
    double finest_error = 0.0;
    for (int i = 0, steps = coarsest; i <= halvings; ++i, steps *= 2) {
      const double h = 1.0 / steps;
      State state = start;
      for (int n = 0; n < steps; ++n) step(integrator, system, acceleration, state, h);
      finest_error = glm::length(state.x[1] - exact);
      log_h.push_back(std::log(h));
      log_error.push_back(std::log(finest_error));
    }
    EXPECT_GT(finest_error, 1e-11) << integrator_name(integrator) << ": kept well above round-off";
    const double slope = fitted_slope(log_h, log_error);
    EXPECT_NEAR(slope, expected_order(integrator), 0.25) << integrator_name(integrator);
    line.append(" ").append(integrator_name(integrator)).append(" ").append(fixed(slope, 2));
    line.append(" (finest error ").append(scientific(finest_error, 1)).append(")");
  }
  std::cout << line << "\n";
}

/// Whether the oscillator (omega = 1, from a stretch of 0.01 m at rest) stays bounded over 2000 steps
/// at omega h: its phase radius never reaches 1 m (100 times the start) and the largest over the last
/// 200 steps is within 1.05 of the largest over the first 200.
///  - Against the first steps, not the start: a stable integrator's orbit is an ellipse, as eccentric
///    as 1 / sqrt(1 - omega h / 2) for symplectic Euler (45 at omega h = 1.999), so the start point
///    says nothing of its size.
///  - Not from 0.2 m: along its line the spring is linear only while the particle stays on its side of
///    the pinned one (|x - 1| < 1); an orbit that reaches it is no longer linear, and a fast-growing
///    one then settles on a bounded cycle (RK4 at omega h = 3 does) that the windows alone would
///    call stable. From 0.01 m a stable orbit stays under 0.45 m up to omega h = 1.999.
bool stays_bounded(Integrator integrator, double omega_h) {
  const System system = oscillator(1.0);
  const Acceleration acceleration = system_acceleration(system);
  State state = stretched(1.01);
  double first = 0.0, last = 0.0;
  for (int n = 0; n < 2000; ++n) {
    step(integrator, system, acceleration, state, omega_h);
    const double r = phase_radius(state, 1.0);
    if (!(r < 1.0)) return false;  // also not finite
    if (n < 200) first = std::max(first, r);
    if (n >= 1800) last = std::max(last, r);
  }
  return last <= 1.05 * first;
}

TEST(ParticlesStability, EachIntegratorIsStableUpToTheLecturesLimitOfOmegaH) {
  // The grid 0.01, 0.25, 0.5, ..., 4; then bisection to 1e-3 between the last stable and the first
  // unstable grid point (the stable omega h form an interval from 0 for each integrator here).
  std::vector<double> grid = {0.01};
  for (int i = 1; i <= 16; ++i) grid.push_back(0.25 * i);
  std::string line = "stability limits of omega h (theory 0 2 2 2.83 inf):";
  for (Integrator integrator : kIntegrators) {
    std::vector<char> stable;
    for (double omega_h : grid) stable.push_back(stays_bounded(integrator, omega_h) ? 1 : 0);
    const auto first_unstable =
        static_cast<std::size_t>(std::find(stable.begin(), stable.end(), 0) - stable.begin());
    for (std::size_t i = first_unstable; i < grid.size(); ++i)
      EXPECT_FALSE(stable[i]) << integrator_name(integrator) << " stable again at omega h " << grid[i];
    double limit = 0.0;
    if (first_unstable == grid.size()) {
      limit = grid.back();
    } else if (first_unstable > 0) {
      double lo = grid[first_unstable - 1], hi = grid[first_unstable];
      for (int i = 0; i < 20 && hi - lo > 1e-3; ++i) {
        const double mid = 0.5 * (lo + hi);
        (stays_bounded(integrator, mid) ? lo : hi) = mid;
      }
      limit = lo;
    }
    line.append(" ").append(integrator_name(integrator)).append(" ").append(fixed(limit, 3));
    switch (integrator) {
      case Integrator::ExplicitEuler:
        // |amplification| = sqrt(1 + (omega h)^2): at 0.01 the orbit grows by 1.09 over 1800 steps.
        EXPECT_EQ(first_unstable, 0u) << "explicit Euler grows at every omega h tested, 0.01 included";
        break;
      case Integrator::SymplecticEuler:
      case Integrator::VelocityVerlet:
        EXPECT_NEAR(limit, 2.0, 0.03) << integrator_name(integrator);
        break;
      case Integrator::Rk4:
        EXPECT_NEAR(limit, 2.0 * std::sqrt(2.0), 0.03) << integrator_name(integrator);
        break;
      case Integrator::BackwardEuler:
        EXPECT_EQ(first_unstable, grid.size()) << "backward Euler is stable at every omega h";
        EXPECT_TRUE(stays_bounded(integrator, 1000.0)) << "backward Euler at omega h = 1000";
        break;
    }
  }
  std::cout << line << "\n";
}

TEST(ParticlesStability, AStiffnessSweepBlowsUpWhereTheStabilityLimitsSay) {
  // k = 1e1 ... 1e7 N/m on 1 kg (omega = sqrt(k)), h = 1/60 and 1/600, 600 steps from a 0.2 m stretch;
  // bounded: every position finite and |x| < 1e3 m throughout.
  for (double steps_per_second : {60.0, 600.0}) {
    const double h = 1.0 / steps_per_second;
    std::string line = "stiffness sweep k = 1e1..1e7, h = 1/" + fixed(steps_per_second, 0) + " (omega h " +
                       fixed(std::sqrt(10.0) * h, 4) + ".." + fixed(std::sqrt(1e7) * h, 1) +
                       "; B bounded, x blew up):";
    for (Integrator integrator : kIntegrators) {
      line.append(" ").append(integrator_name(integrator)).append(" ");
      for (int decade = 1; decade <= 7; ++decade) {
        const double k = std::pow(10.0, decade), omega_h = std::sqrt(k) * h;
        const System system = oscillator(k);
        const Acceleration acceleration = system_acceleration(system);
        State state = stretched();
        bool bounded = true;
        for (int n = 0; n < 600 && bounded; ++n) {
          step(integrator, system, acceleration, state, h);
          bounded = finite(state.x[1]) && glm::length(state.x[1]) < 1e3;
        }
        line += bounded ? 'B' : 'x';
        const std::string where = std::string(integrator_name(integrator)) + " at k = " + scientific(k, 0) +
                                  ", omega h = " + fixed(omega_h, 4);
        switch (integrator) {
          case Integrator::ExplicitEuler: {
            // The stretch grows by sqrt(1 + (omega h)^2) a step: 0.2 (1 + (omega h)^2)^300 after 600 steps
            // (a factor 10 of margin on either side of 1e3; nothing asserted in between).
            const double predicted = 0.2 * std::pow(1.0 + omega_h * omega_h, 300.0);
            if (omega_h >= 1.0 || predicted > 1e4) {
              EXPECT_FALSE(bounded) << where;
            }
            if (predicted < 1e2) {
              EXPECT_TRUE(bounded) << where;
            }
            break;
          }
          case Integrator::SymplecticEuler:
          case Integrator::VelocityVerlet:
            EXPECT_EQ(bounded, omega_h < 2.0) << where;
            break;
          case Integrator::Rk4:
            EXPECT_EQ(bounded, omega_h < 2.0 * std::sqrt(2.0)) << where;
            break;
          case Integrator::BackwardEuler:
            EXPECT_TRUE(bounded) << where;
            break;
        }
      }
    }
    std::cout << line << "\n";
  }
}

TEST(ParticlesStability, EnergyOverAHundredThousandStepsDriftsOnlyAsEachIntegratorShould) {
  // omega = 10, h = 0.01 (omega h = s = 0.1), E0 = 2 J. Per step, for this linear oscillator: explicit
  // Euler multiplies the energy by 1 + s^2, RK4 by 1 - s^6 / 72 + s^8 / 576, backward Euler by
  // 1 / (1 + s^2); symplectic Euler keeps v^2 + omega^2 x^2 - s omega x v, so E / E0 stays within
  // [1 / (1 + s / 2), 1 / (1 - s / 2)]; velocity Verlet keeps (1 - s^2 / 4) omega^2 x^2 + v^2, so
  // E / E0 stays within [1 - s^2 / 4, 1].
  constexpr int kSteps = 100000;
  const double s = 0.1, h = 0.01;
  const System system = oscillator(100.0);
  const Acceleration acceleration = system_acceleration(system);
  const double e0 = energy(system, stretched());
  for (Integrator integrator : kIntegrators) {
    State state = stretched();
    double largest = 0.0, at_100 = 0.0;
    int doubled_at = 0;
    for (int n = 1; n <= kSteps; ++n) {
      step(integrator, system, acceleration, state, h);
      const double e = energy(system, state);
      if (!std::isfinite(e)) {
        largest = kInf;
        break;
      }
      largest = std::max(largest, std::abs(e - e0) / e0);
      if (n == 100) at_100 = e / e0;
      if (doubled_at == 0 && e > 2.0 * e0) doubled_at = n;
    }
    const double e_end = energy(system, state), change = std::abs(e_end - e0) / e0;
    const std::string name = integrator_name(integrator);
    switch (integrator) {
      case Integrator::ExplicitEuler: {
        const int theory = static_cast<int>(std::ceil(std::log(2.0) / std::log(1.0 + s * s)));
        EXPECT_NEAR(doubled_at, theory, 1) << "the step at which explicit Euler's energy doubles";
        EXPECT_TRUE(!std::isfinite(change) || change > 1.0) << change;
        std::cout << name << ": energy doubled at step " << doubled_at << " (theory " << theory
                  << "), relative change after 1e5 steps " << change << "\n";
        break;
      }
      case Integrator::SymplecticEuler:
        EXPECT_LE(largest, 1.0 / (1.0 - s / 2.0) - 1.0 + 1e-3) << "bounded, no drift";
        EXPECT_GT(largest, 0.01) << "symplectic Euler's energy oscillates by about s / 2";
        std::cout << name << ": relative energy change after 1e5 steps " << scientific(change)
                  << ", largest over the run " << scientific(largest) << " (theory "
                  << scientific(1.0 / (1.0 - s / 2.0) - 1.0) << ")\n";
        break;
      case Integrator::VelocityVerlet:
        EXPECT_LE(largest, s * s / 4.0 + 1e-4) << "bounded, no drift";
        EXPECT_GT(largest, s * s / 8.0) << "velocity Verlet's energy oscillates by about s^2 / 4";
        std::cout << name << ": relative energy change after 1e5 steps " << scientific(change)
                  << ", largest over the run " << scientific(largest) << " (theory "
                  << scientific(s * s / 4.0) << ")\n";
        break;
      case Integrator::Rk4: {
        const double theory = 1.0 - std::pow(1.0 - std::pow(s, 6.0) / 72.0 + std::pow(s, 8.0) / 576.0,
                                             static_cast<double>(kSteps));
        EXPECT_NEAR(change, theory, 0.01 * theory) << "RK4 loses energy slowly, as |R(i s)|^2 says";
        EXPECT_LT(change, 2e-3);
        std::cout << name << ": relative energy change after 1e5 steps " << scientific(change) << " (theory "
                  << scientific(theory) << ")\n";
        break;
      }
      case Integrator::BackwardEuler: {
        const double theory_100 = std::pow(1.0 + s * s, -100.0);
        EXPECT_NEAR(at_100, theory_100, 1e-6 * theory_100) << "the energy left after 100 steps";
        EXPECT_LT(e_end / e0, 1e-2) << "backward Euler damps the undamped oscillator";
        std::cout << name << ": energy left after 100 steps " << fixed(at_100, 6) << " (theory "
                  << fixed(theory_100, 6) << "), after 1e5 steps " << scientific(e_end / e0) << "\n";
        break;
      }
    }
  }
}

TEST(ParticlesStability, BackwardEulerDampsTheUndampedOscillatorByOneOverSqrtOnePlusOmegaHSquared) {
  // omega = 10, h = 0.05: omega h = 0.5. The oscillator is linear along its line, so the one
  // linearised solve is exact and every step shrinks the phase radius by the same factor.
  const double omega_h = 0.5, h = omega_h / 10.0, theory = 1.0 / std::sqrt(1.0 + omega_h * omega_h);
  const System system = oscillator(100.0);
  State state = stretched(), reference = stretched();
  double worst = 0.0, mean_ratio = 0.0, radius = phase_radius(state, 10.0);
  const double start_radius = radius;
  for (int n = 0; n < 20; ++n) {
    const CgResult result = backward_euler_step(system, state, h, kTightCg);
    EXPECT_TRUE(result.converged) << "step " << n;
    reference_step(Integrator::BackwardEuler, system, reference, h);
    EXPECT_LT(relative(state.x[1], reference.x[1]), 1e-12) << "step " << n << " against the dense solve";
    const double next = phase_radius(state, 10.0);
    worst = std::max(worst, std::abs(next / radius - theory));
    radius = next;
  }
  mean_ratio = std::pow(radius / start_radius, 1.0 / 20.0);
  EXPECT_LT(worst, 1e-3);
  EXPECT_NEAR(mean_ratio, theory, 1e-3);
  std::cout << "backward_euler at omega h = 0.5: amplitude ratio per step " << fixed(mean_ratio, 9)
            << " (theory 1/sqrt(1.25) = " << fixed(theory, 9) << "), worst step off by " << scientific(worst)
            << "\n";
}

/// The framework's force of `spring` on its end a (reference_forces on the two ends alone).
Vec3 reference_spring_force(const Spring& spring, Vec3 xa, Vec3 xb, Vec3 va, Vec3 vb) {
  System system;
  system.mass = {1.0, 1.0};
  system.springs = {Spring{0, 1, spring.rest_length, spring.stiffness, spring.damping}};
  system.gravity = Vec3(0.0);
  return reference_forces(system, {{xa, xb}, {va, vb}})[0];
}

TEST(ParticlesStability, CoincidentZeroLengthAndHugeSpringsGiveFiniteForcesAndJacobians) {
  const Spring spring{0, 1, 1.0, 1e4, 5.0}, zero_length{0, 1, 0.0, 1e4, 5.0};
  const Vec3 p(1.0, 2.0, 3.0), va(1.0, -2.0, 0.5), vb(-3.0, 1.0, 2.0);
  const Vec3 within = p + Vec3(5e-10, 0.0, 0.0), beyond = p + Vec3(0.0, 2e-9, 0.0);
  const Vec3 far_a(-5e149, 2e149, -1e149), far_b(5e149, -3e149, 4e149), huge_v(1e150, -1e150, 1e150);
  // Coincident (and closer than kCoincident): exactly zero, elastic and damping alike.
  for (const Spring& s : {spring, zero_length})
    for (Vec3 xb : {p, within}) {
      EXPECT_TRUE(is_zero(spring_force(s, p, xb, va, vb))) << "rest length " << s.rest_length;
      const SpringJacobian J = spring_jacobian(s, p, xb, va, vb);
      EXPECT_TRUE(is_zero(J.dfdx) && is_zero(J.dfdv)) << "rest length " << s.rest_length;
    }
  // Just beyond kCoincident, and 1e150 apart (also at 1e150 m/s): finite, as the framework's.
  struct Case {
    const char* name;
    Vec3 xa, xb, va, vb;
  };
  double worst_force = 0.0, worst_jacobian = 0.0, largest = 0.0;
  for (const Spring& s : {spring, zero_length})
    for (const Case& c : {Case{"2e-9 apart", p, beyond, va, vb}, Case{"1e150 apart", far_a, far_b, va, vb},
                          Case{"1e150 apart at 1e150 m/s", far_a, far_b, huge_v, -huge_v}}) {
      const Vec3 f = spring_force(s, c.xa, c.xb, c.va, c.vb);
      const SpringJacobian J = spring_jacobian(s, c.xa, c.xb, c.va, c.vb);
      const SpringJacobian J_ref = reference_spring_jacobian(s, c.xa, c.xb, c.va, c.vb);
      EXPECT_TRUE(finite(f) && finite(J.dfdx) && finite(J.dfdv))
          << c.name << ", rest length " << s.rest_length;
      const double force_error = relative(f, reference_spring_force(s, c.xa, c.xb, c.va, c.vb));
      const double jacobian_error = std::max(relative(J.dfdx, J_ref.dfdx), relative(J.dfdv, J_ref.dfdv));
      EXPECT_LT(force_error, 1e-12) << c.name << ", rest length " << s.rest_length;
      EXPECT_LT(jacobian_error, 1e-12) << c.name << ", rest length " << s.rest_length;
      worst_force = std::max(worst_force, force_error);
      worst_jacobian = std::max(worst_jacobian, jacobian_error);
      largest = std::max(largest, glm::length(f));
    }
  // A network of them: particles 0, 1 and 2 coincide (2 within kCoincident), 3 and 4 are 1e150 away.
  System system;
  system.mass = {1.0, 2.0, 0.5, 3.0, 1.5};
  system.pinned = {0, 0, 1, 0, 0};
  system.drag = 0.25;
  system.springs = {{0, 1, 1.0, 1e4, 5.0}, {1, 2, 0.0, 1e4, 5.0}, {0, 2, 0.0, 1e6, 1.0},
                    {2, 3, 1.0, 1e4, 5.0}, {3, 4, 0.0, 1e7, 2.0}, {4, 2, 2.0, 1e3, 0.0}};
  const State state{{p, p, within, far_a, far_b}, {va, vb, Vec3(0.0), huge_v, -huge_v}};
  std::vector<Vec3> forces;
  accumulate_forces(system, state, forces);
  ASSERT_EQ(forces.size(), system.mass.size());
  const std::vector<Vec3> reference = reference_forces(system, state);
  double worst_network = 0.0;
  for (std::size_t i = 0; i < forces.size(); ++i) {
    EXPECT_TRUE(finite(forces[i])) << "particle " << i;
    worst_network = std::max(worst_network, relative(forces[i], reference[i]));
  }
  EXPECT_LT(worst_network, 1e-12);
  for (std::size_t i : {std::size_t{0}, std::size_t{1}}) {
    const Vec3 alone = system.mass[i] * system.gravity - system.drag * state.v[i];
    EXPECT_LT(relative(forces[i], alone), 1e-15)
        << "particle " << i << ": its coincident springs add nothing";
  }
  std::cout << "degenerate springs: coincident ends give exactly zero; largest force " << scientific(largest)
            << " N, worst relative difference from truth.h: force " << scientific(worst_force)
            << ", jacobian " << scientific(worst_jacobian) << ", network " << scientific(worst_network)
            << "\n";
}

TEST(ParticlesStability, StiffBackwardEulerStaysBoundedAndNeverGainsEnergy) {
  // k = 1e7 on 1 kg at h = 1/60, 600 steps: omega h = 52.7, far past every explicit limit. First the
  // oscillator (linear along its line: each step divides the energy by 1 + (omega h)^2), then a chain
  // of four 1 kg particles on 0.25 m springs of the same k, pinned at one end, falling from the
  // horizontal under gravity (nonlinear: the springs turn; its energy scale is the 24.5 J it would
  // lose hanging straight down).
  const double h = 1.0 / 60.0;
  const System system = oscillator(1e7);
  State state = stretched(), reference = stretched();
  const double e0 = energy(system, state);
  double e = e0, worst_gain = -kInf, largest = 0.0;
  bool bounded = true;
  for (int n = 0; n < 600; ++n) {
    backward_euler_step(system, state, h, kTightCg);
    if (n == 0) {
      reference_step(Integrator::BackwardEuler, system, reference, h);
      EXPECT_LT(relative(state.x[1], reference.x[1]), 1e-12) << "the first step against the dense solve";
    }
    bounded = bounded && finite(state.x[1]) && finite(state.v[1]);
    largest = std::max(largest, glm::length(state.x[1]));
    const double next = energy(system, state);
    worst_gain = std::max(worst_gain, (next - e) / e0);
    e = next;
  }
  EXPECT_TRUE(bounded);
  EXPECT_LT(largest, 1.2 + 1e-12);
  EXPECT_LE(worst_gain, 1e-9) << "the energy never grows between steps";
  EXPECT_LT(e / e0, 1e-9) << "and is damped away";

  System chain;
  chain.mass.assign(5, 1.0);
  chain.pinned = {1, 0, 0, 0, 0};
  State links;
  for (int i = 0; i < 5; ++i) {
    links.x.push_back(Vec3(0.25 * i, 0.0, 0.0));
    links.v.push_back(Vec3(0.0));
    if (i > 0) chain.springs.push_back(Spring{i - 1, i, 0.25, 1e7, 0.0});
  }
  const double scale = 9.81 * 0.25 * (1 + 2 + 3 + 4);
  double chain_energy = energy(chain, links), chain_gain = -kInf, stretch = 0.0;
  for (int n = 0; n < 600; ++n) {
    backward_euler_step(chain, links, h, kTightCg);
    const double next = energy(chain, links);
    chain_gain = std::max(chain_gain, (next - chain_energy) / scale);
    chain_energy = next;
    for (std::size_t i = 1; i < 5; ++i)
      stretch = std::max(stretch, std::abs(glm::length(links.x[i] - links.x[i - 1]) - 0.25) / 0.25);
  }
  EXPECT_TRUE(finite(links.x[4]));
  // A link turning by h |v| in a step stretches by about (h |v|)^2 / (2 L) before the next solve pulls it
  // back: 0.2% here, in the first steps of the fall.
  EXPECT_LT(stretch, 1e-2) << "the stiff links keep their length";
  EXPECT_LE(chain_gain, 1e-9) << "the chain's energy never grows between steps";
  EXPECT_LT(links.x[4].y, -0.9) << "the chain hangs down";
  std::cout << "stiff backward_euler (omega h = 52.7): oscillator largest |x| " << fixed(largest, 6)
            << " m, largest energy change in a step " << scientific(worst_gain) << " E0, left "
            << scientific(e / e0) << " E0; chain largest change in a step " << scientific(chain_gain)
            << " of 24.5 J, largest stretch " << scientific(stretch)
            << ", tip at y = " << fixed(links.x[4].y, 4) << " m\n";
}

TEST(ParticlesStability, AStiffSpringPendulumSwingsWithThePeriodTwoPiSqrtLOverG) {
  // 1 kg on a spring of k = 1e5 N/m and rest length 1 m, started at rest at 0.05 rad from the vertical
  // at the length gravity stretches it to, L = 1 + m g / k; velocity Verlet at h = 1e-4 s.
  const double g = 9.81, k = 1e5, theta = 0.05, h = 1e-4;
  const double L = 1.0 + g / k, period = 2.0 * kPi * std::sqrt(L / g);
  System system;
  system.mass = {1.0, 1.0};
  system.pinned = {1, 0};
  system.springs = {Spring{0, 1, 1.0, k, 0.0}};
  system.gravity = Vec3(0.0, -g, 0.0);
  const Acceleration acceleration = system_acceleration(system);
  State state{{Vec3(0.0), L * Vec3(std::sin(theta), -std::cos(theta), 0.0)}, {Vec3(0.0), Vec3(0.0)}};
  std::vector<double> crossings;  // the times x = 0, interpolated linearly within the step
  const int steps = static_cast<int>(std::ceil(2.0 * period / h));
  for (int n = 0; n < steps && crossings.size() < 4; ++n) {
    const double before = state.x[1].x;
    velocity_verlet_step(acceleration, state, h);
    const double after = state.x[1].x;
    if ((before > 0.0) != (after > 0.0) && before != after)
      crossings.push_back(h * (n + before / (before - after)));
  }
  ASSERT_EQ(crossings.size(), 4u) << "a quarter, three quarters, five and seven quarters of a period";
  const double measured = 0.5 * ((crossings[2] - crossings[0]) + (crossings[3] - crossings[1]));
  const double difference = (measured - period) / period;
  EXPECT_LT(std::abs(difference), 5e-3);
  std::cout << "stiff-spring pendulum: period " << fixed(measured, 6) << " s against 2 pi sqrt(L/g) "
            << fixed(period, 6) << " s, relative difference " << scientific(difference)
            << " (the finite amplitude's theta^2/16 = " << scientific(theta * theta / 16.0) << ")\n";
}

/// The flat 3n vector of n Vec3s and back.
std::vector<double> flat(const std::vector<Vec3>& v) {
  std::vector<double> out;
  for (Vec3 p : v) out.insert(out.end(), {p.x, p.y, p.z});
  return out;
}

/// Solves the dense n x n A x = b (row major) by Gaussian elimination with partial pivoting.
std::vector<double> direct_solve(std::vector<double> A, std::vector<double> b) {
  const std::size_t n = b.size();
  for (std::size_t c = 0; c < n; ++c) {
    std::size_t pivot = c;
    for (std::size_t r = c + 1; r < n; ++r)
      if (std::abs(A[r * n + c]) > std::abs(A[pivot * n + c])) pivot = r;
    for (std::size_t j = 0; j < n; ++j) std::swap(A[c * n + j], A[pivot * n + j]);
    std::swap(b[c], b[pivot]);
    for (std::size_t r = c + 1; r < n; ++r) {
      const double factor = A[r * n + c] / A[c * n + c];
      for (std::size_t j = c; j < n; ++j) A[r * n + j] -= factor * A[c * n + j];
      b[r] -= factor * b[c];
    }
  }
  std::vector<double> x(n, 0.0);
  for (std::size_t r = n; r-- > 0;) {
    double sum = b[r];
    for (std::size_t j = r + 1; j < n; ++j) sum -= A[r * n + j] * x[j];
    x[r] = sum / A[r * n + r];
  }
  return x;
}

TEST(ParticlesStability, ConjugateGradientsSolveARandomSpdSystemInAtMostNIterations) {
  // M = B^T B + I, 30 x 30 (ten Vec3s), B's entries uniform in [-1/2, 1/2) from mt19937 seeded 10:
  // M's eigenvalues lie in [1, 9.5]. (With entries in [-1, 1) they reach 35, and CG in double then
  // needs 32 to 34 iterations to 1e-10 for this and other seeds: it ends within n iterations only in
  // exact arithmetic, and rounding loses the search directions' conjugacy.)
  constexpr std::size_t kN = 30;
  std::mt19937 random(10);
  const auto uniform = [&random] { return 2.0 * (static_cast<double>(random()) + 0.5) / 4294967296.0 - 1.0; };
  std::vector<double> B(kN * kN), M(kN * kN, 0.0);
  for (double& entry : B) entry = 0.5 * uniform();
  for (std::size_t i = 0; i < kN; ++i)
    for (std::size_t j = 0; j < kN; ++j) {
      for (std::size_t r = 0; r < kN; ++r) M[i * kN + j] += B[r * kN + i] * B[r * kN + j];
      if (i == j) M[i * kN + j] += 1.0;
    }
  int products = 0;
  const LinearOperator A = [&](const std::vector<Vec3>& x, std::vector<Vec3>& y) {
    ++products;
    y.assign(x.size(), Vec3(0.0));
    for (std::size_t i = 0; i < kN && i / 3 < x.size(); ++i)
      for (std::size_t j = 0; j < kN && j / 3 < x.size(); ++j)
        y[i / 3][static_cast<int>(i % 3)] += M[i * kN + j] * x[j / 3][static_cast<int>(j % 3)];
  };
  std::vector<Vec3> b(kN / 3);
  for (Vec3& entry : b) entry = Vec3(uniform(), uniform(), uniform());
  const std::vector<double> direct = direct_solve(M, flat(b));
  const auto true_residual = [&](const std::vector<Vec3>& x) {
    std::vector<Vec3> Ax;
    A(x, Ax);
    double r = 0.0, bb = 0.0;
    for (std::size_t i = 0; i < b.size(); ++i) {
      r += glm::dot(b[i] - Ax[i], b[i] - Ax[i]);
      bb += glm::dot(b[i], b[i]);
    }
    return std::sqrt(r / bb);
  };

  std::vector<Vec3> x;  // empty: resized, zeros
  const CgResult solved = conjugate_gradient(A, b, x, {1e-10, 200});
  const int solve_products = products;
  ASSERT_EQ(x.size(), b.size());
  EXPECT_TRUE(solved.converged);
  EXPECT_LE(solved.iterations, static_cast<int>(kN));
  EXPECT_GT(solved.iterations, 0);
  EXPECT_LE(solve_products, solved.iterations + 1) << "one product an iteration, and the first residual's";
  EXPECT_LE(solved.residual, 1e-10);
  EXPECT_LE(true_residual(x), 2e-10);
  double error = 0.0;
  const std::vector<double> x_flat = flat(x);
  for (std::size_t i = 0; i < kN; ++i) error = std::max(error, std::abs(x_flat[i] - direct[i]));
  EXPECT_LT(error, 1e-8) << "against Gaussian elimination";

  std::vector<Vec3> x3;
  const CgResult three = conjugate_gradient(A, b, x3, {1e-10, 3});
  ASSERT_EQ(x3.size(), b.size());
  EXPECT_EQ(three.iterations, 3);
  EXPECT_FALSE(three.converged);
  EXPECT_GT(three.residual, 1e-10);
  EXPECT_NEAR(three.residual, true_residual(x3), 1e-6 * three.residual) << "the residual it reports";

  std::vector<Vec3> x0(b.size(), Vec3(1.0));  // b = 0 gives x = 0, whatever x was
  const CgResult zero = conjugate_gradient(A, std::vector<Vec3>(b.size(), Vec3(0.0)), x0, {1e-10, 200});
  ASSERT_EQ(x0.size(), b.size());
  for (Vec3 entry : x0) EXPECT_TRUE(is_zero(entry));
  EXPECT_EQ(zero.iterations, 0);
  EXPECT_EQ(zero.residual, 0.0);
  EXPECT_TRUE(zero.converged);
  std::cout << "cg on a 30 x 30 SPD system: " << solved.iterations << " iterations to residual "
            << scientific(solved.residual) << ", |x - direct| " << scientific(error)
            << "; after 3 iterations residual " << scientific(three.residual) << "\n";
}

TEST(ParticlesStability, AFastParticleDoesNotTunnelThroughASphereAndARestingOneStaysOnThePlane) {
  // 50 m/s straight down through a sphere of radius 0.1 at the origin in one step of 1/60 s: from
  // y = 0.5 to y = -0.333, the whole sphere in between; and 0.05 m off centre, a chord.
  System one;
  one.mass = {1.0};
  const Collider sphere{Collider::Shape::Sphere, Vec3(0.0), Vec3(0.0, 1.0, 0.0), 0.1, 0.5, 0.3};
  double worst_surface = 0.0;
  for (double offset : {0.0, 0.05}) {
    const std::vector<Vec3> previous = {Vec3(offset, 0.5, 0.0)};
    State state{{previous[0] + Vec3(0.0, -50.0 / 60.0, 0.0)}, {Vec3(0.0, -50.0, 0.0)}};
    State reference = state;
    resolve_collisions({sphere}, one, previous, state);
    reference_collisions({sphere}, one, previous, reference);
    const double surface = std::abs(glm::length(state.x[0]) - 0.1);
    worst_surface = std::max(worst_surface, surface);
    EXPECT_LT(surface, 1e-12) << "on the surface, offset " << offset;
    EXPECT_GT(state.x[0].y, 0.0) << "at the first contact, on the near side: offset " << offset;
    EXPECT_LT(relative(state.x[0], reference.x[0]), 1e-12) << "offset " << offset;
    EXPECT_LT(relative(state.v[0], reference.v[0]), 1e-12) << "offset " << offset;
  }
  // Restitution 0 on the plane y = 0: particle 0 rests on it, particle 1 falls onto it from 0.5 m;
  // 1000 symplectic Euler steps at 1/60 s under gravity, colliding after each.
  System two;
  two.mass = {1.0, 1.0};
  const Collider plane{Collider::Shape::Plane, Vec3(0.0), Vec3(0.0, 1.0, 0.0), 1.0, 0.0, 0.3};
  const Acceleration acceleration = system_acceleration(two);
  State state{{Vec3(0.0), Vec3(1.0, 0.5, 0.0)}, {Vec3(0.0), Vec3(0.0)}};
  double lowest = kInf;
  for (int n = 0; n < 1000; ++n) {
    const std::vector<Vec3> previous = state.x;
    symplectic_euler_step(acceleration, state, 1.0 / 60.0);
    resolve_collisions({plane}, two, previous, state);
    lowest = std::min({lowest, state.x[0].y, state.x[1].y});
  }
  EXPECT_GE(lowest, -1e-12) << "never below the plane";
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_LE(std::abs(state.x[i].y), 1e-12) << "particle " << i << " ends on the plane";
    EXPECT_LE(glm::length(state.v[i]), 1e-12) << "particle " << i << " at rest";
  }
  std::cout << "collisions: 50 m/s through r = 0.1 ends " << scientific(worst_surface)
            << " m from the surface; on the plane (e = 0) over 1000 steps the lowest y is " << lowest
            << " m\n";
}

}  // namespace
}  // namespace gfxlab::particles
