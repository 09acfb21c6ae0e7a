#include "viewer/viewer_session.h"

#include <glad/gl.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <sstream>
#include <stdexcept>

#include "core/errors.h"
#include "core/paths.h"
#include "module_api/render.h"

namespace gfxlab::viewer {

ViewerSession::ViewerSession(std::vector<std::unique_ptr<Module>> modules,
                             std::vector<std::unique_ptr<GroundTruth>> truths)
    : modules_(std::move(modules)), truths_(std::move(truths)) {
  if (modules_.empty()) throw std::logic_error("ViewerSession: no modules");
  select_module(0);
}

std::optional<std::size_t> ViewerSession::index_of(const std::string& number) const {
  for (std::size_t i = 0; i < modules_.size(); ++i)
    if (modules_[i]->info().number == number) return i;
  return std::nullopt;
}

void ViewerSession::select_module(std::size_t index) {
  const ModuleInfo& chosen = modules_.at(index)->info();
  const std::string path = chosen.scenes.empty() ? std::string() : chosen.scenes.front();
  Scene scene = path.empty() ? Scene() : load_scene(resolve_user_path(path));
  module_index_ = index;
  buffer_.clear();
  scene_ = std::move(scene);
  staged_ = scene_;
  view_ = ViewOverride();
  scene_path_ = path;
  parameters_ = std::make_unique<ParameterValues>(chosen.parameters);
  cpu_ = RenderedVersion();
  gl_ = RenderedVersion();
  error_.reset();
  difference_ = Image();
  metrics_.clear();
  invalidate();
}

void ViewerSession::open_scene(const std::string& path) {
  scene_ = load_scene(resolve_user_path(path));
  staged_ = scene_;
  view_ = ViewOverride();
  scene_path_ = path;
  invalidate();
}

void ViewerSession::set_buffer(const std::string& name) {
  if (name == buffer_) return;
  if (!name.empty()) check_buffer_name(info(), name);
  buffer_ = name;
  invalidate();
}

void ViewerSession::set_shown(bool cpu, bool gl) {
  show_cpu_ = cpu;
  show_gl_ = gl;
  // The GL image is read back exactly when the CPU one is shown beside it: render again when the last
  // render's read-back (on_gpu: none) is not the one needed now.
  if (gl && gl_.on_gpu == cpu) gl_stale_ = true;
}

void ViewerSession::set_record_writes(bool on) {
  if (on == record_writes_) return;
  record_writes_ = on;
  cpu_stale_ = true;
}

Image ViewerSession::replay(std::size_t count) const {
  if (cpu_.image.empty()) return Image();
  return replay_writes(Image(cpu_.image.width(), cpu_.image.height(), staged_.background), cpu_.writes,
                       count);
}

void ViewerSession::set_view(const ViewOverride& view) {
  staged_ = staged_scene(scene_, view);
  view_ = view;
  invalidate();
}

void ViewerSession::set_parameter(const std::string& name, const std::string& value) {
  if (parameters_->text(name) == value) return;
  parameters_->set(name, value);
  invalidate();
}

namespace {

/// The module's Float parameter `time`, or null.
const Parameter* time_parameter(const std::vector<Parameter>& declared) {
  for (const Parameter& p : declared)
    if (p.name == "time" && p.type == Parameter::Type::Float) return &p;
  return nullptr;
}

}  // namespace

bool ViewerSession::animated() const {
  return time_parameter(parameters_->declared()) != nullptr;
}

namespace {

/// Sets the `time` parameter to t.
void set_time(ViewerSession& session, double t) {
  std::ostringstream text;
  text.precision(6);
  text << std::fixed << t;
  session.set_parameter("time", text.str());
}

}  // namespace

double ViewerSession::time_end() {
  const Parameter* time = time_parameter(parameters_->declared());
  const std::optional<TimeSpan> span = module().time_span(staged_, *parameters_);
  return span ? std::clamp(span->end, time->min, time->max) : time->max;
}

bool ViewerSession::advance_time(double seconds) {
  const Parameter* time = time_parameter(parameters_->declared());
  if (!time || !std::isfinite(seconds)) return false;
  const double end = time_end();
  const double span = end - time->min;
  double t = std::min(parameters_->number("time"), end) + seconds;
  if (span > 0 && t > end) t = time->min + std::fmod(t - time->min, span);
  set_time(*this, std::clamp(t, time->min, end));
  return true;
}

bool ViewerSession::step_time() {
  const Parameter* time = time_parameter(parameters_->declared());
  if (!time) return false;
  const std::optional<TimeSpan> span = module().time_span(staged_, *parameters_);
  const double step = span && span->step > 0 ? span->step : 1.0 / 60.0;
  set_time(*this,
           std::clamp(std::min(parameters_->number("time"), time_end()) + step, time->min, time_end()));
  return true;
}

bool ViewerSession::reset_time() {
  const Parameter* time = time_parameter(parameters_->declared());
  if (!time) return false;
  set_time(*this, time->min);
  return true;
}

void ViewerSession::set_render_size(int width, int height) {
  if (width == width_ && height == height_) return;
  width_ = width;
  height_ = height;
  invalidate();
}

void ViewerSession::reload_shaders(GlSession& gl) {
  gl.context().make_current();
  gl.clear_programs();
  gl_stale_ = true;
}

void ViewerSession::render(GlSession& gl, bool force_cpu, bool force_gl) {
  if (width_ < 1 || height_ < 1) return;
  const bool due = (cpu_stale_ && show_cpu_) || (gl_stale_ && show_gl_);
  if (show_cpu_ && (cpu_stale_ || force_cpu)) {
    render_cpu_version();
    cpu_stale_ = false;
  }
  if (show_gl_ && (gl_stale_ || force_gl)) {
    render_gl_version(gl);
    gl_stale_ = false;
  }
  if (due) update_comparison();
  if (due) {
    try {
      StageLog quiet;
      const RenderRequest request{staged_, width_, height_, *parameters_, quiet};
      panel_series_ = module().panel_series(request);
    } catch (const std::exception&) {
      panel_series_.clear();  // the plot is optional; the images stand
    }
  }
}

namespace {

/// Stores a successful render as the version's current image (a new generation for the display), with
/// the buffer's picture when one was asked for.
void keep(RenderOutput&& out, const std::optional<BufferRequest>& buffer, RenderedVersion& version) {
  version.buffer = buffer && buffer->picture() ? *buffer->picture() : Image();
  version.writes = std::move(out.writes);
  version.on_gpu = out.image.empty();
  version.image = std::move(out.image);
  version.depth = std::move(out.depth);
  version.milliseconds = out.milliseconds;
  version.log = std::move(out.log);
  version.error.clear();
  ++version.generation;
}

}  // namespace

void ViewerSession::render_cpu_version() {
  try {
    std::optional<BufferRequest> buffer;
    if (!buffer_.empty()) buffer.emplace(buffer_);
    RenderOutput out = gfxlab::render_cpu(module(), staged_, width_, height_, *parameters_,
                                          buffer ? &*buffer : nullptr, record_writes_);
    keep(std::move(out), buffer, cpu_);
  } catch (const std::exception& e) {
    cpu_.error = std::string("CPU version: ") + e.what();
  }
}

void ViewerSession::render_gl_version(GlSession& gl) {
  try {
    std::optional<BufferRequest> buffer;
    if (!buffer_.empty()) buffer.emplace(buffer_);
    const GlReadBack read_back = show_cpu_ ? GlReadBack::Image : GlReadBack::None;
    RenderOutput out = gfxlab::render_gl(module(), staged_, width_, height_, *parameters_, gl,
                                         buffer ? &*buffer : nullptr, read_back);
    keep(std::move(out), buffer, gl_);
  } catch (const std::exception& e) {
    // A failed render can leave its FBO or program bound; the window draws into the default framebuffer.
    gl_.error = e.what();
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glUseProgram(0);
}

void ViewerSession::update_comparison() {
  error_.reset();
  metrics_.clear();
  difference_ = Image();
  const Image& a = cpu_.image;
  const Image& b = gl_.image;
  if (a.empty() || b.empty() || a.width() != b.width() || a.height() != b.height()) return;
  error_ = compare_images(a, b);
  difference_ = difference_heat_map(a, b);
  ++difference_generation_;
  try {
    StageLog quiet;
    const RenderRequest request{staged_, a.width(), a.height(), *parameters_, quiet};
    const GroundTruth* truth = module_index_ < truths_.size() ? truths_[module_index_].get() : nullptr;
    metrics_ = cpu_gl_metrics(module(), truth, request, a, b);
  } catch (const std::exception&) {
    metrics_.clear();  // a module's extra measures are optional; the image comparison stands
  }
}

}  // namespace gfxlab::viewer
