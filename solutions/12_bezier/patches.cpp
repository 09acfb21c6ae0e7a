// 12.3 — Patches: de Casteljau in u then v, the partial derivatives and the normal, with the
// degenerate corners' fallback. Your code goes here; see framework/contracts/bezier.h.
#include <glm/geometric.hpp>

#include "contracts/bezier.h"

namespace gfxlab::bezier {

namespace {

/// Column j of the patch: P_0j .. P_mj, a curve in u.
ControlPolygon column(const Patch& patch, int j) {
  ControlPolygon c(static_cast<std::size_t>(patch.m + 1));
  for (int i = 0; i <= patch.m; ++i) c[static_cast<std::size_t>(i)] = patch.at(i, j);
  return c;
}

}  // namespace

Vec3 patch_point(const Patch& patch, double u, double v) {
  ControlPolygon q(static_cast<std::size_t>(patch.n + 1));
  for (int j = 0; j <= patch.n; ++j) q[static_cast<std::size_t>(j)] = de_casteljau(column(patch, j), u);
  return de_casteljau(q, v);
}

PatchFrame patch_frame(const Patch& patch, double u, double v) {
  ControlPolygon q(static_cast<std::size_t>(patch.n + 1)), d(q.size());
  for (int j = 0; j <= patch.n; ++j) {
    const ControlPolygon c = column(patch, j);
    q[static_cast<std::size_t>(j)] = de_casteljau(c, u);
    d[static_cast<std::size_t>(j)] = de_casteljau(hodograph(c), u);
  }
  PatchFrame frame;
  frame.position = de_casteljau(q, v);
  frame.du = de_casteljau(d, v);
  frame.dv = de_casteljau(hodograph(q), v);
  Vec3 n = glm::cross(frame.du, frame.dv);
  const double scale = glm::dot(frame.du, frame.du) + glm::dot(frame.dv, frame.dv);
  if (glm::length(n) <= 1e-10 * scale) {
    const Vec3 duv = de_casteljau(hodograph(d), v);
    if (glm::length(frame.dv) <= glm::length(frame.du))
      n = (u > 0.5 ? -1.0 : 1.0) * glm::cross(frame.du, duv);
    else
      n = (v > 0.5 ? -1.0 : 1.0) * glm::cross(duv, frame.dv);
  }
  if (glm::dot(n, n) > 1e-30) frame.normal = glm::normalize(n);
  return frame;
}

}  // namespace gfxlab::bezier
