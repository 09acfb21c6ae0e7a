#include "viewer/pixel_grid.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace gfxlab::viewer {

namespace {

constexpr float kGridFrom = 4;     // screen pixels per image pixel from which grid lines are drawn
constexpr float kCentresFrom = 8;  // ... and pixel-centre dots

void rgba_line(const char* label, const RenderedVersion& version, int x, int y) {
  if (version.image.empty() || !version.image.contains(x, y)) {
    ImGui::Text("%-4s (no image)", label);
    return;
  }
  const Color& c = version.image.at(x, y);
  ImGui::Text("%-4s rgba %3d %3d %3d %3d", label, quantize_channel(c.r), quantize_channel(c.g),
              quantize_channel(c.b), quantize_channel(c.a));
  if (version.depth && x < version.depth->width() && y < version.depth->height())
    ImGui::Text("     depth %.6f", static_cast<double>(version.depth->at(x, y)));
}

}  // namespace

void draw_pixel_grid(ImDrawList& list, const ImagePlacement& p, int width, int height) {
  if (p.zoom < kGridFrom) return;
  const ScreenRect& pane = p.pane;
  list.PushClipRect(ImVec2(pane.x, pane.y), ImVec2(pane.x + pane.width, pane.y + pane.height), true);
  const ImU32 line = IM_COL32(110, 110, 120, 150);
  // Only the lines and dots inside the pane: a 32x zoom of a large image would otherwise mean millions.
  const int x0 = std::max(0, static_cast<int>(std::floor((pane.x - p.image.x) / p.zoom)));
  const int x1 = std::min(width, static_cast<int>(std::ceil((pane.x + pane.width - p.image.x) / p.zoom)));
  const int r0 = std::max(0, static_cast<int>(std::floor((pane.y - p.image.y) / p.zoom)));
  const int r1 = std::min(height, static_cast<int>(std::ceil((pane.y + pane.height - p.image.y) / p.zoom)));
  const float top = p.image.y + static_cast<float>(r0) * p.zoom;
  const float bottom = p.image.y + static_cast<float>(r1) * p.zoom;
  const float left = p.image.x + static_cast<float>(x0) * p.zoom;
  const float right = p.image.x + static_cast<float>(x1) * p.zoom;
  for (int x = x0; x <= x1; ++x) {
    const float sx = p.image.x + static_cast<float>(x) * p.zoom + 0.5f;
    list.AddLine(ImVec2(sx, top), ImVec2(sx, bottom), line);
  }
  for (int r = r0; r <= r1; ++r) {
    const float sy = p.image.y + static_cast<float>(r) * p.zoom + 0.5f;
    list.AddLine(ImVec2(left, sy), ImVec2(right, sy), line);
  }
  if (p.zoom >= kCentresFrom) {
    const ImU32 dot = IM_COL32(150, 150, 160, 200);
    const float half = p.zoom >= 16 ? 1.5f : 1.0f;
    for (int r = r0; r < r1; ++r) {
      const float cy = p.image.y + (static_cast<float>(r) + 0.5f) * p.zoom;
      for (int x = x0; x < x1; ++x) {
        const float cx = p.image.x + (static_cast<float>(x) + 0.5f) * p.zoom;
        list.AddRectFilled(ImVec2(cx - half, cy - half), ImVec2(cx + half, cy + half), dot);
      }
    }
  }
  list.PopClipRect();
}

void draw_ideal_primitives(ImDrawList& list, const ImagePlacement& p, int height, const Scene& scene) {
  const ScreenRect& pane = p.pane;
  list.PushClipRect(ImVec2(pane.x, pane.y), ImVec2(pane.x + pane.width, pane.y + pane.height), true);
  const ImU32 ideal = IM_COL32(255, 220, 0, 230);
  for (const Line& line : scene.lines) {
    const glm::vec2 a = line.start.position;
    const glm::vec2 b = line.end.position;
    if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y)) continue;
    const auto [ax, ay] = image_to_screen(p, height, a.x, a.y);
    const auto [bx, by] = image_to_screen(p, height, b.x, b.y);
    list.AddLine(ImVec2(ax, ay), ImVec2(bx, by), ideal, 1.5f);
    list.AddCircleFilled(ImVec2(ax, ay), 3, ideal, 8);
    list.AddCircleFilled(ImVec2(bx, by), 3, ideal, 8);
  }
  list.PopClipRect();
}

void draw_inspector(ImDrawList& list, const ViewLayout& layout, const ViewerSession& session, float sx,
                    float sy, bool at_point) {
  const int w = session.width(), h = session.height();
  for (const ImagePlacement& p : layout.panes) {
    const auto pixel = pixel_under(p, w, h, sx, sy);
    if (!pixel) continue;
    const auto [x, y] = *pixel;
    const auto [px, py] = image_to_screen(p, h, static_cast<float>(x), static_cast<float>(y + 1));
    list.AddRect(ImVec2(px, py), ImVec2(px + p.zoom, py + p.zoom), IM_COL32(255, 255, 255, 255), 0, 0,
                 p.zoom >= 4 ? 2.0f : 1.0f);
    if (at_point) {
      ImGui::SetNextWindowPos(ImVec2(sx + 16, sy + 16));
      ImGui::Begin("inspector", nullptr,
                   ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                       ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing);
    } else {
      ImGui::BeginTooltip();
    }
    ImGui::Text("pixel (%d, %d), centre (%.1f, %.1f)", x, y, x + 0.5, y + 0.5);
    rgba_line("CPU", session.cpu(), x, y);
    rgba_line("GL", session.gl(), x, y);
    if (at_point)
      ImGui::End();
    else
      ImGui::EndTooltip();
    return;
  }
}

}  // namespace gfxlab::viewer
