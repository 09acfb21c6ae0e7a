#include "gl/context.h"

#include <glad/gl.h>

namespace gfxlab {

namespace {

std::string gl_string(GLenum name) {
  if (glGetString == nullptr) return "(GL not loaded)";
  const GLubyte* text = glGetString(name);
  return text != nullptr ? std::string(reinterpret_cast<const char*>(text)) : std::string("(unknown)");
}

}  // namespace

std::string GlContext::description() const {
  return gl_string(GL_VERSION) + " / " + gl_string(GL_RENDERER);
}

}  // namespace gfxlab
