#pragma once
// Where the viewer draws: the render size for the current settings, and the screen rectangle of each
// image. Screen coordinates are ImGui's (pixels, top-left origin); image pixels are the framework's
// (bottom-left origin).

#include <optional>
#include <utility>
#include <vector>

#include "viewer/view_settings.h"

namespace gfxlab::viewer {

/// An axis-aligned rectangle in screen pixels, top-left origin.
struct ScreenRect {
  float x = 0, y = 0, width = 0, height = 0;
  /// True when the point lies inside [x, x + width) x [y, y + height).
  bool contains(float px, float py) const { return px >= x && py >= y && px < x + width && py < y + height; }
};

/// One pane of the viewport and the image drawn in it.
struct ImagePlacement {
  ScreenRect pane;   ///< the part of the viewport this image may use (clipped to it)
  ScreenRect image;  ///< the whole image at `zoom`; integer corners; may overflow the pane
  float zoom = 1;    ///< screen pixels per image pixel (an integer unless a fixed size is shrunk to fit)
};

/// The render size and the panes: one, or two side by side (CPU left, GL right) in split mode.
struct ViewLayout {
  int render_width = 1;
  int render_height = 1;
  std::vector<ImagePlacement> panes;
};

/// Lays out `viewport` for `settings`. With pixel_scale N the render size is 1/N of a pane (at least 1x1)
/// and zoom is N; with a fixed size (settings.fixed_*, else `scene_width` x `scene_height`) zoom is
/// settings.zoom, or the largest integer up to 32 that fits, or a fraction below 1 when the image is larger
/// than the pane. Images are centred in their panes, then moved by settings.pan_*.
ViewLayout compute_layout(const ScreenRect& viewport, const ViewSettings& settings, int scene_width,
                          int scene_height);

/// The image pixel (bottom-left origin) of an image of `width` x `height` drawn at `placement` under the
/// screen point (sx, sy); nullopt outside the image or its pane.
std::optional<std::pair<int, int>> pixel_under(const ImagePlacement& placement, int width, int height,
                                               float sx, float sy);

/// The screen point of the image point (px, py) (pixel units, bottom-left origin) of an image `height`
/// pixels tall drawn at `placement`.
std::pair<float, float> image_to_screen(const ImagePlacement& placement, int height, float px, float py);

}  // namespace gfxlab::viewer
