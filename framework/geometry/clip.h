#pragma once
// Line clipping (Liang–Barsky), used by the line algorithms so that run time follows what is on
// screen: a line with an endpoint a billion pixels away is cut down before anything is stepped.

#include <optional>

#include "scene/scene.h"

namespace gfxlab {

/// An axis-aligned rectangle [min.x, max.x] x [min.y, max.y] in window coordinates.
struct Rect {
  glm::dvec2 min;
  glm::dvec2 max;
};

/// The guard band used by the CPU line algorithms: the framebuffer grown by one framebuffer size on
/// every side. Lines inside it are left exactly as they are (so CPU and GL see the same endpoints);
/// only lines that reach beyond it are cut, far from any visible pixel.
Rect guard_band(int width, int height);

/// Clips `line` to `rect` (Liang–Barsky, in double precision), interpolating the endpoint colours.
/// Returns nothing when the line misses the rectangle or has a non-finite coordinate.
/// A line wholly inside is returned unchanged, bit for bit.
std::optional<Line> clip_line(const Line& line, const Rect& rect);

/// True when both endpoints' coordinates are finite numbers.
bool is_finite(const Line& line);

}  // namespace gfxlab
