#pragma once
// The pixel grid for the lectern: grid lines between enlarged pixels, dots at pixel centres, the scene's
// ideal primitives drawn exactly over them, and the inspector that reads both versions' values under
// the mouse.

#include "scene/scene.h"
#include "viewer/layout.h"
#include "viewer/viewer_session.h"

struct ImDrawList;

namespace gfxlab::viewer {

/// Grid lines between the pixels of a `width` x `height` image drawn at `placement` (from 4 screen pixels
/// per image pixel up) and pixel-centre dots (from 8 up); nothing below 4.
void draw_pixel_grid(ImDrawList& draw_list, const ImagePlacement& placement, int width, int height);

/// The scene's ideal primitives over an image `height` pixels tall at `placement`: every line from its
/// exact start to its exact end, with its endpoints marked.
void draw_ideal_primitives(ImDrawList& draw_list, const ImagePlacement& placement, int height,
                           const Scene& scene);

/// When the screen point (sx, sy) is over one of `layout`'s images, outlines the pixel under it and shows
/// its coordinates and both versions' 8-bit RGBA values (and depth where there is some): as a tooltip at
/// the mouse, or (`at_point`, for screenshots) in a small window beside the point.
void draw_inspector(ImDrawList& draw_list, const ViewLayout& layout, const ViewerSession& session, float sx,
                    float sy, bool at_point);

}  // namespace gfxlab::viewer
