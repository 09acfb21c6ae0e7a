#pragma once
// Showing the images: GL textures of the CPU, GL and difference images, drawn into the viewport's panes
// for each display mode (one version, side by side, difference heat map, A/B wipe).

#include <glad/gl.h>

#include <cstdint>

#include "gl/render_target.h"
#include "image/image.h"
#include "viewer/layout.h"

struct ImDrawList;

namespace gfxlab::viewer {

/// An RGBA8 texture holding one image, sampled nearest so enlarged pixels stay square. Needs the window's
/// GL context for its whole life.
class ImageTexture {
 public:
  ImageTexture() = default;
  ~ImageTexture();
  ImageTexture(const ImageTexture&) = delete;
  ImageTexture& operator=(const ImageTexture&) = delete;

  /// Uploads `image` (alpha shown as opaque) when `generation` differs from the last upload's.
  void update(const Image& image, std::uint64_t generation);

  /// True once an image has been uploaded.
  bool ready() const { return texture_ != 0 && width_ > 0; }
  /// The GL texture name, for ImGui draw lists.
  GLuint id() const { return texture_; }
  /// Size of the uploaded image.
  int width() const { return width_; }
  /// See width().
  int height() const { return height_; }

 private:
  /// Creates the texture, or gives it a new size (contents undefined).
  void allocate(int width, int height);

  GLuint texture_ = 0;
  int width_ = 0, height_ = 0;
  std::uint64_t generation_ = 0;
};

/// The textures a frame draws from.
struct DisplayTextures {
  ImageTexture cpu;
  ImageTexture gl;
  ImageTexture difference;
  ImageTexture cpu_buffer;  ///< buffer mode: the CPU version's picture of the buffer
  ImageTexture gl_buffer;   ///< ... and the GL version's
  bool gl_blitted = false;  ///< the GL image is drawn by blit_to_window, not from `gl`
};

/// Draws `target` (the GL version left on the GPU) straight into the window's framebuffer at `placement`,
/// clipped to its pane (the window `framebuffer_height` pixels tall, `scale` framebuffer pixels per
/// screen pixel). Call after clearing the window and before ImGui draws over it.
void blit_to_window(const RenderTarget& target, const ImagePlacement& placement, int framebuffer_height,
                    float scale);

/// Draws the images `settings.mode` shows into `layout`'s panes, with a caption per pane: the CPU or the
/// GL image, both side by side, the heat map, or the CPU image left of the wipe line and the GL image
/// right of it; or both versions' pictures of a buffer, each fitted into its pane.
void draw_images(ImDrawList& draw_list, const ViewLayout& layout, const ViewSettings& settings,
                 const DisplayTextures& textures);

}  // namespace gfxlab::viewer
