#pragma once
// Module 02's ground truth, computed by the framework alone: the references' side of the module
// (module_api/ground_truth.h), which the check runner never links.
#include "modules/02_triangles/scene.h"

namespace gfxlab::triangles {

/// The framework's ground truth: 256 samples per pixel on a 16 x 16 grid, in double precision, the
/// last triangle covering a sample giving its colour (its last corner's), box-averaged per pixel.
Image coverage_ground_truth(const PreparedTriangles& prepared, int width, int height,
                            const Color& background);

}  // namespace gfxlab::triangles
