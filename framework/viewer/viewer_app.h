#pragma once
// The viewer's window loop: ImGui set-up, one frame after another (input, shortcuts, panels, renders
// when something changed, images, grid, inspector), shader hot reload, screenshots and the frame-time
// benchmark.

#include <deque>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "gl/context.h"
#include "module_api/gl_session.h"
#include "viewer/display.h"
#include "viewer/panels.h"
#include "viewer/shader_watcher.h"
#include "viewer/view_settings.h"
#include "viewer/viewer_session.h"

namespace gfxlab::viewer {

/// How the loop ends: when the window closes, or after a number of frames (screenshot, benchmark).
struct AppOptions {
  std::string screenshot;    ///< write the window here after `frames` frames, then stop
  int frames = 5;            ///< see screenshot
  int benchmark_frames = 0;  ///< render the shown versions every frame for this many frames, then report
  int inspect_x = -1;        ///< screenshots: inspect this image pixel (the mouse is ignored when automated)
  int inspect_y = -1;        ///< see inspect_x
};

/// The viewer window. Construct after the window context, destroy before it.
class ViewerApp {
 public:
  /// Sets up ImGui (GLFW and OpenGL3 backends) on `window`, which must stay alive while this object does.
  ViewerApp(WindowContext& window, ViewerSession& session, const ViewSettings& settings,
            const AppOptions& options);
  /// Shuts ImGui down.
  ~ViewerApp();
  ViewerApp(const ViewerApp&) = delete;
  ViewerApp& operator=(const ViewerApp&) = delete;

  /// Runs frames until the window is closed or the screenshot / benchmark is done; returns the exit status.
  int run(std::ostream& out, std::ostream& err);

 private:
  void frame(bool automated, bool benchmark);
  /// While playing (Space), advances the module's `time` parameter by the real time since the last frame.
  void play_animation();
  void handle_shortcuts();
  void handle_requests(const PanelRequests& requests);
  void apply_ui_scale();
  void reload_shaders(const std::string& why);
  void draw_viewport(const ViewLayout& layout);
  void mouse_navigation(const ViewLayout& layout);
  ScreenRect viewport() const;
  float panel_width() const;
  void set_status(std::string message, bool is_error);
  /// Writes what this frame drew (before the swap) to `path`; throws InputError when it cannot.
  void save_window(const std::string& path);

  WindowContext& window_;
  ViewerSession& session_;
  ViewSettings settings_;
  AppOptions options_;
  GlSession gl_;
  std::unique_ptr<DisplayTextures> textures_;
  ShaderWatcher watcher_;
  PanelStatus status_;
  float applied_ui_scale_ = 1;
  bool screenshot_requested_ = false;
  int screenshot_count_ = 0;
  std::string screenshot_path_;  ///< --screenshot: read back this frame before the swap
  std::deque<double> recent_frames_;
  double last_play_tick_ = 0;                      ///< glfwGetTime() at the last frame (play_animation)
  std::vector<double> frame_ms_, cpu_ms_, gl_ms_;  ///< benchmark samples
  ViewLayout last_layout_;
  bool automated_ = false;  ///< screenshot or benchmark: no waiting for input, the mouse is ignored
};

}  // namespace gfxlab::viewer
