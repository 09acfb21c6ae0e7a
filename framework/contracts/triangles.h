#pragma once
// Module 02 — Triangle rasterization. The student's contract: the functions declared here are the
// ones you write, in assignments/02_triangles/. Do not change this file.
//
// Conventions (see also framework/geometry/fixed_point.h and framework/image/image.h):
//  - Corners arrive in fixed point with 8 sub-pixel bits (FixedPoint: units of 1/256 pixel, origin
//    at the centre of pixel (0, 0), y up). All coverage decisions are exact integer arithmetic.
//  - A triangle may come in either winding (counter-clockwise or clockwise seen with y up). Zero
//    area draws nothing.
//  - The edge function of the directed edge a -> b at point p is
//        E(a, b, p) = (b.x - a.x) (p.y - a.y) - (b.y - a.y) (p.x - a.x),
//    positive when p lies to the left of a -> b. For a counter-clockwise triangle all three are
//    positive inside. Edge i is the one opposite corner i: from corner i+1 to corner i+2 (mod 3).
//  - The tie rule: a sample exactly on an edge (E == 0) is drawn only when that edge "owns" it, so
//    a sample on an edge shared by two triangles is drawn exactly once. GL leaves the choice to the
//    implementation; Mesa's llvmpipe (the GL we grade against) uses the top-left rule in the order
//    it stores rows. A GL framebuffer object stores its bottom row first, so in GL's window
//    coordinates (y up) llvmpipe's rule is: an edge owns its samples when it is a LEFT edge or a
//    BOTTOM edge. Walking a counter-clockwise triangle's edge a -> b: a left edge goes down
//    (b.y < a.y); a bottom edge is horizontal and goes right (b.y == a.y and b.x > a.x).
//  - Write colours only through SampleBuffer::at and Framebuffer::set_pixel, only inside them.

#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

#include "geometry/fixed_point.h"
#include "geometry/sample_pattern.h"
#include "image/image.h"
#include "image/sample_buffer.h"

namespace gfxlab::triangles {

/// A triangle with fixed-point corners, in the order given (either winding).
struct FixedTriangle {
  std::array<FixedPoint, 3> corners;
};

/// An inclusive range of pixels [x0, x1] x [y0, y1]; empty when x0 > x1 or y0 > y1.
struct PixelBox {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
  bool empty() const { return x0 > x1 || y0 > y1; }
};

/// A triangle prepared for traversal (02.2): everything the inner loop needs, computed once.
struct TriangleSetup {
  FixedTriangle triangle;       ///< the corners, counter-clockwise: {c0, c2, c1} if given clockwise
  bool was_clockwise = false;   ///< true when the corners were given clockwise (and so swapped)
  std::int64_t twice_area = 0;  ///< E(c0, c1, c2) of the counter-clockwise corners: > 0, or 0 for none
  PixelBox box;                 ///< the pixels whose centres can be covered, clipped to the framebuffer
  /// Edge i's value E_i at the centre of pixel (box.x0, box.y0), and its change per fixed-point unit
  /// step in x and in y (so per pixel: 256 * step). E_i(p + (dx, dy)) = E_i(p) + dx step_x[i] + dy step_y[i].
  std::array<std::int64_t, 3> edge_at_box_origin{};
  std::array<std::int64_t, 3> step_x{};
  std::array<std::int64_t, 3> step_y{};
  /// The smallest value of E_i at which a sample is inside: 0 when edge i owns its samples, 1 otherwise.
  std::array<std::int64_t, 3> inside_from{};
};

/// 02.1 — The edge function E(a, b, p) (see the file comment), exact in 64-bit integers.
std::int64_t edge_function(FixedPoint a, FixedPoint b, FixedPoint p);

/// 02.3 — The tie rule: true when the directed edge a -> b of a counter-clockwise triangle owns the
/// samples exactly on it (llvmpipe's rule in GL's y-up window coordinates: left and bottom edges).
bool edge_owns_ties(FixedPoint a, FixedPoint b);

/// 02.1 — The inside test: true when sample `p` is covered by `triangle` (either winding), with
/// ties broken by edge_owns_ties. False for every p when the triangle has zero area.
bool covers(const FixedTriangle& triangle, FixedPoint p);

/// 02.2 — The pixels the triangle's bounding box touches, clipped to a width x height framebuffer.
/// Pixel i spans [256 i - 128, 256 i + 128) in fixed point, so the box's corner (min x, min y) lies
/// in pixel (floor((min x + 128) / 256), floor((min y + 128) / 256)), likewise its max corner; then
/// cut to [0, width) x [0, height). Empty when the box misses the framebuffer. (Every sample a
/// pattern places inside a pixel is then considered.)
PixelBox bounding_box(const FixedTriangle& triangle, int width, int height);

/// 02.2 — Prepares `triangle` for traversal of a width x height framebuffer (see TriangleSetup):
/// orients it counter-clockwise, computes its area, its clipped bounding box, and each edge's value
/// at the box's first pixel centre, its steps, and its tie threshold (02.3).
TriangleSetup setup_triangle(const FixedTriangle& triangle, int width, int height);

/// 02.2 + 02.4 — Rasterizes one triangle into `samples`: for every pixel of the setup's box and
/// every sample of `pattern` (offsets from the pixel centre), stores `color` into that sample when
/// the sample is inside. Use the incremental edge values of the setup, not a call per sample.
/// A zero-area setup draws nothing.
void draw_triangle(const TriangleSetup& setup, const SamplePattern& pattern, Color color,
                   SampleBuffer& samples);

/// 02.4 — The box resolve: each pixel of `framebuffer` becomes the average of its samples
/// (every channel, alpha included). The two have the same size.
void resolve(const SampleBuffer& samples, Framebuffer& framebuffer);

/// 02.5 — The GL version's student part: upload an indexed triangle list and draw it.
/// `positions` are clip-space (x, y) with z = 0 and w = 1 implied; `colors` one per position;
/// every three `indices` make a triangle. The framework has bound the render target and a program
/// whose vertex shader reads attribute 0 as `vec2 position` and attribute 1 as `vec4 color`, and
/// whose fragment shader writes the colour of each triangle's last corner (GL's provoking vertex,
/// a `flat` varying). Create a vertex array object, a buffer for positions, one for colours and an
/// element buffer; describe the two attributes; draw with glDrawElements; delete what you created.
void draw_triangles_gl(const std::vector<glm::vec2>& positions, const std::vector<Color>& colors,
                       const std::vector<std::uint32_t>& indices);

}  // namespace gfxlab::triangles
