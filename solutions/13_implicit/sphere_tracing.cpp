// 13.3 — Sphere tracing and soft shadows. Your code goes here; see framework/contracts/implicit.h for
// the contract.
#include <algorithm>

#include "contracts/implicit.h"

namespace gfxlab::implicit {

MarchResult sphere_trace(const Sdf& f, const Ray& ray, const MarchSettings& settings) {
  MarchResult result;
  double t = ray.t_min;
  for (int step = 0; step < settings.max_steps; ++step) {
    const double d = f(ray.origin + t * ray.direction);
    result.steps = step + 1;
    if (step == 0 && d < 0) return {MarchStatus::Inside, ray.t_min, result.steps};
    if (d < settings.tolerance) return {MarchStatus::Hit, t, result.steps};
    t += settings.safety * d;
    if (t > ray.t_max) return {MarchStatus::Miss, t, result.steps};
  }
  return {MarchStatus::StepLimit, t, result.steps};
}

double soft_shadow(const Sdf& f, const Vec3& point, const Vec3& to_light, double t_min, double t_max,
                   double k, int max_steps) {
  double res = 1.0, t = t_min;
  for (int step = 0; step < max_steps; ++step) {
    const double h = f(point + t * to_light);
    if (h < 1e-6) return 0.0;
    res = std::min(res, k * h / t);
    t += h;
    if (t >= t_max) break;
  }
  return std::clamp(res, 0.0, 1.0);
}

}  // namespace gfxlab::implicit
