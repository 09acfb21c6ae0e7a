#pragma once
// Module 04's depth-precision study: two parallel, slightly tilted quads a small distance apart
// (the farther drawn first, so a depth buffer that cannot tell them apart shows the farther one),
// at several near/far ratios and separations, rendered with every depth format on the CPU and on GL.
//
// Theory (standard projection, eye depth d between near n and far f). Window depth is
//     z(d) = f (d - n) / ((f - n) d),   dz/dd = f n / ((f - n) d^2),
// so a depth step dz at d is an eye-space distance  Δd ≈ dz d^2 (f - n) / (f n):
//  - n-bit fixed point: dz = 1 / (2^n - 1), so Δd ≈ d^2 (f - n) / (f n (2^n - 1)): it grows with d^2
//    and with f / n, and at d = f / 2 it is about (f / n) d / 2^(n+1).
//  - float32, standard: z crowds towards 1 (z > 1/2 once d > 2n), where floats are 2^-24 apart:
//    dz = spacing of floats at z, so Δd is that of a 24-bit buffer — the float's exponent is wasted.
//  - float32, reversed Z (z(d) = n (f - d) / ((f - n) d), near at 1): z is small where d is large and
//    floats are relatively dense there: dz = spacing at z ≈ 2^-24 z, so Δd ≈ 2^-24 d (f - d) / f:
//    about the same relative precision at every distance, whatever f / n.
// To each the vertex positions themselves add about 2^-24 d (a float position at distance d), so
//     resolution(format, n, f, d) = Δd(format) + 2^-24 d.
// Prediction: a separation well above the resolution orders every pixel right; one well below
// leaves the two quads at the same stored depth (the farther, drawn first, then wins) or ordered
// by the rounding of their corners' float depths (a coin flip), so many pixels are wrong.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "image/image.h"
#include "module_api/gl_session.h"
#include "module_api/module.h"

namespace gfxlab::zbuffer {

/// The eye-space depth resolution of `format` at eye depth `distance` (see the file comment).
double depth_resolution(DepthFormat format, double near_plane, double far_plane, double distance);

/// A coplanar-pair scene: camera at the origin looking down -Z (45 degrees, near/far as given), a
/// red quad at `distance` + `separation` drawn first and a green one at `distance`, both tilted
/// (depth changes by a quarter of x) and filling a size x size image. The bundled
/// data/scenes/04_zbuffer/coplanar_*.json are such scenes (64 x 64).
nlohmann::json coplanar_scene_json(double near_plane, double far_plane, double distance, double separation,
                                   int size);

/// One cell of the study.
struct PrecisionEntry {
  double near_far_ratio = 0;       ///< f / n (n = 0.1)
  double distance = 0;             ///< eye depth of the front quad: f / 2
  double relative_separation = 0;  ///< separation / distance
  DepthFormat format = DepthFormat::Unorm24;
  double resolution = 0;                  ///< depth_resolution at `distance` (eye-space units)
  double separation_over_resolution = 0;  ///< > 8: predicted all right; < 1/8: predicted mostly wrong
  double cpu_wrong_percent = 0;           ///< pixels showing the farther quad, % of the image
  std::optional<double> gl_wrong_percent;
};

/// The study: every near/far ratio x separation x format, rendered at size x size by `module`'s (04's)
/// CPU version and, when `gl` is given, its GL version; wrong pixels counted against the ground truth.
std::vector<PrecisionEntry> zbuffer_precision_table(Module& module, GlSession* gl, int size = 48,
                                                    const std::vector<double>& ratios = {1e1, 1e2, 1e3, 1e4,
                                                                                         1e5, 1e6},
                                                    const std::vector<double>& separations = {3e-6, 1e-4,
                                                                                              3e-3, 1e-1});

/// The study as a Markdown table: one row per ratio and separation, per format the predicted
/// separation / resolution and the CPU (and GL) wrong percentages.
std::string precision_table_markdown(const std::vector<PrecisionEntry>& entries);

}  // namespace gfxlab::zbuffer
