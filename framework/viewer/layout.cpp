#include "viewer/layout.h"

#include <algorithm>
#include <cmath>

namespace gfxlab::viewer {

namespace {

constexpr float kMaxZoom = 32;

float fit_zoom(const ScreenRect& pane, int width, int height) {
  const float fit =
      std::min(pane.width / static_cast<float>(width), pane.height / static_cast<float>(height));
  if (fit >= 1) return std::min(std::floor(fit), kMaxZoom);
  return std::max(fit, 1.0f / 64.0f);
}

ImagePlacement place(const ScreenRect& pane, int width, int height, float zoom, float pan_x, float pan_y) {
  ImagePlacement p;
  p.pane = pane;
  p.zoom = zoom;
  p.image.width = static_cast<float>(width) * zoom;
  p.image.height = static_cast<float>(height) * zoom;
  p.image.x = pane.x + std::floor((pane.width - p.image.width) / 2 + pan_x);
  p.image.y = pane.y + std::floor((pane.height - p.image.height) / 2 + pan_y);
  return p;
}

}  // namespace

ViewLayout compute_layout(const ScreenRect& viewport, const ViewSettings& settings, int scene_width,
                          int scene_height) {
  std::vector<ScreenRect> panes;
  if (settings.mode == DisplayMode::Split || settings.mode == DisplayMode::Buffer) {
    const float half = std::floor(viewport.width / 2);
    panes.push_back({viewport.x, viewport.y, half, viewport.height});
    panes.push_back({viewport.x + half, viewport.y, viewport.width - half, viewport.height});
  } else {
    panes.push_back(viewport);
  }
  ViewLayout layout;
  float zoom = 1;
  if (settings.pixel_scale > 0) {
    const float n = static_cast<float>(settings.pixel_scale);
    layout.render_width = std::max(1, static_cast<int>(std::floor(panes.front().width / n)));
    layout.render_height = std::max(1, static_cast<int>(std::floor(panes.front().height / n)));
    zoom = n;
  } else {
    layout.render_width = std::max(1, settings.fixed_width > 0 ? settings.fixed_width : scene_width);
    layout.render_height = std::max(1, settings.fixed_height > 0 ? settings.fixed_height : scene_height);
    zoom = settings.zoom > 0 ? static_cast<float>(settings.zoom)
                             : fit_zoom(panes.front(), layout.render_width, layout.render_height);
  }
  for (const ScreenRect& pane : panes)
    layout.panes.push_back(
        place(pane, layout.render_width, layout.render_height, zoom, settings.pan_x, settings.pan_y));
  return layout;
}

std::optional<std::pair<int, int>> pixel_under(const ImagePlacement& placement, int width, int height,
                                               float sx, float sy) {
  if (!placement.pane.contains(sx, sy)) return std::nullopt;
  const float fx = (sx - placement.image.x) / placement.zoom;
  const float fy = (sy - placement.image.y) / placement.zoom;
  if (fx < 0 || fy < 0) return std::nullopt;
  const int x = static_cast<int>(std::floor(fx));
  const int row_from_top = static_cast<int>(std::floor(fy));
  if (x >= width || row_from_top >= height) return std::nullopt;
  return std::pair{x, height - 1 - row_from_top};
}

std::pair<float, float> image_to_screen(const ImagePlacement& placement, int height, float px, float py) {
  return {placement.image.x + px * placement.zoom,
          placement.image.y + (static_cast<float>(height) - py) * placement.zoom};
}

}  // namespace gfxlab::viewer
