#pragma once
// Handles drawn over a 3D scene's image: each light where the camera sees it (a point or spot light
// as a disc at its position, a spot's axis and a directional light's direction as an arrow), the
// selected one highlighted, so a lecturer sees what the drag moves.

#include <cstddef>

#include "viewer/layout.h"
#include "viewer/viewer_session.h"

struct ImDrawList;

namespace gfxlab::viewer {

/// Draws the light handles of `session`'s scene over the image at `placement` (render size
/// `width` x `height`); `selected` is the light a Shift-drag moves. Nothing for scenes without lights
/// or a camera that cannot be parsed.
void draw_light_gizmos(ImDrawList& draw_list, const ImagePlacement& placement, int width, int height,
                       const ViewerSession& session, std::size_t selected);

}  // namespace gfxlab::viewer
