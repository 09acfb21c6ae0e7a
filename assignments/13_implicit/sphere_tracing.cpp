// 13.3 — Sphere tracing and soft shadows. Your code goes here; see framework/contracts/implicit.h for
// the contract.
#include "contracts/implicit.h"

namespace gfxlab::implicit {

namespace {
// Put helper functions here, inside this anonymous namespace.
}  // namespace

MarchResult sphere_trace(const Sdf& f, const Ray& ray, const MarchSettings& settings) {
  // TODO(13.3): march from t_min by safety * f: Inside on a first value < 0, Hit below the
  // tolerance, Miss past t_max, StepLimit after max_steps evaluations. Each step one f.
  (void)f, (void)ray, (void)settings;
  return {};
}

double soft_shadow(const Sdf& f, const Vec3& point, const Vec3& to_light, double t_min, double t_max,
                   double k, int max_steps) {
  // TODO(13.3): march towards the light by f, keeping min(k h / t); 0 when blocked.
  (void)f, (void)point, (void)to_light, (void)t_min, (void)t_max, (void)k, (void)max_steps;
  return 1.0;
}

}  // namespace gfxlab::implicit
