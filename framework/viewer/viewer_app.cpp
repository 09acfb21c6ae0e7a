#include "viewer/viewer_app.h"

#include <glad/gl.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <exception>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "core/errors.h"
#include "core/timing.h"
#include "image/image.h"
#include "scene/objects.h"
#include "viewer/gizmos.h"
#include "viewer/pixel_grid.h"
#include "viewer/preferences.h"
#include "viewer/shortcuts.h"

namespace gfxlab::viewer {

namespace {

constexpr float kPanelWidth = 340;  // at UI scale 1
constexpr std::size_t kRecentFrames = 60;
constexpr double kIdleWaitSeconds = 0.25;  // also the hot-reload polling period when nothing happens
constexpr int kRecordedFrames = 60;        // F10

std::string fixed3(double v) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(3) << v;
  return s.str();
}

/// The default framebuffer's back buffer (what this frame drew) as an opaque image.
Image read_back_buffer(int width, int height) {
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  for (std::size_t i = 3; i < rgba.size(); i += 4) rgba[i] = 255;
  return Image::from_rgba8_bottom_up(width, height, rgba.data());
}

std::string timestamp() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  std::ostringstream s;
  s << std::put_time(&local, "%Y%m%d-%H%M%S");
  return s.str();
}

}  // namespace

ViewerApp::ViewerApp(WindowContext& window, ViewerSession& session, const ViewSettings& settings,
                     const AppOptions& options)
    : window_(window),
      session_(session),
      settings_(settings),
      options_(options),
      gl_(window),
      textures_(std::make_unique<DisplayTextures>()),
      watcher_(ShaderWatcher::project_shader_directories()) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini in the working directory
  ImGui_ImplGlfw_InitForOpenGL(window_.window(), true);
  ImGui_ImplOpenGL3_Init("#version 330");
  applied_ui_scale_ = 0;  // forces the first apply_ui_scale()
  apply_ui_scale();
  automated_ = !options_.screenshot.empty() || options_.benchmark_frames > 0;
  help_ = options_.show_shortcuts;
  if (options_.hide_panel) settings_.panel = false;
  glfwSwapInterval(automated_ ? 0 : 1);
  status_.watched_shaders = watcher_.file_count();
}

ViewerApp::~ViewerApp() {
  window_.make_current();
  textures_.reset();
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

int ViewerApp::run(std::ostream& out, std::ostream& err) {
  const bool benchmark = options_.benchmark_frames > 0;
  const bool automated = benchmark || !options_.screenshot.empty();
  const int total =
      benchmark ? std::max(options_.benchmark_frames, options_.screenshot.empty() ? 1 : options_.frames)
                : std::max(options_.frames, options_.sequence);
  out << "gfxlab view: " << session_.info().number << " " << session_.info().slug << " / "
      << session_.scene().name << ", " << window_.description() << "\n";
  for (int i = 0; !glfwWindowShouldClose(window_.window()); ++i) {
    if (automated && i >= total) break;
    // The last frame is read back before its buffers are swapped.
    if (automated && i + 1 == total && !options_.screenshot.empty()) screenshot_path_ = options_.screenshot;
    if (automated && options_.sequence > 0 && i + options_.sequence == total &&
        !options_.screenshot.empty()) {
      const std::filesystem::path shot(options_.screenshot);
      sequence_stem_ = (shot.parent_path() / shot.stem()).string();
      recorded_ = 0;
      recording_left_ = options_.sequence;
    }
    frame(automated, benchmark);
  }
  if (!options_.screenshot.empty()) out << "wrote " << options_.screenshot << " (" << total << " frames)\n";
  if (options_.sequence > 0 && recorded_ > 0)
    out << "wrote " << recorded_ << " frames " << sequence_stem_ << "-0001.png ...\n";
  for (std::size_t i = 0; i < last_layout_.panes.size() && automated; ++i) {
    const ImagePlacement& p = last_layout_.panes[i];
    out << "layout: render " << last_layout_.render_width << "x" << last_layout_.render_height << " pane "
        << i << " image at " << p.image.x << "," << p.image.y << " zoom " << p.zoom << "\n";
  }
  if (benchmark) {
    out << "benchmark: " << frame_ms_.size() << " frames, mode " << mode_name(settings_.mode) << ", render "
        << session_.width() << "x" << session_.height() << ", window " << ImGui::GetIO().DisplaySize.x << "x"
        << ImGui::GetIO().DisplaySize.y << ": median frame " << fixed3(median(frame_ms_)) << " ms";
    if (!gl_ms_.empty()) out << ", median GL render " << fixed3(median(gl_ms_)) << " ms";
    if (!cpu_ms_.empty()) out << ", median CPU render " << fixed3(median(cpu_ms_)) << " ms";
    out << "\n";
    out << "benchmark phases (median ms): input and panels " << fixed3(median(phase_ms_[0]))
        << ", renders with read-back " << fixed3(median(phase_ms_[1])) << ", textures and drawing "
        << fixed3(median(phase_ms_[2])) << ", swap " << fixed3(median(phase_ms_[3])) << "\n";
  }
  if (!session_.gl().error.empty()) err << "gfxlab view: " << session_.gl().error << "\n";
  if (!session_.cpu().error.empty()) err << "gfxlab view: " << session_.cpu().error << "\n";
  return 0;
}

void ViewerApp::frame(bool automated, bool benchmark) {
  Stopwatch watch;
  if (automated || settings_.playing) {
    glfwPollEvents();
  } else {
    glfwWaitEventsTimeout(kIdleWaitSeconds);
    watch.restart();  // waiting for input is not frame time
  }
  if (const auto changed = watcher_.poll(); !changed.empty()) {
    std::string names;
    for (const auto& path : changed) names += (names.empty() ? "" : ", ") + path.filename().string();
    reload_shaders("saved: " + names);
  }

  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  handle_shortcuts();
  const float scale_before = settings_.ui_scale;
  PanelRequests requests;
  if (settings_.panel) requests = draw_control_panel(session_, settings_, status_, panel_width());
  handle_requests(requests);
  if (settings_.ui_scale != scale_before && options_.remember_ui_scale && !automated_)
    remember_ui_scale(settings_.ui_scale);
  if (help_) draw_help();
  play_animation();

  const ViewLayout layout =
      compute_layout(viewport(), settings_, session_.scene().width, session_.scene().height);
  session_.set_render_size(layout.render_width, layout.render_height);
  if (automated) replay_script(layout);
  choose_buffer();
  session_.set_record_writes(settings_.step_through);
  session_.set_shown(shows_cpu(settings_.mode), shows_gl(settings_.mode));
  const bool force_cpu = benchmark && shows_cpu(settings_.mode);
  const bool force_gl = benchmark && shows_gl(settings_.mode);
  const double ui_done = watch.elapsed_ms();
  session_.render(gl_, force_cpu, force_gl);
  window_.make_current();
  const double render_done = watch.elapsed_ms();
  update_step_through(recent_frames_.empty() ? 0.0 : recent_frames_.back() / 1000.0);
  // Shown alone, the GL version is drawn from its render target into the window (no read-back).
  const RenderTarget* gl_target = session_.gl().on_gpu ? gl_.last_target() : nullptr;
  textures_->gl_blitted = gl_target != nullptr;
  if (!gl_target) textures_->gl.update(session_.gl().image, session_.gl().generation);
  textures_->difference.update(session_.difference(), session_.difference_generation());
  textures_->cpu_buffer.update(session_.cpu().buffer, session_.cpu().generation);
  textures_->gl_buffer.update(session_.gl().buffer, session_.gl().generation);
  draw_viewport(layout);
  draw_error_overlay(session_, viewport());
  last_layout_ = layout;

  ImGui::Render();
  int fb_width = 0, fb_height = 0;
  glfwGetFramebufferSize(window_.window(), &fb_width, &fb_height);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, fb_width, fb_height);
  glClearColor(0.16f, 0.16f, 0.18f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  if (gl_target && !layout.panes.empty())
    blit_to_window(*gl_target, layout.panes.front(), fb_height, ImGui::GetIO().DisplayFramebufferScale.x);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  if (screenshot_requested_) {
    screenshot_requested_ = false;
    const std::string path =
        "gfxlab-out/view/screenshot-" + timestamp() + "-" + std::to_string(++screenshot_count_) + ".png";
    try {
      save_window(path);
      set_status("saved " + path, false);
    } catch (const std::exception& e) {
      set_status(e.what(), true);
    }
  }
  record_sequence_frame();
  if (!screenshot_path_.empty()) {
    save_window(screenshot_path_);  // --screenshot: a failure to write is the command's failure
    screenshot_path_.clear();
  }
  glFinish();
  const double display_done = watch.elapsed_ms();
  glfwSwapBuffers(window_.window());
  glFinish();

  const double ms = watch.elapsed_ms();
  recent_frames_.push_back(ms);
  if (recent_frames_.size() > kRecentFrames) recent_frames_.pop_front();
  status_.frame_ms = median(std::vector<double>(recent_frames_.begin(), recent_frames_.end()));
  if (benchmark) {
    frame_ms_.push_back(ms);
    phase_ms_[0].push_back(ui_done);
    phase_ms_[1].push_back(render_done - ui_done);
    phase_ms_[2].push_back(display_done - render_done);
    phase_ms_[3].push_back(ms - display_done);
    if (force_cpu) cpu_ms_.push_back(session_.cpu().milliseconds);
    if (force_gl) gl_ms_.push_back(session_.gl().milliseconds);
  }
}

void ViewerApp::handle_shortcuts() {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureKeyboard || io.WantTextInput) return;
  const std::size_t count = session_.module_count();
  const auto choose = [this](std::size_t index) {
    PanelRequests r;
    r.module = index;
    handle_requests(r);
  };
  for (int k = 0; k < 10; ++k) {  // keys 1 .. 9 choose the list's first nine modules, key 0 the tenth
    if (!ImGui::IsKeyPressed(k < 9 ? GLFW_KEY_1 + k : GLFW_KEY_0, false)) continue;
    if (static_cast<std::size_t>(k) < count)
      choose(static_cast<std::size_t>(k));
    else
      set_status("the list has " + std::to_string(count) + " modules", true);
  }
  // Page Up / Page Down walk the whole list, however long, wrapping at its ends.
  if (count > 0 && ImGui::IsKeyPressed(GLFW_KEY_PAGE_DOWN, false))
    choose((session_.module_index() + 1) % count);
  if (count > 0 && ImGui::IsKeyPressed(GLFW_KEY_PAGE_UP, false))
    choose((session_.module_index() + count - 1) % count);
  if (ImGui::IsKeyPressed(GLFW_KEY_TAB, false)) settings_.mode = next_mode(settings_.mode);
  if (ImGui::IsKeyPressed(GLFW_KEY_G, false)) settings_.grid = !settings_.grid;
  if (ImGui::IsKeyPressed(GLFW_KEY_R, false)) reload_shaders("R pressed");
  if (ImGui::IsKeyPressed(GLFW_KEY_SPACE, false))
    settings_.playing = !settings_.playing;  // animated scenes only
  if (ImGui::IsKeyPressed(GLFW_KEY_F12, false)) screenshot_requested_ = true;
  if (ImGui::IsKeyPressed(GLFW_KEY_C, false)) reset_camera();
  if (ImGui::IsKeyPressed(GLFW_KEY_F, false) && session_.scene().needs().depth) {
    PanelRequests fit;
    fit.view = kFitView;
    handle_requests(fit);
  }
  if (ImGui::IsKeyPressed(GLFW_KEY_H, false)) settings_.panel = !settings_.panel;
  if (ImGui::IsKeyPressed(GLFW_KEY_F11, false)) toggle_full_screen();
  if (ImGui::IsKeyPressed(GLFW_KEY_F10, false) && recording_left_ == 0) {
    sequence_stem_ = "gfxlab-out/view/sequence-" + timestamp() + "/frame";
    recorded_ = 0;
    recording_left_ = kRecordedFrames;
    set_status("recording " + std::to_string(kRecordedFrames) + " frames to " + sequence_stem_ + "-*.png",
               false);
  }
  // '?' is Shift + '/' on most layouts; ImGui reports the character.
  for (const ImWchar c : ImGui::GetIO().InputQueueCharacters)
    if (c == '?') help_ = !help_;
  if (ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false)) help_ = false;
}

void ViewerApp::toggle_full_screen() {
  GLFWwindow* window = window_.window();
  if (!full_screen_) {
    GLFWmonitor* monitor = glfwGetPrimaryMonitor();
    const GLFWvidmode* mode = monitor != nullptr ? glfwGetVideoMode(monitor) : nullptr;
    if (mode == nullptr) {
      set_status("no monitor to go full screen on", true);
      return;
    }
    glfwGetWindowPos(window, &windowed_[0], &windowed_[1]);
    glfwGetWindowSize(window, &windowed_[2], &windowed_[3]);
    glfwSetWindowMonitor(window, monitor, 0, 0, mode->width, mode->height, mode->refreshRate);
  } else {
    glfwSetWindowMonitor(window, nullptr, windowed_[0], windowed_[1], windowed_[2], windowed_[3], 0);
  }
  full_screen_ = !full_screen_;
}

void ViewerApp::draw_help() const {
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x / 2, io.DisplaySize.y / 2), ImGuiCond_Always,
                          ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowBgAlpha(0.92f);
  ImGui::Begin(
      "shortcuts (? or Esc to close)", nullptr,
      ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoCollapse);
  if (ImGui::BeginTable("shortcuts", 2, ImGuiTableFlags_RowBg)) {
    for (const Shortcut& s : kShortcuts) {
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGui::TextUnformatted(s.keys);
      ImGui::TableSetColumnIndex(1);
      ImGui::TextUnformatted(s.action);
    }
    ImGui::EndTable();
  }
  ImGui::End();
}

void ViewerApp::record_sequence_frame() {
  if (recording_left_ <= 0) return;
  char number[32];
  std::snprintf(number, sizeof number, "-%04d.png", ++recorded_);
  const std::string path = sequence_stem_ + number;
  try {
    std::filesystem::create_directories(std::filesystem::path(path).parent_path());
    save_window(path);
  } catch (const std::exception& e) {
    set_status(e.what(), true);
    recording_left_ = 0;
    return;
  }
  if (--recording_left_ == 0 && !automated_)
    set_status("recorded " + std::to_string(recorded_) + " frames", false);
}

void ViewerApp::play_animation() {
  const double now = glfwGetTime();
  const double elapsed = now - last_play_tick_;
  last_play_tick_ = now;
  if (!settings_.playing) return;
  // The first frame after pressing play (or a stall) moves by at most a tenth of a second.
  if (!session_.advance_time(std::clamp(elapsed, 0.0, 0.1))) {
    settings_.playing = false;
    set_status("nothing to play: module " + session_.info().number + " has no time parameter", true);
  }
}

void ViewerApp::handle_requests(const PanelRequests& requests) {
  try {
    if (requests.module || requests.scene || requests.view || requests.reset_camera) orbit_.reset();
    if (requests.module) {
      session_.select_module(*requests.module);
      set_status("module " + session_.info().number + " " + session_.info().title, false);
    }
    if (requests.scene) {
      session_.open_scene(*requests.scene);
      set_status("scene " + session_.scene().name, false);
    }
    if (requests.reset_camera) reset_camera();
    if (requests.view) {
      ViewOverride view;
      view.view = *requests.view;
      session_.set_view(view);
      set_status("view " + *requests.view, false);
    }
  } catch (const std::exception& e) {
    set_status(e.what(), true);
  }
  if (!requests.error.empty()) set_status(requests.error, true);
  if (requests.reload_shaders) reload_shaders("reload button");
  if (requests.screenshot) screenshot_requested_ = true;
  apply_ui_scale();
}

void ViewerApp::apply_ui_scale() {
  if (settings_.ui_scale == applied_ui_scale_) return;
  // From the default style each time, so repeated changes do not compound.
  ImGuiStyle& style = ImGui::GetStyle();
  style = ImGuiStyle();
  ImGui::StyleColorsDark(&style);
  style.ScaleAllSizes(settings_.ui_scale);
  ImGui::GetIO().FontGlobalScale = settings_.ui_scale;
  applied_ui_scale_ = settings_.ui_scale;
}

void ViewerApp::reload_shaders(const std::string& why) {
  session_.reload_shaders(gl_);
  status_.watched_shaders = watcher_.file_count();
  set_status("reloaded shaders (" + why + ")", false);
}

void ViewerApp::draw_viewport(const ViewLayout& layout) {
  ImDrawList& background = *ImGui::GetBackgroundDrawList();
  ImDrawList& front = *ImGui::GetForegroundDrawList();
  draw_images(background, layout, settings_, *textures_);
  const int w = session_.width(), h = session_.height();
  // A buffer's picture has its own size (a shadow map's), so the image's grid, lines and handles do not fit
  // it.
  const bool over_image = settings_.mode != DisplayMode::Buffer;
  if (over_image) {
    for (const ImagePlacement& p : layout.panes) {
      if (settings_.grid) draw_pixel_grid(background, p, w, h);
      if (settings_.overlay) draw_ideal_primitives(background, p, h, session_.scene());
      if (settings_.gizmos) draw_light_gizmos(front, p, w, h, session_, settings_.light);
    }
  }
  if (settings_.step_through) draw_step_marker(layout);
  if (automated_) {
    if (options_.inspect_x >= 0 && options_.inspect_y >= 0 && !layout.panes.empty()) {
      const auto [sx, sy] =
          image_to_screen(layout.panes.front(), h, static_cast<float>(options_.inspect_x) + 0.5f,
                          static_cast<float>(options_.inspect_y) + 0.5f);
      draw_inspector(front, layout, session_, sx, sy, true);
    }
    return;
  }
  mouse_navigation(layout);
  const ImGuiIO& io = ImGui::GetIO();
  if (!io.WantCaptureMouse && over_image)
    draw_inspector(front, layout, session_, io.MousePos.x, io.MousePos.y, false);
}

void ViewerApp::mouse_navigation(const ViewLayout& layout) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureMouse || layout.panes.empty()) return;
  const ScreenRect area = viewport();
  if (!area.contains(io.MousePos.x, io.MousePos.y)) return;
  const ImagePlacement& p = layout.panes.front();
  // Wipe: drag with the left button to move the line.
  const bool wiping = settings_.mode == DisplayMode::Wipe && ImGui::IsMouseDown(ImGuiMouseButton_Left);
  if (wiping && p.image.width > 0)
    settings_.wipe = std::clamp((io.MousePos.x - p.image.x) / p.image.width, 0.0f, 1.0f);
  // A 3D scene's camera and lights take the mouse, unless Ctrl is held (then the image is zoomed and panned).
  if (session_.scene().needs().depth && !io.KeyCtrl) {
    PointerInput input;
    input.left = !wiping && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0);
    input.right = ImGui::IsMouseDragging(ImGuiMouseButton_Right, 0);
    input.middle = ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 0);
    input.dx = io.MouseDelta.x;
    input.dy = io.MouseDelta.y;
    input.wheel = io.MouseWheel;
    input.shift = io.KeyShift;
    navigate_scene(input, layout);
    return;
  }
  // Pan with the right or middle button.
  if (ImGui::IsMouseDragging(ImGuiMouseButton_Right, 0) ||
      ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 0)) {
    settings_.pan_x += io.MouseDelta.x;
    settings_.pan_y += io.MouseDelta.y;
  }
  // Wheel: zoom a fixed-size image, or change the pixel scale of a window-sized one.
  if (io.MouseWheel != 0) {
    const int step = io.MouseWheel > 0 ? 1 : -1;
    if (settings_.pixel_scale > 0) {
      settings_.pixel_scale =
          std::clamp(step > 0 ? settings_.pixel_scale * 2 : settings_.pixel_scale / 2, 1, 32);
    } else {
      const int current = std::max(1, static_cast<int>(std::floor(p.zoom)));
      settings_.zoom = std::clamp(current + step, 1, 32);
    }
  }
}

void ViewerApp::navigate_scene(const PointerInput& input, const ViewLayout& layout) {
  const bool moved = (input.dx != 0 || input.dy != 0) && (input.left || input.right || input.middle);
  if (!moved && input.wheel == 0) return;
  try {
    const Camera camera = scene_camera(session_.scene());
    const float view_height = layout.panes.empty() ? 1.0f : layout.panes.front().image.height;
    ViewOverride view = session_.view();
    if (input.left && input.shift) {
      const std::vector<Light> lights = scene_lights(session_.scene());
      const auto chosen = movable_light(lights, settings_.light);
      if (!chosen) return;
      settings_.light = *chosen;
      const auto move = drag_light(lights[*chosen], *chosen, camera, input.dx, input.dy, view_height);
      if (!move) return;
      set_light_move(view, *move);
    } else {
      if (!orbit_) orbit_ = OrbitCamera::around(camera);
      if (input.left) orbit_->orbit(-input.dx * kOrbitDegreesPerPixel, input.dy * kOrbitDegreesPerPixel);
      if (input.right || input.middle) orbit_->pan(camera, input.dx, input.dy, view_height);
      if (input.wheel != 0) orbit_->dolly(input.wheel);
      orbit_->apply(view);
    }
    session_.set_view(view);
  } catch (const std::exception& e) {
    set_status(e.what(), true);
  }
}

void ViewerApp::replay_script(const ViewLayout& layout) {
  if (next_drag_ < options_.drags.size()) {
    const ScriptedDrag& drag = options_.drags[next_drag_++];
    PointerInput input;
    input.left = drag.button == ScriptedDrag::Button::Left;
    input.right = drag.button == ScriptedDrag::Button::Right;
    input.middle = drag.button == ScriptedDrag::Button::Middle;
    input.shift = drag.shift;
    input.dx = drag.dx;
    input.dy = drag.dy;
    navigate_scene(input, layout);
    return;
  }
  if (options_.reset_after_drags && !reset_done_) {
    reset_done_ = true;
    reset_camera();
  }
}

void ViewerApp::choose_buffer() {
  const std::vector<BufferView>& buffers = session_.info().buffers;
  if (settings_.mode != DisplayMode::Buffer || buffers.empty()) {
    session_.set_buffer("");
    return;
  }
  const bool declared = std::any_of(buffers.begin(), buffers.end(),
                                    [&](const BufferView& b) { return b.name == settings_.buffer; });
  if (!declared) settings_.buffer = buffers.front().name;
  session_.set_buffer(settings_.buffer);
}

void ViewerApp::update_step_through(double seconds) {
  const RenderedVersion& cpu = session_.cpu();
  const std::size_t total = cpu.writes.size();
  if (settings_.step_through && settings_.step_playing) {
    step_carry_ += seconds * settings_.steps_per_second;
    const auto whole = static_cast<std::size_t>(step_carry_);
    step_carry_ -= static_cast<double>(whole);
    settings_.step = std::min(total, settings_.step + whole);
    if (settings_.step >= total) settings_.step_playing = false;
  }
  const bool replay = settings_.step_through && !cpu.image.empty();
  // The replay is made and uploaded only when what the CPU texture should show changed.
  if (replay == shown_replay_ && cpu.generation == cpu_source_ && (!replay || settings_.step == shown_step_))
    return;
  shown_replay_ = replay;
  cpu_source_ = cpu.generation;
  shown_step_ = settings_.step;
  ++cpu_shown_;
  if (replay)
    textures_->cpu.update(session_.replay(settings_.step), cpu_shown_);
  else
    textures_->cpu.update(cpu.image, cpu_shown_);
}

void ViewerApp::draw_step_marker(const ViewLayout& layout) {
  const std::vector<PixelWrite>& writes = session_.cpu().writes;
  if (layout.panes.empty() || settings_.mode == DisplayMode::Gl || settings_.mode == DisplayMode::Buffer)
    return;
  const ImagePlacement& p = layout.panes.front();
  ImDrawList& list = *ImGui::GetForegroundDrawList();
  char text[160];
  if (settings_.step == 0 || writes.empty()) {
    std::snprintf(text, sizeof text, "step-through: 0 of %zu writes", writes.size());
  } else {
    const PixelWrite& w = writes[std::min(settings_.step, writes.size()) - 1];
    const auto [sx, sy] =
        image_to_screen(p, session_.height(), static_cast<float>(w.x), static_cast<float>(w.y + 1));
    const float size = std::max(3.0f, p.zoom);
    const bool rejected = w.kind == WriteKind::DepthRejected;
    const ImU32 marker = rejected ? IM_COL32(255, 70, 40, 255) : IM_COL32(255, 60, 200, 255);
    list.AddRect(ImVec2(sx - 1, sy - 1), ImVec2(sx + size + 1, sy + size + 1), marker, 0, 0, 2);
    const int prefix = std::snprintf(
        text, sizeof text, "write %zu of %zu: ", std::min(settings_.step, writes.size()), writes.size());
    const std::size_t rest = sizeof text - static_cast<std::size_t>(prefix);
    if (rejected)
      std::snprintf(text + prefix, rest, "depth test failed at (%d, %d): stored depth %.6f kept", w.x, w.y,
                    static_cast<double>(w.depth));
    else
      std::snprintf(text + prefix, rest, "%s (%d, %d)%s rgba %d %d %d %d",
                    w.kind == WriteKind::Sample ? "sample of pixel" : "pixel", w.x, w.y,
                    w.kind == WriteKind::Sample ? ", its samples' mean now" : "", quantize_channel(w.color.r),
                    quantize_channel(w.color.g), quantize_channel(w.color.b), quantize_channel(w.color.a));
    if (p.zoom >= 16) list.AddText(ImVec2(sx + size + 4, sy), marker, text + prefix);
  }
  const ImVec2 at(p.pane.x + 8, p.pane.y + p.pane.height - 24);
  const ImVec2 extent = ImGui::CalcTextSize(text);
  list.AddRectFilled(ImVec2(at.x - 4, at.y - 2), ImVec2(at.x + extent.x + 4, at.y + extent.y + 2),
                     IM_COL32(0, 0, 0, 190), 3);
  list.AddText(at, IM_COL32(255, 255, 255, 255), text);
}

void ViewerApp::reset_camera() {
  orbit_.reset();
  session_.reset_view();
  set_status("camera and lights as in the scene file", false);
}

ScreenRect ViewerApp::viewport() const {
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  const float left = panel_width();
  return {left, 0, std::max(1.0f, size.x - left), std::max(1.0f, size.y)};
}

float ViewerApp::panel_width() const {
  if (!settings_.panel) return 0;
  return std::min(std::floor(kPanelWidth * settings_.ui_scale), std::floor(ImGui::GetIO().DisplaySize.x / 2));
}

void ViewerApp::set_status(std::string message, bool is_error) {
  status_.message = std::move(message);
  status_.message_is_error = is_error;
}

void ViewerApp::save_window(const std::string& path) {
  int fb_width = 0, fb_height = 0;
  glfwGetFramebufferSize(window_.window(), &fb_width, &fb_height);
  write_png(path, read_back_buffer(fb_width, fb_height));
}

}  // namespace gfxlab::viewer
