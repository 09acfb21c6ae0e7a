// Module 04's graded checks: which task each tests, its points, what it runs (GFXLAB_RUNS: the
// check runner's side) and what it expects (GFXLAB_EXPECTS: the grader's side); see module_api/check.h.
#include <cmath>
#include <limits>
#include <sstream>

#include "contracts/zbuffer.h"
#include "core/enum_names.h"
#include "core/timing.h"
#include "module_api/check_kinds.h"
#include "module_api/module.h"

namespace gfxlab {

namespace {

using namespace zbuffer;

using Values = NamedValues;

/// A function-level check of exact values (module_api/check_kinds.h).
Check values_check(const CheckHeader& h, std::function<Values()> compute, Values expected) {
  return named_values_check(h, std::move(compute), std::move(expected), ValueTolerance{});
}

std::string describe(double z) {
  if (std::isnan(z)) return "NaN";
  std::ostringstream s;
  s.precision(9);
  s << z;
  return s.str();
}

#if !defined(GFXLAB_CHECK_RUNNER)
/// The value an n-bit fixed-point or a float depth buffer stores (the framework's own, for judging).
float expected_quantize(float z, DepthFormat format) {
  const bool reversed = format == DepthFormat::ReversedFloat32;
  if (std::isnan(z)) return reversed ? 0.0f : 1.0f;
  const float c = z < 0 ? 0.0f : z > 1 ? 1.0f : z;
  if (format == DepthFormat::Unorm16 || format == DepthFormat::Unorm24) {
    const double steps = format == DepthFormat::Unorm16 ? 65535.0 : 16777215.0;
    return static_cast<float>(std::floor(static_cast<double>(c) * steps + 0.5) / steps);
  }
  return c;
}
#endif

Check quantize_check(double points, const std::string& what, std::vector<DepthFormat> formats,
                     std::vector<float> inputs) {
  const Values expected = GFXLAB_EXPECTS([&] {
    Values values;
    for (DepthFormat f : formats)
      for (float z : inputs)
        values.push_back({std::string("quantize_depth(") + describe(z) + ", " + depth_format_name(f) + ")",
                          expected_quantize(z, f)});
    return values;
  }());
  return values_check(
      check_header("04.4", points, what), GFXLAB_RUNS([formats, inputs] {
        Values out;
        for (DepthFormat f : formats)
          for (float z : inputs)
            out.push_back({std::string("quantize_depth(") + describe(z) + ", " + depth_format_name(f) + ")",
                           quantize_depth(z, f)});
        return out;
      }),
      expected);
}

/// The comparisons as the depth_test checks name them: the contract's enumerators.
constexpr EnumName<DepthCompare> kCompareEnumerators[] = {{DepthCompare::Never, "Never"},
                                                          {DepthCompare::Less, "Less"},
                                                          {DepthCompare::Equal, "Equal"},
                                                          {DepthCompare::LessEqual, "LessEqual"},
                                                          {DepthCompare::Greater, "Greater"},
                                                          {DepthCompare::NotEqual, "NotEqual"},
                                                          {DepthCompare::GreaterEqual, "GreaterEqual"},
                                                          {DepthCompare::Always, "Always"}};
static_assert(one_to_one(kCompareEnumerators));

const char* compare_name(DepthCompare c) {
  return name_of(kCompareEnumerators, c);
}

Check depth_test_check(double points, const std::string& what, std::vector<DepthCompare> compares) {
  const std::vector<std::pair<float, float>> pairs = {
      {0.25f, 0.5f}, {0.5f, 0.5f}, {0.75f, 0.5f}, {0.0f, 1.0f}};
  auto name = [](DepthCompare c, std::pair<float, float> p) {
    return std::string("depth_test(") + describe(p.first) + ", " + describe(p.second) + ", " +
           compare_name(c) + ")";
  };
  const Values expected = GFXLAB_EXPECTS([&] {
    Values values;
    for (DepthCompare c : compares)
      for (const auto& p : pairs) {
        const float a = p.first, b = p.second;
        const bool pass = c == DepthCompare::Less           ? a < b
                          : c == DepthCompare::LessEqual    ? a <= b
                          : c == DepthCompare::Greater      ? a > b
                          : c == DepthCompare::GreaterEqual ? a >= b
                          : c == DepthCompare::Equal        ? a == b
                          : c == DepthCompare::NotEqual     ? a != b
                                                            : c == DepthCompare::Always;
        values.push_back({name(c, p), pass ? 1.0 : 0.0});
      }
    return values;
  }());
  return values_check(check_header("04.1", points, what), GFXLAB_RUNS([compares, pairs, name] {
                        Values out;
                        for (DepthCompare c : compares)
                          for (const auto& p : pairs)
                            out.push_back({name(c, p), depth_test(p.first, p.second, c) ? 1.0 : 0.0});
                        return out;
                      }),
                      expected);
}

Check clear_check(double points) {
  const std::vector<DepthFormat> formats = {DepthFormat::Unorm16, DepthFormat::Unorm24, DepthFormat::Float32,
                                            DepthFormat::ReversedFloat32};
  const Values expected = GFXLAB_EXPECTS([&] {
    Values values;
    for (DepthFormat f : formats) {
      const double far = f == DepthFormat::ReversedFloat32 ? 0.0 : 1.0;
      values.push_back({std::string("clear_depth_value(") + depth_format_name(f) + ")", far});
      values.push_back({std::string("clear_depth(") + depth_format_name(f) + "): smallest pixel", far});
      values.push_back({std::string("clear_depth(") + depth_format_name(f) + "): largest pixel", far});
    }
    return values;
  }());
  return values_check(
      check_header("04.2", points, "clear_depth_value and clear_depth for every format"),
      GFXLAB_RUNS([formats] {
        Values out;
        for (DepthFormat f : formats) {
          out.push_back(
              {std::string("clear_depth_value(") + depth_format_name(f) + ")", clear_depth_value(f)});
          DepthBuffer depth(7, 5, 0.5f);
          clear_depth(depth, f);
          double lo = std::numeric_limits<double>::infinity(), hi = -lo;
          for (int y = 0; y < 5; ++y)
            for (int x = 0; x < 7; ++x) {
              const double d = depth.at(x, y);
              lo = std::isnan(d) ? kNotFiniteValue : std::min(lo, d);
              hi = std::isnan(d) ? kNotFiniteValue : std::max(hi, d);
            }
          out.push_back({std::string("clear_depth(") + depth_format_name(f) + "): smallest pixel", lo});
          out.push_back({std::string("clear_depth(") + depth_format_name(f) + "): largest pixel", hi});
        }
        return out;
      }),
      expected);
}

#if defined(GFXLAB_CHECK_RUNNER)
WindowTriangle flat(glm::vec3 a, glm::vec3 b, glm::vec3 c, Color color) {
  WindowTriangle t;
  t.corners[0].position = a, t.corners[1].position = b, t.corners[2].position = c;
  for (WindowVertex& v : t.corners) v.color = color;
  return t;
}

const Color kWhite(1, 1, 1, 1), kBlack(0, 0, 0, 1);

/// Draws `triangles` in order with `state` through a depth buffer cleared to the format's far value
/// (by the framework, not by 04.2).
std::function<void(Framebuffer&)> zbuffered(std::vector<WindowTriangle> triangles, DepthState state) {
  return [=](Framebuffer& fb) {
    DepthBuffer depth(fb.width(), fb.height(), state.format == DepthFormat::ReversedFloat32 ? 0.0f : 1.0f);
    for (const WindowTriangle& t : triangles) draw_triangle(t, state, fb, depth);
  };
}

/// A white triangle far away, and a black one in front of part of it.
WindowTriangle far_white(float z) {
  return flat({0.5f, 0.5f, z}, {11.5f, 0.5f, z}, {0.5f, 7.5f, z}, kWhite);
}
WindowTriangle near_black(float z, bool clockwise) {
  return clockwise ? flat({4.0f, 1.5f, z}, {11.0f, 7.0f, z}, {11.0f, 1.5f, z}, kBlack)
                   : flat({4.0f, 1.5f, z}, {11.0f, 1.5f, z}, {11.0f, 7.0f, z}, kBlack);
}
#endif

Check painter_order_check(double points) {
  const Values expected = GFXLAB_EXPECTS([] {
    // Back to front, ties in input order.
    const std::vector<double> standard = {1, 4, 3, 5, 0, 2}, reversed = {0, 2, 5, 3, 1, 4};
    Values values;
    for (std::size_t i = 0; i < standard.size(); ++i) {
      values.push_back({"painters_order(standard)[" + std::to_string(i) + "]", standard[i]});
      values.push_back({"painters_order(reversed)[" + std::to_string(i) + "]", reversed[i]});
    }
    values.push_back({"painters_order(empty) size", 0});
    return values;
  }());
  return values_check(
      check_header("04.3", points, "painters_order: back to front by mean depth, ties stable, reversed Z"),
      GFXLAB_RUNS([] {
        auto at_depths = [](float a, float b, float c) {
          return flat({0.5f, 0.5f, a}, {5.5f, 0.5f, b}, {0.5f, 5.5f, c}, kWhite);
        };
        // Depths in eighths, so every sum and mean is exact: means 3/8, 7/8, 3/8, 5/8, 7/8, 4/8.
        const std::vector<WindowTriangle> triangles = {
            at_depths(0.25f, 0.375f, 0.5f),    at_depths(0.875f, 0.875f, 0.875f),
            at_depths(0.125f, 0.625f, 0.375f), at_depths(0.5f, 0.625f, 0.75f),
            at_depths(1.0f, 0.75f, 0.875f),    at_depths(0.0f, 0.75f, 0.75f)};
        Values out;
        const std::vector<std::size_t> a = painters_order(triangles, false),
                                       b = painters_order(triangles, true);
        for (std::size_t i = 0; i < triangles.size(); ++i) {
          out.push_back({"painters_order(standard)[" + std::to_string(i) + "]",
                         i < a.size() ? static_cast<double>(a[i]) : -1.0});
          out.push_back({"painters_order(reversed)[" + std::to_string(i) + "]",
                         i < b.size() ? static_cast<double>(b[i]) : -1.0});
        }
        out.push_back({"painters_order(empty) size", static_cast<double>(painters_order({}, false).size())});
        return out;
      }),
      expected);
}

/// Module 04's image checks: the CPU pixel for pixel, GL against GL's own golden (colours may round one
/// step apart); 04.5 every depth format on the interpenetrating scene, reversed Z at near/far 1e6.
ImageCheckTable image_table(const std::string& folder) {
  return {scenes_folder(folder),
          {0, 0.0},
          {1, 0.0},
          {
              {"04.1",
               5,
               "z-buffer: interpenetrating scene (cpu, unorm24)",
               "cpu",
               "interpenetrating",
               {"depth_format=unorm24"},
               "interpenetrating-cpu-unorm24"},
              {"04.1", 5, "z-buffer: cyclic overlap scene (cpu)", "cpu", "cyclic", {}, "cyclic-cpu-zbuffer"},
              {"04.3",
               4,
               "painter: cyclic overlap scene, where it fails (cpu)",
               "cpu",
               "cyclic",
               {"method=painter"},
               "cyclic-cpu-painter"},
              {"04.3",
               4,
               "painter: interpenetrating scene (cpu)",
               "cpu",
               "interpenetrating",
               {"method=painter"},
               "interpenetrating-cpu-painter",
               Visibility::AfterDueDate},
              {"04.5",
               4,
               "gl: interpenetrating scene, unorm16 (gl)",
               "gl",
               "interpenetrating",
               {"depth_format=unorm16"},
               "interpenetrating-gl-unorm16"},
              {"04.5",
               4,
               "gl: interpenetrating scene, unorm24 (gl)",
               "gl",
               "interpenetrating",
               {"depth_format=unorm24"},
               "interpenetrating-gl-unorm24"},
              {"04.5",
               4,
               "gl: interpenetrating scene, float32 (gl)",
               "gl",
               "interpenetrating",
               {"depth_format=float32"},
               "interpenetrating-gl-float32"},
              {"04.5",
               4,
               "gl: interpenetrating scene, reversed_float32 (gl)",
               "gl",
               "interpenetrating",
               {"depth_format=reversed_float32"},
               "interpenetrating-gl-reversed_float32"},
              {"04.5",
               4,
               "gl: near/far 1e6 scene, reversed_float32 (gl)",
               "gl",
               "far_range",
               {"depth_format=reversed_float32"},
               "far_range-gl-reversed_float32",
               Visibility::Hidden},
              {"04.4",
               5,
               "formats: coplanar quads at near/far 1e3, unorm16 (cpu)",
               "cpu",
               "coplanar_1e3",
               {"depth_format=unorm16"},
               "coplanar_1e3-cpu-unorm16"},
          }};
}

}  // namespace

std::vector<Check> zbuffer_checks(const ModuleName& name) {
  std::vector<Check> checks;
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();

  // 04.1 The depth test.
  checks.push_back(depth_test_check(
      5, "depth_test: Less, LessEqual, Greater, GreaterEqual",
      {DepthCompare::Less, DepthCompare::LessEqual, DepthCompare::Greater, DepthCompare::GreaterEqual}));
  checks.push_back(depth_test_check(
      5, "depth_test: Equal, NotEqual, Always, Never",
      {DepthCompare::Equal, DepthCompare::NotEqual, DepthCompare::Always, DepthCompare::Never}));

  // 04.1 Triangles through the z-buffer: the art shows what is not black.
#if defined(GFXLAB_CHECK_RUNNER)
  const DepthState less{DepthFormat::Unorm24, DepthCompare::Less, true};
#endif
  const std::string far_minus_near = GFXLAB_EXPECTS(R"(
      ............
      ##..........
      ####........
      #####.......
      #######.....
      #####.......
      ####........
      ###########.)");
  const std::vector<RasterCheckRow> rasters = {
      {"04.1", 6, "draw_triangle: a nearer triangle drawn first hides the farther", far_minus_near,
       GFXLAB_RUNS(zbuffered({near_black(0.2f, false), far_white(0.8f)}, less))},
      {"04.1", 4, "draw_triangle: a nearer clockwise triangle drawn last covers the farther", far_minus_near,
       GFXLAB_RUNS(zbuffered({far_white(0.8f), near_black(0.2f, true)}, less))},
      {"04.1", 4, "draw_triangle: coincident triangles, Less keeps the first, LessEqual the last",
       GFXLAB_EXPECTS(R"(
      ............
      ............
      ............
      #...........
      ##..........
      ###.........
      ####........
      #####.......)"),
       GFXLAB_RUNS([=](Framebuffer& fb) {
         // Left: white then black, coincident, with Less (white stays); right: the same with LessEqual
         // (black wins).
         const WindowTriangle left = flat({0.5f, 0.5f, 0.5f}, {5.5f, 0.5f, 0.5f}, {0.5f, 5.5f, 0.5f}, kWhite);
         const WindowTriangle right =
             flat({6.5f, 0.5f, 0.5f}, {11.5f, 0.5f, 0.5f}, {6.5f, 5.5f, 0.5f}, kWhite);
         WindowTriangle left_black = left, right_black = right;
         for (WindowVertex& v : left_black.corners) v.color = kBlack;
         for (WindowVertex& v : right_black.corners) v.color = kBlack;
         const DepthState less_equal{DepthFormat::Unorm24, DepthCompare::LessEqual, true};
         zbuffered({left, left_black}, less)(fb);
         zbuffered({right, right_black}, less_equal)(fb);
       })},
      {"04.1", 3, "draw_triangle: with depth writes off the nearer triangle hides nothing", GFXLAB_EXPECTS(R"(
      ............
      ##..........
      ####........
      #####.......
      #######.....
      ########....
      ##########..
      ###########.)"),
       GFXLAB_RUNS(zbuffered({near_black(0.2f, false), far_white(0.8f)},
                             {DepthFormat::Unorm24, DepthCompare::Less, false}))},
      {"04.1", 3, "draw_triangle: reversed Z, Greater, nearer is larger", far_minus_near,
       GFXLAB_RUNS(zbuffered({near_black(0.8f, false), far_white(0.2f)},
                             {DepthFormat::ReversedFloat32, DepthCompare::Greater, true}))},
  };
  append(checks, raster_checks(rasters));

  // 04.2 The depth clear.
  checks.push_back(clear_check(5));

  // 04.3 The painter's algorithm.
  checks.push_back(painter_order_check(7));

  // 04.4 Depth formats.
  checks.push_back(quantize_check(5, "quantize_depth: unorm16", {DepthFormat::Unorm16},
                                  {0.0f, 1.0f, 0.5f, 1.0f / 3.0f, 0.7777f, 1e-6f, 0.99999f, -0.25f, 1.5f, nan,
                                   3.4f / 65535.0f, 7.6f / 65535.0f}));
  checks.push_back(quantize_check(5, "quantize_depth: unorm24", {DepthFormat::Unorm24},
                                  {0.0f, 1.0f, 0.5f, 1.0f / 3.0f, 0.7777f, 1e-9f, 0.99999994f, -0.25f, 1.5f,
                                   nan, 3.4f / 16777215.0f, 0.123456789f}));
  checks.push_back(quantize_check(5, "quantize_depth: float32 and reversed_float32",
                                  {DepthFormat::Float32, DepthFormat::ReversedFloat32},
                                  {0.25f, 1e-30f, 0.99999994f, -0.5f, 2.0f, nan, inf, -inf}));
  append(checks, image_checks(image_table(name.folder())));
  return in_task_order(std::move(checks));
}

}  // namespace gfxlab
