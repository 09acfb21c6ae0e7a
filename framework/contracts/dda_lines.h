#pragma once
// Module 01 — DDA lines. The student's contract: the functions declared here are the ones you write,
// in assignments/01_dda_lines/. Do not change this file.
//
// Conventions (the same for every module, see framework/image/image.h):
//  - Window coordinates: pixels, origin at the bottom-left corner of the framebuffer. Pixel (x, y)
//    covers [x, x+1) x [y, y+1) and its centre is (x + 0.5, y + 0.5).
//  - Endpoints arrive snapped to 1/256 of a pixel (8 sub-pixel bits, as GL snaps vertices) and
//    finite: the framework drops lines with NaN or infinite endpoints with a warning naming the line.
//  - Write pixels only through Framebuffer::set_pixel, and only inside the framebuffer: writes
//    outside are dropped and counted, and the checks fail on any.
//  - Colours are interpolated linearly between the endpoints along the line's major axis.
//  - Lines may reach far outside the framebuffer (1e9 pixels). Clip first (clip_line with guard_band,
//    framework/geometry/clip.h) so the work follows the visible length, never a billion steps.

#include <vector>

#include "image/image.h"
#include "scene/scene.h"

namespace gfxlab::dda_lines {

/// 01.1 — The DDA (digital differential analyser) line algorithm.
///
/// Inputs: `line` (endpoints in window coordinates, each with a colour) and the framebuffer.
/// Output: one pixel per column (x-major lines, |dy| <= |dx|) or per row (y-major lines), from the
/// pixel holding the start's centre-rounded position to the one holding the end's, both included:
/// in pixel-centre coordinates u = x - 0.5, v = y - 0.5, step u from round(u0) to round(u1) and plot
/// (u, round(v)), where v is the line's value at u, kept by adding the slope m each step.
/// round(a) is floor(a + 0.5). A zero-length line plots the one pixel that holds it.
/// Colour: the endpoints' colours interpolated by t = (u - u0) / (u1 - u0), clamped to [0, 1].
/// The notes give the case 0 <= m <= 1 from left to right; every other octant follows by symmetry
/// (swap the roles of x and y for steep lines, swap the endpoints for right-to-left lines).
void draw_line_dda(const Line& line, Framebuffer& framebuffer);

/// 01.2 — Bresenham's integer line algorithm: the same pixels as DDA for lines whose endpoints are
/// pixel centres, using integers only inside the loop. The endpoints are first rounded to the pixels
/// that hold them (round(u0), round(v0)) and (round(u1), round(v1)); then the decision variable
/// D = 2 dy - dx picks, each step, whether the minor coordinate advances (it does when D > 0).
/// Ties (D == 0) do not advance. Same colour rule as DDA, with t measured between the rounded endpoints.
void draw_line_bresenham(const Line& line, Framebuffer& framebuffer);

/// 01.3 — GL's rule for non-antialiased lines of width 1, the diamond-exit rule, exactly as Mesa's
/// llvmpipe implements it (src/gallium/drivers/llvmpipe/lp_setup_line.c), so that the CPU draws the
/// very pixels GL draws:
///  1. Each pixel owns a diamond |x - xc| + |y - yc| < 1/2 around its centre. A pixel is drawn when
///     the line exits its diamond; the start's pixel is drawn when the line leaves its diamond, the
///     end's pixel is not when the line ends inside it (half-open at the last endpoint).
///  2. The line becomes a parallelogram one pixel thick across the major axis, with its ends moved by
///     up to half a pixel along the major axis so that step 1's decisions for the two end pixels hold.
///  3. The four corners are snapped to fixed point with 8 sub-pixel bits; a pixel is drawn when its
///     centre is inside all four edges. A centre exactly on an edge is inside for a left or a bottom
///     edge: llvmpipe's fill rule in GL's y-up window coordinates, module 02's tie rule (triangles.h).
/// A zero-length line draws nothing. Colour: interpolated along the major axis, not clamped in t.
void draw_line_diamond_exit(const Line& line, Framebuffer& framebuffer);

/// 01.4 — The GL version's student part: upload `lines` to a vertex buffer and draw them with
/// GL_LINES. The framework has bound the render target and a program whose vertex shader reads
/// attribute 0 as `vec2 position` (window coordinates, pixels) and attribute 1 as `vec4 color`, and
/// whose fragment shader writes the interpolated colour. Create a vertex array object and a buffer,
/// upload two vertices per line (interleaved position, colour), describe the two attributes, draw,
/// and delete what you created.
void draw_lines_gl(const std::vector<Line>& lines);

}  // namespace gfxlab::dda_lines
