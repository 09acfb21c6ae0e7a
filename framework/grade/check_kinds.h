#pragma once
// The kinds of graded check every module builds its checks from.
//
//  - raster_check: function level. Runs a drawing function on a small framebuffer and expects an
//    exact pixel set, written as ASCII art ('#' drawn, '.' not, top row first); on failure the
//    output shows the expected and the actual raster side by side.
//  - image_check: image level. Renders a scene with the CPU or the GL version and compares it with
//    a golden image under a tolerance; the report shows expected, actual and a difference heat map.
//  - named_values_check: function level. Runs the student's functions on chosen inputs and expects
//    named numbers within a tolerance; the output lists the wrong ones beside what was expected.
// The first two fail, naming what happened, on a non-finite pixel or a write outside the framebuffer.

#include <functional>
#include <string>
#include <vector>

#include "module/check.h"

namespace gfxlab {

/// The common fields of a check.
struct CheckHeader {
  std::string name;
  std::string task;
  std::string module;
  double points = 0;
  Visibility visibility = Visibility::Visible;
};

/// A check with `header`'s fields and `backend` ("cpu" or "gl"), and no produce() or judge() yet: the
/// start of a hand-written check.
Check check_with_header(const CheckHeader& header, const std::string& backend);

/// A function-level check: `draw` fills a framebuffer of the art's size (cleared to black, no depth);
/// the drawn pixels must be exactly the art's '#'s.
Check raster_check(const CheckHeader& header, const std::string& art, std::function<void(Framebuffer&)> draw);

/// How close an image must be to its golden: a pixel is "over" when some channel differs by more
/// than `max_channel` 8-bit steps; the check passes when at most `max_fraction_over` of pixels are over.
struct ImageTolerance {
  int max_channel = 0;
  double max_fraction_over = 0.0;
};

/// An image-level check: renders `scene` (a project path) with `backend` and `settings`
/// ("name=value"), compares with the golden at data/golden/<folder>/<golden_name>.png.
Check image_check(const CheckHeader& header, const std::string& backend, const std::string& scene,
                  const std::vector<std::string>& settings, const ImageTolerance& tolerance,
                  const std::string& golden_name);

/// The image checks of one module's bundled scenes (modules 05, 07, 08): each renders
/// `<scene_dir><scene>.json` with one version and compares it with a golden, a CPU image within `cpu`
/// and a GL image within `gl`.
struct SceneImageChecks {
  std::string module;     ///< "07"
  std::string scene_dir;  ///< "data/scenes/07_shadow_maps/"
  ImageTolerance cpu{2, 0.002};
  ImageTolerance gl{2, 0.005};

  /// The check "<task> <what> (<backend>)" of `scene` (a file stem) rendered with `settings`.
  Check operator()(const std::string& task, double points, const std::string& what,
                   const std::string& backend, const std::string& scene,
                   const std::vector<std::string>& settings, const std::string& golden,
                   Visibility visibility = Visibility::Visible) const;
};

/// Named numbers, in the order they are reported.
using NamedValues = std::vector<std::pair<std::string, double>>;

/// How a produced NaN or infinity travels from the child to the grader (JSON has neither); it is
/// never within any tolerance of an expected value.
inline constexpr double kNotFiniteValue = 1e300;

/// How close a value must be to the expected one: |value - expected| <= absolute + relative |expected|.
/// The default, zero, asks for exact equality.
struct ValueTolerance {
  double absolute = 0;
  double relative = 0;
};

/// A function-level check of numbers: `compute` runs in the child and returns named results (a NaN or
/// an infinity becomes kNotFiniteValue; the child's run time is added as "ms"); each name of
/// `expected` (computed by the framework, in the grader) must be there and within `tolerance`.
/// The output names up to 12 wrong values with what was expected; the error is their count.
Check named_values_check(const CheckHeader& header, std::function<NamedValues()> compute,
                         NamedValues expected, ValueTolerance tolerance);

/// Splits an ASCII-art block into rows (blank lines and indentation ignored).
std::vector<std::string> art_rows(const std::string& block);

/// The drawn pixels of an image as ASCII-art rows (top row first): '#' where it differs from `background`.
std::vector<std::string> raster_rows(const Image& image, const Color& background);

/// Expected and actual rows side by side, marking rows that differ with "<-".
std::string side_by_side(const std::vector<std::string>& expected, const std::vector<std::string>& actual);

}  // namespace gfxlab
