#pragma once
// Module 07's light framing (modules/07_shadow_maps/bounds.cpp): calls no student code, so the
// pipeline, the references and the grader's judges all frame the light with it.

#include <vector>

#include <glm/vec3.hpp>

#include "contracts/shadow_maps.h"

namespace gfxlab::shadow_maps {

/// The bounding sphere of `points` (the centre of their box, half its diagonal, times 1.05; radius
/// at least 1e-3; the unit sphere at the origin for no points or non-finite ones).
ShadowBounds shadow_bounds(const std::vector<glm::vec3>& points);

}  // namespace gfxlab::shadow_maps
