// 01.3 — GL's diamond-exit rule for lines of width 1, as Mesa's llvmpipe draws them (reference solution).
//
// The steps follow llvmpipe's line setup (lp_setup_line.c) so that the pixels match GL exactly:
// the same float expressions, the same fixed-point snapping and the same edge tests.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "contracts/dda_lines.h"
#include "geometry/clip.h"

namespace gfxlab::dda_lines {

namespace {

constexpr int kSubpixelBits = 8;               // GL's (and llvmpipe's) 8 sub-pixel bits
constexpr int kFixedOne = 1 << kSubpixelBits;  // one pixel in fixed point
constexpr float kPixelOffset = 0.5f;           // pixel centres sit at +0.5
constexpr bool kBottomEdgeRule = false;        // llvmpipe's fill convention for a GL framebuffer object

/// Snaps a window coordinate to fixed point: round to nearest, ties away from zero (Mesa's util_iround).
int subpixel_snap(float a) {
  const float f = static_cast<float>(kFixedOne) * a;
  return f >= 0.0f ? static_cast<int>(f + 0.5f) : static_cast<int>(f - 0.5f);
}

float fraction(float f) {
  return f - std::floor(f);
}

/// The end decisions of step 1 and the resulting shift of the two ends along the major axis.
struct EndAdjustment {
  float start_major = 0, start_minor = 0;  // shift of the start
  float end_major = 0, end_minor = 0;      // shift of the end
};

/// The parallelogram's four corners in fixed point, counter-clockwise in llvmpipe's order.
struct Quad {
  int x[4];
  int y[4];
};

/// Step 3: the quad's pixels. A pixel is drawn when its centre lies inside all four edges; a centre
/// exactly on an edge belongs to it only on left edges (and bottom edges, by llvmpipe's fill rule).
/// `a0` and `da` give the colour as GL's plane equation does: a0 + da * (pixel's major coordinate).
void fill_quad(const Quad& q, const Color& a0, const Color& da, bool x_major, Framebuffer& framebuffer) {
  std::int64_t c[4], dcdx[4], dcdy[4];
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    dcdx[i] = q.y[i] - q.y[j];
    dcdy[i] = q.x[i] - q.x[j];
    c[i] = dcdx[i] * q.x[i] - dcdy[i] * q.y[i];
    if (dcdx[i] < 0) {
      ++c[i];  // left edges own their centres
    } else if (dcdx[i] == 0) {
      if (kBottomEdgeRule ? dcdy[i] < 0 : dcdy[i] > 0) ++c[i];
    }
  }
  // Bounding box in pixels, clipped to the framebuffer.
  const int adj = kBottomEdgeRule ? 1 : 0;
  const int x_lo = std::max(0, (std::min({q.x[0], q.x[1], q.x[2], q.x[3]}) + kFixedOne - 1) >> kSubpixelBits);
  const int x_hi =
      std::min(framebuffer.width() - 1,
               ((std::max({q.x[0], q.x[1], q.x[2], q.x[3]}) + kFixedOne - 1) >> kSubpixelBits) - 1);
  const int y_lo =
      std::max(0, (std::min({q.y[0], q.y[1], q.y[2], q.y[3]}) + kFixedOne - 1 + adj) >> kSubpixelBits);
  const int y_hi =
      std::min(framebuffer.height() - 1,
               ((std::max({q.y[0], q.y[1], q.y[2], q.y[3]}) + kFixedOne - 1 + adj) >> kSubpixelBits) - 1);

  auto inside = [&](int px, int py) {
    const std::int64_t X = static_cast<std::int64_t>(px) * kFixedOne;
    const std::int64_t Y = static_cast<std::int64_t>(py) * kFixedOne;
    for (int i = 0; i < 4; ++i)
      if (c[i] - dcdx[i] * X + dcdy[i] * Y <= 0) return false;
    return true;
  };
  // Step along the major axis; across it the quad is one pixel thick, so only the pixels within a
  // pixel of its centre line can pass the edge test (a speed-up: the test itself decides).
  const double ax = q.x[0], ay = q.y[0], bx = q.x[1], by = q.y[1];  // one long edge, fixed point
  const int major_lo = x_major ? x_lo : y_lo, major_hi = x_major ? x_hi : y_hi;
  const int minor_lo = x_major ? y_lo : x_lo, minor_hi = x_major ? y_hi : x_hi;
  for (int major = major_lo; major <= major_hi; ++major) {
    const double m = static_cast<double>(major) * kFixedOne;
    const double t =
        x_major ? (bx != ax ? (m - ax) / (bx - ax) : 0.0) : (by != ay ? (m - ay) / (by - ay) : 0.0);
    const double edge = (x_major ? ay + t * (by - ay) : ax + t * (bx - ax)) / kFixedOne;  // in pixels
    const int first = std::max(minor_lo, static_cast<int>(std::floor(edge)) - 1);
    const int last = std::min(minor_hi, static_cast<int>(std::floor(edge)) + 2);
    for (int minor = first; minor <= last; ++minor) {
      const int px = x_major ? major : minor, py = x_major ? minor : major;
      if (inside(px, py)) framebuffer.set_pixel(px, py, a0 + da * static_cast<float>(major));
    }
  }
}

}  // namespace

void draw_line_diamond_exit(const Line& input, Framebuffer& framebuffer) {
  const std::optional<Line> clipped = clip_line(input, guard_band(framebuffer.width(), framebuffer.height()));
  if (!clipped) return;
  const Line& line = *clipped;

  const float v1x = line.start.position.x, v1y = line.start.position.y;
  const float v2x = line.end.position.x, v2y = line.end.position.y;
  const float dx = v1x - v2x;
  const float dy = v1y - v2y;
  if (dx * dx + dy * dy == 0.0f) return;  // zero length: nothing is drawn

  // Where each endpoint sits relative to its pixel's centre, in (-0.5, 0.5].
  const float x1diff = v1x - std::floor(v1x) - 0.5f;
  const float y1diff = v1y - std::floor(v1y) - 0.5f;
  float x2diff = v2x - std::floor(v2x) - 0.5f;
  float y2diff = v2y - std::floor(v2y) - 0.5f;
  auto sign = [](float f) { return f >= 0; };

  EndAdjustment shift;
  Quad q{};
  const int half_width = kFixedOne / 2;
  const bool x_major = std::fabs(dx) >= std::fabs(dy);
  // Colour along the major axis: d(colour)/d(major) = (c1 - c2) * d_major / length^2, where llvmpipe's
  // d_major = dx (1 + (dy/dx)^2) makes it (c1 - c2) / dx; anchored at the start's pixel-centre position.
  const Color dcolor = line.start.color - line.end.color;
  const float one_over_area = 1.0f / (dx * dx + dy * dy);
  Color da;

  if (x_major) {
    const float dydx = dy / dx;
    if (y2diff == -0.5f && dy < 0.0f) y2diff = 0.5f;

    // Step 1: the diamond-exit decisions for the start's pixel and the end's pixel.
    bool draw_start, draw_end;
    if (std::fabs(x1diff) + std::fabs(y1diff) < 0.5f) {
      draw_start = true;  // starts inside its diamond, so it leaves it
    } else if (sign(x1diff) == sign(-dx)) {
      draw_start = false;  // starts beyond the diamond in the direction of travel
    } else if (sign(-y1diff) != sign(dy)) {
      draw_start = true;
    } else {
      const float y_intersect = fraction(v1y) + x1diff * dydx;  // does it cross the diamond?
      draw_start = y_intersect < 1.0f && y_intersect > 0.0f;
    }
    if (std::fabs(x2diff) + std::fabs(y2diff) < 0.5f) {
      draw_end = false;  // ends inside its diamond: half-open
    } else if (sign(x2diff) != sign(-dx)) {
      draw_end = false;
    } else if (sign(-y2diff) == sign(dy)) {
      draw_end = true;
    } else {
      const float y_intersect = fraction(v2y) + x2diff * dydx;
      draw_end = y_intersect < 1.0f && y_intersect > 0.0f;
    }

    // Step 2: the parallelogram. Would its plain ends already give those decisions? If not, move
    // an end by up to half a pixel along the major axis.
    const bool will_draw_start = sign(-x1diff) != sign(dx);
    const bool will_draw_end = sign(x2diff) == sign(-dx) || x2diff == 0;
    float ax = v1x, ay = v1y, bx = v2x, by = v2y;
    if (dx < 0.0f) {  // left to right: draw from the right end (llvmpipe swaps the ends)
      std::swap(ax, bx);
      std::swap(ay, by);
      if (will_draw_start != draw_start) {
        shift.end_major = -x1diff - 0.5f;
        shift.end_minor = shift.end_major * dydx;
      }
      if (will_draw_end != draw_end) {
        shift.start_major = -x2diff - 0.5f;
        shift.start_minor = shift.start_major * dydx;
      }
    } else {
      if (will_draw_start != draw_start) {
        shift.start_major = -x1diff + 0.5f;
        shift.start_minor = shift.start_major * dydx;
      }
      if (will_draw_end != draw_end) {
        shift.end_major = -x2diff + 0.5f;
        shift.end_minor = shift.end_major * dydx;
      }
    }
    // Step 3 (first half): corners in fixed point, one pixel thick in y.
    q.x[0] = q.x[3] = subpixel_snap(ax + shift.start_major - kPixelOffset);
    q.x[1] = q.x[2] = subpixel_snap(bx + shift.end_major - kPixelOffset);
    const int ya = subpixel_snap(ay + shift.start_minor - kPixelOffset);
    const int yb = subpixel_snap(by + shift.end_minor - kPixelOffset);
    q.y[0] = ya - half_width, q.y[1] = yb - half_width, q.y[2] = yb + half_width, q.y[3] = ya + half_width;
    da = dcolor * (dx * (1.0f + dydx * dydx)) * one_over_area;
  } else {
    const float dxdy = dx / dy;
    if (x2diff == -0.5f && dx < 0.0f) x2diff = 0.5f;

    bool draw_start, draw_end;
    if (std::fabs(x1diff) + std::fabs(y1diff) < 0.5f) {
      draw_start = true;
    } else if (sign(-y1diff) == sign(dy)) {
      draw_start = false;
    } else if (sign(x1diff) != sign(-dx)) {
      draw_start = true;
    } else {
      const float x_intersect = fraction(v1x) + y1diff * dxdy;
      draw_start = x_intersect < 1.0f && x_intersect > 0.0f;
    }
    if (std::fabs(x2diff) + std::fabs(y2diff) < 0.5f) {
      draw_end = false;
    } else if (sign(-y2diff) != sign(dy)) {
      draw_end = false;
    } else if (sign(x2diff) == sign(-dx)) {
      draw_end = true;
    } else {
      const float x_intersect = fraction(v2x) + y2diff * dxdy;
      draw_end = x_intersect < 1.0f && x_intersect >= 0.0f;
    }

    const bool will_draw_start = sign(y1diff) == sign(dy);
    const bool will_draw_end = sign(-y2diff) == sign(dy) || y2diff == 0;
    float ax = v1x, ay = v1y, bx = v2x, by = v2y;
    if (dy > 0.0f) {  // top to bottom: llvmpipe swaps the ends
      std::swap(ax, bx);
      std::swap(ay, by);
      if (will_draw_start != draw_start) {
        shift.end_major = -y1diff + 0.5f;
        shift.end_minor = shift.end_major * dxdy;
      }
      if (will_draw_end != draw_end) {
        shift.start_major = -y2diff + 0.5f;
        shift.start_minor = shift.start_major * dxdy;
      }
    } else {
      if (will_draw_start != draw_start) {
        shift.start_major = -y1diff - 0.5f;
        shift.start_minor = shift.start_major * dxdy;
      }
      if (will_draw_end != draw_end) {
        shift.end_major = -y2diff - 0.5f;
        shift.end_minor = shift.end_major * dxdy;
      }
    }
    const int xa = subpixel_snap(ax + shift.start_minor - kPixelOffset);
    const int xb = subpixel_snap(bx + shift.end_minor - kPixelOffset);
    q.x[0] = xa - half_width, q.x[1] = xb - half_width, q.x[2] = xb + half_width, q.x[3] = xa + half_width;
    q.y[0] = q.y[3] = subpixel_snap(ay + shift.start_major - kPixelOffset);
    q.y[1] = q.y[2] = subpixel_snap(by + shift.end_major - kPixelOffset);
    da = dcolor * (dy * (1.0f + dxdy * dxdy)) * one_over_area;
  }
  const Color a0 = line.start.color - da * ((x_major ? v1x : v1y) - kPixelOffset);
  fill_quad(q, a0, da, x_major, framebuffer);
}

}  // namespace gfxlab::dda_lines
