#pragma once
// GL contexts: headless (OSMesa, Mesa llvmpipe) for grading and tests, windowed (GLFW) for the viewer.
// Both give an OpenGL 3.3+ core context and load the same glad loader.

#include <memory>
#include <string>

struct GLFWwindow;

namespace gfxlab {

/// An OpenGL context that is current on the calling thread while the object lives.
class GlContext {
 public:
  virtual ~GlContext() = default;
  /// Makes this context current on the calling thread.
  virtual void make_current() = 0;
  /// "OSMesa" or "GLFW".
  virtual std::string kind() const = 0;
  /// GL_VERSION and GL_RENDERER of the current context (make this one current first), e.g. "4.5 (Core
  /// Profile) Mesa 22.3.6 / llvmpipe (LLVM 15.0.6, 256 bits)".
  std::string description() const;
};

/// Creates a headless OSMesa core-profile context (GL 3.3 at least; Mesa gives 4.5) and loads GL
/// through glad. Throws std::runtime_error with the reason when no such context can be made.
/// In debug builds (GFXLAB_GL_DEBUG) KHR_debug messages are printed to stderr.
std::unique_ptr<GlContext> create_headless_context();

/// Options for a window context.
struct WindowOptions {
  int width = 1280;
  int height = 720;
  std::string title = "gfxlab";
  bool visible = true;
};

/// A GLFW window with a GL 3.3 core context; the window is closed when the object is destroyed.
class WindowContext : public GlContext {
 public:
  /// The GLFW window, for input callbacks, buffer swaps and the ImGui backend.
  virtual GLFWwindow* window() const = 0;
};

/// Creates a GLFW window with a GL 3.3 core context, makes it current and loads GL through glad. Throws
/// std::runtime_error when there is no display (the message points to the headless commands and to
/// xvfb-run) or no such context can be made (with GLFW's reason). GLFW is terminated when the last
/// window closes. GLFW must be used from the main thread only.
std::unique_ptr<WindowContext> create_window_context(const WindowOptions& options);

}  // namespace gfxlab
