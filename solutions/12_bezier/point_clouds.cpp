// 12.6 — Point clouds: points uniform by arc length rather than by parameter. Your code goes here;
// see framework/contracts/bezier.h for the contract.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "contracts/bezier.h"

namespace gfxlab::bezier {

namespace {

/// The length of C on [a, b]: 5-point Gauss-Legendre quadrature of |C'(t)|.
double length_between(const ControlPolygon& derivative, double a, double b) {
  static const double x[5] = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                              0.9061798459386640};
  static const double w[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665, 0.2369268850561891,
                              0.2369268850561891};
  double sum = 0.0;
  for (int k = 0; k < 5; ++k)
    sum += w[k] * glm::length(de_casteljau(derivative, 0.5 * (a + b) + 0.5 * (b - a) * x[k]));
  return 0.5 * (b - a) * sum;
}

}  // namespace

std::vector<double> arc_length_parameters(const ControlPolygon& control, int count) {
  if (count < 2) return {0.0};
  const ControlPolygon derivative = hodograph(control);
  // s(t) tabulated on a fine grid, then inverted by linear interpolation and refined by Newton.
  const int cells = 512;
  std::vector<double> s(cells + 1, 0.0);
  for (int k = 0; k < cells; ++k)
    s[k + 1] = s[k] + length_between(derivative, double(k) / cells, double(k + 1) / cells);
  const double total = s[cells];
  std::vector<double> t(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) {
    const double uniform = static_cast<double>(k) / (count - 1);
    if (!(total > 0.0) || k == 0 || k == count - 1) {
      t[k] = uniform;
      continue;
    }
    const double target = uniform * total;
    const int cell = static_cast<int>(std::upper_bound(s.begin(), s.end(), target) - s.begin()) - 1;
    const int c = std::clamp(cell, 0, cells - 1);
    const double span = s[c + 1] - s[c];
    double x = (c + (span > 0 ? (target - s[c]) / span : 0.0)) / cells;
    for (int step = 0; step < 8; ++step) {
      const double speed = glm::length(de_casteljau(derivative, x));
      if (!(speed > 0.0)) break;
      const double error = s[c] + length_between(derivative, double(c) / cells, x) - target;
      x = std::clamp(x - error / speed, double(c) / cells, double(c + 1) / cells);
    }
    t[k] = x;
  }
  return t;
}

}  // namespace gfxlab::bezier
