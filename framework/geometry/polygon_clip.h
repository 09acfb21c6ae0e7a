#pragma once
// Polygon clipping against one plane in clip space (Sutherland–Hodgman), the framework's one copy:
// the reference for the student's clip_polygon (modules 03 and 04), and the ground truths that
// clip. The student writes their own (assignments/03_barycentrics/clipping.cpp).

#include <glm/vec4.hpp>

#include "geometry/pipeline.h"

namespace gfxlab {

/// Which corner of a crossing edge its cut is measured from. The two give the same point in exact
/// arithmetic and differ in float rounding.
enum class CrossingRule {
  /// The textbook rule: t = d_v / (d_v - d_next), from the edge's first corner v.
  FromFirstCorner,
  /// Mesa's rule (draw_pipe_clip.c), so the CPU's clipped corners are GL's to the last bit: from the
  /// corner nearer the plane, the inside one when both are as near.
  FromNearerCorner,
};

/// The signed distance of `v` from `plane` (a, b, c, d): a x + b y + c z + d w, positive inside.
float plane_distance(const ClipVertex& v, glm::vec4 plane);

/// True when `rule` measures the cut of the crossing edge a -> b from a (distances `da`, `db`).
bool cut_from_first_corner(float da, float db, CrossingRule rule);

/// `from` + t (`to` - `from`), position and every attribute alike.
ClipVertex lerp(const ClipVertex& from, const ClipVertex& to, float t);

/// The part of convex `polygon` inside `plane` (distance >= 0), corners in order, attributes
/// interpolated linearly in clip space along each crossing edge. Empty when nothing is inside or a
/// distance is not finite (a NaN or infinite corner).
ClipPolygon clip_to_plane(const ClipPolygon& polygon, glm::vec4 plane, CrossingRule rule);

}  // namespace gfxlab
