#pragma once
// Module 03's references: what the framework computes itself to judge the student's clipper and to
// measure both versions against (`gfxlab sweep`). The references' side of the module
// (module_api/ground_truth.h): the check runner links none of it.
#include "modules/03_barycentrics/pipeline.h"

namespace gfxlab::barycentrics {

/// A reference Sutherland–Hodgman clip with the 03.4 contract and Mesa's crossing rule, for
/// framework code that must not depend on the student's (ground truth, tests).
ClipPolygon reference_clip_polygon(const ClipPolygon& polygon, glm::vec4 plane);

/// The exact image: for each pixel centre, the last triangle (scene order, no depth test, as both
/// versions draw) whose exact clip-space triangle covers it between near and far, and there the
/// perspective-correct colour, from the homogeneous barycentric coordinates in double precision;
/// the background elsewhere. The coverage uses unsnapped corners and counts edges as inside.
Image exact_image(const ClipScene& scene, int width, int height, Color background);

}  // namespace gfxlab::barycentrics
