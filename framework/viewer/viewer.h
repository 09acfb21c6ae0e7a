#pragma once
// `gfxlab view`: the live demo viewer. One window shows a module's CPU and GL versions of a scene (each
// alone, side by side, as a difference heat map or as an A/B wipe) with their run times and the error
// between them, a pixel grid with the ideal primitives over it, an inspector, and shader hot reload.

#include <ostream>
#include <string>
#include <vector>

#include "module_api/module_list.h"
#include "scene/view.h"

namespace gfxlab {

/// Everything `gfxlab view` takes on the command line.
struct ViewerOptions {
  std::string module = "01";      ///< number or slug
  std::string scene;              ///< empty: the module's default scene
  std::vector<std::string> sets;  ///< "name=value" parameter assignments
  std::string mode = "split";     ///< cpu, gl, split, diff or wipe
  int width = 0;                  ///< fixed render size; 0: the scene's (unless pixel_scale is set)
  int height = 0;                 ///< see width
  int pixel_scale = 0;      ///< 1, 2, 4 ... 32: render at 1/N of the viewport (the pixel grid); 0: fixed size
  int zoom = 0;             ///< screen pixels per image pixel at a fixed size; 0: fit
  bool grid = true;         ///< grid lines and pixel centres when pixels are large enough
  bool overlay = false;     ///< the scene's ideal lines over the image
  int window_width = 1280;  ///< window size in screen pixels
  int window_height = 720;  ///< see window_width
  float ui_scale = 1;       ///< ImGui scale for projectors
  bool ui_scale_given = false;  ///< --ui-scale was given; otherwise the one remembered from the last run
  std::string screenshot;       ///< write the window to this PNG after `frames` frames, then exit
  int frames = 5;               ///< frames drawn before the screenshot
  long step = -1;               ///< >= 0: start in step-through, showing the CPU image after this many writes
  bool show_shortcuts = false;  ///< start with the shortcut overlay (`?`) shown
  bool hide_panel = false;      ///< start with the panel hidden (H), e.g. for slides
  int sequence = 0;             ///< with screenshot: also write the last N frames as <stem>-0001.png ...
  int inspect_x = -1;           ///< screenshots: show the inspector for this image pixel
  int inspect_y = -1;           ///< see inspect_x
  int benchmark_frames = 0;     ///< > 0: render the shown versions every frame for this many frames,
                                ///< print median frame and render times, then exit
  ViewOverride camera;          ///< --view, --eye, --target: where the camera starts (C resets to the file's)
  std::string buffer;  ///< --buffer: the buffer view shown in mode "buffer" (empty: the module's first)
  /// Scripted drags "BUTTON:DX,DY" (BUTTON left, right, middle or shift-left; screen pixels), replayed
  /// one per frame as the mouse would make them, for tests and slides.
  std::vector<std::string> drags;
  bool reset_after_drags = false;  ///< then press the reset key (C)
};

/// Runs the viewer over `modules` until its window is closed (or, with a screenshot or benchmark, until it is
/// done). Returns 0 on success and 1 when no window can be opened (the message on `err` points to the
/// headless commands and to xvfb-run). Throws UsageError for a bad module, mode, size or parameter, and
/// InputError for a scene that cannot be loaded, before any window is opened.
int run_viewer(const ModuleList& modules, const ViewerOptions& options, std::ostream& out, std::ostream& err);

}  // namespace gfxlab
