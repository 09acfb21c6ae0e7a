#include "gl/render_target.h"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/errors.h"

namespace gfxlab {

namespace {

std::string framebuffer_status_name(GLenum status) {
  switch (status) {
    case GL_FRAMEBUFFER_COMPLETE:
      return "GL_FRAMEBUFFER_COMPLETE";
    case GL_FRAMEBUFFER_UNDEFINED:
      return "GL_FRAMEBUFFER_UNDEFINED";
    case GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT:
      return "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT";
    case GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT:
      return "GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT";
    case GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER:
      return "GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER";
    case GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER:
      return "GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER";
    case GL_FRAMEBUFFER_UNSUPPORTED:
      return "GL_FRAMEBUFFER_UNSUPPORTED";
    case GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE:
      return "GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE";
    case GL_FRAMEBUFFER_INCOMPLETE_LAYER_TARGETS:
      return "GL_FRAMEBUFFER_INCOMPLETE_LAYER_TARGETS";
    default:
      return "framebuffer status " + std::to_string(status);
  }
}

GLint get_integer(GLenum name) {
  GLint value = 0;
  glGetIntegerv(name, &value);
  return value;
}

/// Restores the framebuffer and renderbuffer bindings (and the pack alignment) on scope exit,
/// so creating or reading a target leaves the caller's GL state as it was.
class BindingGuard {
 public:
  BindingGuard()
      : draw_(get_integer(GL_DRAW_FRAMEBUFFER_BINDING)),
        read_(get_integer(GL_READ_FRAMEBUFFER_BINDING)),
        renderbuffer_(get_integer(GL_RENDERBUFFER_BINDING)),
        pack_alignment_(get_integer(GL_PACK_ALIGNMENT)) {}
  ~BindingGuard() {
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(draw_));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(read_));
    glBindRenderbuffer(GL_RENDERBUFFER, static_cast<GLuint>(renderbuffer_));
    glPixelStorei(GL_PACK_ALIGNMENT, pack_alignment_);
  }
  BindingGuard(const BindingGuard&) = delete;
  BindingGuard& operator=(const BindingGuard&) = delete;

 private:
  GLint draw_;
  GLint read_;
  GLint renderbuffer_;
  GLint pack_alignment_;
};

/// A renderbuffer of `format`, multisampled when samples > 1.
GLuint make_renderbuffer(GLenum format, int samples, int width, int height) {
  GLuint renderbuffer = 0;
  glGenRenderbuffers(1, &renderbuffer);
  glBindRenderbuffer(GL_RENDERBUFFER, renderbuffer);
  if (samples > 1) {
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width, height);
  } else {
    glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
  }
  return renderbuffer;
}

/// Throws when the framebuffer bound to GL_FRAMEBUFFER is incomplete, naming the status.
void require_complete(const char* what) {
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error(std::string("render target: ") + what + " is incomplete (" +
                             framebuffer_status_name(status) + ")");
}

void validate(const RenderTargetSpec& spec) {
  const std::string size = std::to_string(spec.width) + "x" + std::to_string(spec.height);
  if (spec.width <= 0 || spec.height <= 0)
    throw InputError("render target: size must be positive, got " + size);
  const GLint max_size = get_integer(GL_MAX_RENDERBUFFER_SIZE);
  if (spec.width > max_size || spec.height > max_size)
    throw InputError("render target: size " + size + " is over this GL's limit of " +
                     std::to_string(max_size));
  if (spec.samples < 1)
    throw InputError("render target: samples must be at least 1, got " + std::to_string(spec.samples));
  const GLint max_samples = get_integer(GL_MAX_SAMPLES);
  if (spec.samples > max_samples)
    throw InputError("render target: " + std::to_string(spec.samples) +
                     " samples asked for, this GL offers " + std::to_string(max_samples) + " at most");
}

/// Deletes the framebuffers and renderbuffers (0 is skipped by GL) and zeroes the names.
void delete_objects(GLuint& fbo, GLuint& resolve_fbo, GLuint& color, GLuint& depth, GLuint& resolve_color) {
  const GLuint framebuffers[] = {fbo, resolve_fbo};
  const GLuint renderbuffers[] = {color, depth, resolve_color};
  glDeleteFramebuffers(2, framebuffers);
  glDeleteRenderbuffers(3, renderbuffers);
  fbo = resolve_fbo = color = depth = resolve_color = 0;
}

}  // namespace

GLenum gl_depth_format(DepthFormat format) {
  switch (format) {
    case DepthFormat::Unorm16:
      return GL_DEPTH_COMPONENT16;
    case DepthFormat::Unorm24:
      return GL_DEPTH_COMPONENT24;
    case DepthFormat::Float32:
    case DepthFormat::ReversedFloat32:
      return GL_DEPTH_COMPONENT32F;
  }
  return GL_DEPTH_COMPONENT24;
}

RenderTarget::RenderTarget(const RenderTargetSpec& spec) : spec_(spec) {
  validate(spec_);
  const BindingGuard guard;
  try {
    glGenFramebuffers(1, &fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    color_ = make_renderbuffer(GL_RGBA8, spec_.samples, spec_.width, spec_.height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
    if (spec_.depth) {
      depth_ =
          make_renderbuffer(gl_depth_format(spec_.depth_format), spec_.samples, spec_.width, spec_.height);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
    }
    require_complete("the framebuffer");

    if (spec_.samples > 1) {
      glGenFramebuffers(1, &resolve_fbo_);
      glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
      resolve_color_ = make_renderbuffer(GL_RGBA8, 1, spec_.width, spec_.height);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_color_);
      require_complete("the multisample resolve framebuffer");
    }
  } catch (...) {
    delete_objects(fbo_, resolve_fbo_, color_, depth_, resolve_color_);
    throw;
  }
}

RenderTarget::~RenderTarget() {
  delete_objects(fbo_, resolve_fbo_, color_, depth_, resolve_color_);
}

void RenderTarget::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, spec_.width, spec_.height);
}

GLuint RenderTarget::resolved_color() const {
  if (spec_.samples <= 1) return fbo_;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
  glBlitFramebuffer(0, 0, spec_.width, spec_.height, 0, 0, spec_.width, spec_.height, GL_COLOR_BUFFER_BIT,
                    GL_NEAREST);
  return resolve_fbo_;
}

Image RenderTarget::read_color() const {
  const BindingGuard guard;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolved_color());
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(spec_.width) * spec_.height * 4);
  glReadPixels(0, 0, spec_.width, spec_.height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  return Image::from_rgba8_bottom_up(spec_.width, spec_.height, rgba.data());
}

void RenderTarget::blit_color(GLuint destination, int x0, int y0, int x1, int y1) const {
  const BindingGuard guard;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolved_color());
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, destination);
  glBlitFramebuffer(0, 0, spec_.width, spec_.height, x0, y0, x1, y1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

DepthBuffer RenderTarget::read_depth() const {
  if (!spec_.depth) throw std::logic_error("render target: read_depth on a target without a depth buffer");
  const BindingGuard guard;
  // A multisampled depth buffer is first resolved (one sample per pixel) into a temporary one.
  GLuint resolve_fbo = 0;
  GLuint resolve_depth = 0;
  GLuint source = fbo_;
  if (spec_.samples > 1) {
    glGenFramebuffers(1, &resolve_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
    resolve_depth = make_renderbuffer(gl_depth_format(spec_.depth_format), 1, spec_.width, spec_.height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, resolve_depth);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
    glBlitFramebuffer(0, 0, spec_.width, spec_.height, 0, 0, spec_.width, spec_.height, GL_DEPTH_BUFFER_BIT,
                      GL_NEAREST);
    source = resolve_fbo;
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, source);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  DepthBuffer depth(spec_.width, spec_.height);
  std::vector<float> values(static_cast<std::size_t>(spec_.width) * spec_.height);
  glReadPixels(0, 0, spec_.width, spec_.height, GL_DEPTH_COMPONENT, GL_FLOAT, values.data());
  for (int y = 0; y < spec_.height; ++y)
    for (int x = 0; x < spec_.width; ++x)
      depth.at(x, y) = values[static_cast<std::size_t>(y) * spec_.width + x];
  glDeleteFramebuffers(1, &resolve_fbo);
  glDeleteRenderbuffers(1, &resolve_depth);
  return depth;
}

}  // namespace gfxlab
