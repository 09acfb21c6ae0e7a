#include "module/sweep.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "core/errors.h"
#include "core/timing.h"
#include "image/compare.h"
#include "module/render.h"

namespace gfxlab {

namespace {

/// The series parameter's values to sweep: {""} when there is no series (or `sets` fixes it).
std::vector<std::string> series_of(const ModuleInfo& info, const SweepOptions& options) {
  if (info.sweep_series.empty()) return {""};
  for (const std::string& s : options.sets)
    if (s.rfind(info.sweep_series + "=", 0) == 0) return {""};
  for (const Parameter& p : info.parameters)
    if (p.name == info.sweep_series)
      return options.series_values.empty() ? knob_values(p) : options.series_values;
  throw UsageError("module " + info.number + ": sweep_series names no parameter: " + info.sweep_series);
}

const Parameter& knob_of(const ModuleInfo& info) {
  for (const Parameter& p : info.parameters)
    if (p.name == info.quality_knob) return p;
  throw UsageError("module " + info.number + " (" + info.slug + ") declares no quality knob to sweep");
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

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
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

SweepResult run_sweep(Module& module, const Scene& scene, int width, int height, const SweepOptions& options,
                      GlSession* gl) {
  const ModuleInfo& info = module.info();
  const Parameter& knob = knob_of(info);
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
  const std::vector<std::string> values = options.values.empty() ? knob_values(knob) : options.values;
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
    result.truth = module.ground_truth(request);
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
        const Metric m = module.truth_error(request, cpu.image, *result.truth);
        point.cpu_error = m.value;
        point.cpu_details = module.truth_details(request, cpu.image, *result.truth, nullptr);
        result.error_name = m.name;
        result.error_unit = m.unit;
      }
      if (result.gl) {
        const RenderOutput glr =
            median_of(options.runs, [&] { return render_gl(module, scene, width, height, params, *gl); });
        point.gl_ms = glr.milliseconds;
        point.gl_image = glr.image;
        if (result.truth) {
          point.gl_error = module.truth_error(request, glr.image, *result.truth).value;
          point.gl_details = module.truth_details(request, glr.image, *result.truth, gl);
        }
        const ImageDiff diff = compare_images(cpu.image, glr.image, 1);
        point.cpu_vs_gl_mean_abs = diff.mean_abs_rgb();
        point.cpu_vs_gl_differing = diff.differing_pixels;
      }
      result.points.push_back(std::move(point));
    }
  return result;
}

std::string sweep_svg(const SweepResult& result) {
  // The legend's width grows with its longest label ("cpu tessellation=128").
  std::size_t longest = 3;
  for (const SweepPoint& p : result.points)
    longest = std::max(longest, 4 + (result.series.empty() ? 0 : result.series.size() + 2 + p.series.size()));
  const double right = std::max(150.0, 40.0 + 7.0 * static_cast<double>(longest));
  const double w = 570 + right, h = 420, left = 80, top = 40, bottom = 56;
  double t_lo = 1e300, t_hi = 0, e_hi = 0;
  auto consider = [&](double t, std::optional<double> e) {
    t = std::max(t, 1e-3);
    t_lo = std::min(t_lo, t);
    t_hi = std::max(t_hi, t);
    if (e) e_hi = std::max(e_hi, *e);
  };
  for (const SweepPoint& p : result.points) {
    consider(p.cpu_ms, p.cpu_error);
    if (result.gl) consider(p.gl_ms, p.gl_error);
  }
  if (t_hi <= t_lo) t_hi = t_lo * 10;
  if (e_hi <= 0) e_hi = 1;
  const double lx0 = std::floor(std::log10(t_lo)), lx1 = std::ceil(std::log10(t_hi));
  const double span = std::max(1.0, lx1 - lx0);
  auto px = [&](double t) {
    return left + (std::log10(std::max(t, 1e-3)) - lx0) / span * (w - left - right);
  };
  auto py = [&](double e) { return h - bottom - e / (e_hi * 1.1) * (h - top - bottom); };

  std::ostringstream svg;
  svg << std::fixed << std::setprecision(1);
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "\" height=\"" << h
      << "\" font-family=\"sans-serif\">\n";
  svg << "<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>\n";
  svg << "<text x=\"" << left << "\" y=\"22\" font-size=\"14\">"
      << escape(result.module + " " + result.slug + ": " + result.scene + ", knob " + result.knob +
                (result.series.empty() ? "" : " x " + result.series))
      << "</text>\n";
  svg << "<line x1=\"" << left << "\" y1=\"" << h - bottom << "\" x2=\"" << w - right << "\" y2=\""
      << h - bottom << "\" stroke=\"#000\"/>\n<line x1=\"" << left << "\" y1=\"" << top << "\" x2=\"" << left
      << "\" y2=\"" << h - bottom << "\" stroke=\"#000\"/>\n";
  for (double d = lx0; d <= lx0 + span + 1e-9; d += 1) {
    const double x = px(std::pow(10.0, d));
    svg << "<line x1=\"" << x << "\" y1=\"" << h - bottom << "\" x2=\"" << x << "\" y2=\"" << h - bottom + 5
        << "\" stroke=\"#000\"/><text x=\"" << x << "\" y=\"" << h - bottom + 18
        << "\" font-size=\"11\" text-anchor=\"middle\">" << number_text(std::pow(10.0, d)) << "</text>\n";
  }
  for (int i = 0; i <= 4; ++i) {
    const double e = e_hi * 1.1 * i / 4;
    svg << "<text x=\"" << left - 6 << "\" y=\"" << py(e) + 4 << "\" font-size=\"11\" text-anchor=\"end\">"
        << std::setprecision(3) << e << std::setprecision(1) << "</text>\n";
  }
  svg << "<text x=\"" << (left + w - right) / 2 << "\" y=\"" << h - 14
      << "\" font-size=\"12\" text-anchor=\"middle\">run time (ms, log scale)</text>\n";
  svg << "<text x=\"16\" y=\"" << (top + h - bottom) / 2
      << "\" font-size=\"12\" text-anchor=\"middle\" transform=\"rotate(-90 16 " << (top + h - bottom) / 2
      << ")\">" << escape(result.truth ? "error vs truth (" + result.error_unit + ")" : "no ground truth")
      << "</text>\n";
  auto series = [&](bool cpu, const std::string& series_value, const char* colour, const std::string& name,
                    double legend_y) {
    std::ostringstream line;
    for (const SweepPoint& p : result.points) {
      if (p.series != series_value) continue;
      const std::optional<double> e = cpu ? p.cpu_error : p.gl_error;
      if (!e) continue;
      const double x = px(cpu ? p.cpu_ms : p.gl_ms), y = py(*e);
      line << x << "," << y << " ";
      svg << "<circle class=\"point " << (cpu ? "cpu" : "gl") << "\" cx=\"" << x << "\" cy=\"" << y
          << "\" r=\"4\" fill=\"" << colour << "\"/><text x=\"" << x + 6 << "\" y=\"" << y - 6
          << "\" font-size=\"10\" fill=\"" << colour << "\">" << escape(p.value) << "</text>\n";
    }
    svg << "<polyline points=\"" << line.str() << "\" fill=\"none\" stroke=\"" << colour << "\"/>\n";
    svg << "<circle cx=\"" << w - right + 20 << "\" cy=\"" << legend_y << "\" r=\"5\" fill=\"" << colour
        << "\"/><text x=\"" << w - right + 30 << "\" y=\"" << legend_y + 4 << "\" font-size=\"12\">"
        << escape(name) << "</text>\n";
  };
  // One line per version and series; the series of one version share its hue.
  static const char* const cpu_colours[] = {"#e67e22", "#c0392b", "#f1c40f", "#8e5b2a", "#d35400", "#e84393"};
  static const char* const gl_colours[] = {"#2e86de", "#16a085", "#6c5ce7", "#00cec9", "#2d3436", "#0984e3"};
  std::vector<std::string> series_values;
  for (const SweepPoint& p : result.points)
    if (std::find(series_values.begin(), series_values.end(), p.series) == series_values.end())
      series_values.push_back(p.series);
  double legend_y = top + 10;
  for (std::size_t i = 0; i < series_values.size(); ++i) {
    const std::string suffix = result.series.empty() ? "" : " " + result.series + "=" + series_values[i];
    series(true, series_values[i], cpu_colours[i % 6], "cpu" + suffix, legend_y);
    legend_y += 20;
    if (result.gl) {
      series(false, series_values[i], gl_colours[i % 6], "gl" + suffix, legend_y);
      legend_y += 20;
    }
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace gfxlab
