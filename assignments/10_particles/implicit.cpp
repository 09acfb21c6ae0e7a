// 10.3 — Backward Euler linearised once, with a matrix-free conjugate-gradient solve. Your code goes
// here; see framework/contracts/particles.h for the contract.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "contracts/particles.h"

namespace gfxlab::particles {

namespace {
// Put helper functions here, inside this anonymous namespace.
}  // namespace

SpringJacobian spring_jacobian(const Spring& spring, Vec3 xa, Vec3 xb, Vec3 va, Vec3 vb) {
  // TODO(10.3): dfdx = -k (P + max(0, 1 - L / l) (I - P)) and dfdv = -c P, zero when coincident.
  (void)spring, (void)xa, (void)xb, (void)va, (void)vb;
  return {};
}

CgResult conjugate_gradient(const LinearOperator& A, const std::vector<Vec3>& b, std::vector<Vec3>& x,
                            const CgSettings& settings) {
  // TODO(10.3): conjugate gradients from the given x, stopping at |r| <= tolerance |b| or after
  // max_iterations products with A.
  (void)A, (void)settings;
  x.resize(b.size(), Vec3(0.0));
  return {};
}

CgResult backward_euler_step(const System& system, State& state, double h, const CgSettings& settings) {
  // TODO(10.3): build the right-hand side h (f0 + h df/dx v), apply (M - h df/dv - h^2 df/dx) as a
  // LinearOperator (pinned particles filtered out), solve with conjugate_gradient, then update v and x.
  (void)system, (void)state, (void)h, (void)settings;
  return {};
}

}  // namespace gfxlab::particles
