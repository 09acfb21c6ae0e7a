#pragma once
// What the viewer shows: the display mode, the render resolution, the pixel grid, the overlay and the
// UI scale. Plain data, no GL and no ImGui, so the layout can be tested without a window.

#include <cstddef>
#include <optional>
#include <string>

namespace gfxlab::viewer {

/// The six ways to look at the two versions: one alone, side by side, the difference, an A/B wipe,
/// and one of the module's intermediate buffers (both versions' pictures side by side).
enum class DisplayMode { Cpu, Gl, Split, Diff, Wipe, Buffer };

/// "cpu", "gl", "split", "diff", "wipe" or "buffer": the names `--mode` takes.
std::string mode_name(DisplayMode mode);
/// The panel's label: "CPU", "GL", "side by side", "difference", "A/B wipe", "buffer view".
std::string mode_label(DisplayMode mode);
/// The mode named `name` (a mode_name), or nullopt.
std::optional<DisplayMode> parse_mode(const std::string& name);
/// The mode Tab switches to: cpu -> gl -> split -> diff -> wipe -> buffer -> cpu.
DisplayMode next_mode(DisplayMode mode);
/// Whether `mode` shows the CPU image (cpu, split, diff, wipe).
bool shows_cpu(DisplayMode mode);
/// Whether `mode` shows the GL image (gl, split, diff, wipe).
bool shows_gl(DisplayMode mode);

/// The viewer's display choices.
struct ViewSettings {
  DisplayMode mode = DisplayMode::Split;
  /// 0: render at a fixed size (`--size`, else the scene's) and fit it into the viewport. N (1, 2, 4 ... 32):
  /// render at 1/N of the viewport's resolution and show every pixel as an N x N block (the pixel grid).
  int pixel_scale = 0;
  int fixed_width = 0;   ///< the fixed render size (pixel_scale 0); 0: the scene's own size
  int fixed_height = 0;  ///< see fixed_width
  int zoom = 0;      ///< screen pixels per image pixel at a fixed size; 0: the largest that fits (up to 32)
  bool grid = true;  ///< grid lines (and pixel centres from 8x up) once a pixel is 4 screen pixels wide
  bool overlay = false;   ///< draw the scene's ideal primitives (the exact lines) over the image
  float ui_scale = 1;     ///< ImGui font and style scale, for projectors
  float pan_x = 0;        ///< screen pixels the images are moved from their centred place (drag to pan)
  float pan_y = 0;        ///< see pan_x
  float wipe = 0.5f;      ///< A/B wipe: the fraction of the image width that shows the CPU version
  bool playing = false;   ///< animation play/pause (animated scenes only)
  std::size_t light = 0;  ///< the light a Shift-drag moves (3D scenes), in the order of the scene's `lights`
  bool gizmos = true;     ///< draw the light handles over 3D scenes
  bool panel = true;      ///< the control panel is shown (H hides it, for slides)
  bool step_through = false;    ///< show the CPU image after only the first `step` pixel writes
  std::size_t step = 0;         ///< see step_through
  bool step_playing = false;    ///< advance `step` by steps_per_second
  float steps_per_second = 60;  ///< the replay's speed
  std::string buffer;  ///< buffer mode: the buffer shown (ModuleInfo::buffers); empty: the module's first
};

}  // namespace gfxlab::viewer
