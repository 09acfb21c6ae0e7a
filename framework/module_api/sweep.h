#pragma once
// `gfxlab sweep`: turn a module's quality knob and report, for both versions, the error against the
// module's ground truth beside the run time — the "error against run time" table and plot.

#include <optional>
#include <string>
#include <vector>

#include "image/image.h"
#include "module_api/gl_session.h"
#include "module_api/ground_truth.h"
#include "module_api/module.h"

namespace gfxlab {

/// What to sweep.
struct SweepOptions {
  /// The parameter to turn; empty: the module's quality knob (ModuleInfo::quality_knob). Another
  /// one (module 13's marching-cubes `resolution` beside its tolerance) takes `values`, or every
  /// value knob_values gives it, not the module's sweep_values.
  std::string knob;
  std::vector<std::string> values;  ///< knob values to try; empty: every choice / a range (knob_values)
  std::vector<std::string> sets;    ///< other parameters, "name=value"
  /// Values of the module's sweep_series parameter, one series each; empty: every value (knob_values).
  /// Ignored when the module has no series or `sets` fixes that parameter (then there is one series).
  std::vector<std::string> series_values;
  int runs = 3;    ///< renders per version and value; the median time is reported
  bool gl = true;  ///< also sweep the GL version
};

/// One knob value's measurements.
struct SweepPoint {
  std::string series;  ///< the sweep_series parameter's value; empty when the sweep has no series
  std::string value;
  double cpu_ms = 0;
  double gl_ms = 0;
  std::optional<double> cpu_error;  ///< against the ground truth (when the module has one)
  std::optional<double> gl_error;
  std::vector<Metric> cpu_details;      ///< GroundTruth::details of the CPU image (when there is a truth)
  std::vector<Metric> gl_details;       ///< ... and of the GL image
  double cpu_vs_gl_mean_abs = 0;        ///< mean abs difference CPU vs GL, 8-bit steps (RGB)
  std::size_t cpu_vs_gl_differing = 0;  ///< pixels differing by more than one step
  Image cpu_image;
  Image gl_image;
  std::string gl_refused;  ///< why the GL version does not run this point (UsageError); empty: it ran
};

/// A whole sweep.
struct SweepResult {
  std::string module;  ///< "02"
  std::string slug;
  std::string scene;  ///< the scene file
  int width = 0, height = 0;
  std::string knob;
  std::string series;  ///< the series parameter's name; empty when the sweep has none
  std::string
      error_name;  ///< the truth metric's name ("mean_abs_error", "wrong_pixels" ...), empty without truth
  std::string error_unit;
  double truth_ms = 0;  ///< time to compute the ground truth
  std::optional<Image> truth;
  int runs = 0;
  bool gl = true;
  std::vector<SweepPoint> points;
};

/// The values `gfxlab sweep` tries for a parameter: every choice; for an int, min, then doubling up to
/// max; for a float, five evenly spaced values from min to max; for a bool, false and true.
std::vector<std::string> knob_values(const Parameter& parameter);

/// Runs the sweep of `module`'s quality knob on `scene` at width x height, once for each value of its
/// sweep_series parameter (if it has one), series by series, each version's error measured against
/// `truth` (null: none). `gl` is used when options.gl. Throws UsageError when the module has no quality
/// knob or a value is not allowed.
SweepResult run_sweep(Module& module, const GroundTruth* truth, const Scene& scene, int width, int height,
                      const SweepOptions& options, GlSession* gl);

/// The error-against-run-time plot as an SVG document: x = run time (ms, log scale), y = error,
/// one polyline for the CPU and one for GL in each series, each point labelled with its knob value.
std::string sweep_svg(const SweepResult& result);

/// For a knob whose values are numbers (a triangle count, a map size, a subdivision level): the
/// cost-against-knob plot as an SVG document, x = the knob's value, y = run time (ms), each on a log
/// scale when its values are positive and span more than a factor of 20, one polyline per version
/// and series. How the cost grows with the knob (09: brute force linear in the triangles, the trees
/// nearly flat; 11: a straight line on the log time axis, four times the faces a level). Nothing
/// when a value is not a non-negative number.
std::optional<std::string> sweep_cost_svg(const SweepResult& result);

}  // namespace gfxlab
