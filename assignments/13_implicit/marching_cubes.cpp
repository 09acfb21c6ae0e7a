// 13.4 — Marching cubes: the samples, the edge crossings, marching squares on a face with the
// asymptotic decider, and the cubes' loops and fans. Your code goes here; see
// framework/contracts/implicit.h for the contract.
#include "contracts/implicit.h"

namespace gfxlab::implicit {

namespace {
// Put helper functions here, inside this anonymous namespace.
}  // namespace

Grid sample_grid(const Sdf& f, const Vec3& lo, const Vec3& hi, int n) {
  // TODO(13.4): n samples an axis from lo to hi, x fastest, every one evaluated.
  (void)f, (void)lo, (void)hi, (void)n;
  return {};
}

Vec3 edge_crossing(const Vec3& a, const Vec3& b, double fa, double fb, double iso) {
  // TODO(13.4): a + s (b - a), s = (iso - fa) / (fb - fa) clamped to [0, 1]; 1/2 when fa = fb.
  (void)a, (void)b, (void)fa, (void)fb, (void)iso;
  return Vec3(0.0);
}

std::vector<FaceSegment> face_contour(const std::array<double, 4>& values, double iso) {
  // TODO(13.4): marching squares: each segment from the edge entering the inside to the one
  // leaving it (inside on the right); the ambiguous face by the asymptotic decider.
  (void)values, (void)iso;
  return {};
}

TriangleMesh marching_cubes(const Grid& grid, double iso) {
  // TODO(13.4): per cube, the faces' segments chained into loops, each loop fanned (the
  // contract's rule); one shared vertex per crossed grid edge.
  (void)grid, (void)iso;
  return {};
}

}  // namespace gfxlab::implicit
