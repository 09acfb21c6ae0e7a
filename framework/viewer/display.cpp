#include "viewer/display.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace gfxlab::viewer {

namespace {

ImTextureID texture_id(const ImageTexture& texture) {
  return reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(texture.id()));
}

/// The part [u0, u1] (fractions of the width) of `texture`, drawn at `placement`.
void draw_texture(ImDrawList& list, const ImagePlacement& placement, const ImageTexture& texture,
                  float u0 = 0, float u1 = 1) {
  if (!texture.ready()) return;
  const float w = static_cast<float>(texture.width()) * placement.zoom;
  const float h = static_cast<float>(texture.height()) * placement.zoom;
  const ImVec2 p0(placement.image.x + u0 * w, placement.image.y);
  const ImVec2 p1(placement.image.x + u1 * w, placement.image.y + h);
  list.AddImage(texture_id(texture), p0, p1, ImVec2(u0, 0), ImVec2(u1, 1));
}

/// The whole of `texture`, as large as fits into `pane` (leaving room for the caption), centred, square
/// pixels.
void draw_fitted(ImDrawList& list, const ScreenRect& pane, const ImageTexture& texture) {
  if (!texture.ready()) return;
  constexpr float kMargin = 28;
  const float w = static_cast<float>(texture.width()), h = static_cast<float>(texture.height());
  const float scale =
      std::max(1e-3f, std::min((pane.width - 2 * kMargin) / w, (pane.height - 2 * kMargin) / h));
  const float x = std::floor(pane.x + (pane.width - w * scale) / 2);
  const float y = std::floor(pane.y + (pane.height - h * scale) / 2);
  list.AddImage(texture_id(texture), ImVec2(x, y), ImVec2(x + w * scale, y + h * scale));
}

void caption(ImDrawList& list, const ImagePlacement& placement, float x_offset, const char* text) {
  const ImVec2 at(placement.pane.x + x_offset + 8, placement.pane.y + 6);
  const ImVec2 size = ImGui::CalcTextSize(text);
  list.AddRectFilled(ImVec2(at.x - 4, at.y - 2), ImVec2(at.x + size.x + 4, at.y + size.y + 2),
                     IM_COL32(0, 0, 0, 170), 3);
  list.AddText(at, IM_COL32(255, 255, 255, 255), text);
}

}  // namespace

ImageTexture::~ImageTexture() {
  if (texture_ != 0) glDeleteTextures(1, &texture_);
}

void ImageTexture::allocate(int width, int height) {
  if (texture_ == 0) {
    glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_A, GL_ONE);  // shown opaque, however it was drawn
  }
  glBindTexture(GL_TEXTURE_2D, texture_);
  if (width == width_ && height == height_) return;
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  width_ = width;
  height_ = height;
}

void ImageTexture::update(const Image& image, std::uint64_t generation) {
  if (image.empty() || (generation == generation_ && texture_ != 0)) return;
  std::vector<std::uint8_t> rgba = image.to_rgba8_top_down();
  allocate(image.width(), image.height());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  // Rows top first: texture row 0 is the image's top row, which ImGui draws at v = 0 (the top).
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  glBindTexture(GL_TEXTURE_2D, 0);
  generation_ = generation;
}

void blit_to_window(const RenderTarget& target, const ImagePlacement& p, int framebuffer_height,
                    float scale) {
  auto px = [scale](float v) { return static_cast<int>(std::lround(v * scale)); };
  const int pane_x = px(p.pane.x), pane_width = px(p.pane.width), pane_height = px(p.pane.height);
  glEnable(GL_SCISSOR_TEST);
  glScissor(pane_x, framebuffer_height - px(p.pane.y) - pane_height, pane_width, pane_height);
  // The image's bottom-left pixel lands at the bottom of its rectangle: GL's window origin is bottom-left
  // too.
  const int x0 = px(p.image.x), top = px(p.image.y);
  const int x1 = px(p.image.x + static_cast<float>(target.spec().width) * p.zoom);
  const int bottom = px(p.image.y + static_cast<float>(target.spec().height) * p.zoom);
  target.blit_color(0, x0, framebuffer_height - bottom, x1, framebuffer_height - top);
  glDisable(GL_SCISSOR_TEST);
}

void draw_images(ImDrawList& list, const ViewLayout& layout, const ViewSettings& settings,
                 const DisplayTextures& textures) {
  for (std::size_t i = 0; i < layout.panes.size(); ++i) {
    const ImagePlacement& p = layout.panes[i];
    list.PushClipRect(ImVec2(p.pane.x, p.pane.y), ImVec2(p.pane.x + p.pane.width, p.pane.y + p.pane.height),
                      true);
    switch (settings.mode) {
      case DisplayMode::Cpu:
        draw_texture(list, p, textures.cpu);
        caption(list, p, 0, "CPU version");
        break;
      case DisplayMode::Gl:
        if (!textures.gl_blitted) draw_texture(list, p, textures.gl);
        caption(list, p, 0, "GL version");
        break;
      case DisplayMode::Split:
        draw_texture(list, p, i == 0 ? textures.cpu : textures.gl);
        caption(list, p, 0, i == 0 ? "CPU version" : "GL version");
        break;
      case DisplayMode::Diff:
        draw_texture(list, p, textures.difference);
        caption(list, p, 0, "difference |CPU - GL| (black: equal)");
        break;
      case DisplayMode::Wipe: {
        const float t = std::clamp(settings.wipe, 0.0f, 1.0f);
        draw_texture(list, p, textures.cpu, 0, t);
        draw_texture(list, p, textures.gl, t, 1);
        const float x = p.image.x + t * p.image.width;
        list.AddLine(ImVec2(x, p.image.y), ImVec2(x, p.image.y + p.image.height),
                     IM_COL32(255, 255, 255, 230), 2);
        caption(list, p, 0, "CPU  |  GL (drag to wipe)");
        break;
      }
      case DisplayMode::Buffer: {
        const ImageTexture& picture = i == 0 ? textures.cpu_buffer : textures.gl_buffer;
        draw_fitted(list, p.pane, picture);
        caption(list, p, 0, i == 0 ? "CPU version's buffer" : "GL version's buffer");
        break;
      }
    }
    list.PopClipRect();
  }
}

}  // namespace gfxlab::viewer
