#pragma once
// The project's one plotter: a scatter plot with optional lines, drawn as an SVG document. The sweep
// (`gfxlab sweep`, error against run time per knob value) and the grade report (error against render
// time per check) both draw with it. It does what a plotting library does for such a plot:
//  - ticks at round values: 1, 2 or 5 times a power of ten apart on a linear axis, powers of ten
//    (with 2 and 5 between them over a short range) on a log axis, and the axis range widened to
//    the ticks around the data;
//  - point labels placed where they overlap no other label, marker or the plot's border (the first
//    free place of eight around the point; a label with no free place is left out, and every
//    point keeps its full text as a tooltip);
//  - the legend in its own column right of the plot area, so it never covers data;
//  - the title above the plot area.

#include <optional>
#include <string>
#include <vector>

namespace gfxlab {

/// One point: where it is, the short label drawn beside it (may be empty), the tooltip text.
struct PlotPoint {
  double x = 0;
  double y = 0;
  std::string label;
  std::string tooltip;
};

/// A marker's shape.
enum class PlotMarker { Circle, Square };

/// A named set of points drawn alike, in the legend under its name.
struct PlotSeries {
  std::string name;
  std::string colour = "#2e86de";  ///< any SVG colour
  PlotMarker marker = PlotMarker::Circle;
  bool connect = false;      ///< a line through the points in their order
  std::string marker_class;  ///< CSS class of each marker (e.g. "point cpu"), for tests and styling
  std::vector<PlotPoint> points;
};

/// An axis: its title, whether it is logarithmic, and an optional fixed range.
struct PlotAxis {
  std::string title;
  bool log = false;
  std::optional<double> min;  ///< when unset, from the data (widened to round ticks)
  std::optional<double> max;
};

/// A whole plot.
struct Plot {
  std::string title;
  PlotAxis x;
  PlotAxis y;
  std::vector<PlotSeries> series;
  double width = 720;  ///< SVG size in pixels, legend included
  double height = 400;
  std::string svg_class;  ///< CSS class of the <svg> element
};

/// The plot as an SVG document (an <svg> element; embeddable in HTML).
std::string plot_svg(const Plot& plot);

/// Round tick values covering [lo, hi] on a linear axis: about `count` of them, 1, 2 or 5 times a
/// power of ten apart, the first at or below lo and the last at or above hi.
std::vector<double> linear_ticks(double lo, double hi, int count = 5);

/// Tick values covering [lo, hi] (lo > 0) on a log axis: the powers of ten around it, with 2 and 5
/// times each power added when the range spans fewer than three decades.
std::vector<double> log_ticks(double lo, double hi);

/// `text` with &, <, > and " escaped, for XML (SVG) and HTML.
std::string xml_escape(const std::string& text);

/// A tick label: the value with up to four significant digits, without trailing zeros (0.001, 2.5, 1e+06).
std::string tick_text(double value);

}  // namespace gfxlab
