#pragma once
// Module 06's GL host code for textures: the same texels, filter and wrap modes as the CPU version,
// the student's 06.4 pyramid uploaded level by level, and the comparison with glGenerateMipmap.
// Needs a current GL context for the textures' whole life.

#include <glad/gl.h>

#include <array>
#include <vector>

#include "image/image.h"
#include "modules/06_texturing/scene.h"

namespace gfxlab::texturing {

/// A GL texture object, deleted with its owner.
class GlTexture {
 public:
  GlTexture();
  ~GlTexture();
  GlTexture(const GlTexture&) = delete;
  GlTexture& operator=(const GlTexture&) = delete;
  GLuint id() const { return id_; }

 private:
  GLuint id_ = 0;
};

/// Uploads a 2D texture as GL_RGBA8: `levels` are the base level (nearest, bilinear) or the whole
/// pyramid (trilinear: GL_TEXTURE_MAX_LEVEL = levels - 1), with the filter and wrap modes set. A
/// pyramid whose sizes are not GL's leaves the texture incomplete, and GL samples it as black.
void upload_texture_2d(const GlTexture& texture, const std::vector<Image>& levels, Filter filter,
                       WrapMode wrap);

/// Uploads a cube map as GL_RGBA8, GL_LINEAR and GL_CLAMP_TO_EDGE, faces +X, -X, +Y, -Y, +Z, -Z.
void upload_cube_map(const GlTexture& texture, const std::array<Image, 6>& faces);

/// How far a pyramid is from the one glGenerateMipmap makes from its base level (read back with
/// glGetTexImage), over every level both have, in 8-bit steps.
struct MipmapDifference {
  int levels_compared = 0;
  int max_steps = 0;           ///< the largest channel difference
  double mean_steps = 0;       ///< the mean over all texels and RGB channels of the compared levels
  double over_one = 0;         ///< the share of texels with some channel more than one step apart
  std::vector<int> level_max;  ///< max_steps for each level
};

/// Compares `pyramid` (level 0 its base) with glGenerateMipmap's on llvmpipe.
MipmapDifference generated_mipmap_difference(const std::vector<Image>& pyramid);

}  // namespace gfxlab::texturing
