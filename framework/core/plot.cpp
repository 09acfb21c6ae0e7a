#include "core/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace gfxlab {

namespace {

constexpr double kLabelFont = 10, kTickFont = 11, kTitleFont = 14, kAxisFont = 12;
constexpr double kMarkerRadius = 4.5;

/// About how wide `text` is at `font_size` (sans-serif averages a little over half an em per character).
double text_width(const std::string& text, double font_size) {
  return 0.58 * font_size * static_cast<double>(text.size());
}

struct Box {
  double x0, y0, x1, y1;
  bool overlaps(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
  bool inside(const Box& o) const { return x0 >= o.x0 && x1 <= o.x1 && y0 >= o.y0 && y1 <= o.y1; }
};

/// One axis mapped onto [pixel_lo, pixel_hi]: its ticks and the value-to-pixel function.
struct Scale {
  bool log = false;
  std::vector<double> ticks;
  double lo = 0, hi = 1, pixel_lo = 0, pixel_hi = 1;
  double at(double v) const {
    const double t =
        log ? (std::log10(std::max(v, 1e-300)) - std::log10(lo)) / (std::log10(hi) - std::log10(lo))
            : (v - lo) / (hi - lo);
    return pixel_lo + std::clamp(t, -0.05, 1.05) * (pixel_hi - pixel_lo);
  }
};

bool usable(double v, bool log) {
  return std::isfinite(v) && (!log || v > 0);
}

Scale make_scale(const PlotAxis& axis, const std::vector<PlotSeries>& series, bool is_x, double pixel_lo,
                 double pixel_hi) {
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (const PlotSeries& s : series)
    for (const PlotPoint& p : s.points) {
      const double v = is_x ? p.x : p.y;
      if (!usable(v, axis.log)) continue;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  if (axis.min) lo = *axis.min;
  if (axis.max) hi = *axis.max;
  if (!(lo <= hi)) lo = axis.log ? 1 : 0, hi = axis.log ? 10 : 1;
  if (hi == lo) {
    if (axis.log)
      lo /= 2, hi *= 2;
    else
      lo -= 0.5 * std::max(1e-12, std::abs(lo)), hi += 0.5 * std::max(1e-12, std::abs(hi));
  }
  Scale s;
  s.log = axis.log;
  s.ticks = axis.log ? log_ticks(lo, hi) : linear_ticks(lo, hi);
  s.lo = axis.min ? *axis.min : std::min(lo, s.ticks.front());
  s.hi = axis.max ? *axis.max : std::max(hi, s.ticks.back());
  s.ticks.erase(std::remove_if(s.ticks.begin(), s.ticks.end(),
                               [&](double t) { return t < s.lo * (1 - 1e-9) || t > s.hi * (1 + 1e-9); }),
                s.ticks.end());
  s.pixel_lo = pixel_lo;
  s.pixel_hi = pixel_hi;
  return s;
}

/// The eight places a label may take beside a marker at (x, y), in order of preference: the label's
/// anchor, its text-anchor and its box.
struct LabelPlace {
  double x, y;
  const char* anchor;
  Box box;
};

std::vector<LabelPlace> label_places(double x, double y, double w) {
  const double h = kLabelFont, gap = kMarkerRadius + 2;
  auto place = [&](double ax, double baseline, const char* anchor) {
    const double x0 = anchor[0] == 's' ? ax : anchor[0] == 'e' ? ax - w : ax - w / 2;
    return LabelPlace{ax, baseline, anchor, {x0, baseline - h, x0 + w, baseline + 2}};
  };
  return {place(x + gap, y - gap, "start"),
          place(x + gap, y + gap + h, "start"),
          place(x - gap, y - gap, "end"),
          place(x - gap, y + gap + h, "end"),
          place(x, y - gap - 2, "middle"),
          place(x, y + gap + h + 2, "middle"),
          place(x + gap + 2, y + h / 2 - 1, "start"),
          place(x - gap - 2, y + h / 2 - 1, "end")};
}

}  // namespace

std::string xml_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::vector<double> linear_ticks(double lo, double hi, int count) {
  if (!(hi > lo)) return {lo};
  const double raw = (hi - lo) / std::max(1, count - 1);
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  double step = power;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * power >= raw) {
      step = m * power;
      break;
    }
  std::vector<double> ticks;
  for (double t = std::floor(lo / step) * step; t < hi + step * 0.999; t += step)
    ticks.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
  return ticks;
}

std::vector<double> log_ticks(double lo, double hi) {
  const int first = static_cast<int>(std::floor(std::log10(lo) + 1e-9));
  const int last = std::max(first + 1, static_cast<int>(std::ceil(std::log10(hi) - 1e-9)));
  const bool fine = last - first < 3;
  std::vector<double> ticks;
  for (int e = first; e <= last; ++e) {
    const double p = std::pow(10.0, e);
    ticks.push_back(p);
    if (fine && e < last) {
      ticks.push_back(2 * p);
      ticks.push_back(5 * p);
    }
  }
  // Only the fine ticks just around the data (keep the decades that frame it).
  if (fine) {
    while (ticks.size() > 2 && ticks[1] <= lo) ticks.erase(ticks.begin());
    while (ticks.size() > 2 && ticks[ticks.size() - 2] >= hi) ticks.pop_back();
  }
  return ticks;
}

std::string tick_text(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", value);
  return buffer;
}

std::string plot_svg(const Plot& plot) {
  double legend_width = 0;
  for (const PlotSeries& s : plot.series)
    legend_width = std::max(legend_width, text_width(s.name, kAxisFont));
  legend_width = plot.series.empty() ? 20 : legend_width + 48;
  const double left = 72, top = 40, bottom = 52, right = legend_width;
  const Box area{left, top, plot.width - right, plot.height - bottom};
  const Scale sx = make_scale(plot.x, plot.series, true, area.x0, area.x1);
  const Scale sy = make_scale(plot.y, plot.series, false, area.y1, area.y0);

  std::ostringstream svg;
  svg.setf(std::ios::fixed);
  svg.precision(1);
  svg << "<svg" << (plot.svg_class.empty() ? "" : " class=\"" + xml_escape(plot.svg_class) + "\"")
      << " xmlns=\"http://www.w3.org/2000/svg\" width=\"" << plot.width << "\" height=\"" << plot.height
      << "\" viewBox=\"0 0 " << plot.width << " " << plot.height << "\" font-family=\"sans-serif\">\n";
  svg << "<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>\n";
  svg << "<text x=\"" << left << "\" y=\"24\" font-size=\"" << kTitleFont << "\">" << xml_escape(plot.title)
      << "</text>\n";
  // Grid and ticks.
  for (double t : sx.ticks) {
    const double x = sx.at(t);
    svg << "<line x1=\"" << x << "\" y1=\"" << area.y0 << "\" x2=\"" << x << "\" y2=\"" << area.y1
        << "\" stroke=\"#eee\"/><text x=\"" << x << "\" y=\"" << area.y1 + 16 << "\" font-size=\""
        << kTickFont << "\" text-anchor=\"middle\">" << tick_text(t) << "</text>\n";
  }
  for (double t : sy.ticks) {
    const double y = sy.at(t);
    svg << "<line x1=\"" << area.x0 << "\" y1=\"" << y << "\" x2=\"" << area.x1 << "\" y2=\"" << y
        << "\" stroke=\"#eee\"/><text x=\"" << area.x0 - 6 << "\" y=\"" << y + 4 << "\" font-size=\""
        << kTickFont << "\" text-anchor=\"end\">" << tick_text(t) << "</text>\n";
  }
  svg << "<rect x=\"" << area.x0 << "\" y=\"" << area.y0 << "\" width=\"" << area.x1 - area.x0
      << "\" height=\"" << area.y1 - area.y0 << "\" fill=\"none\" stroke=\"#333\"/>\n";
  svg << "<text x=\"" << (area.x0 + area.x1) / 2 << "\" y=\"" << plot.height - 12 << "\" font-size=\""
      << kAxisFont << "\" text-anchor=\"middle\">" << xml_escape(plot.x.title) << "</text>\n";
  const double mid = (area.y0 + area.y1) / 2;
  svg << "<text x=\"18\" y=\"" << mid << "\" font-size=\"" << kAxisFont
      << "\" text-anchor=\"middle\" transform=\"rotate(-90 18 " << mid << ")\">" << xml_escape(plot.y.title)
      << "</text>\n";

  // Markers first (their boxes are what labels must avoid), then lines under them, then labels.
  std::vector<Box> taken;
  for (const PlotSeries& s : plot.series)
    for (const PlotPoint& p : s.points)
      if (usable(p.x, plot.x.log) && usable(p.y, plot.y.log)) {
        const double x = sx.at(p.x), y = sy.at(p.y);
        taken.push_back({x - kMarkerRadius, y - kMarkerRadius, x + kMarkerRadius, y + kMarkerRadius});
      }
  for (const PlotSeries& s : plot.series) {
    std::ostringstream line;
    line.setf(std::ios::fixed);
    line.precision(1);
    for (const PlotPoint& p : s.points) {
      if (!usable(p.x, plot.x.log) || !usable(p.y, plot.y.log)) continue;
      const double x = sx.at(p.x), y = sy.at(p.y);
      line << x << "," << y << " ";
      const std::string cls = s.marker_class.empty() ? "" : " class=\"" + xml_escape(s.marker_class) + "\"";
      const std::string tip = "<title>" + xml_escape(p.tooltip.empty() ? p.label : p.tooltip) + "</title>";
      if (s.marker == PlotMarker::Square)
        svg << "<rect" << cls << " x=\"" << x - kMarkerRadius << "\" y=\"" << y - kMarkerRadius
            << "\" width=\"" << 2 * kMarkerRadius << "\" height=\"" << 2 * kMarkerRadius << "\" fill=\""
            << s.colour << "\" fill-opacity=\"0.85\">" << tip << "</rect>\n";
      else
        svg << "<circle" << cls << " cx=\"" << x << "\" cy=\"" << y << "\" r=\"" << kMarkerRadius
            << "\" fill=\"" << s.colour << "\" fill-opacity=\"0.85\">" << tip << "</circle>\n";
    }
    if (s.connect)
      svg << "<polyline points=\"" << line.str() << "\" fill=\"none\" stroke=\"" << s.colour << "\"/>\n";
  }
  for (const PlotSeries& s : plot.series)
    for (const PlotPoint& p : s.points) {
      if (p.label.empty() || !usable(p.x, plot.x.log) || !usable(p.y, plot.y.log)) continue;
      for (const LabelPlace& place : label_places(sx.at(p.x), sy.at(p.y), text_width(p.label, kLabelFont))) {
        if (!place.box.inside(area)) continue;
        if (std::any_of(taken.begin(), taken.end(), [&](const Box& b) { return b.overlaps(place.box); }))
          continue;
        taken.push_back(place.box);
        svg << "<text class=\"label\" x=\"" << place.x << "\" y=\"" << place.y << "\" font-size=\""
            << kLabelFont << "\" text-anchor=\"" << place.anchor << "\" fill=\"" << s.colour << "\">"
            << xml_escape(p.label) << "</text>\n";
        break;
      }
    }

  // The legend, in its own column.
  double legend_y = area.y0 + 10;
  for (const PlotSeries& s : plot.series) {
    const double x = area.x1 + 18;
    if (s.marker == PlotMarker::Square)
      svg << "<rect x=\"" << x - 5 << "\" y=\"" << legend_y - 5 << "\" width=\"10\" height=\"10\" fill=\""
          << s.colour << "\"/>";
    else
      svg << "<circle cx=\"" << x << "\" cy=\"" << legend_y << "\" r=\"5\" fill=\"" << s.colour << "\"/>";
    svg << "<text x=\"" << x + 12 << "\" y=\"" << legend_y + 4 << "\" font-size=\"" << kAxisFont << "\">"
        << xml_escape(s.name) << "</text>\n";
    legend_y += 20;
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace gfxlab
