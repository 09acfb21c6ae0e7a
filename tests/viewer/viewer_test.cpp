// `gfxlab view`: the layout and the shader watcher (pure), the viewer session on a headless context (render
// only on change, the last good image kept when a shader breaks), the command without a display, and,
// where there is a display (CI runs these under xvfb-run), screenshots of the real window.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "core/paths.h"
#include "image/image.h"
#include "modules/registry.h"
#include "support/build_paths.h"
#include "support/gfxlab_command.h"
#include "viewer/layout.h"
#include "viewer/shader_watcher.h"
#include "viewer/viewer_session.h"

namespace gfxlab {
namespace {

namespace fs = std::filesystem;
using testing::CommandOptions;
using testing::CommandResult;
using testing::contains;
using testing::gfxlab;
using testing::show;
using viewer::DisplayMode;
using viewer::ScreenRect;
using viewer::ViewSettings;

const std::string kStar = "data/scenes/01_dda_lines/star.json";

fs::path test_dir(const std::string& name) {
  const fs::path dir = fs::path(testing::test_tmp()) / "viewer" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

bool have_display() {
  const char* display = std::getenv("DISPLAY");
  return display != nullptr && *display != '\0';
}

/// No display for the child, whatever this process has.
CommandOptions without_display() {
  return CommandOptions{"", {{"DISPLAY", ""}, {"WAYLAND_DISPLAY", ""}}};
}

// ---- layout ---------------------------------------------------------------------------------------

TEST(ViewerLayout, FixedSizeIsCentredAtTheLargestIntegerZoomThatFits) {
  ViewSettings s;
  s.mode = DisplayMode::Gl;
  const auto layout = viewer::compute_layout({340, 0, 940, 720}, s, 256, 256);
  EXPECT_EQ(layout.render_width, 256);
  EXPECT_EQ(layout.render_height, 256);
  ASSERT_EQ(layout.panes.size(), 1u);
  EXPECT_EQ(layout.panes[0].zoom, 2.0f);
  EXPECT_EQ(layout.panes[0].image.x, 340.0f + (940 - 512) / 2);
  EXPECT_EQ(layout.panes[0].image.y, (720 - 512) / 2.0f);
}

TEST(ViewerLayout, SplitHasTwoPanesAndPixelScaleRendersAFractionOfThePane) {
  ViewSettings s;
  s.mode = DisplayMode::Split;
  s.pixel_scale = 8;
  const auto layout = viewer::compute_layout({0, 0, 1000, 720}, s, 256, 256);
  ASSERT_EQ(layout.panes.size(), 2u);
  EXPECT_EQ(layout.render_width, 500 / 8);
  EXPECT_EQ(layout.render_height, 720 / 8);
  EXPECT_EQ(layout.panes[0].zoom, 8.0f);
  EXPECT_EQ(layout.panes[1].pane.x, 500.0f);
}

TEST(ViewerLayout, PixelUnderTheMouseUsesABottomLeftOrigin) {
  ViewSettings s;
  s.mode = DisplayMode::Cpu;
  s.zoom = 4;
  const auto layout = viewer::compute_layout({0, 0, 400, 400}, s, 10, 10);
  const auto& p = layout.panes[0];                                         // a 40x40 image at (180, 180)
  EXPECT_EQ(viewer::pixel_under(p, 10, 10, 181, 181), (std::pair{0, 9}));  // top-left on screen
  EXPECT_EQ(viewer::pixel_under(p, 10, 10, 219, 219), (std::pair{9, 0}));
  EXPECT_FALSE(viewer::pixel_under(p, 10, 10, 179, 200));
  const auto [sx, sy] = viewer::image_to_screen(p, 10, 0.5f, 0.5f);
  EXPECT_EQ(viewer::pixel_under(p, 10, 10, sx, sy), (std::pair{0, 0}));
}

// ---- shader watcher -------------------------------------------------------------------------------

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

/// Polls `watcher` until it reports something or `seconds` pass.
std::vector<fs::path> poll_for(viewer::ShaderWatcher& watcher, double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < deadline) {
    auto changed = watcher.poll();
    if (!changed.empty()) return changed;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return {};
}

TEST(ViewerShaderWatcher, ReportsASavedShaderWithinOneSecondAndIgnoresOtherFiles) {
  const fs::path dir = test_dir("watcher");
  fs::create_directories(dir / "nested");
  write_file(dir / "nested" / "a.frag", "void main() {}\n");
  write_file(dir / "notes.txt", "not a shader\n");
  viewer::ShaderWatcher watcher({dir, dir / "missing"});
  EXPECT_EQ(watcher.file_count(), 1u);
  EXPECT_TRUE(watcher.scan().empty());

  write_file(dir / "notes.txt", "still not a shader, longer\n");
  EXPECT_TRUE(poll_for(watcher, 0.4).empty());

  // The same size, and a modification time moved explicitly (coarse file-system clocks).
  write_file(dir / "nested" / "a.frag", "void main() {} \n");
  fs::last_write_time(dir / "nested" / "a.frag",
                      fs::last_write_time(dir / "nested" / "a.frag") + std::chrono::seconds(2));
  const auto started = std::chrono::steady_clock::now();
  const auto changed = poll_for(watcher, 1.0);
  ASSERT_EQ(changed.size(), 1u);
  EXPECT_EQ(changed[0].filename(), "a.frag");
  EXPECT_LT(std::chrono::steady_clock::now() - started, std::chrono::seconds(1));

  write_file(dir / "b.vert", "void main() {}\n");
  fs::remove(dir / "nested" / "a.frag");
  const auto both = watcher.scan();
  EXPECT_EQ(both.size(), 2u);
  EXPECT_EQ(watcher.file_count(), 1u);
}

// ---- session (headless GL) ------------------------------------------------------------------------

/// Points GFXLAB_ROOT at a copy of data/ and shaders/ for one test, and back afterwards.
class TemporaryRoot {
 public:
  explicit TemporaryRoot(const std::string& name) : dir_(test_dir(name)) {
    const fs::path source = project_root();
    fs::copy(source / "data", dir_ / "data", fs::copy_options::recursive);
    fs::copy(source / "shaders", dir_ / "shaders", fs::copy_options::recursive);
    if (const char* old = std::getenv("GFXLAB_ROOT")) previous_ = old;
    setenv("GFXLAB_ROOT", dir_.c_str(), 1);
  }
  ~TemporaryRoot() {
    if (previous_)
      setenv("GFXLAB_ROOT", previous_->c_str(), 1);
    else
      unsetenv("GFXLAB_ROOT");
  }
  TemporaryRoot(const TemporaryRoot&) = delete;
  TemporaryRoot& operator=(const TemporaryRoot&) = delete;
  const fs::path& dir() const { return dir_; }

 private:
  fs::path dir_;
  std::optional<std::string> previous_;
};

void replace_in_file(const fs::path& path, const std::string& from, const std::string& to) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const auto at = s.find(from);
  ASSERT_NE(at, std::string::npos) << path << " has no '" << from << "'";
  s.replace(at, from.size(), to);
  in.close();
  write_file(path, s);
}

TEST(ViewerSession, RendersOnlyWhenSomethingChanged) {
  GlSession gl;
  viewer::ViewerSession session(all_modules());
  session.set_render_size(64, 48);
  session.render(gl);
  ASSERT_TRUE(session.cpu().error.empty()) << session.cpu().error;
  ASSERT_TRUE(session.gl().error.empty()) << session.gl().error;
  EXPECT_EQ(session.cpu().generation, 1u);
  EXPECT_EQ(session.gl().generation, 1u);
  ASSERT_TRUE(session.error().has_value());

  session.render(gl);  // nothing changed
  EXPECT_EQ(session.cpu().generation, 1u);
  EXPECT_EQ(session.gl().generation, 1u);

  session.set_parameter("algorithm", "bresenham");
  session.render(gl);
  EXPECT_EQ(session.cpu().generation, 2u);
  EXPECT_EQ(session.gl().generation, 2u);

  session.render(gl, false, true);  // the benchmark's forced GL render
  EXPECT_EQ(session.cpu().generation, 2u);
  EXPECT_EQ(session.gl().generation, 3u);
}

// Only the versions shown are rendered, and the GL version shown alone stays on the GPU (no read-back):
// the window then draws it from its render target.
TEST(ViewerSession, RendersOnlyTheShownVersionsAndLeavesALoneGlImageOnTheGpu) {
  GlSession gl;
  viewer::ViewerSession session(all_modules());
  session.set_render_size(64, 48);
  session.set_shown(false, true);
  session.render(gl);
  EXPECT_EQ(session.cpu().generation, 0u) << "the CPU version is not shown";
  EXPECT_EQ(session.gl().generation, 1u);
  EXPECT_TRUE(session.gl().on_gpu);
  EXPECT_TRUE(session.gl().image.empty());
  ASSERT_NE(gl.last_target(), nullptr);
  EXPECT_EQ(gl.last_target()->spec().width, 64);
  EXPECT_FALSE(session.error().has_value());

  session.set_shown(true, true);
  session.render(gl);
  EXPECT_EQ(session.cpu().generation, 1u);
  EXPECT_EQ(session.gl().generation, 2u) << "read back now that both are compared";
  EXPECT_FALSE(session.gl().on_gpu);
  EXPECT_EQ(gl.last_target()->read_color().width(), session.gl().image.width());
  EXPECT_EQ(compare_images(gl.last_target()->read_color(), session.gl().image).max_abs_any(), 0);
  EXPECT_TRUE(session.error().has_value());
}

/// Play (Space) advances an animated module's `time` parameter and wraps it at its max; a module
/// without one has nothing to play.
TEST(ViewerSession, PlayAdvancesTheTimeParameterAndWrapsAtItsEnd) {
  viewer::ViewerSession session(all_modules());
  EXPECT_FALSE(session.animated());  // 01 DDA lines
  EXPECT_FALSE(session.advance_time(0.5));
  std::size_t keyframing = session.module_count();
  for (std::size_t i = 0; i < session.module_count(); ++i)
    if (session.info(i).slug == "keyframing") keyframing = i;
  ASSERT_LT(keyframing, session.module_count()) << "module 08 keyframing is not registered";
  session.select_module(keyframing);
  ASSERT_TRUE(session.animated());
  const Parameter* time = nullptr;
  for (const Parameter& p : session.parameters().declared())
    if (p.name == "time") time = &p;
  ASSERT_NE(time, nullptr);
  const double start = session.parameters().number("time");
  ASSERT_TRUE(session.advance_time(0.25));
  EXPECT_NEAR(session.parameters().number("time"), start + 0.25, 1e-6);
  EXPECT_TRUE(session.pending());
  ASSERT_TRUE(session.advance_time(time->max - time->min));  // one whole period later: the same time
  EXPECT_NEAR(session.parameters().number("time"), start + 0.25, 1e-5);
  EXPECT_FALSE(session.advance_time(std::nan("")));
  EXPECT_NEAR(session.parameters().number("time"), start + 0.25, 1e-5);
}

/// A simulation (module 10) plays up to its scene's end time and wraps there, steps by its own h,
/// resets to 0, and plots the energy of what it drew in the panel.
TEST(ViewerSession, ASimulationPlaysToItsEndStepsByItsStepResetsAndPlotsItsEnergy) {
  GlSession gl;
  viewer::ViewerSession session(all_modules());
  std::size_t particles = session.module_count();
  for (std::size_t i = 0; i < session.module_count(); ++i)
    if (session.info(i).slug == "particles") particles = i;
  ASSERT_LT(particles, session.module_count()) << "module 10 particles is not registered";
  session.select_module(particles);  // its first scene: damped_oscillator, h = 1/60 s, end 2 s
  session.set_render_size(64, 48);
  ASSERT_TRUE(session.animated());
  ASSERT_TRUE(session.reset_time());
  EXPECT_EQ(session.parameters().number("time"), 0.0);
  ASSERT_TRUE(session.step_time());
  EXPECT_NEAR(session.parameters().number("time"), 1.0 / 60.0, 1e-6);
  ASSERT_TRUE(session.advance_time(1.0));
  EXPECT_NEAR(session.parameters().number("time"), 1.0 + 1.0 / 60.0, 1e-6);
  ASSERT_TRUE(session.advance_time(1.2));  // past the end (2 s): wraps to the start
  EXPECT_NEAR(session.parameters().number("time"), 0.2 + 1.0 / 60.0, 1e-5);
  session.render(gl);
  ASSERT_TRUE(session.cpu().error.empty()) << session.cpu().error;
  ASSERT_TRUE(session.gl().error.empty()) << session.gl().error;
  ASSERT_EQ(session.panel_series().size(), 2u) << "the energy of each version";
  for (const PanelSeries& series : session.panel_series()) {
    EXPECT_EQ(series.unit, "J");
    EXPECT_GT(series.values.size(), 10u) << series.name;
  }
}

TEST(ViewerSession, ABrokenShaderKeepsTheLastGoodImageAndNamesFileAndLine) {
  TemporaryRoot root("broken_shader");
  const fs::path frag = root.dir() / "shaders/01_dda_lines/lines.frag";
  GlSession gl;
  viewer::ViewerSession session(all_modules());
  session.open_scene(kStar);
  session.set_render_size(80, 60);
  session.render(gl);
  ASSERT_TRUE(session.gl().error.empty()) << session.gl().error;
  const Image good = session.gl().image;

  viewer::ShaderWatcher watcher(viewer::ShaderWatcher::project_shader_directories());
  replace_in_file(frag, "frag_color = v_color;", "frag_color = v_colour;");
  fs::last_write_time(frag, fs::last_write_time(frag) + std::chrono::seconds(2));
  ASSERT_FALSE(poll_for(watcher, 1.0).empty()) << "the watcher did not see " << frag;
  session.reload_shaders(gl);
  session.render(gl);
  EXPECT_TRUE(contains(session.gl().error, "lines.frag:")) << session.gl().error;
  EXPECT_TRUE(contains(session.gl().error, "v_colour")) << session.gl().error;
  EXPECT_EQ(session.gl().generation, 1u);
  EXPECT_EQ(compare_images(session.gl().image, good).max_abs_any(), 0);
  EXPECT_TRUE(session.cpu().error.empty());

  replace_in_file(frag, "frag_color = v_colour;", "frag_color = vec4(v_color.rgb * 0.5, 1.0);");
  session.reload_shaders(gl);
  session.render(gl);
  EXPECT_TRUE(session.gl().error.empty()) << session.gl().error;
  EXPECT_EQ(session.gl().generation, 2u);
  EXPECT_GT(compare_images(session.gl().image, good).max_abs_any(), 0) << "the edited shader should draw";
}

// ---- the command -----------------------------------------------------------------------------------

TEST(ViewerCli, WithoutADisplayExitsOneAndPointsToTheHeadlessCommands) {
  const CommandResult r = gfxlab({"view"}, without_display());
  EXPECT_EQ(r.exit_code, 1) << show(r);
  EXPECT_TRUE(contains(r.err, "no display")) << show(r);
  EXPECT_TRUE(contains(r.err, "gfxlab render")) << show(r);
  EXPECT_TRUE(contains(r.err, "gfxlab compare")) << show(r);
  EXPECT_TRUE(contains(r.err, "gfxlab grade")) << show(r);
  EXPECT_TRUE(contains(r.err, "xvfb-run")) << show(r);
}

TEST(ViewerCli, UsageAndInputErrorsComeBeforeTheWindow) {
  EXPECT_EQ(gfxlab({"view", "--module", "99"}, without_display()).exit_code, 2);
  EXPECT_EQ(gfxlab({"view", "--mode", "sideways"}, without_display()).exit_code, 2);
  EXPECT_EQ(gfxlab({"view", "--set", "algorithm=magic"}, without_display()).exit_code, 2);
  EXPECT_EQ(gfxlab({"view", "--pixel-scale", "3"}, without_display()).exit_code, 2);
  const CommandResult missing = gfxlab({"view", "--scene", "no/such/scene.json"}, without_display());
  EXPECT_EQ(missing.exit_code, 1) << show(missing);
  EXPECT_TRUE(contains(missing.err, "no/such/scene.json")) << show(missing);
}

// ---- the window (needs a display: xvfb-run) ---------------------------------------------------------

#define SKIP_WITHOUT_DISPLAY() \
  if (!have_display()) GTEST_SKIP() << "no DISPLAY; CI runs the window tests under xvfb-run"

std::array<int, 3> rgb(const Image& image, int x, int y) {
  const Color& c = image.at(x, y);
  return {quantize_channel(c.r), quantize_channel(c.g), quantize_channel(c.b)};
}

/// "layout: render WxH pane N image at X,Y zoom Z" lines of a screenshot run.
struct PaneLine {
  int render_width = 0, render_height = 0, x = 0, y = 0;
  float zoom = 0;
};
std::optional<PaneLine> pane_line(const std::string& out, int pane) {
  std::istringstream lines(out);
  for (std::string line; std::getline(lines, line);) {
    PaneLine p;
    int index = -1;
    if (std::sscanf(line.c_str(), "layout: render %dx%d pane %d image at %d,%d zoom %f", &p.render_width,
                    &p.render_height, &index, &p.x, &p.y, &p.zoom) == 6 &&
        index == pane)
      return p;
  }
  return std::nullopt;
}

// The lecture's defaults (issue 31): a 3D module opens at the window's resolution (one image pixel a
// screen pixel), a module about pixels (01-04) at its scene's size on the grid, zoomed up.
TEST(ViewerWindow, ThreeDModulesOpenAtTheWindowsResolutionAndThePixelModulesOnTheGrid) {
  SKIP_WITHOUT_DISPLAY();
  const fs::path dir = test_dir("lecture_defaults");
  const CommandResult shading =
      gfxlab({"view", "--module", "05", "--screenshot", (dir / "05.png").string(), "--frames", "2"});
  ASSERT_EQ(shading.exit_code, 0) << show(shading);
  const auto lit = pane_line(shading.out, 0);
  ASSERT_TRUE(lit) << show(shading);
  EXPECT_EQ(lit->zoom, 1) << shading.out;
  EXPECT_EQ(lit->render_height, 720) << "the window's height, not the scene's 128";
  const CommandResult triangles =
      gfxlab({"view", "--module", "02", "--screenshot", (dir / "02.png").string(), "--frames", "2"});
  ASSERT_EQ(triangles.exit_code, 0) << show(triangles);
  const auto grid = pane_line(triangles.out, 0);
  ASSERT_TRUE(grid) << show(triangles);
  EXPECT_GT(grid->zoom, 1) << triangles.out;
  EXPECT_LT(grid->render_height, 720) << "the scene's own size";
}

TEST(ViewerWindow, ScreenshotShowsBothVersionsAndTheUi) {
  SKIP_WITHOUT_DISPLAY();
  const fs::path out = test_dir("split") / "view.png";
  const CommandResult r = gfxlab({"view", "--scene", kStar, "--screenshot", out.string(), "--frames", "5"});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  const Image shot = read_png(out);
  ASSERT_EQ(shot.width(), 1280);
  ASSERT_EQ(shot.height(), 720);
  const auto cpu = pane_line(r.out, 0), gl = pane_line(r.out, 1);
  ASSERT_TRUE(cpu && gl) << show(r);

  // Not blank: inside each image some pixels are drawn (the star's lines on black).
  for (const PaneLine& p : {*cpu, *gl}) {
    int drawn = 0;
    for (int y = 0; y < p.render_height; ++y)
      for (int x = 0; x < p.render_width; ++x) {
        const auto c = rgb(shot, p.x + x, shot.height() - 1 - (p.y + y));
        drawn += c[0] + c[1] + c[2] > 0;
      }
    EXPECT_GT(drawn, 500) << "pane at " << p.x << "," << p.y;
  }
  // The UI: the panel at the left holds text (many distinct colours) and differs from the viewport's
  // plain background at the window's right edge.
  std::set<std::array<int, 3>> panel_colours;
  for (int y = 0; y < shot.height(); ++y)
    for (int x = 0; x < 300; ++x) panel_colours.insert(rgb(shot, x, y));
  EXPECT_GT(panel_colours.size(), 20u);
  const auto background = rgb(shot, 1275, 5);
  int differing = 0;
  for (int y = 0; y < shot.height(); y += 4)
    for (int x = 0; x < 300; x += 4) differing += rgb(shot, x, y) != background;
  EXPECT_GT(differing, 1000);
}

TEST(ViewerWindow, GlViewportMatchesGfxlabRenderWithinOneStep) {
  SKIP_WITHOUT_DISPLAY();
  const fs::path dir = test_dir("gl_match");
  const CommandResult r = gfxlab({"view", "--scene", kStar, "--mode", "gl", "--size", "200x150", "--zoom",
                                  "1", "--no-grid", "--screenshot", (dir / "view.png").string()});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  const CommandResult ref = gfxlab({"render", "01", kStar, "--backend", "gl", "--size", "200x150", "--out",
                                    (dir / "render.png").string()});
  ASSERT_EQ(ref.exit_code, 0) << show(ref);
  const auto pane = pane_line(r.out, 0);
  ASSERT_TRUE(pane) << show(r);
  ASSERT_EQ(pane->zoom, 1.0f);
  const Image shot = read_png(dir / "view.png");
  const Image expected = read_png(dir / "render.png");
  // Tolerance: at most one 8-bit step per channel on 99.9% of the pixels.
  int off = 0, total = 0, drawn = 0;
  for (int y = 0; y < expected.height(); ++y)
    for (int x = 0; x < expected.width(); ++x) {
      const int row_from_top = expected.height() - 1 - y;
      const auto a = rgb(shot, pane->x + x, shot.height() - 1 - (pane->y + row_from_top));
      const auto b = rgb(expected, x, y);
      int worst = 0;
      for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(a[k] - b[k]));
      off += worst > 1;
      drawn += b[0] + b[1] + b[2] > 0;
      ++total;
    }
  EXPECT_GT(drawn, 500);
  EXPECT_LE(off, total / 1000) << off << " of " << total << " pixels differ by more than one step";
}

TEST(ViewerWindow, EveryDisplayModeAndThePixelGridDraw) {
  SKIP_WITHOUT_DISPLAY();
  const fs::path dir = test_dir("modes");
  for (const std::string mode : {"cpu", "diff", "wipe"}) {
    const CommandResult r = gfxlab({"view", "--scene", kStar, "--mode", mode, "--screenshot",
                                    (dir / (mode + ".png")).string(), "--frames", "3"});
    EXPECT_EQ(r.exit_code, 0) << mode << "\n" << show(r);
  }
  const CommandResult grid = gfxlab({"view", "--mode", "gl", "--pixel-scale", "8", "--overlay", "--inspect",
                                     "5,5", "--screenshot", (dir / "grid.png").string(), "--frames", "3"});
  ASSERT_EQ(grid.exit_code, 0) << show(grid);
  const auto pane = pane_line(grid.out, 0);
  ASSERT_TRUE(pane) << show(grid);
  EXPECT_EQ(pane->zoom, 8.0f);
}

/// The rendered image inside a screenshot's first pane (`zoom` screen pixels per image pixel, sampled at
/// each image pixel's centre), bottom-left origin.
Image pane_image(const Image& shot, const PaneLine& pane) {
  Image image(pane.render_width, pane.render_height);
  const int zoom = static_cast<int>(pane.zoom);
  for (int y = 0; y < pane.render_height; ++y)
    for (int x = 0; x < pane.render_width; ++x) {
      const int row_from_top = pane.render_height - 1 - y;
      const int sx = pane.x + x * zoom + zoom / 2, sy = pane.y + row_from_top * zoom + zoom / 2;
      image.at(x, y) = shot.at(sx, shot.height() - 1 - sy);
    }
  return image;
}

// The mouse moves a 3D scene's camera and light (scripted drags through the same code as the mouse), and
// the reset key puts both back: the image is then the undisturbed one, pixel for pixel.
TEST(ViewerWindow, ScriptedDragsOrbitAndMoveTheLightAndResetRestoresTheImagePixelForPixel) {
  SKIP_WITHOUT_DISPLAY();
  const fs::path dir = test_dir("orbit");
  auto shoot = [&](const std::string& name, std::vector<std::string> extra) {
    std::vector<std::string> args = {"view",
                                     "--module",
                                     "05",
                                     "--mode",
                                     "gl",
                                     "--size",
                                     "128x128",
                                     "--zoom",
                                     "2",
                                     "--no-grid",
                                     "--frames",
                                     "4",
                                     "--screenshot",
                                     (dir / (name + ".png")).string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const CommandResult r = gfxlab(args);
    EXPECT_EQ(r.exit_code, 0) << name << "\n" << show(r);
    const auto pane = pane_line(r.out, 0);
    EXPECT_TRUE(pane) << show(r);
    return pane ? pane_image(read_png(dir / (name + ".png")), *pane) : Image();
  };
  const Image still = shoot("still", {});
  const Image orbit = shoot("orbit", {"--drag", "left:80,0", "--drag", "right:0,20"});
  const Image light = shoot("light", {"--drag", "shift-left:60,40"});
  const Image reset = shoot("reset", {"--drag", "left:80,0", "--drag", "right:0,20", "--reset-after-drags"});
  ASSERT_FALSE(still.empty() || orbit.empty() || light.empty() || reset.empty());
  EXPECT_GT(compare_images(still, orbit).differing_pixels, 1000u) << "the orbit should turn the sphere";
  EXPECT_GT(compare_images(still, light).differing_pixels, 500u) << "the light should move";
  const ImageDiff back = compare_images(still, reset);
  EXPECT_EQ(back.max_abs_any(), 0) << back.differing_pixels << " pixels differ after the reset";
}

// Buffer mode: both versions' pictures of module 07's shadow map fill the two panes.
TEST(ViewerWindow, BufferModeShowsBothVersionsPicturesOfTheShadowMap) {
  SKIP_WITHOUT_DISPLAY();
  const fs::path shot_path = test_dir("buffer") / "shadow_map.png";
  const CommandResult r =
      gfxlab({"view", "--module", "07", "--mode", "buffer", "--buffer", "shadow_map", "--set", "map_size=256",
              "--screenshot", shot_path.string(), "--frames", "3"});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  const Image shot = read_png(shot_path);
  // In each half of the viewport (right of the panel), many pixels of the ramp: neither the viewport's
  // grey nor black.
  const auto background = rgb(shot, shot.width() - 3, 3);
  for (const int half : {0, 1}) {
    const int x0 = 340 + half * (shot.width() - 340) / 2, x1 = 340 + (half + 1) * (shot.width() - 340) / 2;
    int coloured = 0;
    for (int y = 0; y < shot.height(); y += 2)
      for (int x = x0; x < x1; x += 2) {
        const auto c = rgb(shot, x, y);
        coloured += c != background && c[0] + c[1] + c[2] > 60;
      }
    EXPECT_GT(coloured, 5000) << (half == 0 ? "CPU" : "GL") << " pane";
  }
  const CommandResult bad = gfxlab({"view", "--module", "07", "--mode", "buffer", "--buffer", "mip"});
  EXPECT_EQ(bad.exit_code, 2) << show(bad);
}

// Slides: the last N frames beside the screenshot, the panel hidden (the viewport then starts at the
// window's left edge), the shortcut overlay.
TEST(ViewerWindow, ASequenceOfFramesThePanelHiddenAndTheShortcutList) {
  SKIP_WITHOUT_DISPLAY();
  const fs::path dir = test_dir("slides");
  const CommandResult r = gfxlab({"view", "--module", "05", "--drag", "left:30,0", "--drag", "left:30,0",
                                  "--drag", "left:30,0", "--hide-panel", "--screenshot",
                                  (dir / "orbit.png").string(), "--frames", "4", "--sequence", "3"});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  for (const char* frame : {"orbit-0001.png", "orbit-0002.png", "orbit-0003.png"})
    EXPECT_TRUE(fs::exists(dir / frame)) << frame << "\n" << show(r);
  EXPECT_FALSE(fs::exists(dir / "orbit-0004.png"));
  // Each drag turns the sphere a little further: consecutive frames differ.
  EXPECT_GT(
      compare_images(read_png(dir / "orbit-0001.png"), read_png(dir / "orbit-0002.png")).differing_pixels,
      100u);
  const auto pane = pane_line(r.out, 0);
  ASSERT_TRUE(pane) << show(r);
  EXPECT_LT(pane->x, 340) << "without the panel the image is centred in the whole window";

  const CommandResult help =
      gfxlab({"view", "--shortcuts", "--screenshot", (dir / "help.png").string(), "--frames", "3"});
  ASSERT_EQ(help.exit_code, 0) << show(help);
  const CommandResult plain = gfxlab({"view", "--screenshot", (dir / "plain.png").string(), "--frames", "3"});
  ASSERT_EQ(plain.exit_code, 0) << show(plain);
  EXPECT_GT(compare_images(read_png(dir / "help.png"), read_png(dir / "plain.png")).differing_pixels, 20000u)
      << "the shortcut list covers the middle of the window";
  const CommandResult bad = gfxlab({"view", "--sequence", "3"});
  EXPECT_EQ(bad.exit_code, 2) << show(bad);
}

// Step-through in the window: the CPU pane at write 10 shows a few pixels of the star, at the end all.
TEST(ViewerWindow, StepThroughShowsOnlyTheFirstWritesInTheCpuPane) {
  SKIP_WITHOUT_DISPLAY();
  const fs::path dir = test_dir("step");
  auto drawn_in_pane = [&](const std::string& step) {
    const fs::path path = dir / ("step-" + step + ".png");
    const CommandResult r =
        gfxlab({"view", "--scene", kStar, "--mode", "cpu", "--size", "128x128", "--zoom", "2", "--no-grid",
                "--step", step, "--screenshot", path.string(), "--frames", "3"});
    EXPECT_EQ(r.exit_code, 0) << show(r);
    const auto pane = pane_line(r.out, 0);
    if (!pane) return -1;
    const Image image = pane_image(read_png(path), *pane);
    int drawn = 0;
    for (const Color& c : image.pixels())
      drawn += quantize_channel(c.r) + quantize_channel(c.g) + quantize_channel(c.b) > 40;
    return drawn;
  };
  const int early = drawn_in_pane("10"), all = drawn_in_pane("1000000");
  EXPECT_GE(early, 5);
  EXPECT_LE(early, 16) << "ten writes, and the marker around the latest (up to 4 sampled pixel centres)";
  EXPECT_GT(all, 200);
}

}  // namespace
}  // namespace gfxlab
