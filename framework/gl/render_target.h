#pragma once
// An off-screen render target (framebuffer object) and its read-back into the framework's Image.

#include <glad/gl.h>

#include "image/image.h"

namespace gfxlab {

/// What a GL render needs besides the colour buffer. Only what is asked for is allocated.
struct RenderTargetSpec {
  int width = 0;
  int height = 0;
  bool depth = false;  ///< attach a 24-bit depth buffer (3D scenes only)
  int samples = 1;     ///< multisample count; > 1 renders into an MSAA buffer resolved on read-back
};

/// An FBO with an RGBA8 colour attachment and, when asked for, a depth attachment.
/// Needs a current GL context for its whole life.
class RenderTarget {
 public:
  /// Creates the FBO; throws std::runtime_error if it is incomplete (the status is named).
  explicit RenderTarget(const RenderTargetSpec& spec);
  ~RenderTarget();
  RenderTarget(const RenderTarget&) = delete;
  RenderTarget& operator=(const RenderTarget&) = delete;

  /// Binds the FBO for drawing and sets the viewport to the whole target.
  void bind() const;
  /// Reads the colour buffer back (resolving multisampling first) into an image, bottom-left origin.
  Image read_color() const;
  /// Reads the depth buffer back; only valid when the target has depth.
  DepthBuffer read_depth() const;

  const RenderTargetSpec& spec() const { return spec_; }
  bool has_depth() const { return spec_.depth; }
  GLuint framebuffer() const { return fbo_; }

 private:
  RenderTargetSpec spec_;
  GLuint fbo_ = 0;
  GLuint color_ = 0;
  GLuint depth_ = 0;
  GLuint resolve_fbo_ = 0;
  GLuint resolve_color_ = 0;
};

}  // namespace gfxlab
