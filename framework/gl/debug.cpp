#include "gl/debug.h"

#include <cstdio>
#include <sstream>

namespace gfxlab {

namespace {

const char* debug_source_name(GLenum source) {
  switch (source) {
    case GL_DEBUG_SOURCE_API:
      return "api";
    case GL_DEBUG_SOURCE_WINDOW_SYSTEM:
      return "window system";
    case GL_DEBUG_SOURCE_SHADER_COMPILER:
      return "shader compiler";
    case GL_DEBUG_SOURCE_THIRD_PARTY:
      return "third party";
    case GL_DEBUG_SOURCE_APPLICATION:
      return "application";
    default:
      return "other";
  }
}

const char* debug_type_name(GLenum type) {
  switch (type) {
    case GL_DEBUG_TYPE_ERROR:
      return "error";
    case GL_DEBUG_TYPE_DEPRECATED_BEHAVIOR:
      return "deprecated";
    case GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR:
      return "undefined behaviour";
    case GL_DEBUG_TYPE_PORTABILITY:
      return "portability";
    case GL_DEBUG_TYPE_PERFORMANCE:
      return "performance";
    case GL_DEBUG_TYPE_MARKER:
      return "marker";
    case GL_DEBUG_TYPE_PUSH_GROUP:
      return "push group";
    case GL_DEBUG_TYPE_POP_GROUP:
      return "pop group";
    default:
      return "other";
  }
}

const char* debug_severity_name(GLenum severity) {
  switch (severity) {
    case GL_DEBUG_SEVERITY_HIGH:
      return "high";
    case GL_DEBUG_SEVERITY_MEDIUM:
      return "medium";
    case GL_DEBUG_SEVERITY_LOW:
      return "low";
    default:
      return "notification";
  }
}

void GLAD_API_PTR print_debug_message(GLenum source, GLenum type, GLuint /*id*/, GLenum severity,
                                      GLsizei length, const GLchar* message, const void* /*user*/) {
  // Notifications are noise; compiler messages reach the user as ShaderError, with file names.
  if (severity == GL_DEBUG_SEVERITY_NOTIFICATION || source == GL_DEBUG_SOURCE_SHADER_COMPILER) return;
  const int shown = length >= 0 ? static_cast<int>(length) : -1;
  if (shown >= 0) {
    std::fprintf(stderr, "gl debug [%s/%s/%s]: %.*s\n", debug_source_name(source), debug_type_name(type),
                 debug_severity_name(severity), shown, message);
  } else {
    std::fprintf(stderr, "gl debug [%s/%s/%s]: %s\n", debug_source_name(source), debug_type_name(type),
                 debug_severity_name(severity), message);
  }
}

}  // namespace

void install_gl_debug_output() {
  if (!GLAD_GL_KHR_debug || glDebugMessageCallback == nullptr) return;
  glEnable(GL_DEBUG_OUTPUT);
  glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  glDebugMessageCallback(print_debug_message, nullptr);
  // Notifications are filtered in the callback too; this keeps the driver from producing them.
  glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DEBUG_SEVERITY_NOTIFICATION, 0, nullptr, GL_FALSE);
}

std::string gl_error_string(GLenum error) {
  switch (error) {
    case GL_NO_ERROR:
      return "GL_NO_ERROR";
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
      return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    case GL_STACK_UNDERFLOW:
      return "GL_STACK_UNDERFLOW";
    case GL_STACK_OVERFLOW:
      return "GL_STACK_OVERFLOW";
    default: {
      std::ostringstream out;
      out << "GL error 0x" << std::hex << error;
      return out.str();
    }
  }
}

}  // namespace gfxlab
