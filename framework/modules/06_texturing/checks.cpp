// Module 06's graded checks: which task each tests, its points, what it runs (GFXLAB_RUNS: the
// check runner's side) and what it expects (GFXLAB_EXPECTS: the grader's side); see module_api/check.h.
#include <cmath>
#include <limits>
#include <sstream>

#include "contracts/texturing.h"
#include "core/timing.h"
#include "module_api/check_kinds.h"
#include "module_api/module.h"
#include "modules/06_texturing/scene.h"

namespace gfxlab {

namespace {

using namespace texturing;

using Values = NamedValues;

/// A function-level check of values within `tolerance` of `expected` (module_api/check_kinds.h). A throw
/// in the child (an out-of-bounds texel read through Image::at) fails the check with its message.
Check values_check(const CheckHeader& h, std::function<Values()> compute, Values expected, double tolerance) {
  return named_values_check(h, std::move(compute), std::move(expected), ValueTolerance{tolerance, 0});
}

std::string text(double x) {
  if (std::isnan(x)) return "NaN";
  std::ostringstream s;
  s.precision(9);
  s << x;
  return s.str();
}

std::string vec_text(glm::vec3 p) {
  // Appended piece by piece: GCC 12's -Wrestrict misfires on "(" + std::string&& at -O3 (its bug 105329).
  std::string s = "(";
  s += text(p.x);
  s += ", ";
  s += text(p.y);
  s += ", ";
  s += text(p.z);
  s += ")";
  return s;
}

void add_uv(Values& out, const std::string& name, glm::vec2 uv) {
  out.push_back({name + ".u", uv.x});
  out.push_back({name + ".v", uv.y});
}

void add_color(Values& out, const std::string& name, Color c) {
  for (int k = 0; k < 4; ++k) out.push_back({name + "[" + std::to_string(k) + "]", c[k]});
}

// ---- 06.1 -------------------------------------------------------------------------------------------

Check projection_check(double points) {
  const std::vector<glm::vec3> points_in = {
      {0.25f, -0.1f, 0.3f}, {1, 0, 0}, {0, 0, -1}, {-1, 0.4f, 0}, {0, 0, 1},
      {0.5f, 0.5f, -1e-7f}, {0, 2, 0}, {0, -1, 0}, {0, 0, 0},     {0.3f, 0.3f, 0.3f},
      {-0.2f, 0.9f, 0.1f}};
  Values expected = GFXLAB_EXPECTS([&] {
    const double pi = 3.141592653589793;
    auto u_of = [&](glm::vec3 p) {
      if (p.x == 0 && p.z == 0) return 0.0;
      double u = std::atan2(-static_cast<double>(p.z), static_cast<double>(p.x)) / (2 * pi);
      if (u < 0) u += 1;
      return u >= 1 - 1e-9 ? 0.0 : u;
    };
    Values e;
    for (glm::vec3 p : points_in) {
      const std::string at = vec_text(p);
      add_uv(e, "planar_uv" + at, {p.x + 0.5f, p.y + 0.5f});
      e.push_back({"cylindrical_uv" + at + ".u", u_of(p)});
      e.push_back({"cylindrical_uv" + at + ".v", p.y + 0.5});
      const double length = std::sqrt(double{p.x} * p.x + double{p.y} * p.y + double{p.z} * p.z);
      e.push_back({"spherical_uv" + at + ".u", length > 0 ? u_of(p) : 0.0});
      e.push_back({"spherical_uv" + at + ".v",
                   length > 0 ? std::asin(std::clamp(p.y / length, -1.0, 1.0)) / pi + 0.5 : 0.5});
    }
    return e;
  }());
  return values_check(
      check_header("06.1", points, "planar, cylindrical and spherical uv: seam, poles, axis, origin"),
      GFXLAB_RUNS([points_in] {
        Values out;
        for (glm::vec3 p : points_in) {
          const std::string at = vec_text(p);
          add_uv(out, "planar_uv" + at, planar_uv(p));
          add_uv(out, "cylindrical_uv" + at, cylindrical_uv(p));
          add_uv(out, "spherical_uv" + at, spherical_uv(p));
        }
        return out;
      }),
      expected, 1e-5);
}

Check atlas_check(double points) {
  struct Case {
    glm::vec2 uv;
    int cell, columns, rows;
  };
  const std::vector<Case> cases = {
      {{0.5f, 0.5f}, 0, 3, 2}, {{0.25f, 0.75f}, 4, 3, 2}, {{1.0f, 1.0f}, 5, 3, 2}, {{-0.5f, 1.5f}, 2, 3, 2},
      {{0.5f, 0.5f}, 7, 3, 2}, {{0.1f, 0.2f}, -1, 3, 2},  {{0.5f, 0.25f}, 3, 0, 0}};
  auto name = [](const Case& c) {
    return "atlas_uv((" + text(c.uv.x) + ", " + text(c.uv.y) + "), " + std::to_string(c.cell) + ", " +
           std::to_string(c.columns) + ", " + std::to_string(c.rows) + ")";
  };
  Values expected = GFXLAB_EXPECTS([&] {
    Values e;
    for (const Case& c : cases) {
      const int columns = std::max(c.columns, 1), rows = std::max(c.rows, 1), cells = columns * rows;
      const int cell = ((c.cell % cells) + cells) % cells;
      const double u = std::clamp(c.uv.x, 0.0f, 1.0f), v = std::clamp(c.uv.y, 0.0f, 1.0f);
      e.push_back({name(c) + ".u", (cell % columns + u) / columns});
      e.push_back({name(c) + ".v", (cell / columns + v) / rows});
    }
    return e;
  }());
  return values_check(check_header("06.1", points, "atlas_uv: cells, clamping, wrapping cell numbers"),
                      GFXLAB_RUNS([cases, name] {
                        Values out;
                        for (const Case& c : cases)
                          add_uv(out, name(c), atlas_uv(c.uv, c.cell, c.columns, c.rows));
                        return out;
                      }),
                      expected, 1e-6);
}

// ---- 06.2 -------------------------------------------------------------------------------------------

Check interpolation_check(double points) {
  const std::array<glm::vec4, 3> corner = {glm::vec4(0, 0, 1, 2), glm::vec4(1, 0, 3, 2),
                                           glm::vec4(0, 1, 5, 2)};
  const std::vector<std::pair<glm::dvec3, glm::dvec3>> cases = {{{1.0 / 3, 1.0 / 3, 1.0 / 3}, {1, 0.25, 0.5}},
                                                                {{0.5, 0.5, 0}, {1, 0.1, 1}},
                                                                {{0.2, 0.3, 0.5}, {1, 1, 1}},
                                                                {{0, 0, 1}, {0.3, 0.6, 0.9}}};
  Values expected = GFXLAB_EXPECTS([&] {
    Values e;
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const auto [l, w] = cases[i];
      const glm::dvec3 q = l * w;
      const glm::dvec3 p = q / (q.x + q.y + q.z);
      for (int mode = 0; mode < 2; ++mode) {
        const glm::dvec3 b = mode == 0 ? p : l;
        for (int k = 0; k < 4; ++k)
          e.push_back({std::string(mode == 0 ? "perspective" : "screen") + " case " + std::to_string(i) +
                           "[" + std::to_string(k) + "]",
                       b.x * corner[0][k] + b.y * corner[1][k] + b.z * corner[2][k]});
      }
    }
    return e;
  }());
  return values_check(
      check_header("06.2", points, "interpolate_attribute: perspective-correct and screen-space"),
      GFXLAB_RUNS([corner, cases] {
        Values out;
        for (std::size_t i = 0; i < cases.size(); ++i)
          for (int mode = 0; mode < 2; ++mode) {
            const glm::vec4 a = interpolate_attribute(cases[i].first, cases[i].second, corner,
                                                      mode == 0 ? barycentrics::Interpolation::Perspective
                                                                : barycentrics::Interpolation::ScreenSpace);
            for (int k = 0; k < 4; ++k)
              out.push_back({std::string(mode == 0 ? "perspective" : "screen") + " case " +
                                 std::to_string(i) + "[" + std::to_string(k) + "]",
                             a[k]});
          }
        return out;
      }),
      expected, 1e-5);
}

// ---- 06.3 -------------------------------------------------------------------------------------------

#if !defined(GFXLAB_CHECK_RUNNER)
/// wrap_texel as the contract states it, to judge by (the grader's side only).
int expected_wrap(double texel, int size, WrapMode mode) {
  if (std::isnan(texel)) return 0;
  if (mode == WrapMode::ClampToEdge) return static_cast<int>(std::clamp(texel, 0.0, size - 1.0));
  if (!std::isfinite(texel)) return 0;
  const double n = size;
  if (mode == WrapMode::Repeat) return static_cast<int>(texel - n * std::floor(texel / n));
  const double a = texel - 2 * n * std::floor(texel / (2 * n)) - n;
  return static_cast<int>(n - 1 - (a >= 0 ? a : -(1 + a)));
}
#endif

Check wrap_check(double points) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> texels = {0,  3,  4,   5,        7,        8,   -1,   -4,
                                      -5, -9, 1e6, -1e6 - 3, 1e15 + 1, inf, -inf, nan};
  const std::vector<int> sizes = {4, 1, 5};
  auto name = [](double t, int size, WrapMode m) {
    return std::string("wrap_texel(") + text(t) + ", " + std::to_string(size) + ", " + wrap_name(m) + ")";
  };
  const std::vector<WrapMode> modes = {WrapMode::Repeat, WrapMode::ClampToEdge, WrapMode::MirroredRepeat};
  Values expected = GFXLAB_EXPECTS([&] {
    Values e;
    for (WrapMode m : modes)
      for (int s : sizes)
        for (double t : texels) e.push_back({name(t, s, m), expected_wrap(t, s, m)});
    return e;
  }());
  return values_check(
      check_header("06.3", points,
                   "wrap_texel: repeat, clamp_to_edge, mirrored_repeat, huge and non-finite texels"),
      GFXLAB_RUNS([=] {
        Values out;
        for (WrapMode m : modes)
          for (int s : sizes)
            for (double t : texels) out.push_back({name(t, s, m), wrap_texel(t, s, m)});
        return out;
      }),
      expected, 0);
}

/// A 4 x 3 texture with distinct texels: red = i / 3, green = j / 2, blue = (i + 4 j) / 11.
Image test_texture() {
  Image image(4, 3);
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 4; ++i)
      image.at(i, j) = Color(static_cast<float>(i) / 3.0f, static_cast<float>(j) / 2.0f,
                             static_cast<float>(i + 4 * j) / 11.0f, 1);
  return image;
}

Check sampling_check(double points, bool bilinear) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<glm::vec2> uvs = {{0.1f, 0.1f},  {0.5f, 0.5f},   {0.99f, 0.99f}, {0.3f, 0.7f},
                                      {1.2f, -0.4f}, {-0.05f, 0.2f}, {2.6f, 1.9f},   {nan, 0.5f},
                                      {1e6f, -1e6f}, {0.125f, 0.5f}};
  const std::vector<WrapMode> modes = {WrapMode::Repeat, WrapMode::ClampToEdge, WrapMode::MirroredRepeat};
  const Image texture = test_texture();
  auto name = [bilinear](glm::vec2 uv, WrapMode m) {
    return std::string(bilinear ? "sample_bilinear" : "sample_nearest") + "((" + text(uv.x) + ", " +
           text(uv.y) + "), " + wrap_name(m) + ")";
  };
  Values expected = GFXLAB_EXPECTS([&] {
    Values e;
    for (WrapMode m : modes)
      for (glm::vec2 uv : uvs) {
        const double u = std::isfinite(uv.x) ? uv.x : 0.0, v = std::isfinite(uv.y) ? uv.y : 0.0;
        Color c;
        if (!bilinear) {
          c = texture.at(expected_wrap(std::floor(u * 4), 4, m), expected_wrap(std::floor(v * 3), 3, m));
        } else {
          const double x = u * 4 - 0.5, y = v * 3 - 0.5, i0 = std::floor(x), j0 = std::floor(y);
          const double a = x - i0, b = y - j0;
          glm::dvec4 s =
              (1 - a) * (1 - b) * glm::dvec4(texture.at(expected_wrap(i0, 4, m), expected_wrap(j0, 3, m))) +
              a * (1 - b) * glm::dvec4(texture.at(expected_wrap(i0 + 1, 4, m), expected_wrap(j0, 3, m))) +
              (1 - a) * b * glm::dvec4(texture.at(expected_wrap(i0, 4, m), expected_wrap(j0 + 1, 3, m))) +
              a * b * glm::dvec4(texture.at(expected_wrap(i0 + 1, 4, m), expected_wrap(j0 + 1, 3, m)));
          c = Color(s);
        }
        add_color(e, name(uv, m), c);
      }
    return e;
  }());
  return values_check(
      check_header("06.3", points,
                   bilinear ? "sample_bilinear: texel centres, every wrap mode, NaN and huge uv"
                            : "sample_nearest: every wrap mode, NaN and huge uv"),
      GFXLAB_RUNS([=] {
        Values out;
        for (WrapMode m : modes)
          for (glm::vec2 uv : uvs)
            add_color(out, name(uv, m),
                      bilinear ? sample_bilinear(texture, uv, m) : sample_nearest(texture, uv, m));
        return out;
      }),
      expected, 1e-4);
}

// ---- 06.4 -------------------------------------------------------------------------------------------

#if !defined(GFXLAB_CHECK_RUNNER)
/// The framework's own pyramid (the contract's filter): 06.4's expectation, on the grader's side only.
std::vector<Image> framework_pyramid(const Image& base) {
  std::vector<Image> out = {base};
  auto taps = [](int i, int n, int k, double& w) {
    if (n == 1) return w = k == 0 ? 1 : 0, 0;
    if (n % 2 == 0) return w = k < 2 ? 0.5 : 0, 2 * i + std::min(k, 1);
    const int m = n / 2;
    w = k == 0 ? double(m - i) / n : k == 1 ? double(m) / n : double(i + 1) / n;
    return 2 * i + k;
  };
  while (out.back().width() > 1 || out.back().height() > 1) {
    const Image& a = out.back();
    Image b(std::max(1, a.width() / 2), std::max(1, a.height() / 2));
    for (int y = 0; y < b.height(); ++y)
      for (int x = 0; x < b.width(); ++x) {
        glm::dvec4 sum(0);
        for (int ky = 0; ky < 3; ++ky)
          for (int kx = 0; kx < 3; ++kx) {
            double wx = 0, wy = 0;
            const int ix = taps(x, a.width(), kx, wx), iy = taps(y, a.height(), ky, wy);
            if (wx * wy > 0) sum += wx * wy * glm::dvec4(a.at(ix, iy));
          }
        b.at(x, y) = Color(sum);
      }
    out.push_back(b);
  }
  return out;
}
#endif

Image pattern(int w, int h) {
  Image image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      image.at(x, y) = Color(static_cast<float>((x * 37 + y * 11) % 17) / 16.0f,
                             static_cast<float>((x * 5 + y * 23) % 13) / 12.0f, (x + y) % 2 ? 1.0f : 0.0f, 1);
  return image;
}

/// A pyramid as named values: its level count, each level's size and, with `texels`, every texel's
/// RGB. At most 20 levels are listed (a runaway pyramid from the child stays bounded).
void add_pyramid_values(const std::string& prefix, const std::vector<Image>& pyramid, bool texels,
                        Values& out) {
  out.push_back({prefix + " levels", static_cast<double>(pyramid.size())});
  for (std::size_t k = 0; k < pyramid.size() && k < 20; ++k) {
    const std::string level = prefix + " level " + std::to_string(k);
    out.push_back({level + " width", pyramid[k].width()});
    out.push_back({level + " height", pyramid[k].height()});
    if (texels)
      for (int y = 0; y < pyramid[k].height(); ++y)
        for (int x = 0; x < pyramid[k].width(); ++x)
          for (int c = 0; c < 3; ++c)
            out.push_back({level + " texel (" + std::to_string(x) + ", " + std::to_string(y) + ")[" +
                               std::to_string(c) + "]",
                           pyramid[k].at(x, y)[c]});
  }
}

Check pyramid_check(double points, const std::string& what, std::vector<glm::ivec2> sizes, bool texels) {
  auto prefix = [](glm::ivec2 s) {
    return "build_pyramid(" + std::to_string(s.x) + "x" + std::to_string(s.y) + ")";
  };
  Values expected = GFXLAB_EXPECTS([&] {
    Values e;
    for (glm::ivec2 s : sizes) add_pyramid_values(prefix(s), framework_pyramid(pattern(s.x, s.y)), texels, e);
    return e;
  }());
  return values_check(check_header("06.4", points, what), GFXLAB_RUNS([=] {
                        Values out;
                        for (glm::ivec2 s : sizes)
                          add_pyramid_values(prefix(s), build_pyramid(pattern(s.x, s.y)), texels, out);
                        return out;
                      }),
                      expected, 1e-5);
}

// ---- 06.5 -------------------------------------------------------------------------------------------

Check lod_check(double points) {
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  struct Case {
    float dudx, dvdx, dudy, dvdy;
    int w, h, levels;
  };
  const std::vector<Case> cases = {{1 / 64.0f, 0, 0, 1 / 64.0f, 64, 64, 7},
                                   {4 / 64.0f, 0, 0, 1 / 64.0f, 64, 64, 7},
                                   {0, 3 / 64.0f, 0.01f, 0, 64, 64, 7},
                                   {0.01f, 0.02f, -0.03f, 0.005f, 256, 128, 9},
                                   {0, 0, 0, 0, 64, 64, 7},
                                   {inf, 0, 0, 0, 64, 64, 7},
                                   {nan, 0, 0, 0, 64, 64, 7},
                                   {1e-3f, 0, 0, 1e-3f, 64, 64, 7},
                                   {100, 100, 100, 100, 64, 64, 7},
                                   {0.3f, 0, 0, 0, 5, 3, 3},
                                   {1 / 32.0f, 1 / 32.0f, 0, 0, 32, 32, 1}};
  auto name = [](const Case& c) {
    return "level_of_detail(" + text(c.dudx) + ", " + text(c.dvdx) + ", " + text(c.dudy) + ", " +
           text(c.dvdy) + ", " + std::to_string(c.w) + ", " + std::to_string(c.h) + ", " +
           std::to_string(c.levels) + ")";
  };
  Values expected = GFXLAB_EXPECTS([&] {
    Values e;
    for (const Case& c : cases) {
      const double rho = std::max(std::hypot(double{c.dudx} * c.w, double{c.dvdx} * c.h),
                                  std::hypot(double{c.dudy} * c.w, double{c.dvdy} * c.h));
      double lambda = std::isnan(rho) || !(rho > 0) ? 0.0 : std::clamp(std::log2(rho), 0.0, c.levels - 1.0);
      e.push_back({name(c), lambda});
    }
    return e;
  }());
  return values_check(
      check_header("06.5", points,
                   "level_of_detail: rho, log2, clamping, zero, infinite and NaN derivatives"),
      GFXLAB_RUNS([=] {
        Values out;
        for (const Case& c : cases)
          out.push_back({name(c), level_of_detail(c.dudx, c.dvdx, c.dudy, c.dvdy, c.w, c.h, c.levels)});
        return out;
      }),
      expected, 1e-5);
}

Check trilinear_check(double points) {
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<float> lambdas = {0, 0.5f, 1, 1.75f, 2.5f, 3, 10, -2, inf, -inf, nan};
  const std::vector<glm::vec2> uvs = {{0.3f, 0.6f}, {0.9f, 0.1f}, {-0.7f, 2.2f}};
  // The pyramid comes from the framework, so this checks 06.5 alone. Its levels have a pyramid's sizes
  // (8x6, 4x3, 2x1, 1x1) but each its own pattern, not a filtered copy of the level below: the child
  // sees this input, and it must not be 06.4's expected result.
  std::vector<Image> pyramid;
  for (const glm::ivec2 size : {glm::ivec2(8, 6), glm::ivec2(4, 3), glm::ivec2(2, 1), glm::ivec2(1, 1)}) {
    Image level(size.x, size.y);
    const int k = static_cast<int>(pyramid.size());
    for (int y = 0; y < size.y; ++y)
      for (int x = 0; x < size.x; ++x)
        level.at(x, y) = Color(static_cast<float>((x * 7 + y * 3 + k * 5) % 11) / 10.0f,
                               static_cast<float>((x * 2 + y * 9 + k) % 7) / 6.0f,
                               static_cast<float>((x + k) % 3) / 2.0f, 1);
    pyramid.push_back(level);
  }
  auto name = [](glm::vec2 uv, float l) {
    return "sample_trilinear((" + text(uv.x) + ", " + text(uv.y) + "), " + text(l) + ")";
  };
  Values expected = GFXLAB_EXPECTS([&] {
    const auto bilinear = [](const Image& t, glm::vec2 uv) {
      const double x = double{uv.x} * t.width() - 0.5, y = double{uv.y} * t.height() - 0.5,
                   i0 = std::floor(x), j0 = std::floor(y);
      const double a = x - i0, b = y - j0;
      auto at = [&](double i, double j) {
        return glm::dvec4(t.at(expected_wrap(i, t.width(), WrapMode::Repeat),
                               expected_wrap(j, t.height(), WrapMode::Repeat)));
      };
      return (1 - a) * (1 - b) * at(i0, j0) + a * (1 - b) * at(i0 + 1, j0) + (1 - a) * b * at(i0, j0 + 1) +
             a * b * at(i0 + 1, j0 + 1);
    };
    Values e;
    for (glm::vec2 uv : uvs)
      for (float l : lambdas) {
        const double top = static_cast<double>(pyramid.size() - 1);
        const double d = std::isnan(l) ? 0.0 : std::clamp(static_cast<double>(l), 0.0, top);
        const auto lo = static_cast<std::size_t>(std::floor(d));
        const std::size_t hi = std::min(lo + 1, pyramid.size() - 1);
        const double f = d - static_cast<double>(lo);
        add_color(e, name(uv, l), Color((1 - f) * bilinear(pyramid[lo], uv) + f * bilinear(pyramid[hi], uv)));
      }
    add_color(e, "sample_trilinear(empty pyramid)", Color(0, 0, 0, 1));
    return e;
  }());
  return values_check(
      check_header("06.5", points, "sample_trilinear: between levels, clamped lambda, NaN, empty pyramid"),
      GFXLAB_RUNS([=] {
        Values out;
        for (glm::vec2 uv : uvs)
          for (float l : lambdas)
            add_color(out, name(uv, l), sample_trilinear(pyramid, uv, l, WrapMode::Repeat));
        add_color(out, "sample_trilinear(empty pyramid)",
                  sample_trilinear({}, {0.5f, 0.5f}, 0, WrapMode::Repeat));
        return out;
      }),
      expected, 1e-4);
}

// ---- 06.6 -------------------------------------------------------------------------------------------

Check reflect_check(double points) {
  const std::vector<std::pair<glm::vec3, glm::vec3>> cases = {{{0, -1, 0}, {0, 1, 0}},
                                                              {{1, -1, 0}, {0, 2, 0}},
                                                              {{0.3f, 0.4f, -0.5f}, {1, 1, 1}},
                                                              {{0, 0, -1}, {0, 0, 0}}};
  auto name = [](std::pair<glm::vec3, glm::vec3> c) {
    return "reflect_direction(" + vec_text(c.first) + ", " + vec_text(c.second) + ")";
  };
  Values expected = GFXLAB_EXPECTS([&] {
    Values e;
    for (const auto& c : cases) {
      const glm::dvec3 i(c.first), n0(c.second);
      const double len = std::sqrt(n0.x * n0.x + n0.y * n0.y + n0.z * n0.z);
      glm::dvec3 r = i;
      if (len > 0) {
        const glm::dvec3 n = n0 / len;
        r = i - 2 * (n.x * i.x + n.y * i.y + n.z * i.z) * n;
      }
      for (int k = 0; k < 3; ++k) e.push_back({name(c) + "[" + std::to_string(k) + "]", r[k]});
    }
    return e;
  }());
  return values_check(
      check_header("06.6", points, "reflect_direction: R = I - 2 (N.I) N, unnormalised and zero normals"),
      GFXLAB_RUNS([=] {
        Values out;
        for (const auto& c : cases) {
          const glm::vec3 r = reflect_direction(c.first, c.second);
          for (int k = 0; k < 3; ++k) out.push_back({name(c) + "[" + std::to_string(k) + "]", r[k]});
        }
        return out;
      }),
      expected, 1e-5);
}

Check cube_check(double points) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<glm::vec3> directions = {
      {1, 0.2f, -0.4f},   {-2, 0.5f, 0.5f}, {0.1f, 3, -0.2f}, {0.3f, -1, 0.6f}, {-0.25f, 0.5f, 1},
      {0.5f, -0.25f, -1}, {1, 1, 0},        {0, -1, -1},      {0, 0, 0},        {nan, 1, 0}};
  Values expected = GFXLAB_EXPECTS([&] {
    Values e;
    for (glm::vec3 r : directions) {
      const float ax = std::abs(r.x), ay = std::abs(r.y), az = std::abs(r.z);
      double face = 0, sc = 0, tc = 0, ma = 0;
      if (std::isnan(r.x) || (ax == 0 && ay == 0 && az == 0)) {
        face = 0, sc = 0, tc = 0, ma = 1;
      } else if (ax >= ay && ax >= az) {
        face = r.x >= 0 ? 0 : 1, sc = r.x >= 0 ? -r.z : r.z, tc = -r.y, ma = ax;
      } else if (ay >= az) {
        face = r.y >= 0 ? 2 : 3, sc = r.x, tc = r.y >= 0 ? r.z : -r.z, ma = ay;
      } else {
        face = r.z >= 0 ? 4 : 5, sc = r.z >= 0 ? r.x : -r.x, tc = -r.y, ma = az;
      }
      const std::string at = "cube_coordinate" + vec_text(r);
      e.push_back({at + ".face", face});
      e.push_back({at + ".s", 0.5 * (sc / ma + 1)});
      e.push_back({at + ".t", 0.5 * (tc / ma + 1)});
    }
    return e;
  }());
  return values_check(
      check_header("06.6", points, "cube_coordinate: major axis, sc/tc/ma per face, ties, zero and NaN"),
      GFXLAB_RUNS([=] {
        Values out;
        for (glm::vec3 r : directions) {
          const CubeCoordinate c = cube_coordinate(r);
          const std::string at = "cube_coordinate" + vec_text(r);
          out.push_back({at + ".face", c.face});
          out.push_back({at + ".s", c.s});
          out.push_back({at + ".t", c.t});
        }
        return out;
      }),
      expected, 1e-6);
}

Check sample_cube_check(double points) {
  std::array<Image, 6> faces;
  for (int f = 0; f < 6; ++f) {
    faces[static_cast<std::size_t>(f)] = Image(2, 2);
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i)
        faces[static_cast<std::size_t>(f)].at(i, j) =
            Color(static_cast<float>(f) / 5.0f, static_cast<float>(i), static_cast<float>(j), 1);
  }
  const std::vector<glm::vec3> directions = {
      {1, 0, 0}, {-1, 0.9f, -0.9f}, {0.2f, 1, 0.7f}, {0, 0, -1}, {0.99f, -0.99f, 1}};
  Values expected = GFXLAB_EXPECTS([&] {
    Values e;
    for (glm::vec3 r : directions) {
      const float ax = std::abs(r.x), ay = std::abs(r.y), az = std::abs(r.z);
      int face = 0;
      double sc = 0, tc = 0, ma = 0;
      if (ax >= ay && ax >= az)
        face = r.x >= 0 ? 0 : 1, sc = r.x >= 0 ? -r.z : r.z, tc = -r.y, ma = ax;
      else if (ay >= az)
        face = r.y >= 0 ? 2 : 3, sc = r.x, tc = r.y >= 0 ? r.z : -r.z, ma = ay;
      else
        face = r.z >= 0 ? 4 : 5, sc = r.z >= 0 ? r.x : -r.x, tc = -r.y, ma = az;
      const double s = 0.5 * (sc / ma + 1), t = 0.5 * (tc / ma + 1);
      // Bilinear on a 2 x 2 face, clamped: the weights are the clamped distances from the texel centres.
      const double a = std::clamp(2 * s - 0.5, 0.0, 1.0), b = std::clamp(2 * t - 0.5, 0.0, 1.0);
      add_color(e, "sample_cube" + vec_text(r),
                Color(static_cast<float>(face) / 5.0f, static_cast<float>(a), static_cast<float>(b), 1));
    }
    return e;
  }());
  return values_check(
      check_header("06.6", points, "sample_cube: the face's texels, bilinear, clamped to the face's edge"),
      GFXLAB_RUNS([=] {
        Values out;
        for (glm::vec3 r : directions) add_color(out, "sample_cube" + vec_text(r), sample_cube(faces, r));
        return out;
      }),
      expected, 1e-4);
}

/// Module 06's image checks, each version against its golden.
ImageCheckTable image_table(const std::string& folder) {
  return {scenes_folder(folder),
          {1, 0.001},
          {2, 0.01},
          {
              {"06.1",
               4,
               "projections: planar, cylindrical, spherical, atlas (cpu)",
               "cpu",
               "projections",
               {"filter=bilinear"},
               "projections-cpu-bilinear"},
              {"06.1",
               3,
               "projections in texturing.frag (gl)",
               "gl",
               "projections",
               {"filter=bilinear"},
               "projections-gl-bilinear"},
              {"06.1",
               3,
               "grazing checkerboard, bilinear, the GLSL lookup (gl)",
               "gl",
               "grazing_checker_plane",
               {"filter=bilinear"},
               "grazing-gl-bilinear"},
              {"06.2",
               2,
               "perspective quad, perspective-correct uv (cpu)",
               "cpu",
               "perspective_quad",
               {"interpolation=perspective"},
               "perspective_quad-cpu-perspective"},
              {"06.2",
               2,
               "perspective quad, screen-space uv (cpu)",
               "cpu",
               "perspective_quad",
               {"interpolation=screen"},
               "perspective_quad-cpu-screen"},
              {"06.2",
               2,
               "perspective quad, noperspective uv in GLSL (gl)",
               "gl",
               "perspective_quad",
               {"interpolation=screen"},
               "perspective_quad-gl-screen"},
              {"06.3",
               2,
               "wrap modes scene, repeat (cpu)",
               "cpu",
               "wrap_modes",
               {"wrap=repeat"},
               "wrap_modes-cpu-repeat"},
              {"06.3",
               1,
               "wrap modes scene, clamp_to_edge (cpu)",
               "cpu",
               "wrap_modes",
               {"wrap=clamp_to_edge"},
               "wrap_modes-cpu-clamp_to_edge"},
              {"06.3",
               1,
               "wrap modes scene, mirrored_repeat (cpu)",
               "cpu",
               "wrap_modes",
               {"wrap=mirrored_repeat"},
               "wrap_modes-cpu-mirrored_repeat"},
              {"06.3",
               2,
               "grazing checkerboard, nearest (cpu)",
               "cpu",
               "grazing_checker_plane",
               {"filter=nearest"},
               "grazing-cpu-nearest"},
              {"06.3",
               2,
               "grazing checkerboard, bilinear (cpu)",
               "cpu",
               "grazing_checker_plane",
               {"filter=bilinear"},
               "grazing-cpu-bilinear"},
              {"06.4",
               3,
               "grazing checkerboard, trilinear with your pyramid uploaded (gl)",
               "gl",
               "grazing_checker_plane",
               {"filter=trilinear"},
               "grazing-gl-trilinear"},
              {"06.5",
               6,
               "grazing checkerboard, trilinear (cpu)",
               "cpu",
               "grazing_checker_plane",
               {"filter=trilinear"},
               "grazing-cpu-trilinear"},
              {"06.6",
               3,
               "environment: reflective sphere in a sky cube map (cpu)",
               "cpu",
               "environment",
               {"filter=bilinear"},
               "environment-cpu"},
              {"06.6",
               2,
               "environment: the reflection lookup in GLSL (gl)",
               "gl",
               "environment",
               {"filter=bilinear"},
               "environment-gl"},
          }};
}

}  // namespace

std::vector<Check> texturing_checks(const ModuleName& name) {
  std::vector<Check> checks;

  // 06.1 Projections and the atlas; the GLSL lookup.
  checks.push_back(projection_check(7));
  checks.push_back(atlas_check(3));

  // 06.2 Perspective-correct and screen-space uv.
  checks.push_back(interpolation_check(4));

  // 06.3 Wrap modes and sampling.
  checks.push_back(wrap_check(5));
  checks.push_back(sampling_check(3, false));
  checks.push_back(sampling_check(4, true));

  // 06.4 The pyramid.
  checks.push_back(pyramid_check(4,
                                 "build_pyramid: level count and GL's sizes (64x64, 1x1, 1x7, 3x5, 100x37)",
                                 {{64, 64}, {1, 1}, {1, 7}, {3, 5}, {100, 37}}, false));
  checks.push_back(pyramid_check(4, "build_pyramid: 2x2 box texels (8x4, 2x2)", {{8, 4}, {2, 2}}, true));
  checks.push_back(pyramid_check(4, "build_pyramid: odd sizes, 3-tap box texels (3x5, 7x2, 1x3)",
                                 {{3, 5}, {7, 2}, {1, 3}}, true));

  // 06.5 Level of detail and trilinear filtering.
  checks.push_back(lod_check(7));
  checks.push_back(trilinear_check(7));

  // 06.6 Environment mapping.
  checks.push_back(reflect_check(3));
  checks.push_back(cube_check(5));
  checks.push_back(sample_cube_check(2));
  append(checks, image_checks(image_table(name.folder())));
  return in_task_order(std::move(checks));
}

}  // namespace gfxlab
