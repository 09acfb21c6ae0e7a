#pragma once
// Module 03 — Barycentric interpolation. The student's contract: the functions declared here are the
// ones you write, in assignments/03_barycentrics/. Do not change this file.
//
// Builds on module 02: coverage comes from 02's setup_triangle and its edge values; this module adds
// what is interpolated across the triangle, and the clipping that makes perspective safe.
//
// Conventions:
//  - The barycentric coordinates (l0, l1, l2) of a point p weigh the corners: p = l0 c0 + l1 c1 + l2 c2
//    with l0 + l1 + l2 = 1. From the edge functions: l_i = E_i(p) / E(c0, c1, c2), the area of the
//    sub-triangle opposite corner i over the whole (edge i is opposite corner i, see triangles.h).
//  - Screen-space ("noperspective") interpolation uses l_i directly. Perspective-correct ("smooth",
//    GL's default) interpolation interpolates a / w and 1 / w linearly in the window and divides:
//    a = (sum l_i a_i / w_i) / (sum l_i / w_i).
//  - Clipping happens in homogeneous clip space, before the divide by w: a point v is inside the
//    plane P when dot(P, v) >= 0 (GL's near plane is (0, 0, 1, 1): z >= -w). Only after clipping
//    against the near plane is every w > 0, so the divide is safe.
//  - Colours written to the framebuffer are interpolated linear RGBA (no clamping before the write).

#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "contracts/triangles.h"
#include "geometry/pipeline.h"
#include "image/image.h"

namespace gfxlab::barycentrics {

/// How attributes are interpolated across a triangle.
enum class Interpolation {
  Perspective,  ///< perspective-correct (GLSL `smooth`, the default)
  ScreenSpace,  ///< linear in window coordinates (GLSL `noperspective`)
};

/// 03.1 — Barycentric coordinates from a sample's three edge values and the triangle's doubled area
/// (both from 02's TriangleSetup): l_i = edges[i] / twice_area. twice_area must be > 0.
glm::dvec3 barycentric_from_edges(const std::array<std::int64_t, 3>& edges, std::int64_t twice_area);

/// 03.1 — The barycentric coordinates of fixed-point point `p` in the setup's (counter-clockwise)
/// triangle, computed with 02's edge_function. Outside the triangle some coordinate is negative.
glm::dvec3 barycentric(const triangles::TriangleSetup& setup, FixedPoint p);

/// 03.3 — Perspective correction: the weights (l_i / w_i) / (sum_j l_j / w_j) from screen-space
/// weights `lambda` and the corners' 1 / w (`inv_w`, all > 0). They sum to 1.
glm::dvec3 perspective_correct(glm::dvec3 lambda, glm::dvec3 inv_w);

/// 03.2 — Interpolates a four-component attribute with weights (l0, l1, l2): sum l_i a_i.
glm::vec4 interpolate(glm::dvec3 weights, glm::vec4 a0, glm::vec4 a1, glm::vec4 a2);

/// 03.4 — Sutherland–Hodgman clipping of a convex polygon against one plane in homogeneous clip
/// space: keeps the part with dot(plane, position) >= 0. Walk the edges (v, next); keep inside
/// corners; where an edge crosses the plane add the crossing point, at t = d_v / (d_v - d_next)
/// from v (d = dot(plane, position)), interpolating position, colour and uv linearly in t (clip
/// space is where linear interpolation is correct). (GL's clipper, Mesa's draw_pipe_clip.c, measures
/// t from the corner nearer the plane instead, the inside one on a tie: the same point up to float
/// rounding; the reference does so to match GL's pixels, the checks accept either.) Returns an empty
/// polygon when nothing is inside, the polygon unchanged when all of it is. Corners on the plane
/// (d == 0) are inside.
ClipPolygon clip_polygon(const ClipPolygon& polygon, glm::vec4 plane);

/// 03.2 + 03.3 — Draws one window-space triangle (either winding) with its colour interpolated by
/// `mode`, into `framebuffer`, at one sample per pixel (the pixel centre): snap the corners with
/// to_fixed, prepare with 02's setup_triangle, walk its box with incremental edge values, and for each
/// covered pixel compute the barycentric coordinates (03.1), correct them for perspective when asked
/// (03.3) and write the interpolated colour (03.2). Remember setup_triangle's corner swap for
/// clockwise triangles when you pick each corner's attributes.
void draw_triangle(const WindowTriangle& triangle, Interpolation mode, Framebuffer& framebuffer);

/// 03.5 — The GL version's student part: draw `vertices` (clip space, every three a triangle) with
/// glDrawArrays from one interleaved buffer of ClipVertex. The framework has bound the render target
/// and a program whose vertex shader reads attribute 0 as `vec4 position` (clip space), attribute 1 as
/// `vec4 color` and attribute 2 as `vec2 uv`; its varyings are `smooth` or `noperspective` as the
/// request asks. Create a vertex array object and one buffer, upload the vertices, describe the three
/// attributes with the struct's stride and member offsets, draw, and delete what you created.
void draw_clip_triangles_gl(const std::vector<ClipVertex>& vertices);

}  // namespace gfxlab::barycentrics
