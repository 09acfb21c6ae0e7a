// 12.3 — Patches: de Casteljau in u then v, the partial derivatives and the normal, with the
// degenerate corners' fallback. Your code goes here; see framework/contracts/bezier.h.
#include <glm/geometric.hpp>

#include "contracts/bezier.h"

namespace gfxlab::bezier {

namespace {
// Put helper functions here, inside this anonymous namespace.
}  // namespace

Vec3 patch_point(const Patch& patch, double u, double v) {
  // TODO(12.3): each column P_0j .. P_mj at u (your de_casteljau) gives Q_j; the curve Q at v.
  (void)patch, (void)u, (void)v;
  return Vec3(0.0);
}

PatchFrame patch_frame(const Patch& patch, double u, double v) {
  // TODO(12.3): du from the columns' hodographs at u, then at v; dv from Q's hodograph at v; the
  // normal normalize(du x dv), and where that is degenerate the contract's fallback with the mixed
  // partial duv (the vase's bottom and top centres are such places).
  (void)patch, (void)u, (void)v;
  return PatchFrame{};
}

}  // namespace gfxlab::bezier
