// Module 01's graded checks: which task each tests, its points, what it runs (GFXLAB_RUNS: the
// check runner's side) and what it expects (GFXLAB_EXPECTS: the grader's side); see module_api/check.h.
#include <cmath>
#include <limits>

#include "contracts/dda_lines.h"
#include "module_api/check_kinds.h"
#include "module_api/module.h"

namespace gfxlab {

namespace {

using DrawLine = void (*)(const Line&, Framebuffer&);

Line white(float x0, float y0, float x1, float y1) {
  return {{{x0, y0}, Color(1, 1, 1, 1)}, {{x1, y1}, Color(1, 1, 1, 1)}};
}

/// Draws `lines` with `draw`, one after another.
std::function<void(Framebuffer&)> drawing(DrawLine draw, std::vector<Line> lines) {
  return [=](Framebuffer& fb) {
    for (const Line& line : lines) draw(line, fb);
  };
}

/// Extreme lines on a 16x12 framebuffer: a row from -1e9 to 1e9, a NaN line, a zero-length line,
/// a vertical line along the left border, a slope of 1e-6 and one of 1e6.
std::vector<Line> extreme_lines() {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  return {white(-1e9f, 10.5f, 1e9f, 10.5f),        white(nan, 3.0f, 8.0f, nan),
          white(7.5f, 5.5f, 7.5f, 5.5f),           white(0.5f, 1.5f, 0.5f, 8.5f),
          white(2.5f, 1.5f, 14.5f, 1.5f + 12e-6f), white(12.5f, 3.5f, 12.5f + 5e-6f, 8.5f)};
}

/// The four line checks of one drawing algorithm (01.1 DDA, 01.2 Bresenham): the same lines, the
/// pixels that algorithm draws.
std::vector<RasterCheckRow> line_rows(const std::string& task, const std::string& algorithm, DrawLine draw,
                                      const std::string& shallow, const std::string& steep,
                                      const std::string& tie, const std::string& extremes) {
  return {
      {task, 4, algorithm + ": shallow line, pixel centre to centre", shallow,
       drawing(draw, {white(1.5f, 1.5f, 6.5f, 3.5f)})},
      {task, 4, algorithm + ": steep line drawn right to left, downwards", steep,
       drawing(draw, {white(5.5f, 5.5f, 2.5f, 0.5f)})},
      {task, 4, algorithm + ": slope 1/2 through a tie", tie,
       drawing(draw, {white(0.5f, 0.5f, 2.5f, 1.5f), white(0.5f, 3.5f, 4.5f, 5.5f)})},
      {task, 5, algorithm + ": extreme lines (1e9 off screen, NaN, slopes 1e-6, 1e6)", extremes,
       drawing(draw, extreme_lines())},
  };
}

/// The shallow and the steep line of line_rows as DDA and Bresenham draw them (no tie on either).
const std::string kShallowDrawnByDdaAndBresenham = GFXLAB_EXPECTS(R"(
      ........
      .....##.
      ...##...
      .##.....
      ........)");
const std::string kSteepDrawnByDdaAndBresenham = GFXLAB_EXPECTS(R"(
      .....#.
      ....#..
      ....#..
      ...#...
      ...#...
      ..#....)");

/// extreme_lines() as DDA and Bresenham draw them (both endpoints drawn; the zero-length line is one
/// pixel; the NaN line is skipped; the billion-pixel row fills the framebuffer's width).
const std::string kExtremesDrawnByDdaAndBresenham = GFXLAB_EXPECTS(R"(
      ................
      ################
      ................
      #...........#...
      #...........#...
      #...........#...
      #......#....#...
      #...........#...
      #...........#...
      #...............
      #.#############.
      ................)");

/// Module 01's image checks: every bundled scene drawn by each algorithm on the CPU (pixel for pixel)
/// and by GL (against GL's own golden: the same llvmpipe draws the same pixels; colours may round one
/// step apart).
ImageCheckTable image_table(const std::string& folder) {
  const ImageTolerance exact{0, 0.0};
  ImageCheckTable table{
      scenes_folder(folder),
      exact,
      {1, 0.0},
      {
          {"01.1", 4, "dda: star scene (cpu)", "cpu", "star", {"algorithm=dda"}, "star-cpu-dda"},
          {"01.1",
           4,
           "dda: clipped scene (cpu)",
           "cpu",
           "clipped",
           {"algorithm=dda"},
           "clipped-cpu-dda",
           Visibility::AfterDueDate},
          {"01.2",
           4,
           "bresenham: star scene (cpu)",
           "cpu",
           "star",
           {"algorithm=bresenham"},
           "star-cpu-bresenham"},
          {"01.2",
           4,
           "bresenham: clipped scene (cpu)",
           "cpu",
           "clipped",
           {"algorithm=bresenham"},
           "clipped-cpu-bresenham",
           Visibility::AfterDueDate},
      }};
  // 01.3 and 01.4: every bundled scene; subpixel's images are hidden.
  for (const std::string scene : {"octants", "solid", "interpolated", "star", "clipped", "subpixel"}) {
    const Visibility visibility = scene == "subpixel" ? Visibility::Hidden : Visibility::Visible;
    table.rows.push_back({"01.3",
                          3.5,
                          "diamond: " + scene + " scene (cpu)",
                          "cpu",
                          scene,
                          {"algorithm=diamond"},
                          scene + "-cpu-diamond",
                          visibility});
    table.rows.push_back({"01.4",
                          scene == "star" ? 5.0 : 3.0,
                          "gl: " + scene + " scene (gl)",
                          "gl",
                          scene,
                          {},
                          scene + "-gl",
                          visibility});
  }
  return table;
}

}  // namespace

std::vector<Check> dda_lines_checks(const ModuleName& name) {
  // 01.1 DDA (contracts/dda_lines.h): v = 1, 1.4, 1.8, 2.2, 2.6, 3.0 rounded; steep lines swap x and y.
  std::vector<RasterCheckRow> rows =
      line_rows("01.1", "dda", GFXLAB_RUNS(dda_lines::draw_line_dda), kShallowDrawnByDdaAndBresenham,
                kSteepDrawnByDdaAndBresenham, GFXLAB_EXPECTS(R"(
      ...##
      .##..
      #....
      .....
      .##..
      #....)"),
                kExtremesDrawnByDdaAndBresenham);
  // 01.2 Bresenham: the same as DDA except at ties (D == 0 does not advance).
  for (RasterCheckRow& row :
       line_rows("01.2", "bresenham", GFXLAB_RUNS(dda_lines::draw_line_bresenham),
                 kShallowDrawnByDdaAndBresenham, kSteepDrawnByDdaAndBresenham, GFXLAB_EXPECTS(R"(
      ....#
      ..##.
      ##...
      .....
      ..#..
      ##...)"),
                 kExtremesDrawnByDdaAndBresenham))
    rows.push_back(std::move(row));
  // 01.3 diamond exit: half-open at the end; a zero-length line draws nothing; llvmpipe's quirks.
  const DrawLine diamond = GFXLAB_RUNS(dda_lines::draw_line_diamond_exit);
  rows.push_back({"01.3", 3, "diamond: half-open at the end, zero length draws nothing", GFXLAB_EXPECTS(R"(
      .......
      .####..
      .......
      .......)"),
                  drawing(diamond, {white(1.5f, 2.5f, 5.5f, 2.5f), white(3.5f, 0.5f, 3.5f, 0.5f)})});
  rows.push_back({"01.3", 3, "diamond: vertical downwards, row boundary (llvmpipe)", GFXLAB_EXPECTS(R"(
      ........
      ........
      .#......
      .#......
      .#......
      ..######
      ........)"),
                  drawing(diamond, {white(1.5f, 5.5f, 1.5f, 1.5f), white(2.0f, 2.0f, 8.0f, 2.0f)})});
  rows.push_back({"01.3", 3, "diamond: extreme lines (1e9 off screen, NaN, slopes 1e-6, 1e6)",
                  GFXLAB_EXPECTS(R"(
      ................
      ################
      ................
      ................
      #...........#...
      #...........#...
      #...........#...
      #...........#...
      #...........#...
      #...............
      #.############..
      ................)"),
                  drawing(diamond, extreme_lines())});
  std::vector<Check> checks = raster_checks(rows);
  append(checks, image_checks(image_table(name.folder())));
  return in_task_order(std::move(checks));
}

}  // namespace gfxlab
