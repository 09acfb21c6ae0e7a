// The window context: a GLFW window with a GL 3.3 core context, for the viewer.

#include <glad/gl.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "gl/context.h"
#include "gl/debug.h"

namespace gfxlab {

namespace {

/// The last GLFW error while a window is being created (reported in the exception), or printed
/// to stderr when it happens at any other time.
std::string g_glfw_error;
bool g_capture_glfw_errors = false;
/// Live windows; GLFW is terminated when the last one closes.
int g_window_count = 0;

void on_glfw_error(int code, const char* description) {
  if (g_capture_glfw_errors) {
    g_glfw_error = description != nullptr ? description : "unknown error";
  } else {
    std::fprintf(stderr, "glfw error %d: %s\n", code, description != nullptr ? description : "");
  }
}

bool env_set(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr && *value != '\0';
}

/// True when the failure is (most likely) that there is no display to open a window on.
bool no_display(const std::string& glfw_error) {
  if (!env_set("DISPLAY") && !env_set("WAYLAND_DISPLAY")) return true;
  return glfw_error.find("DISPLAY") != std::string::npos || glfw_error.find("display") != std::string::npos;
}

[[noreturn]] void throw_window_error(const std::string& what) {
  const std::string reason = g_glfw_error.empty() ? std::string("no reason given") : g_glfw_error;
  if (no_display(g_glfw_error)) {
    throw std::runtime_error(
        "cannot open a window: there is no display (" + reason +
        "). Render headless with `gfxlab render` or `gfxlab compare` (OSMesa), or run the viewer under a "
        "virtual display: `xvfb-run -a gfxlab view ...`");
  }
  throw std::runtime_error(what + ": " + reason);
}

/// Captures GLFW errors into g_glfw_error for the scope of a window's creation.
class CaptureGlfwErrors {
 public:
  CaptureGlfwErrors() {
    g_glfw_error.clear();
    g_capture_glfw_errors = true;
  }
  ~CaptureGlfwErrors() { g_capture_glfw_errors = false; }
  CaptureGlfwErrors(const CaptureGlfwErrors&) = delete;
  CaptureGlfwErrors& operator=(const CaptureGlfwErrors&) = delete;
};

class GlfwWindowContext final : public WindowContext {
 public:
  explicit GlfwWindowContext(const WindowOptions& options) {
    if (options.width <= 0 || options.height <= 0)
      throw std::runtime_error("window size must be positive, got " + std::to_string(options.width) + "x" +
                               std::to_string(options.height));
    CaptureGlfwErrors capture;
    glfwSetErrorCallback(on_glfw_error);
    if (glfwInit() != GLFW_TRUE) throw_window_error("cannot initialise GLFW");
    ++g_window_count;
    try {
      glfwDefaultWindowHints();
      glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
      glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
      glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
      glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
      glfwWindowHint(GLFW_VISIBLE, options.visible ? GLFW_TRUE : GLFW_FALSE);
#ifdef GFXLAB_GL_DEBUG
      glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, GLFW_TRUE);
#endif
      window_ = glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
      if (window_ == nullptr) throw_window_error("cannot create a window with a GL 3.3 core context");
      make_current();
    } catch (...) {
      release();
      throw;
    }
  }

  ~GlfwWindowContext() override {
    release();
  }

  GlfwWindowContext(const GlfwWindowContext&) = delete;
  GlfwWindowContext& operator=(const GlfwWindowContext&) = delete;

  void make_current() override {
    glfwMakeContextCurrent(window_);
    // glad's (non-MX) function pointers are global; reloading them keeps them right for this context.
    const int version = gladLoadGL(glfwGetProcAddress);
    if (version == 0) throw std::runtime_error("GLFW: glad could not load the GL functions");
    const int major = GLAD_VERSION_MAJOR(version);
    const int minor = GLAD_VERSION_MINOR(version);
    if (major < 3 || (major == 3 && minor < 3))
      throw std::runtime_error("GLFW: got GL " + std::to_string(major) + "." + std::to_string(minor) +
                               ", gfxlab needs 3.3 core");
#ifdef GFXLAB_GL_DEBUG
    install_gl_debug_output();
#endif
  }

  std::string kind() const override {
    return "GLFW";
  }
  GLFWwindow* window() const override {
    return window_;
  }

 private:
  void release() {
    if (window_ != nullptr) {
      if (glfwGetCurrentContext() == window_) glfwMakeContextCurrent(nullptr);
      glfwDestroyWindow(window_);
      window_ = nullptr;
    }
    if (--g_window_count == 0) glfwTerminate();
  }

  GLFWwindow* window_ = nullptr;
};

}  // namespace

std::unique_ptr<WindowContext> create_window_context(const WindowOptions& options) {
  return std::make_unique<GlfwWindowContext>(options);
}

}  // namespace gfxlab
