#pragma once
// `gfxlab view`: the live demo viewer. One window shows a module's CPU and GL versions of a scene (each
// alone, side by side, as a difference heat map or as an A/B wipe) with their run times and the error
// between them, a pixel grid with the ideal primitives over it, an inspector, and shader hot reload.

#include <ostream>
#include <string>
#include <vector>

#include "module_api/module_list.h"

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
  std::string screenshot;   ///< write the window to this PNG after `frames` frames, then exit
  int frames = 5;           ///< frames drawn before the screenshot
  int inspect_x = -1;       ///< screenshots: show the inspector for this image pixel
  int inspect_y = -1;       ///< see inspect_x
  int benchmark_frames = 0;  ///< > 0: render the shown versions every frame for this many frames,
                             ///< print median frame and render times, then exit
};

/// Runs the viewer over `modules` until its window is closed (or, with a screenshot or benchmark, until it is
/// done). Returns 0 on success and 1 when no window can be opened (the message on `err` points to the
/// headless commands and to xvfb-run). Throws UsageError for a bad module, mode, size or parameter, and
/// InputError for a scene that cannot be loaded, before any window is opened.
int run_viewer(const ModuleList& modules, const ViewerOptions& options, std::ostream& out, std::ostream& err);

}  // namespace gfxlab
