#pragma once
// Module 12: the scene's `curves` and `patches` sections.
//
//   "curves": {                      a 2D scene: window coordinates (pixels, origin bottom-left)
//     "list": [ { "control": [[x, y], ...], "color": [r, g, b] } ],   2 to 31 points (degree 1..30)
//     "color": [r, g, b] }                                               the default colour
//   "patches": {                     a 3D scene (its camera and lights as every 3D scene's)
//     "list":    [ { "degree": [m, n], "control": [[x, y, z], ...] } ],  (m + 1)(n + 1) points, i major
//     "revolve": { "profile": [[r, z], ...], "segments": 4 },   a surface of revolution about z: the
//                profile's 3k + 1 points are k cubic pieces, each swept by `segments` (4) cubic arcs
//     "file":    "teapot.bpt",      Bézier patches in the common text format (below), relative to
//                                   the scene file (or the working directory)
//     "transpose": true,            swap every patch's u and v (P_ij -> P_ji): du x dv turns round.
//                                   Newell's teapot as distributed runs u down the body and v
//                                   clockwise seen from above, so its normals point inwards without it
//     "transform": { "scale": s, "translate": [x, y, z] },   applied to every patch's points
//     "color":   [r, g, b], "ks": [r, g, b], "shininess": s }
//
// The text format (Newell's teapot as it is distributed): the number of patches, then for each
// patch a line "m n" (its degrees) and (m + 1)(n + 1) lines "x y z". A non-finite number, a short
// patch or a degree over kMaxDegree is an InputError naming the file and the line.

#include <memory>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "contracts/bezier.h"
#include "scene/scene.h"

namespace gfxlab::bezier {

/// A curve of a 2D scene.
struct SceneCurve {
  ControlPolygon control;
  glm::vec3 color{1.0f};
};

/// What a scene's module-12 sections hold.
struct BezierScene {
  std::vector<SceneCurve> curves;
  std::vector<Patch> patches;
  glm::vec3 patch_color{0.8f, 0.55f, 0.3f};
  glm::vec3 ks{0.35f};
  float shininess = 48.0f;
  std::vector<std::string>
      notes;  ///< one line each for what was read and is not drawn (e.g. a file's extras)
};

/// The sections of `scene`, parsed (remembered for the last few scenes). Throws InputError naming
/// the scene file and the JSON path (or the patch file and its line) of a bad value.
std::shared_ptr<const BezierScene> bezier_scene(const Scene& scene);

/// `p` with u and v swapped: P_ij becomes P_ji, so du x dv turns round (the section's `transpose`).
Patch transposed(const Patch& p);

/// The patches of a text file in the format above (every one checked: finite, sizes, degrees).
std::vector<Patch> read_patch_file(const std::string& path);

/// The bicubic patches of a surface of revolution about z: `profile` (3k + 1 points (r, z), k >= 1)
/// swept by `segments` (>= 3) arcs, each the cubic Bézier approximation of its circular arc
/// (inner control points at 4/3 tan(angle / 4) of the radius along the tangents). u runs around the
/// axis, v along the profile: du x dv points outwards for a profile that runs up (z growing) on
/// the outside.
std::vector<Patch> revolve(const std::vector<Vec2>& profile, int segments);

}  // namespace gfxlab::bezier
