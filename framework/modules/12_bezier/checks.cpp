// Module 12's graded checks: which task each tests, its points, what it runs (GFXLAB_RUNS: the
// check runner's side) and what it expects (GFXLAB_EXPECTS: the grader's side); see module_api/check.h.
//
// The grader never links student code, so what it expects comes from the references (truth.h):
// de Casteljau in long double, the flattening and tessellation rules written again from the
// contract, arc length by adaptive quadrature. The checks that a shortcut cannot pass:
//  - degree 30 to 1e-12: the power basis (Horner) is off by 1e-8 there (README's table);
//  - the adaptive flattening's points are compared with the subdivided control polygons' end
//    points, one by one and in number: sampling the curve densely gives other points and more;
//  - the adaptive tessellation's triangles are compared with the rule's, as a set in (u, v): a
//    uniform grid at the finest rate is crack-free too, but not these triangles;
//  - the derivatives to 1e-12: finite differences are off by 1e-6;
//  - the hidden cases are other seeds of the same generators: a copied table of answers fails them.
#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include <glm/geometric.hpp>

#include "contracts/bezier.h"
#include "module_api/check_kinds.h"
#include "module_api/module.h"
#include "modules/12_bezier/cases.h"
#include "modules/12_bezier/gl.h"
#if !defined(GFXLAB_CHECK_RUNNER)
#include "modules/12_bezier/truth.h"
#endif

namespace gfxlab::bezier {

namespace {

using Values = NamedValues;

/// Double against long double: a few units in the last place of the largest coordinate.
constexpr ValueTolerance kClose{1e-12, 1e-12};
constexpr ValueTolerance kExact{0.0, 0.0};
/// The GL version computes in float: 3e-6 of the unit-sized vase (measured: README).
constexpr ValueTolerance kGlPositions{3e-6, 3e-6};
constexpr ValueTolerance kGlNormals{2e-5, 0.0};

std::string at(const std::string& name, std::size_t i) {
  return name + "[" + std::to_string(i) + "]";
}

void add_vec(Values& out, const std::string& name, const Vec3& v) {
  out.push_back({name + ".x", v.x});
  out.push_back({name + ".y", v.y});
  out.push_back({name + ".z", v.z});
}

void add_polygon(Values& out, const std::string& name, const ControlPolygon& p) {
  out.push_back({name + " points", static_cast<double>(p.size())});
  for (std::size_t i = 0; i < p.size(); ++i) add_vec(out, at(name, i), p[i]);
}

/// A polygon scaled so its largest coordinate is 1: what a relative tolerance needs for huge and tiny ones.
ControlPolygon normalised(ControlPolygon p, double scale) {
  for (Vec3& q : p) q /= scale;
  return p;
}

// ---- 12.1: curves -------------------------------------------------------------------------------

const double kTs[] = {0.0, 1.0 / 3.0, 0.5, 0.8125, 1.0};

Values points_of(const ControlPolygon& control, double scale, bool reference) {
  Values out;
  for (const double t : kTs) {
    Vec3 p;
    if (reference) {
      GFXLAB_EXPECTS(p = reference_point(control, t));
    } else {
      GFXLAB_RUNS(p = de_casteljau(control, t));
    }
    add_vec(out, "C(" + std::to_string(t) + ")", p / scale);
  }
  return out;
}

Check points_check(const std::string& what, double points, ControlPolygon control, double scale,
                   Visibility visibility = Visibility::Visible) {
  return named_values_check(check_header("12.1", points, what, visibility),
                            GFXLAB_RUNS([control, scale] { return points_of(control, scale, false); }),
                            GFXLAB_EXPECTS(points_of(control, scale, true)), kClose);
}

/// Every degree 1 .. 30 at five t: the error a power-basis evaluation makes grows past 1e-8.
Values degrees_values(std::uint32_t seed, bool reference) {
  Values out;
  for (int n = 1; n <= kMaxDegree; ++n) {
    const ControlPolygon c = random_polygon(n, seed + static_cast<std::uint32_t>(n));
    for (const double t : {0.1, 0.37, 0.5, 0.77, 0.93}) {
      Vec3 p;
      if (reference) {
        GFXLAB_EXPECTS(p = reference_point(c, t));
      } else {
        GFXLAB_RUNS(p = de_casteljau(c, t));
      }
      add_vec(out, "degree " + std::to_string(n) + " C(" + std::to_string(t) + ")", p);
    }
  }
  return out;
}

/// Coordinates of twelve orders of magnitude, of both signs: P + t (Q - P) at t = 1 rounds away
/// from Q on them (Q - P is not exact), as the power basis does.
ControlPolygon mixed_magnitudes() {
  return {Vec3(221000.0, -255000.0, 796000.0),
          Vec3(274.0, -84.8, 0.00497),
          Vec3(0.000268, -69.6, 6.63),
          Vec3(790.0, -451000.0, -0.051),
          Vec3(-5720000.0, -1990000.0, 0.000535),
          Vec3(21.2, -6.72e-06, 8.5e-06)};
}

/// The end points, exactly: t = 0 and t = 1 are convex combinations with weight 1.
Values end_values(const ControlPolygon& c, bool expected) {
  Values out;
  Vec3 a = c.front(), b = c.back(), one = Vec3(0.0), none = Vec3(0.0);
  if (!expected) {
    GFXLAB_RUNS(a = de_casteljau(c, 0.0); b = de_casteljau(c, 1.0); one = de_casteljau({Vec3(3, -2, 7)}, 0.4);
                none = de_casteljau({}, 0.5));
  } else {
    one = Vec3(3, -2, 7);
  }
  add_vec(out, "C(0)", a);
  add_vec(out, "C(1)", b);
  add_vec(out, "degree 0: C(0.4)", one);
  add_vec(out, "empty: C(0.5)", none);
  return out;
}

Values hodograph_values(const ControlPolygon& c, bool reference) {
  Values out;
  ControlPolygon q;
  if (reference) {
    GFXLAB_EXPECTS(if (c.size() < 2) q = {Vec3(0.0)}; else {
      for (std::size_t i = 0; i + 1 < c.size(); ++i)
        q.push_back(static_cast<double>(c.size() - 1) * (c[i + 1] - c[i]));
    });
  } else {
    GFXLAB_RUNS(q = hodograph(c));
  }
  add_polygon(out, "Q", q);
  // The derivative it gives, C'(0.3) = Q(0.3), against the reference's derivative.
  Vec3 d(0.0);
  if (reference) {
    GFXLAB_EXPECTS(d = c.size() < 2 ? Vec3(0.0) : reference_derivative(c, 0.3));
  } else {
    GFXLAB_RUNS(d = de_casteljau(q, 0.3));
  }
  add_vec(out, "C'(0.3)", d);
  return out;
}

Values split_values(const ControlPolygon& c, double t, double scale, bool reference) {
  Split s;
  if (reference) {
    GFXLAB_EXPECTS(s = reference_split(c, t));
  } else {
    GFXLAB_RUNS(s = subdivide(c, t));
  }
  Values out;
  add_polygon(out, "left", normalised(s.left, scale));
  add_polygon(out, "right", normalised(s.right, scale));
  return out;
}

std::vector<Check> curve_checks() {
  std::vector<Check> checks;
  checks.push_back(points_check("de Casteljau: a cubic with a loop at t = 0, 1/3, 1/2, 0.8125, 1", 1.5,
                                loop_cubic(), 256));
  checks.push_back(points_check("de Casteljau: a degree-7 curve in 3D", 1.5, random_polygon(7, 3), 1));
  checks.push_back(
      named_values_check(check_header("12.1", 4, "de Casteljau: degrees 1 to 30 against exact arithmetic"),
                         GFXLAB_RUNS([] { return degrees_values(100, false); }),
                         GFXLAB_EXPECTS(degrees_values(100, true)), kClose));
  checks.push_back(named_values_check(
      check_header("12.1", 1, "t exactly 0 and 1 give the end points exactly; degree 0 and empty polygons"),
      GFXLAB_RUNS([] { return end_values(mixed_magnitudes(), false); }),
      GFXLAB_EXPECTS(end_values(mixed_magnitudes(), true)), kExact));
  for (const auto& [what, polygon] : std::vector<std::pair<std::string, ControlPolygon>>{
           {"the hodograph: a cubic", loop_cubic()},
           {"the hodograph: degree 12", random_polygon(12, 5)},
           {"the hodograph: a line and a point", {Vec3(1, 2, 3), Vec3(4, 0, -1)}},
           {"the hodograph of a point is zero", {Vec3(5, 5, 5)}}}) {
    const ControlPolygon c = polygon;
    checks.push_back(named_values_check(check_header("12.1", 0.75, what),
                                        GFXLAB_RUNS([c] { return hodograph_values(c, false); }),
                                        GFXLAB_EXPECTS(hodograph_values(c, true)), kClose));
  }
  const struct {
    const char* what;
    ControlPolygon control;
    double t, scale;
    Visibility visibility;
  } splits[] = {
      {"subdivide: a cubic at t = 1/2, both halves", loop_cubic(), 0.5, 256, Visibility::Visible},
      {"subdivide: degree 12 at t = 0.3", random_polygon(12, 8), 0.3, 1, Visibility::Visible},
      {"subdivide at t = 0 and t = 1: one half a point", random_polygon(5, 9), 0.0, 1, Visibility::Visible},
      {"subdivide: degree 30 at t = 0.7", random_polygon(30, 10), 0.7, 1, Visibility::Visible},
      {"subdivide: coordinates near 1e150", random_polygon(6, 11, 1e150), 0.45, 1e150, Visibility::Hidden},
      {"subdivide: coordinates near 1e-150", random_polygon(6, 12, 1e-150), 0.55, 1e-150, Visibility::Hidden},
  };
  for (const auto& s : splits) {
    const ControlPolygon c = s.control;
    const double t = s.t, scale = s.scale;
    checks.push_back(named_values_check(
        check_header("12.1", s.visibility == Visibility::Hidden ? 1 : 1.5, s.what, s.visibility),
        GFXLAB_RUNS([c, t, scale] { return split_values(c, t, scale, false); }),
        GFXLAB_EXPECTS(split_values(c, t, scale, true)), kClose));
  }
  checks.push_back(points_check("de Casteljau: coordinates near 1e200 and 1e-200", 1,
                                normalised(random_polygon(5, 13), 1e-200), 1e200, Visibility::Hidden));
  return checks;
}

// ---- 12.2: flattening ---------------------------------------------------------------------------

Values flatness_values(bool reference) {
  const std::vector<ControlPolygon> cases = {
      {Vec3(0, 0, 0), Vec3(5, 3, 0), Vec3(10, 0, 0)},
      {Vec3(0, 0, 0), Vec3(12, 1, 0), Vec3(10, 0, 0)},  // beyond the end: 2.236 to the segment, 1 to its line
      {Vec3(0, 0, 0), Vec3(3, 4, 0), Vec3(-1, 2, 0), Vec3(0, 0, 0)},  // closed: distance to P_0
      {Vec3(0, 0, 0), Vec3(1, 1, 1)},
      random_polygon(7, 30, 10),
      loop_cubic(),
  };
  Values out;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    double f = 0;
    if (reference) {
      GFXLAB_EXPECTS(f = reference_flatness(cases[i]));
    } else {
      GFXLAB_RUNS(f = flatness(cases[i]));
    }
    out.push_back({at("flatness", i), f});
  }
  return out;
}

/// The flattening's points themselves (up to 2,000; beyond, their count and weighted sums).
Values polyline_values(const std::vector<Vec3>& points, double scale) {
  Values out = {{"points", static_cast<double>(points.size())}};
  if (points.size() <= 2000) {
    for (std::size_t i = 0; i < points.size(); ++i) add_vec(out, at("point", i), points[i] / scale);
    return out;
  }
  Vec3 sum(0.0), weighted(0.0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    sum += points[i] / scale;
    weighted += static_cast<double>(i % 97 + 1) * points[i] / scale;
  }
  add_vec(out, "sum of points", sum);
  add_vec(out, "sum of points (weighted)", weighted);
  return out;
}

Check adaptive_check(const std::string& what, double points, ControlPolygon control, double tolerance,
                     double scale, Visibility visibility = Visibility::Visible) {
  return named_values_check(
      check_header("12.2", points, what, visibility), GFXLAB_RUNS([control, tolerance, scale] {
        return polyline_values(flatten_adaptive(control, tolerance), scale);
      }),
      GFXLAB_EXPECTS(polyline_values(reference_flatten_adaptive(control, tolerance).points, scale)),
      ValueTolerance{1e-11, 1e-11});
}

Values uniform_values(const ControlPolygon& control, int segments, bool reference) {
  std::vector<Vec3> points;
  if (reference) {
    GFXLAB_EXPECTS(const int k = std::max(segments, 1);
                   for (int i = 0; i <= k; ++i) points.push_back(reference_point(control, double(i) / k)));
  } else {
    GFXLAB_RUNS(points = flatten_uniform(control, segments));
  }
  return polyline_values(points, 256);
}

std::vector<Check> flattening_checks() {
  std::vector<Check> checks;
  checks.push_back(named_values_check(
      check_header("12.2", 3, "flatness: the distance to the chord segment (not its line), closed polygons"),
      GFXLAB_RUNS([] { return flatness_values(false); }), GFXLAB_EXPECTS(flatness_values(true)), kClose));
  checks.push_back(adaptive_check("adaptive flattening: a loop, exactly the subdivided end points", 3,
                                  loop_cubic(), 0.3, 256));
  checks.push_back(adaptive_check("adaptive flattening: a cusp", 3, cusp_cubic(), 0.07, 256));
  checks.push_back(
      adaptive_check("adaptive flattening: an S curve at a coarse tolerance", 2, s_cubic(), 2.1, 256));
  checks.push_back(
      adaptive_check("adaptive flattening: degree 30", 2, random_polygon(30, 40, 100, true), 0.05, 100));
  checks.push_back(
      adaptive_check("adaptive flattening: tolerance 0 splits to the depth limit (65,537 points)", 2,
                     loop_cubic(), 0.0, 256));
  checks.push_back(adaptive_check("adaptive flattening: a 3D curve", 1, random_polygon(9, 41, 50), 0.013, 50,
                                  Visibility::Hidden));
  checks.push_back(adaptive_check("adaptive flattening: every control point the same", 1,
                                  ControlPolygon(5, Vec3(7, 7, 0)), 0.1, 7, Visibility::Hidden));
  checks.push_back(
      named_values_check(check_header("12.2", 2, "uniform flattening: 7 segments of a degree-5 curve"),
                         GFXLAB_RUNS([] { return uniform_values(random_polygon(5, 42, 200), 7, false); }),
                         GFXLAB_EXPECTS(uniform_values(random_polygon(5, 42, 200), 7, true)), kClose));
  checks.push_back(named_values_check(check_header("12.2", 1, "uniform flattening: 0 segments count as 1"),
                                      GFXLAB_RUNS([] { return uniform_values(loop_cubic(), 0, false); }),
                                      GFXLAB_EXPECTS(uniform_values(loop_cubic(), 0, true)), kClose));
  return checks;
}

// ---- 12.3: patches ------------------------------------------------------------------------------

const Vec2 kUvs[] = {{0, 0}, {1, 1}, {0.3, 0.7}, {0.5, 0.5}, {1, 0.25}, {0.9, 0.05}};

Values frame_values(const Patch& patch, bool reference, bool derivatives, bool normals) {
  Values out;
  for (const Vec2& uv : kUvs) {
    PatchFrame f;
    if (reference) {
      GFXLAB_EXPECTS(f = reference_patch_frame(patch, uv.x, uv.y));
    } else if (!derivatives && !normals) {
      GFXLAB_RUNS(f.position = patch_point(patch, uv.x, uv.y));
    } else {
      GFXLAB_RUNS(f = patch_frame(patch, uv.x, uv.y));
    }
    const std::string name = "S(" + std::to_string(uv.x) + ", " + std::to_string(uv.y) + ")";
    if (!derivatives && !normals) add_vec(out, name, f.position);
    if (derivatives) {
      add_vec(out, "du at " + name, f.du);
      add_vec(out, "dv at " + name, f.dv);
    }
    if (normals) add_vec(out, "normal at " + name, f.normal);
  }
  return out;
}

Check frame_check(const std::string& what, double points, Patch patch, bool derivatives, bool normals,
                  Visibility visibility = Visibility::Visible) {
  return named_values_check(
      check_header("12.3", points, what, visibility),
      GFXLAB_RUNS([patch, derivatives, normals] { return frame_values(patch, false, derivatives, normals); }),
      GFXLAB_EXPECTS(frame_values(patch, true, derivatives, normals)), kClose);
}

/// The saddle's normals against the analytic ones (not a reference's: the surface is known).
Values saddle_values(bool expected) {
  Values out;
  for (const Vec2& uv : kUvs) {
    Vec3 n = saddle_normal(uv.x, uv.y);
    if (!expected) GFXLAB_RUNS(n = patch_frame(saddle_patch(), uv.x, uv.y).normal);
    add_vec(out, "normal at (" + std::to_string(uv.x) + ", " + std::to_string(uv.y) + ")", n);
  }
  return out;
}

/// At the vase's collapsed edges (its bottom's and top's centres) and on the point patch: the
/// fallback's normal (that it is the limit of the normals just inside is a test's:
/// BezierPatches.TheFallbackIsTheLimitOfTheNormalsInside).
Values degenerate_values(bool reference) {
  const std::vector<Patch> vase = vase_patches();
  const struct {
    std::size_t patch;
    Vec2 uv;
  } places[] = {
      {0, {0.0, 0.0}}, {1, {0.6, 0.0}}, {vase.size() - 1, {0.3, 1.0}}, {vase.size() - 2, {1.0, 1.0}}};
  Values out;
  for (const auto& place : places) {
    PatchFrame f;
    if (reference) {
      GFXLAB_EXPECTS(f = reference_patch_frame(vase[place.patch], place.uv.x, place.uv.y));
    } else {
      GFXLAB_RUNS(f = patch_frame(vase[place.patch], place.uv.x, place.uv.y));
    }
    add_vec(out,
            "vase patch " + std::to_string(place.patch) + " normal at (" + std::to_string(place.uv.x) + ", " +
                std::to_string(place.uv.y) + ")",
            f.normal);
  }
  Vec3 none(0.0);
  if (!reference) GFXLAB_RUNS(none = patch_frame(point_patch(), 0.5, 0.5).normal);
  add_vec(out, "a patch that is a point: normal", none);
  return out;
}

std::vector<Check> patch_checks() {
  std::vector<Check> checks;
  checks.push_back(frame_check("patch point: a bicubic patch", 2, random_patch(3, 3, 1), false, false));
  checks.push_back(frame_check("patch point: a 2 x 5 patch", 2, random_patch(2, 5, 2), false, false));
  checks.push_back(
      frame_check("partial derivatives du and dv: bicubic", 2, random_patch(3, 3, 3), true, false));
  checks.push_back(frame_check("partial derivatives: a 4 x 1 patch", 1, random_patch(4, 1, 4), true, false));
  checks.push_back(named_values_check(
      check_header("12.3", 2, "normals of the saddle z = x y against the analytic ones"),
      GFXLAB_RUNS([] { return saddle_values(false); }), GFXLAB_EXPECTS(saddle_values(true)), kClose));
  checks.push_back(frame_check("normals: a 3 x 3 patch", 1, random_patch(3, 3, 5), false, true));
  checks.push_back(named_values_check(
      check_header("12.3", 4,
                   "degenerate corners: the vase's bottom and top centres, a patch that is a point"),
      GFXLAB_RUNS([] { return degenerate_values(false); }), GFXLAB_EXPECTS(degenerate_values(true)), kClose));
  checks.push_back(frame_check("normals and derivatives: a 6 x 6 patch", 1, random_patch(6, 6, 6), true, true,
                               Visibility::Hidden));
  return checks;
}

// ---- 12.4: tessellation -------------------------------------------------------------------------

Values uniform_mesh_values(const PatchMesh& mesh) {
  Values out = {{"vertices", static_cast<double>(mesh.uvs.size())},
                {"triangles", static_cast<double>(mesh.triangles.size())}};
  for (std::size_t v = 0; v < mesh.uvs.size() && v < mesh.positions.size() && v < mesh.normals.size(); ++v) {
    out.push_back({at("uv", v) + ".u", mesh.uvs[v].x});
    out.push_back({at("uv", v) + ".v", mesh.uvs[v].y});
    add_vec(out, at("position", v), mesh.positions[v]);
    add_vec(out, at("normal", v), mesh.normals[v]);
  }
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (std::size_t k = 0; k < 3; ++k)
      out.push_back({at(at("triangle", t), k), double(mesh.triangles[t][k])});
  return out;
}

Values rate_values(bool reference) {
  const std::vector<std::pair<ControlPolygon, double>> cases = {
      {loop_cubic(), 0.3},
      {{Vec3(3, 4, 5), Vec3(0, 0, 2), Vec3(-1, 1, 1), Vec3(2, 2, 2)}, 0.01},
      {{Vec3(2, 2, 2), Vec3(-1, 1, 1), Vec3(0, 0, 2), Vec3(3, 4, 5)}, 0.01},  // the same reversed
      {{Vec3(0, 0, 0), Vec3(10, 10, 10)}, 0.001},                             // a line: 1
      {random_polygon(8, 50), 0.0},                                           // tolerance 0: kMaxRate
      {random_polygon(5, 51), 1e-7},                                          // past kMaxRate
      {random_polygon(3, 52), 0.02},
  };
  Values out;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    int r = 0;
    if (reference) {
      GFXLAB_EXPECTS(r = reference_edge_rate(cases[i].first, cases[i].second));
    } else {
      GFXLAB_RUNS(r = edge_rate(cases[i].first, cases[i].second));
    }
    out.push_back({at("rate", i), double(r)});
  }
  return out;
}

/// The triangles' corners in canonical order: (u, v) and position each (up to 200 triangles; beyond,
/// their count and weighted sums, so that a tessellation far too fine still reads as a count).
Values adaptive_values(const std::vector<Corners>& triangles, std::size_t repeated) {
  Values out = {{"triangles", static_cast<double>(triangles.size())},
                {"vertices repeated", double(repeated)}};
  if (triangles.size() > 200) {
    Vec2 uv(0.0);
    Vec3 position(0.0);
    for (std::size_t t = 0; t < triangles.size(); ++t)
      for (std::size_t k = 0; k < 3; ++k) {
        const double w = static_cast<double>((t % 97 + 1) * (k + 1));
        uv += w * triangles[t][k].uv;
        position += w * triangles[t][k].position;
      }
    out.push_back({"sum of corners' u (weighted)", uv.x});
    out.push_back({"sum of corners' v (weighted)", uv.y});
    add_vec(out, "sum of corners' positions (weighted)", position);
    return out;
  }
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (std::size_t k = 0; k < 3; ++k) {
      const std::string name = at(at("triangle", t), k);
      out.push_back({name + ".u", triangles[t][k].uv.x});
      out.push_back({name + ".v", triangles[t][k].uv.y});
      add_vec(out, name + " position", triangles[t][k].position);
    }
  return out;
}

Check adaptive_mesh_check(const std::string& what, double points, Patch patch, double tolerance,
                          Visibility visibility = Visibility::Visible) {
  return named_values_check(
      check_header("12.4", points, what, visibility), GFXLAB_RUNS([patch, tolerance] {
        const PatchMesh mesh = tessellate_adaptive(patch, tolerance);
        return adaptive_values(canonical_triangles(mesh), repeated_vertices(mesh));
      }),
      GFXLAB_EXPECTS(adaptive_values(reference_adaptive_triangles(patch, tolerance), 0)), kClose);
}

/// The vase at a tolerance, every patch's adaptive tessellation: the edges that only one triangle
/// has, once positions are matched (within 1e-9), over all patches; the vase is closed, so 0. And
/// each patch's (u, v) area, 1 (no hole, no overlap inside a patch).
Values crack_values() {
  Values out;
  GFXLAB_RUNS({
    std::vector<Vec3> positions;
    std::vector<std::array<int, 3>> triangles;
    const std::vector<Patch> vase = vase_patches();
    for (std::size_t p = 0; p < vase.size(); ++p) {
      const PatchMesh mesh = tessellate_adaptive(vase[p], 0.004);
      out.push_back({at("uv area of patch", p), uv_area(mesh)});
      const int first = static_cast<int>(positions.size());
      positions.insert(positions.end(), mesh.positions.begin(), mesh.positions.end());
      for (const std::array<int, 3>& t : mesh.triangles)
        triangles.push_back({t[0] + first, t[1] + first, t[2] + first});
    }
    out.push_back(
        {"edges of one triangle only (cracks)", double(unmatched_edges(positions, triangles, 1e-9))});
  });
  GFXLAB_EXPECTS({
    for (std::size_t p = 0; p < vase_patches().size(); ++p) out.push_back({at("uv area of patch", p), 1.0});
    out.push_back({"edges of one triangle only (cracks)", 0.0});
  });
  return out;
}

std::vector<Check> tessellation_checks() {
  std::vector<Check> checks;
  checks.push_back(named_values_check(
      check_header("12.4", 3, "uniform tessellation at rate 3: vertices, numbering, triangles"),
      GFXLAB_RUNS([] { return uniform_mesh_values(tessellate_uniform(random_patch(3, 3, 60), 3)); }),
      GFXLAB_EXPECTS(uniform_mesh_values(reference_uniform(random_patch(3, 3, 60), 3))), kClose));
  checks.push_back(named_values_check(
      check_header("12.4", 1, "uniform tessellation: rate 0 counts as 1"),
      GFXLAB_RUNS([] { return uniform_mesh_values(tessellate_uniform(random_patch(2, 3, 61), 0)); }),
      GFXLAB_EXPECTS(uniform_mesh_values(reference_uniform(random_patch(2, 3, 61), 0))), kClose));
  checks.push_back(named_values_check(
      check_header("12.4", 3, "edge rates: the bound, a reversed edge, a line, the limits"),
      GFXLAB_RUNS([] { return rate_values(false); }), GFXLAB_EXPECTS(rate_values(true)), kExact));
  const std::vector<Patch> vase = vase_patches();
  checks.push_back(
      adaptive_mesh_check("adaptive tessellation: a vase patch, the stated triangles", 3, vase[5], 0.02));
  checks.push_back(adaptive_mesh_check("adaptive tessellation: a collapsed edge", 2, vase[0], 0.01));
  checks.push_back(adaptive_mesh_check("adaptive tessellation: four edges at four rates", 2,
                                       random_patch(3, 3, 62), 0.02));
  checks.push_back(adaptive_mesh_check("adaptive tessellation: a coarse tolerance (rate 1)", 1,
                                       saddle_patch(), 10.0, Visibility::Hidden));
  checks.push_back(named_values_check(
      check_header("12.4", 4, "no cracks: the vase's patches at their own rates"),
      GFXLAB_RUNS([] { return crack_values(); }), GFXLAB_EXPECTS(crack_values()), ValueTolerance{1e-9, 0}));
  return checks;
}

// ---- 12.5: the GL version -----------------------------------------------------------------------

/// The vase's patches on a uniform grid at rate 4: what the student's bezier_patch.vert computed.
Values gl_values(const std::vector<Patch>& patches, const std::vector<Vec3>& positions,
                 const std::vector<Vec3>& normals, bool want_normals, bool want_positions) {
  Values out;
  std::size_t k = 0;
  for (std::size_t p = 0; p < patches.size(); ++p)
    for (int i = 0; i <= 4; ++i)
      for (int j = 0; j <= 4; ++j, ++k) {
        const std::string name =
            "patch " + std::to_string(p) + " (" + std::to_string(i) + "/4, " + std::to_string(j) + "/4)";
        if (want_positions)
          add_vec(out, name + " position", k < positions.size() ? positions[k] : Vec3(1e300));
        if (want_normals) add_vec(out, name + " normal", k < normals.size() ? normals[k] : Vec3(1e300));
      }
  return out;
}

Check gl_check(const std::string& what, double points, [[maybe_unused]] const std::string& module_folder,
               bool normals, Visibility visibility = Visibility::Visible) {
  return named_values_check(check_header("12.5", points, what, visibility), "gl",
                            GFXLAB_RUNS([module_folder, normals](ProduceContext& context) {
                              const std::vector<Patch> vase = vase_patches();
                              const GpuPatches gpu = gpu_patches(vase);
                              const GpuFrames frames = evaluate_patches_gl(
                                  gpu, uniform_grid(gpu, std::vector<int>(vase.size(), 4)), context.gl(),
                                  module_folder);
                              std::vector<Vec3> positions(frames.positions.begin(), frames.positions.end()),
                                  normal_list(frames.normals.begin(), frames.normals.end());
                              return gl_values(vase, positions, normal_list, normals, !normals);
                            }),
                            GFXLAB_EXPECTS([normals] {
                              const std::vector<Patch> vase = vase_patches();
                              std::vector<Vec3> positions, normal_list;
                              for (const Patch& p : vase)
                                for (int i = 0; i <= 4; ++i)
                                  for (int j = 0; j <= 4; ++j) {
                                    const PatchFrame f = reference_patch_frame(p, i / 4.0, j / 4.0);
                                    positions.push_back(f.position);
                                    normal_list.push_back(f.normal);
                                  }
                              return gl_values(vase, positions, normal_list, normals, !normals);
                            }()),
                            normals ? kGlNormals : kGlPositions);
}

std::vector<Check> gl_checks(const std::string& folder) {
  return {gl_check("GL version: the vase's positions within 3e-6 of exact", 5, folder, false),
          gl_check("GL version: the vase's normals, its collapsed edges too, within 2e-5", 6, folder, true)};
}

// ---- 12.6: point clouds -------------------------------------------------------------------------

Values arc_values(const ControlPolygon& c, int count, bool reference) {
  std::vector<double> t;
  if (reference) {
    GFXLAB_EXPECTS(t = reference_arc_length_parameters(c, count));
  } else {
    GFXLAB_RUNS(t = arc_length_parameters(c, count));
  }
  Values out = {{"count", double(t.size())}};
  for (std::size_t k = 0; k < t.size(); ++k) out.push_back({at("t", k), t[k]});
  return out;
}

Check arc_check(const std::string& what, double points, ControlPolygon c, int count,
                Visibility visibility = Visibility::Visible) {
  return named_values_check(check_header("12.6", points, what, visibility),
                            GFXLAB_RUNS([c, count] { return arc_values(c, count, false); }),
                            GFXLAB_EXPECTS(arc_values(c, count, true)), ValueTolerance{1e-7, 0});
}

std::vector<Check> point_cloud_checks() {
  return {arc_check("arc length: 12 points on an S curve, equally spaced along it", 3, s_cubic(), 12),
          arc_check("arc length: 20 points on a degree-9 curve in 3D", 3, random_polygon(9, 70), 20),
          arc_check("arc length: a cusp (speed zero at t = 1/2)", 2, cusp_cubic(), 9),
          arc_check("arc length: a curve of zero length gives the uniform parameters", 1,
                    ControlPolygon(4, Vec3(1, 2, 3)), 5),
          arc_check("arc length: count 1 gives {0}", 0.5, loop_cubic(), 1),
          arc_check("arc length: a loop, 33 points", 0.5, loop_cubic(), 33, Visibility::Hidden)};
}

// ---- images -------------------------------------------------------------------------------------

ImageCheckTable image_table(const std::string& folder) {
  return {scenes_folder(folder),
          {2, 0.002},
          {2, 0.004},
          {
              {"12.4", 1, "the vase, adaptive, lit by your 05 (cpu)", "cpu", "vase", {}, "vase-cpu"},
              {"12.5", 2, "the vase (gl)", "gl", "vase", {"method=uniform", "rate=8"}, "vase-gl"},
              {"12.5",
               2,
               "four patches, one 2 x 3, meeting without cracks (gl)",
               "gl",
               "patch_grid",
               {"method=uniform", "rate=6"},
               "patch_grid-gl"},
          }};
}

std::vector<Check> all_checks(const std::string& folder) {
  std::vector<Check> checks = curve_checks();
  append(checks, flattening_checks());
  append(checks, patch_checks());
  append(checks, tessellation_checks());
  append(checks, gl_checks(folder));
  append(checks, point_cloud_checks());
  append(checks, image_checks(image_table(folder)));
  return in_task_order(std::move(checks));
}

}  // namespace

}  // namespace gfxlab::bezier

namespace gfxlab {

std::vector<Check> bezier_checks(const ModuleName& name) {
  return bezier::all_checks(name.folder());
}

}  // namespace gfxlab
