// Module 02's graded checks: which task each tests, its points, what it runs (GFXLAB_RUNS: the
// check runner's side) and what it expects (GFXLAB_EXPECTS: the grader's side); see module_api/check.h.
#include <cmath>

#include "contracts/triangles.h"
#include "module_api/check_kinds.h"
#include "module_api/module.h"

namespace gfxlab {

namespace {

using triangles::FixedTriangle;

#if defined(GFXLAB_CHECK_RUNNER)

const Color kWhite(1, 1, 1, 1);

/// A triangle from window corners (pixels; pixel centres at .5), snapped to fixed point.
FixedTriangle window(float ax, float ay, float bx, float by, float cx, float cy) {
  return {{to_fixed({ax, ay}), to_fixed({bx, by}), to_fixed({cx, cy})}};
}

/// Marks every pixel whose centre `covers` puts inside one of the triangles.
std::function<void(Framebuffer&)> covered_centres(std::vector<FixedTriangle> list) {
  return [=](Framebuffer& fb) {
    for (const FixedTriangle& t : list)
      for (int y = 0; y < fb.height(); ++y)
        for (int x = 0; x < fb.width(); ++x)
          if (triangles::covers(t, pixel_centre(x, y))) fb.set_pixel(x, y, kWhite);
  };
}

/// How many of `list` draw_triangle puts on each pixel's centre (one sample per pixel).
std::vector<int> coverage_counts(const std::vector<FixedTriangle>& list, int width, int height) {
  std::vector<int> counts(static_cast<std::size_t>(width) * height, 0);
  const SamplePattern centre = sample_pattern(1);
  for (const FixedTriangle& t : list) {
    SampleBuffer samples(width, height, 1, Color(0, 0, 0, 1));
    triangles::draw_triangle(triangles::setup_triangle(t, width, height), centre, kWhite, samples);
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x)
        counts[static_cast<std::size_t>(y) * width + x] += samples.at(x, y, 0) == kWhite;
  }
  return counts;
}

/// Marks the pixels drawn by at least one of the triangles (draw_triangle, one sample per pixel).
std::function<void(Framebuffer&)> drawn(std::vector<FixedTriangle> list) {
  return [=](Framebuffer& fb) {
    const std::vector<int> counts = coverage_counts(list, fb.width(), fb.height());
    for (int y = 0; y < fb.height(); ++y)
      for (int x = 0; x < fb.width(); ++x)
        if (counts[static_cast<std::size_t>(y) * fb.width() + x] > 0) fb.set_pixel(x, y, kWhite);
  };
}

/// Marks the pixels drawn by exactly one of the triangles: a gap or a double-drawn pixel both show as '.'.
std::function<void(Framebuffer&)> drawn_exactly_once(std::vector<FixedTriangle> list) {
  return [=](Framebuffer& fb) {
    const std::vector<int> counts = coverage_counts(list, fb.width(), fb.height());
    for (int y = 0; y < fb.height(); ++y)
      for (int x = 0; x < fb.width(); ++x)
        if (counts[static_cast<std::size_t>(y) * fb.width() + x] == 1) fb.set_pixel(x, y, kWhite);
  };
}

/// Eight triangles around the centre of pixel (6, 6), their windings alternating.
std::vector<FixedTriangle> fan_around_a_pixel_centre() {
  std::vector<FixedTriangle> fan;
  const float corner[8][2] = {{5, 0}, {3, 3}, {0, 5}, {-3, 3}, {-5, 0}, {-3, -3}, {0, -5}, {3, -3}};
  for (int k = 0; k < 8; ++k) {
    const auto& a = corner[k];
    const auto& b = corner[(k + 1) % 8];
    // Alternate the windings: the rule must not depend on the order the corners come in.
    if (k % 2 == 0)
      fan.push_back(window(6.5f, 6.5f, 6.5f + a[0], 6.5f + a[1], 6.5f + b[0], 6.5f + b[1]));
    else
      fan.push_back(window(6.5f + b[0], 6.5f + b[1], 6.5f + a[0], 6.5f + a[1], 6.5f, 6.5f));
  }
  return fan;
}

#endif

/// 02.4: resolve of a 4 x 1 buffer with 4 samples per pixel against the averages the grader computes
/// (each channel, alpha too), with no write outside the framebuffer.
Check resolve_value_check(const CheckHeader& h) {
  // Sample s of pixel x.
  static const Color kSamples[4][4] = {
      {{1, 0, 0, 1}, {1, 0, 0, 1}, {1, 0, 0, 1}, {1, 0, 0, 1}},
      {{0, 0, 0, 1}, {1, 1, 1, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}},
      {{0, 0, 0, 1}, {0, 1, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}},
      {{1, 1, 1, 0}, {1, 1, 1, 1}, {1, 1, 1, 1}, {0.2f, 0.6f, 1, 1}},
  };
  static const char* const kChannel = "rgba";
  const auto name = [](int x, int k) { return "pixel " + std::to_string(x) + "." + kChannel[k]; };
  return named_values_check(h, GFXLAB_RUNS([name] {
                              SampleBuffer samples(4, 1, 4);
                              for (int x = 0; x < 4; ++x)
                                for (int s = 0; s < 4; ++s) samples.at(x, 0, s) = kSamples[x][s];
                              Framebuffer fb(4, 1, false);
                              triangles::resolve(samples, fb);
                              NamedValues values = {{"writes outside the framebuffer",
                                                     static_cast<double>(fb.out_of_bounds_writes())}};
                              for (int x = 0; x < 4; ++x)
                                for (int k = 0; k < 4; ++k)
                                  values.emplace_back(name(x, k), fb.color.at(x, 0)[k]);
                              return values;
                            }),
                            GFXLAB_EXPECTS([name] {
                              NamedValues values = {{"writes outside the framebuffer", 0}};
                              for (int x = 0; x < 4; ++x) {
                                Color mean(0);
                                for (int s = 0; s < 4; ++s) mean += kSamples[x][s];
                                mean /= 4.0f;
                                for (int k = 0; k < 4; ++k) values.emplace_back(name(x, k), mean[k]);
                              }
                              return values;
                            }()),
                            {1e-4, 0});
}

/// Module 02's image checks: the bundled scenes at 1, 4 and 16 samples per pixel, the CPU pixel for
/// pixel, GL against its own golden (the same llvmpipe draws the same samples; colours may round one
/// step apart).
ImageCheckTable image_table(const std::string& folder) {
  return {scenes_folder(folder),
          {0, 0.0},
          {1, 0.0},
          {
              {"02.2", 4, "basic scene, 1spp (cpu)", "cpu", "basic", {"samples=1"}, "basic-cpu-1spp"},
              {"02.2", 3, "big scene, 1spp (cpu)", "cpu", "big", {"samples=1"}, "big-cpu-1spp"},
              {"02.2",
               3,
               "slivers scene, 1spp (cpu)",
               "cpu",
               "slivers",
               {"samples=1"},
               "slivers-cpu-1spp",
               Visibility::AfterDueDate},
              {"02.3", 3, "grid scene, 1spp (cpu)", "cpu", "grid", {"samples=1"}, "grid-cpu-1spp"},
              {"02.3", 3, "fan scene, 1spp (cpu)", "cpu", "fan", {"samples=1"}, "fan-cpu-1spp"},
              {"02.3",
               3,
               "axis_aligned scene, 1spp (cpu)",
               "cpu",
               "axis_aligned",
               {"samples=1"},
               "axis_aligned-cpu-1spp",
               Visibility::Hidden},
              {"02.4", 3, "basic scene, 4spp (cpu)", "cpu", "basic", {"samples=4"}, "basic-cpu-4spp"},
              {"02.4", 3, "slivers scene, 4spp (cpu)", "cpu", "slivers", {"samples=4"}, "slivers-cpu-4spp"},
              {"02.4", 3, "basic scene, 16spp (cpu)", "cpu", "basic", {"samples=16"}, "basic-cpu-16spp"},
              {"02.4",
               3,
               "fan scene, 16spp (cpu)",
               "cpu",
               "fan",
               {"samples=16"},
               "fan-cpu-16spp",
               Visibility::AfterDueDate},
              {"02.5", 2, "basic scene, 1spp (gl)", "gl", "basic", {"samples=1"}, "basic-gl-1spp"},
              {"02.5", 2, "fan scene, 1spp (gl)", "gl", "fan", {"samples=1"}, "fan-gl-1spp"},
              {"02.5", 2, "grid scene, 1spp (gl)", "gl", "grid", {"samples=1"}, "grid-gl-1spp"},
              {"02.5",
               2,
               "axis_aligned scene, 1spp (gl)",
               "gl",
               "axis_aligned",
               {"samples=1"},
               "axis_aligned-gl-1spp"},
              {"02.5", 1.5, "slivers scene, 1spp (gl)", "gl", "slivers", {"samples=1"}, "slivers-gl-1spp"},
              {"02.5",
               1.5,
               "big scene, 1spp (gl)",
               "gl",
               "big",
               {"samples=1"},
               "big-gl-1spp",
               Visibility::Hidden},
              {"02.5", 2, "basic scene, 4spp (gl)", "gl", "basic", {"samples=4"}, "basic-gl-4spp"},
              {"02.5", 2, "basic scene, 16spp (gl)", "gl", "basic", {"samples=16"}, "basic-gl-16spp"},
          }};
}

}  // namespace

std::vector<Check> triangles_checks(const ModuleName& name) {
  std::vector<Check> checks;
  // 02.1 edge functions and the inside test (pixel centres only, no traversal), 02.2 bounding-box
  // traversal, 02.3 the tie rule (contracts/triangles.h, edge_owns_ties).
  const std::vector<RasterCheckRow> rasters = {
      {"02.1", 5, "edge function: positive left of a -> b", GFXLAB_EXPECTS(R"(
      ############
      ###########.
      #########...
      ########....
      ######......
      ####........
      ##..........
      #...........)"),
       GFXLAB_RUNS([](Framebuffer& fb) {
         const FixedPoint a = to_fixed({2.5f, 1.5f}), b = to_fixed({9.5f, 5.5f});
         for (int y = 0; y < fb.height(); ++y)
           for (int x = 0; x < fb.width(); ++x)
             if (triangles::edge_function(a, b, pixel_centre(x, y)) > 0) fb.set_pixel(x, y, kWhite);
       })},
      {"02.1", 5, "covers: counter-clockwise triangle", GFXLAB_EXPECTS(R"(
      ............
      ............
      ....##......
      ...####.....
      ...######...
      ..########..
      ............
      ............)"),
       GFXLAB_RUNS(covered_centres({window(1.5f, 1.5f, 10.5f, 2.5f, 4.5f, 6.5f)}))},
      {"02.1", 5, "covers: clockwise triangles", GFXLAB_EXPECTS(R"(
      ###.........
      ##..........
      ##..##......
      #..####.....
      ...######...
      ..########..
      ............
      ............)"),
       GFXLAB_RUNS(covered_centres(
           {window(4.5f, 6.5f, 10.5f, 2.5f, 1.5f, 1.5f), window(0.2f, 7.8f, 3.7f, 7.9f, 0.3f, 4.1f)}))},
      {"02.1", 5, "covers: zero area draws nothing, a thin triangle beside it does", GFXLAB_EXPECTS(R"(
      ............
      .######.....
      ............
      ............
      ............
      ............
      ............
      ............)"),
       GFXLAB_RUNS(covered_centres(
           {window(1.5f, 1.5f, 5.5f, 3.5f, 9.5f, 5.5f), window(3.0f, 3.0f, 3.0f, 3.0f, 3.0f, 3.0f),
            window(7.5f, 0.5f, 7.5f, 7.5f, 7.5f, 4.5f), window(1.5f, 6.2f, 10.5f, 6.2f, 1.5f, 6.9f)}))},
      {"02.2", 5, "bounding box: clipped to the framebuffer, empty when off it", GFXLAB_EXPECTS(R"(
      ##########..
      ##########..
      ##########..
      ##########..
      ##########..
      ##########..
      ##########..
      ##########..)"),
       GFXLAB_RUNS([](Framebuffer& fb) {
         for (const FixedTriangle& t :
              {window(-3.2f, 1.7f, 9.9f, -2.0f, 5.3f, 14.0f), window(20.0f, 1.0f, 30.0f, 2.0f, 25.0f, 7.0f),
               window(-9.0f, -9.0f, -1.0f, -8.0f, -5.0f, -0.6f)}) {
           const triangles::PixelBox box = triangles::bounding_box(t, fb.width(), fb.height());
           for (int y = box.y0; y <= box.y1; ++y)
             for (int x = box.x0; x <= box.x1; ++x) fb.set_pixel(x, y, kWhite);
         }
       })},
      {"02.2", 5, "traversal: a triangle reaching beyond the framebuffer", GFXLAB_EXPECTS(R"(
      .##########.
      ############
      ############
      ############
      ############
      ############
      ############
      ############)"),
       GFXLAB_RUNS(drawn({window(-5.0f, -3.0f, 20.0f, 2.0f, 3.0f, 12.0f)}))},
      {"02.2", 5, "traversal: both windings", GFXLAB_EXPECTS(R"(
      ............
      ..#......##.
      ..#....####.
      .###...####.
      .####...###.
      .####....##.
      .#####....#.
      ............)"),
       GFXLAB_RUNS(drawn(
           {window(0.6f, 0.4f, 6.3f, 1.2f, 2.1f, 7.3f), window(11.4f, 7.6f, 10.9f, 0.3f, 6.8f, 5.2f)}))},
      {"02.3", 4, "tie rule: horizontal and vertical edges on pixel centres", GFXLAB_EXPECTS(R"(
      ..............
      ..............
      .##......####.
      .###......###.
      .####......##.
      .#####......#.
      .######.......
      ..............)"),
       GFXLAB_RUNS(drawn(
           {window(1.5f, 1.5f, 7.5f, 1.5f, 1.5f, 6.5f), window(13.5f, 6.5f, 8.5f, 6.5f, 13.5f, 1.5f)}))},
      {"02.3", 4, "tie rule: a rectangle of two triangles, each pixel once", GFXLAB_EXPECTS(R"(
      ...........
      ...........
      .#######...
      .#######...
      .#######...
      .#######...
      ...........)"),
       GFXLAB_RUNS(drawn_exactly_once(
           {window(1.5f, 1.5f, 8.5f, 1.5f, 8.5f, 5.5f), window(1.5f, 1.5f, 8.5f, 5.5f, 1.5f, 5.5f)}))},
      {"02.3", 4, "tie rule: a diagonal through pixel centres, each pixel once", GFXLAB_EXPECTS(R"(
      ...........
      ...........
      .########..
      .########..
      .########..
      .########..
      .########..
      .########..
      .########..
      .########..
      ...........)"),
       GFXLAB_RUNS(drawn_exactly_once(
           {window(1.5f, 1.5f, 9.5f, 1.5f, 9.5f, 9.5f), window(9.5f, 9.5f, 1.5f, 9.5f, 1.5f, 1.5f)}))},
      {"02.3", 4, "tie rule: a fan around a pixel centre, each pixel once", GFXLAB_EXPECTS(R"(
      .............
      .............
      .....###.....
      ...######....
      ...#######...
      ..#########..
      .##########..
      ..#########..
      ...#######...
      ...######....
      .....###.....
      .............
      .............)"),
       GFXLAB_RUNS(drawn_exactly_once(fan_around_a_pixel_centre()))},
  };
  append(checks, raster_checks(rasters));

  // 02.4 supersampling and the box resolve.
  checks.push_back(
      resolve_value_check(check_header("02.4", 3, "resolve: the average of 4 samples, alpha included")));

  // 02.5 GL: every bundled scene at one sample, and the supersampled rates, against GL's golden.
  append(checks, image_checks(image_table(name.folder())));
  return in_task_order(std::move(checks));
}

}  // namespace gfxlab
