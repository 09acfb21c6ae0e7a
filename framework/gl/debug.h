#pragma once
// GL error and debug-message reporting shared by both context factories.

#include <glad/gl.h>

#include <string>

namespace gfxlab {

/// When the current context offers KHR_debug, enables synchronous debug output and prints every
/// message except notifications to stderr as `gl debug [source/type/severity]: message`. Shader
/// compiler messages are left out too: ShaderError reports them with file names and line numbers.
/// Does nothing when KHR_debug is missing. Needs a current context with GL loaded through glad.
/// The context factories call it only in debug builds (GFXLAB_GL_DEBUG).
void install_gl_debug_output();

/// The name of a glGetError() value, e.g. "GL_INVALID_ENUM"; unknown values are given in hex.
std::string gl_error_string(GLenum error);

}  // namespace gfxlab
