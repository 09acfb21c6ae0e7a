#pragma once
// An off-screen render target (framebuffer object) and its read-back into the framework's Image.

#include <glad/gl.h>

#include "image/image.h"

namespace gfxlab {

/// What a GL render needs besides the colour buffer. Only what is asked for is allocated.
struct RenderTargetSpec {
  int width = 0;
  int height = 0;
  bool depth = false;  ///< attach a depth buffer (3D scenes only)
  int samples = 1;     ///< multisample count; > 1 renders into an MSAA buffer resolved on read-back
  DepthFormat depth_format = DepthFormat::Unorm24;  ///< the depth attachment's format

  bool operator==(const RenderTargetSpec&) const = default;
};

/// The GL internal format of a depth format: GL_DEPTH_COMPONENT16, 24 or 32F (reversed Z is 32F too).
GLenum gl_depth_format(DepthFormat format);

/// An FBO with an RGBA8 colour attachment and, when asked for, a depth attachment.
/// Needs a current GL context for its whole life.
class RenderTarget {
 public:
  /// Creates the FBO; throws std::runtime_error if it is incomplete (the status is named), and InputError
  /// for a size <= 0 or over GL_MAX_RENDERBUFFER_SIZE, or a sample count < 1 or over GL_MAX_SAMPLES.
  /// Leaves the caller's framebuffer and renderbuffer bindings as they were.
  explicit RenderTarget(const RenderTargetSpec& spec);
  /// Deletes the FBO and its buffers; needs the context it was made in to be current.
  ~RenderTarget();
  RenderTarget(const RenderTarget&) = delete;
  RenderTarget& operator=(const RenderTarget&) = delete;

  /// Binds the FBO for drawing and sets the viewport to the whole target.
  void bind() const;
  /// Reads the colour buffer back (resolving multisampling first) into an image, bottom-left origin.
  /// Leaves the caller's framebuffer bindings and pack alignment as they were.
  Image read_color() const;
  /// Copies the colour buffer (resolved first when multisampled) on the GPU into the rectangle
  /// (x0, y0)-(x1, y1) of the draw framebuffer `destination` (0: the window's), nearest-neighbour, with
  /// no read-back: how the viewer shows the GL version when nothing needs its pixels on the CPU. x1 < x0
  /// or y1 < y0 mirrors it; the scissor test, when enabled, clips it. Leaves the caller's bindings as
  /// they were.
  void blit_color(GLuint destination, int x0, int y0, int x1, int y1) const;
  /// Reads the depth buffer back (a multisampled one is resolved to one sample per pixel first).
  /// Throws std::logic_error when the target has no depth.
  DepthBuffer read_depth() const;

  /// The spec the target was made with.
  const RenderTargetSpec& spec() const { return spec_; }
  /// True when the target has a depth attachment.
  bool has_depth() const { return spec_.depth; }
  /// The FBO to draw into (multisampled when spec().samples > 1).
  GLuint framebuffer() const { return fbo_; }

 private:
  /// The FBO whose colour is this target's one sample per pixel: the target's own, or (multisampled,
  /// which may be neither read nor scaled nor mirrored) its resolve FBO after resolving into it.
  /// Changes the framebuffer bindings; callers hold a BindingGuard.
  GLuint resolved_color() const;

  RenderTargetSpec spec_;
  GLuint fbo_ = 0;
  GLuint color_ = 0;
  GLuint depth_ = 0;
  GLuint resolve_fbo_ = 0;
  GLuint resolve_color_ = 0;
};

}  // namespace gfxlab
