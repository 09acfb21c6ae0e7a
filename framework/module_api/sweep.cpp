#include "module_api/sweep.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "core/errors.h"
#include "core/paths.h"
#include "core/plot.h"
#include "core/timing.h"
#include "image/compare.h"
#include "module_api/render.h"

namespace gfxlab {

namespace {

/// The series parameter's values to sweep: {""} when there is no series (or `sets` fixes it).
std::vector<std::string> series_of(const ModuleInfo& info, const SweepOptions& options) {
  if (info.sweep_series.empty()) return {""};
  for (const std::string& s : options.sets)
    if (s.rfind(info.sweep_series + "=", 0) == 0) return {""};
  for (const Parameter& p : info.parameters)
    if (p.name == info.sweep_series)
      return !options.series_values.empty()      ? options.series_values
             : !info.sweep_series_values.empty() ? info.sweep_series_values
                                                 : knob_values(p);
  throw UsageError("module " + info.number + ": sweep_series names no parameter: " + info.sweep_series);
}

/// The parameter `name` names (empty: the module's quality knob).
const Parameter& knob_of(const ModuleInfo& info, const std::string& name) {
  const std::string wanted = name.empty() ? info.quality_knob : name;
  for (const Parameter& p : info.parameters)
    if (p.name == wanted) return p;
  if (name.empty())
    throw UsageError("module " + info.number + " (" + info.slug + ") declares no quality knob to sweep");
  std::string names;
  for (const Parameter& p : info.parameters) names += (names.empty() ? "" : ", ") + p.name;
  throw UsageError("module " + info.number + " (" + info.slug + ") has no parameter \"" + name +
                   "\" to sweep (" + names + ")");
}

std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

/// Renders once to warm up (GL: program compile, llvmpipe's shader variants), then `runs` times;
/// keeps the last output with the median time.
template <typename RenderOnce>
RenderOutput median_of(int runs, RenderOnce render_once) {
  std::vector<double> times;
  RenderOutput last = render_once();
  for (int i = 0; i < std::max(1, runs); ++i) {
    last = render_once();
    times.push_back(last.milliseconds);
  }
  last.milliseconds = median(times);
  return last;
}

/// The scene's path as the plot's title shows it: relative to the project when inside it, else its file name.
std::string shown_scene_path(const std::string& scene) {
  const std::filesystem::path path(scene);
  if (path.is_relative()) return scene;
  const std::filesystem::path relative = path.lexically_relative(project_root());
  if (!relative.empty() && *relative.begin() != "..") return relative.generic_string();
  return path.filename().string();
}

}  // namespace

std::vector<std::string> knob_values(const Parameter& parameter) {
  switch (parameter.type) {
    case Parameter::Type::Choice:
      return parameter.choices;
    case Parameter::Type::Bool:
      return {"false", "true"};
    case Parameter::Type::Int: {
      std::vector<std::string> values;
      for (long long v = static_cast<long long>(parameter.min); v <= static_cast<long long>(parameter.max);
           v = v <= 0 ? v + 1 : v * 2)
        values.push_back(std::to_string(v));
      const std::string last = std::to_string(static_cast<long long>(parameter.max));
      if (values.empty() || values.back() != last) values.push_back(last);
      return values;
    }
    case Parameter::Type::Float: {
      std::vector<std::string> values;
      for (int i = 0; i < 5; ++i)
        values.push_back(number_text(parameter.min + (parameter.max - parameter.min) * i / 4.0));
      return values;
    }
  }
  return {};
}

namespace {

/// One version's error for the sweep: the detail the truth names (GroundTruth::sweep_error), else
/// the truth's error() of its image.
Metric version_error(const GroundTruth& truth, const RenderRequest& request, const Image& image,
                     const Image& truth_image, const std::vector<Metric>& details) {
  const std::string name = truth.sweep_error();
  if (name.empty()) return truth.error(request, image, truth_image);
  for (const Metric& m : details)
    if (m.name == name) return m;
  throw std::logic_error("the ground truth's sweep error \"" + name + "\" is not among its details");
}

}  // namespace

SweepResult run_sweep(Module& module, const GroundTruth* truth, const Scene& scene, int width, int height,
                      const SweepOptions& options, GlSession* gl) {
  const ModuleInfo& info = module.info();
  const Parameter& knob = knob_of(info, options.knob);
  SweepResult result;
  result.module = info.number;
  result.slug = info.slug;
  result.scene = scene.file;
  result.width = width;
  result.height = height;
  result.knob = knob.name;
  result.runs = options.runs;
  result.gl = options.gl && gl != nullptr;

  ParameterValues base(info.parameters);
  for (const std::string& s : info.sweep_sets) base.set_assignment(s);
  for (const std::string& s : options.sets) base.set_assignment(s);
  const bool own_knob = knob.name == info.quality_knob;
  const std::vector<std::string> values = !options.values.empty()                  ? options.values
                                          : own_knob && !info.sweep_values.empty() ? info.sweep_values
                                                                                   : knob_values(knob);
  const std::vector<std::string> series = series_of(info, options);
  if (series.size() > 1 || !series.front().empty()) result.series = info.sweep_series;
  for (const std::string& v : values)
    ParameterValues(base).set(knob.name, v);  // usage errors before any work
  for (const std::string& s : series)
    if (!s.empty()) ParameterValues(base).set(info.sweep_series, s);

  {
    StageLog quiet;
    const RenderRequest request{scene, width, height, base, quiet};
    Stopwatch watch;
    if (truth) result.truth = truth->image(request);
    result.truth_ms = watch.elapsed_ms();
  }

  for (const std::string& series_value : series)
    for (const std::string& value : values) {
      ParameterValues params(base);
      if (!series_value.empty()) params.set(info.sweep_series, series_value);
      params.set(knob.name, value);
      SweepPoint point;
      point.series = series_value;
      point.value = value;
      const RenderOutput cpu =
          median_of(options.runs, [&] { return render_cpu(module, scene, width, height, params); });
      point.cpu_ms = cpu.milliseconds;
      point.cpu_image = cpu.image;
      StageLog quiet;
      const RenderRequest request{scene, width, height, params, quiet};
      if (result.truth) {
        point.cpu_details = truth->details(request, cpu.image, *result.truth, nullptr);
        const Metric m = version_error(*truth, request, cpu.image, *result.truth, point.cpu_details);
        point.cpu_error = m.value;
        result.error_name = m.name;
        result.error_unit = m.unit;
      }
      if (result.gl) {
        RenderOutput glr;
        try {
          glr = median_of(options.runs, [&] { return render_gl(module, scene, width, height, params, *gl); });
        } catch (const UsageError& e) {  // a setting the GL version does not run (module 10's backward Euler)
          point.gl_refused = e.what();
          result.points.push_back(std::move(point));
          continue;
        }
        point.gl_ms = glr.milliseconds;
        point.gl_image = glr.image;
        if (result.truth) {
          point.gl_details = truth->details(request, glr.image, *result.truth, gl);
          point.gl_error = version_error(*truth, request, glr.image, *result.truth, point.gl_details).value;
        }
        const ImageDiff diff = compare_images(cpu.image, glr.image, 1);
        point.cpu_vs_gl_mean_abs = diff.mean_abs_rgb();
        point.cpu_vs_gl_differing = diff.differing_pixels;
      }
      result.points.push_back(std::move(point));
    }
  return result;
}

namespace {

/// The sweep's series values, in the order they first appear ({""} without a series).
std::vector<std::string> series_in(const SweepResult& result) {
  std::vector<std::string> values;
  for (const SweepPoint& p : result.points)
    if (std::find(values.begin(), values.end(), p.series) == values.end()) values.push_back(p.series);
  return values;
}

/// The empty polyline of one version in series number `i` (value `value`): the series of one version
/// share its hue.
PlotSeries version_line(const SweepResult& result, std::size_t i, const std::string& value, bool cpu) {
  static const char* const cpu_colours[] = {"#e67e22", "#c0392b", "#f1c40f", "#8e5b2a", "#d35400", "#e84393"};
  static const char* const gl_colours[] = {"#2e86de", "#16a085", "#6c5ce7", "#00cec9", "#2d3436", "#0984e3"};
  PlotSeries line;
  line.name =
      (cpu ? "cpu" : "gl") + (result.series.empty() ? std::string() : " " + result.series + "=" + value);
  line.colour = (cpu ? cpu_colours : gl_colours)[i % 6];
  line.connect = true;
  line.marker_class = cpu ? "point cpu" : "point gl";
  return line;
}

/// One polyline per version and series, its points made by point(p, cpu) (none: left out).
template <class PointOf>
void add_version_lines(Plot& plot, const SweepResult& result, PointOf point) {
  const std::vector<std::string> series = series_in(result);
  for (std::size_t i = 0; i < series.size(); ++i)
    for (const bool cpu : {true, false}) {
      if (!cpu && !result.gl) continue;
      PlotSeries line = version_line(result, i, series[i], cpu);
      for (const SweepPoint& p : result.points)
        if (p.series == series[i])
          if (const std::optional<PlotPoint> at = point(p, cpu, line.name)) line.points.push_back(*at);
      if (!line.points.empty()) plot.series.push_back(std::move(line));  // e.g. a GL version not run
    }
}

/// True when every value is positive and the largest is over `factor` times the smallest: a log axis.
bool spans(const std::vector<double>& values, double factor) {
  if (values.empty()) return false;
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  return *lo > 0 && *hi > factor * *lo;
}

}  // namespace

std::string sweep_svg(const SweepResult& result) {
  Plot plot;
  plot.title = result.module + " " + result.slug + ": " + shown_scene_path(result.scene) + ", knob " +
               result.knob + (result.series.empty() ? "" : " x " + result.series);
  plot.x.title = "run time (ms, log scale)";
  plot.x.log = true;
  plot.y.title = result.truth ? "error vs truth (" + result.error_unit + ")" : "no ground truth";
  plot.y.min = 0;
  plot.width = 800;
  plot.height = 440;
  // Errors spanning many decades (an integrator's convergence) are drawn on a log scale.
  std::vector<double> errors;
  for (const SweepPoint& p : result.points)
    for (const std::optional<double>& e : {p.cpu_error, p.gl_error})
      if (e) errors.push_back(*e);
  plot.y.log = spans(errors, 100);
  if (plot.y.log) {
    plot.y.min.reset();
    plot.y.title += ", log scale";
  }
  add_version_lines(plot, result, [&](const SweepPoint& p, bool cpu, const std::string& name) {
    const std::optional<double> e = cpu ? p.cpu_error : p.gl_error;
    if (!e) return std::optional<PlotPoint>();
    const double ms = cpu ? p.cpu_ms : p.gl_ms;
    return std::optional<PlotPoint>(PlotPoint{std::max(ms, 1e-3), *e, p.value,
                                              name + ", " + result.knob + "=" + p.value + ": " +
                                                  number_text(ms) + " ms, error " + number_text(*e)});
  });
  return plot_svg(plot);
}

std::optional<std::string> sweep_cost_svg(const SweepResult& result) {
  std::vector<double> knob, times;
  for (const SweepPoint& p : result.points) {
    char* end = nullptr;
    const double v = std::strtod(p.value.c_str(), &end);
    if (p.value.empty() || *end != '\0' || !(v >= 0)) return std::nullopt;
    knob.push_back(v);
    times.push_back(std::max(p.cpu_ms, 1e-3));
    if (result.gl && p.gl_refused.empty()) times.push_back(std::max(p.gl_ms, 1e-3));
  }
  if (knob.empty()) return std::nullopt;
  Plot plot;
  plot.title = result.module + " " + result.slug + ": " + shown_scene_path(result.scene) +
               ", run time against " + result.knob + (result.series.empty() ? "" : " x " + result.series);
  plot.x.log = spans(knob, 20);
  plot.x.title = result.knob + (plot.x.log ? " (log scale)" : "");
  plot.y.log = spans(times, 20);
  plot.y.title = std::string("run time (ms") + (plot.y.log ? ", log scale)" : ")");
  plot.width = 800;
  plot.height = 440;
  add_version_lines(plot, result, [&](const SweepPoint& p, bool cpu, const std::string& name) {
    if (!cpu && !p.gl_refused.empty()) return std::optional<PlotPoint>();
    const double ms = std::max(cpu ? p.cpu_ms : p.gl_ms, 1e-3);
    return std::optional<PlotPoint>(
        PlotPoint{std::strtod(p.value.c_str(), nullptr), ms, "",
                  name + ", " + result.knob + "=" + p.value + ": " + number_text(ms) + " ms"});
  });
  return plot_svg(plot);
}

}  // namespace gfxlab
