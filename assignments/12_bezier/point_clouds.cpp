// 12.6 — Point clouds: points uniform by arc length rather than by parameter. Your code goes here;
// see framework/contracts/bezier.h for the contract.
#include <glm/geometric.hpp>

#include "contracts/bezier.h"

namespace gfxlab::bezier {

namespace {
// Put helper functions here, inside this anonymous namespace.
}  // namespace

std::vector<double> arc_length_parameters(const ControlPolygon& control, int count) {
  // TODO(12.6): the length s(t) = integral of |C'| (your hodograph; Gauss-Legendre on small pieces),
  // then each t_k where s(t_k) = k / (count - 1) L, to 1e-7 in t (Newton or bisection).
  (void)control, (void)count;
  return {};
}

}  // namespace gfxlab::bezier
