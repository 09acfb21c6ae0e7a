#include "viewer/panels.h"

#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <exception>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "scene/objects.h"
#include "scene/view.h"
#include "viewer/camera_control.h"

namespace gfxlab::viewer {

namespace {

constexpr int kPixelScales[] = {1, 2, 4, 8, 16, 32};

std::string number_text(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

/// One widget per declared parameter: Choice a combo, Int and Float a slider, Bool a checkbox.
void parameter_widgets(ViewerSession& session, PanelRequests& requests) {
  const std::vector<Parameter>& declared = session.parameters().declared();
  if (declared.empty()) ImGui::TextDisabled("(this module has no parameters)");
  for (const Parameter& p : declared) {
    std::optional<std::string> value;
    const char* name = p.name.c_str();
    switch (p.type) {
      case Parameter::Type::Choice: {
        const std::string& current = session.parameters().text(p.name);
        if (ImGui::BeginCombo(name, current.c_str())) {
          for (const std::string& choice : p.choices)
            if (ImGui::Selectable(choice.c_str(), choice == current)) value = choice;
          ImGui::EndCombo();
        }
        break;
      }
      case Parameter::Type::Int: {
        int v = session.parameters().integer(p.name);
        if (ImGui::SliderInt(name, &v, static_cast<int>(p.min), static_cast<int>(p.max)))
          value = std::to_string(v);
        break;
      }
      case Parameter::Type::Float: {
        float v = static_cast<float>(session.parameters().number(p.name));
        // An animated module's `time` is a timeline over the scene's own span (a clip's length).
        const bool timeline = p.name == "time" && session.animated();
        const double end = timeline ? session.time_end() : p.max;
        if (ImGui::SliderFloat(name, &v, static_cast<float>(p.min), static_cast<float>(end),
                               timeline ? "%.3f s" : "%.3f"))
          value = number_text(static_cast<double>(v));
        break;
      }
      case Parameter::Type::Bool: {
        bool v = session.parameters().flag(p.name);
        if (ImGui::Checkbox(name, &v)) value = v ? "true" : "false";
        break;
      }
    }
    if (ImGui::IsItemHovered() && !p.description.empty()) ImGui::SetTooltip("%s", p.description.c_str());
    if (!value) continue;
    try {
      session.set_parameter(p.name, *value);
    } catch (const std::exception& e) {
      requests.error = e.what();
    }
  }
}

void module_and_scene(const ViewerSession& session, PanelRequests& requests) {
  const ModuleInfo& current = session.info();
  const std::string preview = current.number + " " + current.title;
  if (ImGui::BeginCombo("module", preview.c_str())) {
    for (std::size_t i = 0; i < session.module_count(); ++i) {
      const ModuleInfo& info = session.info(i);
      const std::string label = info.number + " " + info.title;
      if (ImGui::Selectable(label.c_str(), i == session.module_index()) && i != session.module_index())
        requests.module = i;
    }
    ImGui::EndCombo();
  }
  std::vector<std::string> scenes = current.scenes;
  bool listed = false;
  for (const std::string& s : scenes) listed = listed || s == session.scene_path();
  if (!listed) scenes.insert(scenes.begin(), session.scene_path());
  const std::string scene_preview = std::filesystem::path(session.scene_path()).stem().string();
  if (ImGui::BeginCombo("scene", scene_preview.c_str())) {
    for (const std::string& s : scenes) {
      const std::string label = std::filesystem::path(s).stem().string();
      if (ImGui::Selectable(label.c_str(), s == session.scene_path()) && s != session.scene_path())
        requests.scene = s;
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", s.c_str());
    }
    ImGui::EndCombo();
  }
  if (!session.scene().description.empty()) ImGui::TextWrapped("%s", session.scene().description.c_str());
}

/// Buffer mode: which of the module's buffers is shown, and what its picture means.
void buffer_controls(ViewSettings& settings, const ViewerSession& session) {
  const std::vector<BufferView>& buffers = session.info().buffers;
  if (buffers.empty()) {
    ImGui::TextDisabled("module %s has no buffer views", session.info().number.c_str());
    return;
  }
  const BufferView* shown = &buffers.front();
  for (const BufferView& b : buffers)
    if (b.name == settings.buffer) shown = &b;
  if (ImGui::BeginCombo("buffer", shown->name.c_str())) {
    for (const BufferView& b : buffers)
      if (ImGui::Selectable(b.name.c_str(), &b == shown)) settings.buffer = b.name;
    ImGui::EndCombo();
  }
  ImGui::TextWrapped("%s", shown->description.c_str());
}

void display_controls(ViewSettings& settings, const ViewerSession& session) {
  ImGui::Text("display (Tab)");
  int mode = static_cast<int>(settings.mode);
  for (DisplayMode m : {DisplayMode::Cpu, DisplayMode::Gl, DisplayMode::Split, DisplayMode::Diff,
                        DisplayMode::Wipe, DisplayMode::Buffer}) {
    if (m == DisplayMode::Gl || m == DisplayMode::Diff || m == DisplayMode::Buffer) ImGui::SameLine();
    ImGui::RadioButton(mode_label(m).c_str(), &mode, static_cast<int>(m));
  }
  settings.mode = static_cast<DisplayMode>(mode);
  if (settings.mode == DisplayMode::Wipe) ImGui::SliderFloat("wipe", &settings.wipe, 0, 1, "%.2f");
  if (settings.mode == DisplayMode::Buffer) buffer_controls(settings, session);

  const std::string fixed = settings.fixed_width > 0 ? "fixed " + std::to_string(settings.fixed_width) + "x" +
                                                           std::to_string(settings.fixed_height)
                                                     : "scene size " + std::to_string(session.scene().width) +
                                                           "x" + std::to_string(session.scene().height);
  const std::string preview =
      settings.pixel_scale == 0
          ? fixed
          : (settings.pixel_scale == 1 ? std::string("window")
                                       : "window / " + std::to_string(settings.pixel_scale));
  if (ImGui::BeginCombo("resolution", preview.c_str())) {
    if (ImGui::Selectable(fixed.c_str(), settings.pixel_scale == 0)) settings.pixel_scale = 0;
    for (int n : kPixelScales) {
      const std::string label = n == 1 ? std::string("window") : "window / " + std::to_string(n);
      if (ImGui::Selectable(label.c_str(), settings.pixel_scale == n)) settings.pixel_scale = n;
    }
    ImGui::EndCombo();
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "window / N renders at 1/N of the viewport and shows each pixel N x N (the pixel grid)");
  if (settings.pixel_scale == 0)
    ImGui::SliderInt("zoom", &settings.zoom, 0, 32, settings.zoom == 0 ? "fit" : "%dx");
  if (ImGui::Button("reset view")) {
    settings.zoom = 0;
    settings.pan_x = settings.pan_y = 0;
  }
  ImGui::SameLine();
  ImGui::TextDisabled("wheel: zoom, right drag: pan");
  ImGui::Checkbox("pixel grid (G)", &settings.grid);
  ImGui::SameLine();
  ImGui::Checkbox("ideal lines", &settings.overlay);
}

/// Step-through: replay the CPU version's pixel writes in the order its code made them.
void step_controls(const ViewerSession& session, ViewSettings& settings) {
  ImGui::Separator();
  ImGui::Checkbox("step through the CPU writes", &settings.step_through);
  if (!settings.step_through) return;
  const std::size_t total = session.cpu().writes.size();
  int step = static_cast<int>(std::min(settings.step, total));
  if (ImGui::SliderInt("write", &step, 0, static_cast<int>(total), "%d"))
    settings.step = static_cast<std::size_t>(std::max(0, step));
  if (ImGui::Button("<") && settings.step > 0) --settings.step;
  ImGui::SameLine();
  if (ImGui::Button(settings.step_playing ? "pause" : "play")) {
    if (settings.step >= total) settings.step = 0;
    settings.step_playing = !settings.step_playing;
  }
  ImGui::SameLine();
  if (ImGui::Button(">") && settings.step < total) ++settings.step;
  ImGui::SameLine();
  ImGui::SliderFloat("/s", &settings.steps_per_second, 1, 5000, "%.0f", ImGuiSliderFlags_Logarithmic);
  ImGui::TextDisabled("%zu writes; zoom in (pixel grid) to see each", total);
}

/// The camera and the lights of a 3D scene: its named views, which light a Shift-drag moves, where the
/// camera is, and the reset.
void camera_controls(const ViewerSession& session, ViewSettings& settings, PanelRequests& requests) {
  const Scene& scene = session.scene();
  if (!scene.needs().depth) return;
  ImGui::Separator();
  ImGui::Text("camera and lights");
  std::vector<std::string> views = view_names(session.loaded_scene());
  if (std::find(views.begin(), views.end(), kFitView) == views.end()) views.emplace_back(kFitView);
  {
    const std::string& current = session.view().view;
    if (ImGui::BeginCombo("view", current.empty() ? "the scene's camera" : current.c_str())) {
      if (ImGui::Selectable("the scene's camera", current.empty())) requests.reset_camera = true;
      for (const std::string& v : views)
        if (ImGui::Selectable(v.c_str(), v == current)) requests.view = v;
      ImGui::EndCombo();
    }
  }
  try {
    const Camera camera = scene_camera(scene);
    ImGui::Text("eye    %7.3f %7.3f %7.3f", camera.eye.x, camera.eye.y, camera.eye.z);
    ImGui::Text("target %7.3f %7.3f %7.3f", camera.target.x, camera.target.y, camera.target.z);
    const std::vector<Light> lights = scene_lights(scene);
    if (!lights.empty()) {
      settings.light = movable_light(lights, settings.light).value_or(0);
      const Light& chosen = lights[settings.light];
      const std::string preview = chosen.name + " (" + light_type_name(chosen.type) + ")";
      if (ImGui::BeginCombo("light", preview.c_str())) {
        for (std::size_t i = 0; i < lights.size(); ++i) {
          const std::string label = lights[i].name + " (" + light_type_name(lights[i].type) + ")";
          if (ImGui::Selectable(label.c_str(), i == settings.light)) settings.light = i;
        }
        ImGui::EndCombo();
      }
      ImGui::Checkbox("light handles", &settings.gizmos);
    }
  } catch (const std::exception& e) {
    ImGui::TextWrapped("%s", e.what());
  }
  if (ImGui::Button("reset camera and lights (C)")) requests.reset_camera = true;
  ImGui::TextDisabled("drag: orbit, right drag: pan, wheel: dolly");
  ImGui::TextDisabled("Shift-drag: move the light; Ctrl: zoom/pan the image");
}

/// Play and pause, one step, back to the start.
void time_controls(ViewerSession& session, ViewSettings& settings, PanelRequests& requests) {
  ImGui::Checkbox("play (Space)", &settings.playing);
  ImGui::SameLine();
  try {
    if (ImGui::Button("step")) {
      settings.playing = false;
      session.step_time();
    }
    ImGui::SameLine();
    if (ImGui::Button("reset")) session.reset_time();
  } catch (const std::exception& e) {
    requests.error = e.what();
  }
}

/// The module's series (e.g. the energy against time), one line plot each.
void series_plots(const ViewerSession& session, float width) {
  for (const PanelSeries& series : session.panel_series()) {
    if (series.values.empty()) continue;
    const auto [lo, hi] = std::minmax_element(series.values.begin(), series.values.end());
    const std::string overlay = number_text(static_cast<double>(*lo)) + " .. " +
                                number_text(static_cast<double>(*hi)) + " " + series.unit;
    ImGui::TextUnformatted(series.name.c_str());
    ImGui::PlotLines(("##" + series.name).c_str(), series.values.data(),
                     static_cast<int>(series.values.size()), 0, overlay.c_str(), FLT_MAX, FLT_MAX,
                     ImVec2(width, 70.0f));
  }
}

void figures(const ViewerSession& session, const PanelStatus& status) {
  ImGui::Text("render %dx%d", session.width(), session.height());
  ImGui::Text("CPU version  %9.3f ms", session.cpu().milliseconds);
  ImGui::Text("GL version   %9.3f ms", session.gl().milliseconds);
  ImGui::Text("frame        %9.3f ms", status.frame_ms);
  if (const auto& e = session.error()) {
    const double pixels = static_cast<double>(session.width()) * session.height();
    ImGui::Text("error CPU vs GL: max abs %d", e->max_abs_any());
    ImGui::Text("  differing pixels %zu (%.3f%%)", e->differing_pixels,
                pixels > 0 ? 100.0 * static_cast<double>(e->differing_pixels) / pixels : 0.0);
    if (std::isfinite(e->psnr))
      ImGui::Text("  mean abs %.4f, PSNR %.2f dB", e->mean_abs_rgb(), e->psnr);
    else
      ImGui::Text("  identical (PSNR inf)");
  } else {
    ImGui::TextDisabled("error CPU vs GL: (needs both images)");
  }
  for (const Metric& m : session.metrics())
    ImGui::Text("  %s %.4f %s", m.name.c_str(), m.value, m.unit.c_str());
}

}  // namespace

PanelRequests draw_control_panel(ViewerSession& session, ViewSettings& settings, const PanelStatus& status,
                                 float width) {
  PanelRequests requests;
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(width, io.DisplaySize.y));
  ImGui::Begin("gfxlab view", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus);
  ImGui::PushItemWidth(width * 0.55f);
  module_and_scene(session, requests);
  ImGui::Separator();
  ImGui::Text("parameters");
  parameter_widgets(session, requests);
  if (session.animated()) time_controls(session, settings, requests);
  ImGui::Separator();
  display_controls(settings, session);
  step_controls(session, settings);
  camera_controls(session, settings, requests);
  ImGui::Separator();
  figures(session, status);
  series_plots(session, width * 0.9f);
  ImGui::Separator();
  ImGui::SliderFloat("UI scale", &settings.ui_scale, 0.75f, 3.0f, "%.2f");
  requests.reload_shaders = ImGui::Button("reload shaders (R)");
  ImGui::SameLine();
  requests.screenshot = ImGui::Button("screenshot (F12)");
  ImGui::TextDisabled("watching %zu shader files", status.watched_shaders);
  if (!status.message.empty()) {
    if (status.message_is_error)
      ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", status.message.c_str());
    else
      ImGui::TextWrapped("%s", status.message.c_str());
  }
  ImGui::Separator();
  ImGui::TextDisabled("? every shortcut   H hide this panel");
  ImGui::TextDisabled("hover the image to inspect a pixel");
  ImGui::PopItemWidth();
  ImGui::End();
  return requests;
}

void draw_error_overlay(const ViewerSession& session, const ScreenRect& viewport) {
  const std::string& cpu = session.cpu().error;
  const std::string& gl = session.gl().error;
  if (cpu.empty() && gl.empty()) return;
  ImGui::SetNextWindowPos(ImVec2(viewport.x + 16, viewport.y + 36));
  ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(viewport.width - 32, viewport.height * 0.6f));
  ImGui::SetNextWindowBgAlpha(0.88f);
  ImGui::Begin("render error", nullptr,
               ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoMove |
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing);
  const ImVec4 red(1.0f, 0.45f, 0.4f, 1.0f);
  for (const std::string* text : {&gl, &cpu}) {
    if (text->empty()) continue;
    ImGui::PushStyleColor(ImGuiCol_Text, red);
    ImGui::TextUnformatted(text->c_str());
    ImGui::PopStyleColor();
  }
  ImGui::TextDisabled("showing the last good image; save the file to try again");
  ImGui::End();
}

}  // namespace gfxlab::viewer
