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
#include <optional>
#include <string>
#include <vector>

#include "module_api/check.h"

namespace gfxlab {

/// The common fields of a check.
struct CheckHeader {
  std::string name;
  std::string task;
  std::string module;
  double points = 0;
  Visibility visibility = Visibility::Visible;
};

/// The header of a check of task `task` ("01.2"): named "<task> <what>", of the task's module ("01").
CheckHeader check_header(const std::string& task, double points, const std::string& what,
                         Visibility visibility = Visibility::Visible);

/// A check with `header`'s fields and `backend` ("cpu" or "gl"), and no produce() or judge() yet: the
/// start of a hand-written check.
Check check_with_header(const CheckHeader& header, const std::string& backend);

/// A function-level check: `draw` fills a framebuffer of the art's size (cleared to black, no depth);
/// the drawn pixels must be exactly the art's '#'s.
Check raster_check(const CheckHeader& header, const std::string& art, std::function<void(Framebuffer&)> draw);

/// An image-level check: renders `scene` (a project path) with its module's `backend` version and
/// `settings` ("name=value"), compares with the golden <golden_name>.png of the module
/// (data/golden/<folder>/, module_api/module_list.h).
Check image_check(const CheckHeader& header, const std::string& backend, const std::string& scene,
                  const std::vector<std::string>& settings, const ImageTolerance& tolerance,
                  const std::string& golden_name);

/// One image-level check as a row of its module's table (image_checks): it renders
/// `<scene_dir><scene>.json` with `backend` and `settings` and compares the image with the golden
/// `<golden>.png`.
struct ImageCheckRow {
  std::string task;  ///< "05.5"
  double points = 0;
  std::string what;     ///< the name after the task, as students see it: "Phong shading: sphere (cpu)"
  std::string backend;  ///< "cpu" or "gl"
  std::string scene;    ///< a file stem in the table's scene folder
  std::vector<std::string> settings;  ///< "name=value"
  std::string golden;                 ///< a file stem in the module's golden folder
  Visibility visibility = Visibility::Visible;
  std::optional<ImageTolerance> tolerance = std::nullopt;  ///< unset: the table's for the backend
};

/// A module's image checks: where its scenes are, how close each version's image must be, its rows.
struct ImageCheckTable {
  std::string scene_dir;  ///< "data/scenes/07_shadow_maps/"
  ImageTolerance cpu{2, 0.002};
  ImageTolerance gl{2, 0.005};
  std::vector<ImageCheckRow> rows;
};

/// The checks of `table`'s rows, in row order.
std::vector<Check> image_checks(const ImageCheckTable& table);

/// One function-level raster check as a table row: `draw` fills a framebuffer of the art's size and
/// must draw exactly the art's '#'s (raster_check).
struct RasterCheckRow {
  std::string task;
  double points = 0;
  std::string what;
  std::string art;                         ///< empty on the runner's side (GFXLAB_EXPECTS)
  std::function<void(Framebuffer&)> draw;  ///< empty on the grader's side (GFXLAB_RUNS)
  Visibility visibility = Visibility::Visible;
};

/// The checks of `rows`, in row order.
std::vector<Check> raster_checks(const std::vector<RasterCheckRow>& rows);

/// `checks` ordered by task ("01.1" < "01.2" < ... < "01.10"), keeping the order within a task: a
/// module builds its checks kind by kind, table by table, and lists them task by task.
std::vector<Check> in_task_order(std::vector<Check> checks);

/// `to`, with `from`'s checks appended.
void append(std::vector<Check>& to, std::vector<Check> from);

/// How a produced NaN or infinity travels from the child to the grader (JSON has neither); it is
/// never within any tolerance of an expected value.
inline constexpr double kNotFiniteValue = 1e300;

/// `value`, or kNotFiniteValue for a NaN or an infinity: a value as it travels to the grader.
double travelling_value(double value);

/// A function-level check of numbers: `compute` runs in the child and returns named results (a NaN or
/// an infinity becomes kNotFiniteValue; the child's run time is added as "ms"); each name of
/// `expected` (computed by the framework, in the grader) must be there and within `tolerance`.
/// The output names up to 12 wrong values with what was expected; the error is their count.
Check named_values_check(const CheckHeader& header, std::function<NamedValues()> compute,
                         NamedValues expected, ValueTolerance tolerance);

/// The same for `backend` ("cpu" or "gl"), with `compute` given the child's ProduceContext (its GL
/// session: a GL version's numbers, e.g. a transform feedback run read back).
Check named_values_check(const CheckHeader& header, const std::string& backend,
                         std::function<NamedValues(ProduceContext&)> compute, NamedValues expected,
                         ValueTolerance tolerance);

/// The judge of `check`, from its expectation (Check::expectation; its kind's rule, scoring the
/// check's points): what every builder above sets as judge(), and what the grader sets on a check read
/// from an expectations file (grade/expectations.h). The grader's side only; a check whose expectation
/// is of kind None gets a judge that fails saying so.
std::function<Verdict(const Artifact&, const JudgeContext&)> judge_of(const Check& check);

/// Splits an ASCII-art block into rows (blank lines and indentation ignored).
std::vector<std::string> art_rows(const std::string& block);

/// The drawn pixels of an image as ASCII-art rows (top row first): '#' where it differs from `background`.
std::vector<std::string> raster_rows(const Image& image, const Color& background);

/// Expected and actual rows side by side, marking rows that differ with "<-".
std::string side_by_side(const std::vector<std::string>& expected, const std::vector<std::string>& actual);

}  // namespace gfxlab
