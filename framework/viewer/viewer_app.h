#pragma once
// The viewer's window loop: ImGui set-up, one frame after another (input, shortcuts, panels, renders
// when something changed, images, grid, inspector), shader hot reload, screenshots and the frame-time
// benchmark.

#include <array>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "gl/context.h"
#include "module_api/gl_session.h"
#include "viewer/camera_control.h"
#include "viewer/display.h"
#include "viewer/panels.h"
#include "viewer/shader_watcher.h"
#include "viewer/view_settings.h"
#include "viewer/viewer_session.h"

namespace gfxlab::viewer {

/// A mouse drag the viewer replays in an automated run (`--drag`), as if the user made it over the
/// first image: the camera and light handles are tested through the same code as the mouse.
struct ScriptedDrag {
  enum class Button { Left, Right, Middle };
  Button button = Button::Left;
  bool shift = false;  ///< held during the drag (Shift + left moves the selected light)
  float dx = 0;        ///< screen pixels, right
  float dy = 0;        ///< screen pixels, down
};

/// How the loop ends: when the window closes, or after a number of frames (screenshot, benchmark).
struct AppOptions {
  std::string screenshot;    ///< write the window here after `frames` frames, then stop
  int frames = 5;            ///< see screenshot
  int benchmark_frames = 0;  ///< render the shown versions every frame for this many frames, then report
  int inspect_x = -1;        ///< screenshots: inspect this image pixel (the mouse is ignored when automated)
  int inspect_y = -1;        ///< see inspect_x
  std::vector<ScriptedDrag> drags;  ///< replayed one per frame from the first frame on
  bool reset_after_drags = false;   ///< then press the reset key (C) once
  /// With `screenshot`: also write the last `sequence` frames as <stem>-0001.png ... beside it (slides).
  int sequence = 0;
  bool show_shortcuts = false;     ///< start with the `?` overlay shown
  bool hide_panel = false;         ///< start with the panel hidden (H)
  bool remember_ui_scale = false;  ///< save the UI scale when the user changes it (not in automated runs)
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
  /// The orbit camera, pan, dolly and light drag of 3D scenes, from this frame's mouse (or a script).
  void navigate_scene(const PointerInput& input, const ViewLayout& layout);
  /// Replays the next scripted drag (automated runs), then the scripted reset.
  void replay_script(const ViewLayout& layout);
  /// Back to the scene file's camera and lights (key C).
  void reset_camera();
  /// Buffer mode: asks the session for the chosen buffer (the module's first when none is chosen).
  void choose_buffer();
  /// F11: the window to the primary monitor's full size and back.
  void toggle_full_screen();
  /// The `?` overlay: every shortcut (kShortcuts).
  void draw_help() const;
  /// The frames being recorded (F10, --sequence): writes this frame when one is due.
  void record_sequence_frame();
  /// Step-through: records the CPU version's writes, advances a playing replay, and uploads the
  /// image after the first `step` writes in place of the CPU image.
  void update_step_through(double seconds);
  /// Step-through: outlines the latest replayed write in the CPU pane and labels it with its value.
  void draw_step_marker(const ViewLayout& layout);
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
  /// Benchmark: each frame's input and panels, renders (with any read-back), textures and drawing, swap.
  std::array<std::vector<double>, 4> phase_ms_;
  ViewLayout last_layout_;
  bool automated_ = false;            ///< screenshot or benchmark: no waiting for input, the mouse is ignored
  std::optional<OrbitCamera> orbit_;  ///< the camera being moved; empty: the scene's own
  std::size_t next_drag_ = 0;         ///< the scripted drag to replay next
  bool reset_done_ = false;
  bool help_ = false;             ///< the shortcut overlay is shown
  std::uint64_t cpu_shown_ = 0;   ///< generation of what the CPU texture shows (image or replay)
  std::uint64_t cpu_source_ = 0;  ///< the CPU render generation it was made from
  std::size_t shown_step_ = 0;    ///< the replay step it shows
  bool shown_replay_ = false;     ///< whether it shows a replay
  double step_carry_ = 0;         ///< fractional steps of a playing replay
  bool full_screen_ = false;
  int windowed_[4] = {0, 0, 0, 0};  ///< x, y, width, height before full screen
  int recording_left_ = 0;          ///< frames still to record
  int recorded_ = 0;                ///< frames recorded into sequence_stem_
  std::string sequence_stem_;       ///< path prefix of the frames: <stem>-0001.png ...
};

}  // namespace gfxlab::viewer
