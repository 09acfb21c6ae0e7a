#include "gl/buffer_texture.h"

namespace gfxlab {

namespace {

/// A new texture reading `buffer`; the active unit's buffer texture binding is kept as it was (so
/// making one never unbinds another that was bound there).
GLuint texture_over(GLuint buffer) {
  GLint bound = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_BUFFER, &bound);
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_BUFFER, texture);
  glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, buffer);
  glBindTexture(GL_TEXTURE_BUFFER, static_cast<GLuint>(bound));
  return texture;
}

}  // namespace

BufferTexture::BufferTexture(const std::vector<float>& texels, GLenum usage) {
  glGenBuffers(1, &buffer_);
  glBindBuffer(GL_TEXTURE_BUFFER, buffer_);
  const std::vector<float> one(4, 0.0f);
  const std::vector<float>& data = texels.empty() ? one : texels;
  glBufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), usage);
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
  texture_ = texture_over(buffer_);
}

BufferTexture BufferTexture::over(GLuint buffer) {
  BufferTexture out;
  out.buffer_ = buffer;
  out.owns_buffer_ = false;
  out.texture_ = texture_over(buffer);
  return out;
}

BufferTexture::~BufferTexture() {
  if (texture_) glDeleteTextures(1, &texture_);
  if (owns_buffer_ && buffer_) glDeleteBuffers(1, &buffer_);
}

BufferTexture::BufferTexture(BufferTexture&& other) noexcept
    : buffer_(other.buffer_), texture_(other.texture_), owns_buffer_(other.owns_buffer_) {
  other.buffer_ = 0;
  other.texture_ = 0;
}

void BufferTexture::bind(const ShaderProgram& program, const char* uniform, int unit) const {
  glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
  glBindTexture(GL_TEXTURE_BUFFER, texture_);
  glUniform1i(program.uniform(uniform), unit);
}

}  // namespace gfxlab
