#pragma once
// The viewer's ImGui panels: the control panel (module, scene, parameters generated from ModuleInfo,
// display mode, resolution and grid, run times and the error between the versions, UI scale) and the
// overlay that shows a failed render's error over the last good image.

#include <cstddef>
#include <optional>
#include <string>

#include "viewer/layout.h"
#include "viewer/view_settings.h"
#include "viewer/viewer_session.h"

namespace gfxlab::viewer {

/// What the panel shows besides the session: frame times and the latest status line.
struct PanelStatus {
  double frame_ms = 0;  ///< median of the recent frames
  std::string message;  ///< e.g. "reloaded shaders/01_dda_lines/lines.frag"
  bool message_is_error = false;
  std::size_t watched_shaders = 0;
};

/// What the user asked for in the panel this frame (the caller carries it out).
struct PanelRequests {
  std::optional<std::size_t> module;  ///< switch to this module
  std::optional<std::string> scene;   ///< open this scene file
  std::optional<std::string> view;    ///< switch to this named view of the scene
  bool reset_camera = false;          ///< camera and lights back to the scene file's
  bool reload_shaders = false;
  bool screenshot = false;
  std::string error;  ///< a parameter value the session refused
};

/// The control panel, docked at the window's left edge, `width` screen pixels wide. Parameter values are
/// set on `session` directly; module and scene switches are returned.
PanelRequests draw_control_panel(ViewerSession& session, ViewSettings& settings, const PanelStatus& status,
                                 float width);

/// When the latest render of a version failed, an overlay at the top of `viewport` with its error
/// (`file:line: message` for shaders) and a note that the last good image is shown.
void draw_error_overlay(const ViewerSession& session, const ScreenRect& viewport);

}  // namespace gfxlab::viewer
