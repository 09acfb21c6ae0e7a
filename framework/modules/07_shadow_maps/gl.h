#pragma once
// Module 07's GL host code for the depth pass: one depth-only framebuffer object per shadow map,
// its GL_DEPTH_COMPONENT24 texture (GL_NEAREST, GL_CLAMP_TO_BORDER with border depth 1, compare
// mode none, so the student's shader reads it with texelFetch), drawn with the framework's
// shaders/07_shadow_maps/shadow_depth.{vert,frag} from the same light clip positions the CPU uses.
// Needs a current GL context for the whole life of each object.

#include <glad/gl.h>

#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "module_api/gl_session.h"
#include "modules/05_shading/pipeline.h"

namespace gfxlab::shadow_maps {

/// A size x size depth texture attached to a depth-only framebuffer object.
class GlShadowMap {
 public:
  /// Creates the texture and the FBO; throws std::runtime_error when the FBO is incomplete.
  explicit GlShadowMap(int size);
  ~GlShadowMap();
  GlShadowMap(const GlShadowMap&) = delete;
  GlShadowMap& operator=(const GlShadowMap&) = delete;

  /// The depth pass: every triangle of `prepared` through `view_projection` (both faces, depth test
  /// LESS, cleared to 1) with the shadow_depth shaders of module `folder` (07's). Leaves
  /// GL_FRAMEBUFFER bound to 0; the caller rebinds its own target.
  void render(GlSession& gl, const std::string& folder, const shading::PreparedScene& prepared,
              const glm::mat4& view_projection);
  /// The depth texture.
  GLuint texture() const { return texture_; }
  /// The depths the pass stored, size * size, bottom row first (for the shadow_map buffer view).
  std::vector<float> read_depth() const;
  int size() const { return size_; }

 private:
  int size_ = 0;
  GLuint texture_ = 0;
  GLuint fbo_ = 0;
};

}  // namespace gfxlab::shadow_maps
