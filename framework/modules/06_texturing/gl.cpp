// Module 06's GL textures (see texturing_gl.h).
#include "modules/06_texturing/gl.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>

namespace gfxlab::texturing {

namespace {

GLint gl_wrap(WrapMode wrap) {
  switch (wrap) {
    case WrapMode::ClampToEdge:
      return GL_CLAMP_TO_EDGE;
    case WrapMode::MirroredRepeat:
      return GL_MIRRORED_REPEAT;
    case WrapMode::Repeat:
      break;
  }
  return GL_REPEAT;
}

/// The image's texels as 8-bit RGBA, bottom row first (glTexImage2D's order).
std::vector<std::uint8_t> rgba8(const Image& image) {
  std::vector<std::uint8_t> out;
  out.reserve(image.pixels().size() * 4);
  for (const Color& c : image.pixels())
    for (int k = 0; k < 4; ++k) out.push_back(quantize_channel(c[k]));
  return out;
}

void upload_level(GLenum target, int level, const Image& image) {
  const std::vector<std::uint8_t> texels = rgba8(image);
  glTexImage2D(target, level, GL_RGBA8, image.width(), image.height(), 0, GL_RGBA, GL_UNSIGNED_BYTE,
               texels.data());
}

}  // namespace

GlTexture::GlTexture() {
  glGenTextures(1, &id_);
}

GlTexture::~GlTexture() {
  glDeleteTextures(1, &id_);
}

void upload_texture_2d(const GlTexture& texture, const std::vector<Image>& levels, Filter filter,
                       WrapMode wrap) {
  glBindTexture(GL_TEXTURE_2D, texture.id());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const int count =
      filter == Filter::Trilinear ? static_cast<int>(std::min<std::size_t>(levels.size(), 15)) : 1;
  for (int level = 0; level < count; ++level)
    if (!levels[static_cast<std::size_t>(level)].empty())
      upload_level(GL_TEXTURE_2D, level, levels[static_cast<std::size_t>(level)]);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, std::max(count - 1, 0));
  const GLint min = filter == Filter::Nearest    ? GL_NEAREST
                    : filter == Filter::Bilinear ? GL_LINEAR
                                                 : GL_LINEAR_MIPMAP_LINEAR;
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, min);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter == Filter::Nearest ? GL_NEAREST : GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, gl_wrap(wrap));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, gl_wrap(wrap));
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);  // GL's default, for whatever uploads next
}

void upload_cube_map(const GlTexture& texture, const std::array<Image, 6>& faces) {
  glBindTexture(GL_TEXTURE_CUBE_MAP, texture.id());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (int f = 0; f < 6; ++f)
    if (!faces[static_cast<std::size_t>(f)].empty())
      upload_level(static_cast<GLenum>(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f), 0,
                   faces[static_cast<std::size_t>(f)]);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAX_LEVEL, 0);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
}

MipmapDifference generated_mipmap_difference(const std::vector<Image>& pyramid) {
  MipmapDifference out;
  if (pyramid.empty()) return out;
  GlTexture texture;
  glBindTexture(GL_TEXTURE_2D, texture.id());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  upload_level(GL_TEXTURE_2D, 0, pyramid[0]);
  glGenerateMipmap(GL_TEXTURE_2D);
  double sum = 0, texels = 0, over = 0;
  for (std::size_t level = 0; level < pyramid.size(); ++level) {
    GLint w = 0, h = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, static_cast<GLint>(level), GL_TEXTURE_WIDTH, &w);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, static_cast<GLint>(level), GL_TEXTURE_HEIGHT, &h);
    const Image& mine = pyramid[level];
    if (w != mine.width() || h != mine.height() || w == 0) break;
    std::vector<std::uint8_t> theirs(static_cast<std::size_t>(w) * h * 4);
    glGetTexImage(GL_TEXTURE_2D, static_cast<GLint>(level), GL_RGBA, GL_UNSIGNED_BYTE, theirs.data());
    const std::vector<std::uint8_t> ours = rgba8(mine);
    int level_max = 0;
    for (std::size_t t = 0; t < ours.size() / 4; ++t) {
      int texel_max = 0;
      for (int k = 0; k < 3; ++k) {
        const int d = std::abs(int{ours[4 * t + k]} - int{theirs[4 * t + k]});
        texel_max = std::max(texel_max, d);
        sum += d;
      }
      level_max = std::max(level_max, texel_max);
      over += texel_max > 1 ? 1 : 0;
      texels += 1;
    }
    out.level_max.push_back(level_max);
    out.max_steps = std::max(out.max_steps, level_max);
    ++out.levels_compared;
  }
  glBindTexture(GL_TEXTURE_2D, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  out.mean_steps = texels > 0 ? sum / (3 * texels) : 0;
  out.over_one = texels > 0 ? over / texels : 0;
  return out;
}

}  // namespace gfxlab::texturing
