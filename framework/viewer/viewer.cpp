#include "viewer/viewer.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/errors.h"
#include "gl/context.h"
#include "module_api/module_list.h"
#include "module_api/render.h"
#include "viewer/preferences.h"
#include "viewer/viewer_app.h"
#include "viewer/viewer_session.h"

namespace gfxlab {

namespace {

viewer::ViewSettings settings_from(const ViewerOptions& o) {
  viewer::ViewSettings s;
  const auto mode = viewer::parse_mode(o.mode);
  if (!mode) throw UsageError("--mode: expected cpu, gl, split, diff, wipe or buffer, got '" + o.mode + "'");
  s.mode = *mode;
  bool power_of_two = false;
  for (int n : {0, 1, 2, 4, 8, 16, 32}) power_of_two = power_of_two || o.pixel_scale == n;
  if (!power_of_two) throw UsageError("--pixel-scale: expected 1, 2, 4, 8, 16 or 32");
  if (o.pixel_scale > 0 && o.width > 0)
    throw UsageError("--pixel-scale and --size both set the render size; give one of them");
  if (o.zoom < 0 || o.zoom > 32) throw UsageError("--zoom: expected 0 (fit) to 32");
  if (o.ui_scale < 0.5f || o.ui_scale > 4.0f) throw UsageError("--ui-scale: expected 0.5 to 4");
  if (o.window_width < 320 || o.window_height < 240 || o.window_width > 16384 || o.window_height > 16384)
    throw UsageError("--window: expected at least 320x240");
  s.pixel_scale = o.pixel_scale;
  s.fixed_width = o.width;
  s.fixed_height = o.height;
  s.zoom = o.zoom;
  s.grid = o.grid;
  s.overlay = o.overlay;
  s.ui_scale = o.ui_scale;
  if (!o.ui_scale_given)
    if (const auto remembered = viewer::remembered_ui_scale()) s.ui_scale = *remembered;
  if (o.sequence < 0 || o.sequence > 10000) throw UsageError("--sequence: expected 0 to 10000 frames");
  if (o.sequence > 0 && o.screenshot.empty())
    throw UsageError("--sequence needs --screenshot (the frames are written beside it)");
  s.buffer = o.buffer;
  if (o.step >= 0) {
    s.step_through = true;
    s.step = static_cast<std::size_t>(o.step);
  }
  return s;
}

/// "left:40,0", "shift-left:10,-5", "right:...", "middle:...": one scripted drag; throws UsageError.
viewer::ScriptedDrag parse_drag(const std::string& text) {
  struct ButtonName {
    const char* name;
    viewer::ScriptedDrag::Button button;
    bool shift;
  };
  static const ButtonName kButtons[] = {{"left", viewer::ScriptedDrag::Button::Left, false},
                                        {"shift-left", viewer::ScriptedDrag::Button::Left, true},
                                        {"right", viewer::ScriptedDrag::Button::Right, false},
                                        {"middle", viewer::ScriptedDrag::Button::Middle, false}};
  const auto colon = text.find(':');
  const std::string name = text.substr(0, colon);
  viewer::ScriptedDrag drag;
  bool known = false;
  for (const ButtonName& b : kButtons)
    if (name == b.name) drag.button = b.button, drag.shift = b.shift, known = true;
  char comma = 0;
  std::istringstream in(colon == std::string::npos ? std::string() : text.substr(colon + 1));
  if (!known || !(in >> drag.dx >> comma >> drag.dy) || comma != ',' || !in.eof() ||
      !std::isfinite(drag.dx) || !std::isfinite(drag.dy))
    throw UsageError("--drag: expected BUTTON:DX,DY with BUTTON left, shift-left, right or middle, got '" +
                     text + "'");
  return drag;
}

}  // namespace

int run_viewer(const ModuleList& modules, const ViewerOptions& options, std::ostream& out,
               std::ostream& err) {
  // Everything the command line names is checked before a window opens, so usage and input errors are
  // reported the same way with or without a display.
  const std::string number = find_entry(modules, options.module).number;
  viewer::ViewSettings settings = settings_from(options);
  std::vector<std::unique_ptr<Module>> made;
  std::vector<std::unique_ptr<GroundTruth>> truths;
  for (const ModuleEntry& entry : modules) {
    made.push_back(entry.make());
    truths.push_back(entry.truth());
  }
  viewer::ViewerSession session(std::move(made), std::move(truths));
  session.select_module(session.index_of(number).value());
  for (const std::string& s : options.sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos) throw UsageError("--set: expected name=value, got '" + s + "'");
    session.set_parameter(s.substr(0, eq), s.substr(eq + 1));
  }
  if (!options.scene.empty()) session.open_scene(options.scene);
  // The lecture's default: a 3D module at the window's resolution, 01-04 at the scene's size on the grid.
  if (options.pixel_scale == 0 && options.width == 0 && !session.info().pixel_grid) settings.pixel_scale = 1;
  if (!options.camera.empty()) session.set_view(options.camera);
  if (!options.buffer.empty()) check_buffer_name(session.info(), options.buffer);
  std::vector<viewer::ScriptedDrag> drags;
  for (const std::string& d : options.drags) drags.push_back(parse_drag(d));

  std::unique_ptr<WindowContext> window;
  try {
    window = create_window_context({options.window_width, options.window_height, "gfxlab view", true});
  } catch (const std::runtime_error& e) {
    err << "gfxlab view: " << e.what() << "\n"
        << "gfxlab view needs a display. Without one, use the headless commands: `gfxlab render`, "
           "`gfxlab compare` or `gfxlab grade`; or give the viewer a virtual display with xvfb-run, e.g. "
           "`xvfb-run -a -s \"-screen 0 1920x1080x24\" gfxlab view --screenshot view.png`.\n";
    return 1;
  }
  viewer::AppOptions app_options;
  app_options.screenshot = options.screenshot;
  app_options.frames = options.frames;
  app_options.benchmark_frames = options.benchmark_frames;
  app_options.inspect_x = options.inspect_x;
  app_options.inspect_y = options.inspect_y;
  app_options.drags = drags;
  app_options.sequence = options.sequence;
  app_options.show_shortcuts = options.show_shortcuts;
  app_options.hide_panel = options.hide_panel;
  app_options.remember_ui_scale = true;
  app_options.reset_after_drags = options.reset_after_drags;
  viewer::ViewerApp app(*window, session, settings, app_options);
  return app.run(out, err);
}

}  // namespace gfxlab
