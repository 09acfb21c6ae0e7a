// 10.3 — Backward Euler linearised once, with a matrix-free conjugate-gradient solve (the reference
// solution).
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "contracts/particles.h"

namespace gfxlab::particles {

namespace {

double dot(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += glm::dot(a[i], b[i]);
  return sum;
}

/// y = a + s b.
void add_scaled(std::vector<Vec3>& y, const std::vector<Vec3>& a, double s, const std::vector<Vec3>& b) {
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = a[i] + s * b[i];
}

}  // namespace

SpringJacobian spring_jacobian(const Spring& spring, Vec3 xa, Vec3 xb, Vec3 va, Vec3 vb) {
  (void)va, (void)vb;
  const Vec3 d = xb - xa;
  const double l = glm::length(d);
  if (!(l > kCoincident)) return {};
  const Vec3 u = d / l;
  const glm::dmat3 P = glm::outerProduct(u, u);
  const glm::dmat3 I(1.0);
  const double transverse = std::max(0.0, 1.0 - spring.rest_length / l);
  return {-spring.stiffness * (P + transverse * (I - P)), -spring.damping * P};
}

CgResult conjugate_gradient(const LinearOperator& A, const std::vector<Vec3>& b, std::vector<Vec3>& x,
                            const CgSettings& settings) {
  x.resize(b.size(), Vec3(0.0));
  CgResult result;
  const double b_norm = std::sqrt(dot(b, b));
  if (b_norm == 0.0) {
    std::fill(x.begin(), x.end(), Vec3(0.0));
    result.converged = true;
    return result;
  }
  std::vector<Vec3> Ax, r(b.size()), p, Ap;
  A(x, Ax);
  add_scaled(r, b, -1.0, Ax);
  p = r;
  double rr = dot(r, r);
  while (std::sqrt(rr) > settings.tolerance * b_norm && result.iterations < settings.max_iterations) {
    A(p, Ap);
    const double pAp = dot(p, Ap);
    if (!(pAp > 0.0)) break;  // not positive definite along p (or p = 0): no further progress
    const double alpha = rr / pAp;
    add_scaled(x, x, alpha, p);
    add_scaled(r, r, -alpha, Ap);
    const double rr_next = dot(r, r);
    add_scaled(p, r, rr_next / rr, p);
    rr = rr_next;
    ++result.iterations;
  }
  result.residual = std::sqrt(rr) / b_norm;
  result.converged = result.residual <= settings.tolerance;
  return result;
}

CgResult backward_euler_step(const System& system, State& state, double h, const CgSettings& settings) {
  const std::size_t n = state.x.size();
  std::vector<Vec3> f;
  accumulate_forces(system, state, f);
  std::vector<SpringJacobian> J;
  J.reserve(system.springs.size());
  for (const Spring& s : system.springs) {
    const auto a = static_cast<std::size_t>(s.a), b = static_cast<std::size_t>(s.b);
    J.push_back(spring_jacobian(s, state.x[a], state.x[b], state.v[a], state.v[b]));
  }
  const auto free = [&](std::size_t i) { return system.pinned.empty() || !system.pinned[i]; };

  // y = (M - h df/dv - h^2 df/dx) q, filtered: a pinned particle's share is zero.
  const LinearOperator A = [&](const std::vector<Vec3>& q, std::vector<Vec3>& y) {
    y.assign(n, Vec3(0.0));
    for (std::size_t i = 0; i < n; ++i)
      if (free(i)) y[i] = (system.mass[i] + h * system.drag) * q[i];
    for (std::size_t k = 0; k < system.springs.size(); ++k) {
      const auto a = static_cast<std::size_t>(system.springs[k].a);
      const auto b = static_cast<std::size_t>(system.springs[k].b);
      const glm::dmat3 K = -h * J[k].dfdv - h * h * J[k].dfdx;  // the block on (a, a) and (b, b)
      const Vec3 qa = free(a) ? q[a] : Vec3(0.0), qb = free(b) ? q[b] : Vec3(0.0);
      if (free(a)) y[a] += K * (qa - qb);
      if (free(b)) y[b] += K * (qb - qa);
    }
  };

  // b = h (f0 + h df/dx v), filtered.
  std::vector<Vec3> rhs(n);
  for (std::size_t i = 0; i < n; ++i) rhs[i] = f[i];
  for (std::size_t k = 0; k < system.springs.size(); ++k) {
    const auto a = static_cast<std::size_t>(system.springs[k].a);
    const auto b = static_cast<std::size_t>(system.springs[k].b);
    const Vec3 df = h * (J[k].dfdx * (state.v[a] - state.v[b]));
    rhs[a] += df;
    rhs[b] -= df;
  }
  for (std::size_t i = 0; i < n; ++i) rhs[i] = free(i) ? h * rhs[i] : Vec3(0.0);

  std::vector<Vec3> dv(n, Vec3(0.0));
  const CgResult result = conjugate_gradient(A, rhs, dv, settings);
  for (std::size_t i = 0; i < n; ++i) {
    if (!free(i)) continue;
    state.v[i] += dv[i];
    state.x[i] += h * state.v[i];
  }
  return result;
}

}  // namespace gfxlab::particles
