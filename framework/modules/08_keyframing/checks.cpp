// Module 08's graded checks: which task each tests, its points, what it runs (GFXLAB_RUNS: the
// check runner's side) and what it expects (GFXLAB_EXPECTS: the grader's side); see module_api/check.h.

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>

#include "contracts/keyframing.h"
#include "core/paths.h"
#include "module_api/check_kinds.h"
#include "module_api/module.h"
#include "modules/08_keyframing/scene.h"
#include "scene/objects.h"
#include "scene/scene.h"
#if defined(GFXLAB_CHECK_RUNNER)
#include "module_api/gl_session.h"
#include "modules/08_keyframing/pipeline.h"
#else
#include "modules/08_keyframing/truth.h"
#endif

namespace gfxlab {

namespace {

using namespace keyframing;
using Values = NamedValues;

constexpr double kAbsolute = 1e-5, kRelative = 1e-4;  // float results against the double reference
constexpr double kGlAbsolute = 1e-4,
                 kGlRelative = 1e-4;  // the GL pose pass (GPU float, approximate sin/acos)
const float kNan = std::numeric_limits<float>::quiet_NaN();

Check values_check(const CheckHeader& h, std::function<Values()> compute, Values expected) {
  return named_values_check(h, std::move(compute), std::move(expected), ValueTolerance{kAbsolute, kRelative});
}

std::string text(double x) {
  if (std::isnan(x)) return "NaN";
  std::ostringstream s;
  s.precision(7);
  s << x;
  return s.str();
}

std::string text(glm::vec4 v) {
  return "(" + text(v.x) + ", " + text(v.y) + ", " + text(v.z) + ", " + text(v.w) + ")";
}

void put(Values& out, const std::string& name, glm::dvec4 v) {
  static const char* const axis[] = {".x", ".y", ".z", ".w"};
  for (int k = 0; k < 4; ++k) out.push_back({name + axis[k], v[k]});
}

void put(Values& out, const std::string& name, glm::dvec3 v) {
  static const char* const axis[] = {".x", ".y", ".z"};
  for (int k = 0; k < 3; ++k) out.push_back({name + axis[k], v[k]});
}

void put(Values& out, const std::string& name, const glm::dmat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      out.push_back({name + "[" + std::to_string(c) + "][" + std::to_string(r) + "]", m[c][r]});
}

void put(Values& out, const std::string& name, const glm::dmat3& m) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      out.push_back({name + "[" + std::to_string(c) + "][" + std::to_string(r) + "]", m[c][r]});
}

// ---- 08.1 -------------------------------------------------------------------------------------------

struct IntervalCase {
  std::vector<float> times;
  float t = 0;
};

Check interval_check(double points, const std::string& what, const std::vector<IntervalCase>& cases) {
  const auto name = [](std::size_t i, const IntervalCase& c) {
    return "find_key_interval(case " + std::to_string(i) + ": " + std::to_string(c.times.size()) +
           " keys from " + text(c.times.front()) + " to " + text(c.times.back()) + ", t = " + text(c.t) + ")";
  };
  Values expected;
  GFXLAB_EXPECTS({
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const ReferenceInterval r = reference_key_interval(cases[i].times, static_cast<double>(cases[i].t));
      expected.push_back({name(i, cases[i]) + ".index", static_cast<double>(r.index)});
      expected.push_back({name(i, cases[i]) + ".u", r.u});
    }
  });
  return values_check(check_header("08.1", points, what), GFXLAB_RUNS([cases, name] {
                        Values out;
                        for (std::size_t i = 0; i < cases.size(); ++i) {
                          const KeyInterval k = find_key_interval(cases[i].times, cases[i].t);
                          out.push_back({name(i, cases[i]) + ".index", static_cast<double>(k.index)});
                          out.push_back({name(i, cases[i]) + ".u", static_cast<double>(k.u)});
                        }
                        return out;
                      }),
                      expected);
}

std::vector<IntervalCase> small_interval_cases() {
  const std::vector<float> keys = {0.0f, 0.5f, 1.0f, 2.5f, 4.0f};
  std::vector<IntervalCase> cases;
  for (float t : {-3.0f, 0.0f, 0.25f, 0.5f, 0.75f, 1.0f, 2.0f, 2.5f, 3.999f, 4.0f, 7.0f, 1e9f, -1e9f, kNan})
    cases.push_back({keys, t});
  cases.push_back({{2.0f}, 1.0f});
  cases.push_back({{2.0f}, 5.0f});
  cases.push_back({{-1.0f, 3.0f}, 0.0f});
  cases.push_back({{-1.0f, 3.0f}, 3.0f});
  return cases;
}

std::vector<IntervalCase> large_interval_cases() {
  std::vector<float> keys;
  float t = -5;
  for (int i = 0; i < 1000; ++i) {
    keys.push_back(t);
    t += 0.001f + 0.05f * static_cast<float>((i * 7919) % 13) * static_cast<float>((i % 3) == 0 ? 10 : 1);
  }
  std::vector<IntervalCase> cases;
  for (int q = 0; q < 200; ++q) {
    const float x = keys.front() + (keys.back() - keys.front()) * static_cast<float>((q * 37) % 200) / 199.0f;
    cases.push_back({keys, q % 10 == 0 ? keys[static_cast<std::size_t>(q * 4)] : x});
  }
  return cases;
}

// ---- 08.2 / 08.3 / 08.5 ------------------------------------------------------------------------------

const glm::vec4 kA(0.5f, -1.0f, 2.0f, 0.25f), kB(1.5f, 3.0f, -2.0f, 1.0f);

Check step_check(double points) {
  const std::vector<float> us = {0.0f, 0.5f, 0.999f, 1.0f};
  Values expected;
  GFXLAB_EXPECTS({
    for (float u : us)
      put(expected, "interpolate_step(a, b, u = " + text(u) + ")", glm::dvec4(u < 1 ? kA : kB));
  });
  return values_check(
      check_header("08.2", points, "interpolate_step: a before the end of the interval, b at u = 1"),
      GFXLAB_RUNS([us] {
        Values out;
        for (float u : us)
          put(out, "interpolate_step(a, b, u = " + text(u) + ")", glm::dvec4(interpolate_step(kA, kB, u)));
        return out;
      }),
      expected);
}

Check linear_check(double points) {
  const std::vector<float> us = {0.0f, 0.25f, 0.5f, 0.8f, 1.0f};
  const glm::vec4 big_a(1e6f, -3e5f, 7.0f, 0.0f), big_b(1e6f + 64.0f, 2e5f, 7.0f, 1.0f);
  Values expected;
  GFXLAB_EXPECTS({
    for (float u : us) {
      const double d = u;
      put(expected, "interpolate_linear(a, b, u = " + text(u) + ")",
          (1 - d) * glm::dvec4(kA) + d * glm::dvec4(kB));
      put(expected, "interpolate_linear(big a, big b, u = " + text(u) + ")",
          (1 - d) * glm::dvec4(big_a) + d * glm::dvec4(big_b));
    }
  });
  return values_check(
      check_header("08.2", points, "interpolate_linear: (1 - u) a + u b, exact ends, large values"),
      GFXLAB_RUNS([us, big_a, big_b] {
        Values out;
        for (float u : us) {
          put(out, "interpolate_linear(a, b, u = " + text(u) + ")",
              glm::dvec4(interpolate_linear(kA, kB, u)));
          put(out, "interpolate_linear(big a, big b, u = " + text(u) + ")",
              glm::dvec4(interpolate_linear(big_a, big_b, u)));
        }
        return out;
      }),
      expected);
}

Check hermite_check(double points) {
  const glm::vec4 m0(1.0f, 0.0f, -2.0f, 0.5f), m1(-0.5f, 2.0f, 1.0f, 0.0f);
  const std::vector<float> us = {0.0f, 0.3f, 0.5f, 0.9f, 1.0f};
  const std::vector<float> dts = {0.5f, 1.0f, 2.5f};
  Values expected;
  GFXLAB_EXPECTS({
    for (float u : us) {
      put(expected, "hermite(p0, m0, p1, m1, u = " + text(u) + ")",
          reference_hermite(glm::dvec4(kA), glm::dvec4(m0), glm::dvec4(kB), glm::dvec4(m1), u));
      for (float dt : dts)
        put(expected, "cubic_spline(p0, b0, p1, a1, dt = " + text(dt) + ", u = " + text(u) + ")",
            reference_hermite(glm::dvec4(kA), double{dt} * glm::dvec4(m0), glm::dvec4(kB),
                              double{dt} * glm::dvec4(m1), u));
    }
  });
  return values_check(
      check_header("08.3", points,
                   "hermite and cubic_spline (glTF CUBICSPLINE: tangents times the interval length)"),
      GFXLAB_RUNS([us, dts, m0, m1] {
        Values out;
        for (float u : us) {
          put(out, "hermite(p0, m0, p1, m1, u = " + text(u) + ")", glm::dvec4(hermite(kA, m0, kB, m1, u)));
          for (float dt : dts)
            put(out, "cubic_spline(p0, b0, p1, a1, dt = " + text(dt) + ", u = " + text(u) + ")",
                glm::dvec4(cubic_spline(kA, m0, kB, m1, dt, u)));
        }
        return out;
      }),
      expected);
}

struct CatmullCase {
  std::string label;
  glm::vec4 p0, p1, p2, p3;
};

std::vector<CatmullCase> catmull_cases() {
  return {
      {"evenly spaced", {0, 0, 0, 0}, {1, 1, 0, 0}, {2, 1, 0, 0}, {3, 0, 0, 0}},
      {"uneven spacing", {-1.8f, 0, 0, 0}, {-1.7f, 0.05f, 0, 0}, {1.2f, 0.2f, 0, 0}, {1.3f, 0, 0, 0}},
      {"long then short", {0, 0, 0, 0}, {3, 0, 0, 0}, {3.1f, 0.2f, 0, 0}, {3.2f, 0.1f, 1, 0}},
      {"p0 == p1", {1, 2, 3, 0}, {1, 2, 3, 0}, {2, 2, 1, 0}, {4, 1, 0, 0}},
      {"p1 == p2", {0, 0, 0, 0}, {1, 1, 1, 1}, {1, 1, 1, 1}, {2, 0, 0, 0}},
      {"colour-like 4D",
       {0.1f, 0.2f, 0.3f, 1},
       {0.9f, 0.1f, 0.1f, 1},
       {0.2f, 0.4f, 0.95f, 1},
       {0.2f, 0.9f, 0.3f, 0.5f}},
  };
}

Check catmull_check(double points, float alpha, const std::string& what) {
  const std::vector<CatmullCase> cases = catmull_cases();
  const std::vector<float> us = {0.0f, 0.2f, 0.5f, 0.75f, 1.0f};
  const auto name = [alpha](const CatmullCase& c, float u) {
    return "catmull_rom(" + c.label + ", u = " + text(u) + ", alpha = " + text(alpha) + ")";
  };
  Values expected;
  GFXLAB_EXPECTS({
    for (const CatmullCase& c : cases)
      for (float u : us)
        put(expected, name(c, u),
            reference_catmull_rom(glm::dvec4(c.p0), glm::dvec4(c.p1), glm::dvec4(c.p2), glm::dvec4(c.p3), u,
                                  alpha));
  });
  return values_check(check_header("08.3", points, what), GFXLAB_RUNS([cases, us, alpha, name] {
                        Values out;
                        for (const CatmullCase& c : cases)
                          for (float u : us)
                            put(out, name(c, u), glm::dvec4(catmull_rom(c.p0, c.p1, c.p2, c.p3, u, alpha)));
                        return out;
                      }),
                      expected);
}

Check ease_check(double points) {
  const std::vector<float> us = {-0.5f, 0.0f, 0.1f, 0.25f, 0.5f, 0.75f, 1.0f, 1.5f};
  Values expected;
  GFXLAB_EXPECTS({
    for (float u : us) expected.push_back({"ease_in_out(" + text(u) + ")", reference_ease_in_out(u)});
  });
  return values_check(
      check_header("08.5", points, "ease_in_out: smoothstep of u clamped to [0, 1]"), GFXLAB_RUNS([us] {
        Values out;
        for (float u : us)
          out.push_back({"ease_in_out(" + text(u) + ")", static_cast<double>(ease_in_out(u))});
        return out;
      }),
      expected);
}

// ---- 08.4 -------------------------------------------------------------------------------------------

glm::vec4 about(glm::vec3 axis, float degrees) {
  const glm::dvec3 a = glm::normalize(glm::dvec3(axis));
  const double h = static_cast<double>(degrees) * 3.14159265358979323846 / 360.0;
  return glm::vec4(glm::dvec4(a * std::sin(h), std::cos(h)));
}

struct SlerpCase {
  std::string label;
  glm::vec4 a, b;
};

std::vector<SlerpCase> slerp_cases() {
  return {
      {"0 to 90 degrees about z", about({0, 0, 1}, 0), about({0, 0, 1}, 90)},
      {"30 to 150 degrees about y", about({0, 1, 0}, 30), about({0, 1, 0}, 150)},
      {"different axes", about({1, 2, 0.5f}, 40), about({-0.3f, 1, 0.8f}, 110)},
      {"170 degrees apart", about({0, 0, 1}, -85), about({0, 0, 1}, 85)},
  };
}

std::vector<SlerpCase> slerp_edge_cases() {
  const glm::vec4 q = about({0.2f, 1, 0.1f}, 50);
  const glm::dvec4 near_b = glm::normalize(glm::dvec4(q) + glm::dvec4(0, 4.5e-5, 0, 0));  // dot ~ 1 - 1e-9
  // Unit keys with dot 0.99951, just above kSlerpDotThreshold: the normalised-lerp branch, where a
  // lerp left unnormalised is sqrt((1 + dot) / 2) = 1 - 1.2e-4 long at u = 0.5, beyond the tolerance.
  const double apart = 2.0 * std::acos(0.99951) * 180.0 / 3.14159265358979323846;  // degrees
  return {
      {"antipodal (q, -q)", q, -q},
      {"shortest path (b in the other hemisphere)", about({0, 0, 1}, 20), -about({0, 0, 1}, 120)},
      {"nearly identical (dot = 1 - 1e-9)", q, glm::vec4(near_b)},
      {"just above the nlerp threshold (dot = 0.99951)", q,
       about({0.2f, 1, 0.1f}, static_cast<float>(50.0 + apart))},
      {"identical", q, q},
      {"unnormalised keys", 2.0f * about({1, 0, 0}, 10), 0.5f * about({1, 0, 0}, 70)},
  };
}

Check slerp_check(double points, const std::string& what, const std::vector<SlerpCase>& cases, bool extra) {
  const std::vector<float> us = {0.0f, 0.25f, 0.5f, 0.9f, 1.0f};
  const auto name = [](const SlerpCase& c, float u) { return "slerp(" + c.label + ", u = " + text(u) + ")"; };
  const std::vector<glm::vec4> raw = {
      {0, 0, 0, 0}, {0, 0, 0, 3}, {1, 2, 2, 4}, {kNan, 0, 0, 1}, {1e-11f, 0, 0, 0}};
  Values expected;
  GFXLAB_EXPECTS({
    for (const SlerpCase& c : cases)
      for (float u : us) {
        const glm::dvec4 r = reference_slerp(glm::dvec4(c.a), glm::dvec4(c.b), u);
        put(expected, name(c, u), r);
        expected.push_back({name(c, u) + " length", glm::length(r)});
      }
    if (extra)
      for (glm::vec4 q : raw)
        put(expected, "normalize_quaternion" + text(q), reference_normalize_quaternion(glm::dvec4(q)));
  });
  return values_check(check_header("08.4", points, what), GFXLAB_RUNS([cases, us, name, raw, extra] {
                        Values out;
                        for (const SlerpCase& c : cases)
                          for (float u : us) {
                            const glm::vec4 r = slerp(c.a, c.b, u);
                            put(out, name(c, u), glm::dvec4(r));
                            out.push_back({name(c, u) + " length", static_cast<double>(glm::length(r))});
                          }
                        if (extra)
                          for (glm::vec4 q : raw)
                            put(out, "normalize_quaternion" + text(q), glm::dvec4(normalize_quaternion(q)));
                        return out;
                      }),
                      expected);
}

// ---- 08.6 -------------------------------------------------------------------------------------------

Check matrices_check(double points) {
  struct Case {
    std::string label;
    glm::vec3 t;
    glm::vec4 q;
    glm::vec3 s;
  };
  const std::vector<Case> cases = {
      {"identity", {0, 0, 0}, {0, 0, 0, 1}, {1, 1, 1}},
      {"translation", {1, -2, 3}, {0, 0, 0, 1}, {1, 1, 1}},
      {"90 degrees about z", {0, 0, 0}, about({0, 0, 1}, 90), {1, 1, 1}},
      {"T R S", {0.5f, 1, -1}, about({1, 2, 3}, 75), {2, 0.5f, 1.5f}},
      {"zero scale", {1, 1, 1}, about({0, 1, 0}, 30), {0, 0, 0}},
      {"flattened (scale y 0)", {0, 0, 0}, about({1, 0, 0}, 20), {1, 0, 1}},
      {"mirrored (scale x -1)", {0, 2, 0}, about({0, 1, 0}, 45), {-1, 1, 1}},
  };
  Values expected;
  GFXLAB_EXPECTS({
    for (const Case& c : cases) {
      const glm::dmat4 m = reference_local_matrix(glm::dvec3(c.t), glm::dvec4(c.q), glm::dvec3(c.s));
      put(expected, "local_matrix(" + c.label + ")", m);
      put(expected, "normal_matrix(local_matrix(" + c.label + "))", reference_normal_matrix(m));
    }
    put(expected, "rotation_matrix(90 degrees about x)",
        reference_local_matrix(glm::dvec3(0), glm::dvec4(about({1, 0, 0}, 90)), glm::dvec3(1)));
  });
  return values_check(
      check_header("08.6", points,
                   "rotation_matrix, local_matrix (T R S), normal_matrix (zero scale is singular: zero)"),
      GFXLAB_RUNS([cases] {
        Values out;
        for (const Case& c : cases) {
          const glm::mat4 m = local_matrix(c.t, c.q, c.s);
          put(out, "local_matrix(" + c.label + ")", glm::dmat4(m));
          put(out, "normal_matrix(local_matrix(" + c.label + "))", glm::dmat3(normal_matrix(m)));
        }
        put(out, "rotation_matrix(90 degrees about x)", glm::dmat4(rotation_matrix(about({1, 0, 0}, 90))));
        return out;
      }),
      expected);
}

/// Tracks of every method, easing and path, for sample_track.
std::vector<Track> sample_tracks() {
  Track base;
  base.times = {0.0f, 1.0f, 1.5f, 4.0f};
  base.values = {{0, 0, 0, 0}, {1, 2, 0, 0}, {1.5f, 2, 1, 0}, {3, -1, 1, 0}};
  base.in_tangents = {{0, 0, 0, 0}, {1, 0, 0, 0}, {0, -1, 2, 0}, {0.5f, 0.5f, 0, 0}};
  base.out_tangents = {{2, 1, 0, 0}, {0, 1, 0, 0}, {1, 0, -1, 0}, {0, 0, 0, 0}};
  std::vector<Track> tracks;
  // `track` once with every interpolation method, named "<path> <METHOD>".
  auto with_every_method = [&tracks](const Track& track, const std::string& path) {
    for (Interpolation m : {Interpolation::Step, Interpolation::Linear, Interpolation::CatmullRom,
                            Interpolation::Centripetal, Interpolation::CubicSpline}) {
      Track t = track;
      t.interpolation = m;
      t.name = path + " " + interpolation_name(m);
      tracks.push_back(t);
    }
  };
  with_every_method(base, "translation");
  Track eased = base;
  eased.easing = Easing::EaseInOut;
  eased.name = "translation LINEAR eased";
  tracks.push_back(eased);
  Track rotation;
  rotation.path = Path::Rotation;
  rotation.times = {0.0f, 1.0f, 2.0f, 3.0f};
  rotation.values = {about({0, 0, 1}, 0), -about({0, 0, 1}, 60), about({0, 0, 1}, 130),
                     -about({0, 1, 1}, 200)};
  with_every_method(rotation, "rotation");
  Track single = base;
  single.times = {2.0f};
  single.values = {{4, 5, 6, 1}};
  single.in_tangents = single.out_tangents = {};
  single.interpolation = Interpolation::CatmullRom;
  single.name = "a single key";
  tracks.push_back(single);
  return tracks;
}

Check sample_track_check(double points) {
  const std::vector<Track> tracks = sample_tracks();
  const std::vector<float> ts = {-1.0f, 0.0f, 0.4f, 1.0f, 1.2f, 2.7f, 4.0f, 9.0f};
  const auto name = [](const Track& track, float t) {
    return "sample_track(" + track.name + ", t = " + text(t) + ")";
  };
  Values expected;
  GFXLAB_EXPECTS({
    for (const Track& track : tracks)
      for (float t : ts) put(expected, name(track, t), reference_sample_track(track, t, std::nullopt));
  });
  return values_check(
      check_header("08.6", points,
                   "sample_track: every method, easing, rotations normalised and in one hemisphere"),
      GFXLAB_RUNS([tracks, ts, name] {
        Values out;
        for (const Track& track : tracks)
          for (float t : ts) put(out, name(track, t), glm::dvec4(sample_track(track, t)));
        return out;
      }),
      expected);
}

/// The pose values of `scene` at `times`: every node's world matrix and colour.
void put_pose(Values& out, const std::string& label, const Animation& animation, double t,
              const std::vector<glm::dmat4>& worlds, const std::vector<glm::dvec4>& colors) {
  for (std::size_t i = 0; i < animation.nodes.size(); ++i) {
    const std::string node = label + " t = " + text(t) + " " + animation.nodes[i].name;
    put(out, node + ".world", worlds[i]);
    put(out, node + ".color", colors[i]);
  }
}

/// The animation of scene `scene_name` in the folder `scenes` (the module's, scenes_folder).
SceneAnimation load_animation(const std::string& scenes, const std::string& scene_name,
                              int keys_per_second = 4) {
  const Scene scene = load_scene(resolve_path(scenes + scene_name + ".json"));
  return parse_animation(scene, *cached_scene_objects(scene), keys_per_second);
}

#if !defined(GFXLAB_CHECK_RUNNER)
Values reference_pose_values(const std::string& label, const Animation& animation,
                             const std::vector<float>& times, std::optional<Interpolation> method) {
  Values out;
  for (float t : times) {
    std::vector<glm::dmat4> worlds;
    std::vector<glm::dvec4> colors;
    for (const ReferenceNodePose& p : reference_pose(animation, t, method)) {
      worlds.push_back(p.world);
      colors.push_back(p.has_color ? p.color : glm::dvec4(-1.0));
    }
    put_pose(out, label, animation, t, worlds, colors);
  }
  return out;
}
#endif

/// evaluate_pose on robot_arm.json (in the folder `scenes`) at three times, against the reference pose.
Check evaluate_pose_check(double points, const std::string& scenes) {
  const std::vector<float> times = {0.5f, 1.7f, 3.2f};
  Check check =
      values_check(check_header("08.6", points,
                                "evaluate_pose: robot_arm.json's hierarchy, instanced fingers, colour track"),
                   // The scene is read in the child, where only check.files can be read.
                   GFXLAB_RUNS([times, scenes] {
                     const Animation animation = load_animation(scenes, "robot_arm").animation;
                     Values out;
                     for (float t : times) {
                       const Pose pose = evaluate_pose(animation, t);
                       std::vector<glm::dmat4> worlds(animation.nodes.size(), glm::dmat4(0.0));
                       std::vector<glm::dvec4> colors(animation.nodes.size(), glm::dvec4(-1.0));
                       for (std::size_t i = 0; i < pose.nodes.size() && i < worlds.size(); ++i) {
                         worlds[i] = glm::dmat4(pose.nodes[i].world);
                         if (pose.nodes[i].has_color) colors[i] = glm::dvec4(pose.nodes[i].color);
                       }
                       put_pose(out, "robot_arm", animation, t, worlds, colors);
                     }
                     return out;
                   }),
                   GFXLAB_EXPECTS(reference_pose_values(
                       "robot_arm", load_animation(scenes, "robot_arm").animation, times, std::nullopt)));
  check.files = {scenes + "robot_arm.json"};
  return check;
}

// ---- 08.7 -------------------------------------------------------------------------------------------

struct PoseCase {
  std::string scene;
  std::vector<float> times;
  std::optional<Interpolation> method;
};

std::string pose_label(const PoseCase& c) {
  return c.scene + (c.method ? std::string(" ") + interpolation_name(*c.method) : std::string());
}

/// The student's GLSL pose pass on `cases` (scenes in the folder `scenes`), against the reference pose.
Check gl_pose_check(double points, const std::string& what, const std::string& scenes,
                    const std::vector<PoseCase>& cases) {
  Values expected;
  GFXLAB_EXPECTS({
    for (const PoseCase& c : cases) {
      const Values v =
          reference_pose_values(pose_label(c), load_animation(scenes, c.scene).animation, c.times, c.method);
      expected.insert(expected.end(), v.begin(), v.end());
    }
  });
  // No compute: its produce() is the GL pass below.
  Check check = named_values_check(check_header("08.7", points, what), {}, expected,
                                   ValueTolerance{kGlAbsolute, kGlRelative});
  check.backend = "gl";
  for (const PoseCase& c : cases) {
    const std::string file = scenes + c.scene + ".json";
    if (std::find(check.files.begin(), check.files.end(), file) == check.files.end())
      check.files.push_back(file);
  }
  check.produce = GFXLAB_RUNS([cases, scenes](ProduceContext& context) {
    Artifact a;
    GlSession& gl = context.gl();
    for (const PoseCase& c : cases) {
      const Scene scene = load_scene(resolve_path(scenes + c.scene + ".json"));
      const PreparedAnimation prepared = prepare_animation(scene, 4);
      const std::vector<glm::vec4> texels =
          gl_pose_pass(prepared, c.times, c.method, gl, context.module().info().folder());
      const Animation& animation = prepared.animation.animation;
      const std::size_t nodes = animation.nodes.size();
      Values v;
      for (std::size_t ti = 0; ti < c.times.size(); ++ti) {
        std::vector<glm::dmat4> worlds(nodes);
        std::vector<glm::dvec4> colors(nodes);
        for (std::size_t n = 0; n < nodes; ++n) {
          const std::size_t base = (ti * nodes + n) * 5;
          for (int col = 0; col < 4; ++col)
            worlds[n][col] = glm::dvec4(texels[base + static_cast<std::size_t>(col)]);
          colors[n] = glm::dvec4(texels[base + 4]);
        }
        put_pose(v, pose_label(c), animation, c.times[ti], worlds, colors);
      }
      for (const auto& [name, value] : v) a.values[name] = travelling_value(value);
    }
    return a;
  });
  return check;
}

// ---- 08.8 -------------------------------------------------------------------------------------------

/// A rotation by `degrees` about `axis` (any length), as a matrix.
glm::dmat4 turn(glm::dvec3 axis, double degrees) {
  return glm::rotate(glm::dmat4(1.0), glm::radians(degrees), glm::normalize(axis));
}

/// The nodes' world matrices and the skin of the joint_matrices check: three nodes, a skin naming
/// them out of order, each joint with its own inverse bind matrix.
std::vector<glm::dmat4> joint_check_worlds() {
  const glm::dmat4 base = glm::translate(glm::dmat4(1.0), glm::dvec3(1, 2, 3));
  return {base, turn({1, 1, 0}, 40) * glm::scale(glm::dmat4(1.0), glm::dvec3(2, 0.5, 1)),
          base * turn({0, 0, 1}, 90)};
}
Skin joint_check_skin() {
  Skin skin;
  skin.joints = {2, 0, 1};
  skin.inverse_binds = {glm::mat4(glm::translate(glm::dmat4(1.0), glm::dvec3(-0.5, 0, 0))), glm::mat4(1.0f),
                        glm::mat4(glm::scale(glm::dmat4(1.0), glm::dvec3(0.5)) * turn({0, 1, 0}, -30))};
  return skin;
}

Check joint_matrices_check(double points) {
  return values_check(
      check_header("08.8", points, "joint_matrices: world * inverse bind, joints out of node order"),
      GFXLAB_RUNS([] {
        Pose pose;
        for (const glm::dmat4& w : joint_check_worlds())
          pose.nodes.push_back({glm::mat4(1.0f), glm::mat4(w)});
        const std::vector<glm::mat4> joints = joint_matrices(joint_check_skin(), pose);
        Values out;
        for (std::size_t j = 0; j < 3; ++j)
          put(out, "joint " + std::to_string(j), j < joints.size() ? glm::dmat4(joints[j]) : glm::dmat4(0.0));
        return out;
      }),
      GFXLAB_EXPECTS([] {
        const std::vector<glm::dmat4> joints =
            reference_joint_matrices(joint_check_skin(), joint_check_worlds());
        Values out;
        for (std::size_t j = 0; j < 3; ++j) put(out, "joint " + std::to_string(j), joints[j]);
        return out;
      }()));
}

/// The joint matrices and the influences of the skinning_matrix check.
std::vector<glm::dmat4> skinning_check_joints() {
  return {turn({0, 0, 1}, 90), glm::translate(glm::dmat4(1.0), glm::dvec3(0, 1, 0)),
          glm::scale(glm::dmat4(1.0), glm::dvec3(2)) * turn({1, 0, 0}, 30)};
}
struct SkinningCase {
  const char* what;
  VertexWeights vertex;
};
std::vector<SkinningCase> skinning_cases() {
  const float nan = kNan, inf = std::numeric_limits<float>::infinity();
  return {{"one joint", {{1, 0, 0, 0}, {1, 0, 0, 0}}},
          {"two halves", {{0, 1, 0, 0}, {0.5f, 0.5f, 0, 0}}},
          {"weights summing to 2", {{0, 2, 1, 0}, {1.2f, 0.6f, 0.2f, 0}}},
          {"weights summing to 0.25", {{2, 0, 0, 0}, {0.15f, 0.1f, 0, 0}}},
          {"four joints", {{2, 1, 0, 1}, {0.4f, 0.3f, 0.2f, 0.1f}}},
          {"a negative weight", {{0, 1, 0, 0}, {0.6f, -0.4f, 0, 0}}},
          {"a NaN and an infinite weight", {{0, 1, 2, 0}, {nan, 0.5f, inf, 0}}},
          {"a joint past the last", {{7, 1, 0, 0}, {0.5f, 0.5f, 0, 0}}},
          {"no weight", {{0, 0, 0, 0}, {0, 0, 0, 0}}}};
}

Check skinning_matrix_check(double points) {
  return values_check(
      check_header(
          "08.8", points,
          "skinning_matrix: weights renormalised; negative, NaN and infinite weights and unknown joints "
          "count zero; none: the identity"),
      GFXLAB_RUNS([] {
        std::vector<glm::mat4> joints;
        for (const glm::dmat4& j : skinning_check_joints()) joints.emplace_back(j);
        Values out;
        for (const SkinningCase& c : skinning_cases())
          put(out, c.what, glm::dmat4(skinning_matrix(joints, c.vertex)));
        return out;
      }),
      GFXLAB_EXPECTS([] {
        Values out;
        for (const SkinningCase& c : skinning_cases())
          put(out, c.what, reference_skinning_matrix(skinning_check_joints(), c.vertex));
        return out;
      }()));
}

/// The twist angles of the candy-wrapper check (degrees about the tube's axis).
const std::vector<double> kTwistDegrees = {90, 180};

/// skinned_twist.json's node worlds at rest, the upper joint (the skin's last) twisted about its y axis.
std::vector<glm::dmat4> twisted_worlds(const Animation& animation, double degrees) {
  std::vector<glm::dmat4> worlds;
  for (const glm::mat4& w : rest_worlds(animation)) worlds.emplace_back(w);
  worlds.back() = worlds.back() * turn({0, 1, 0}, degrees);
  return worlds;
}

/// The student's joint_matrices and skinning_matrix on skinned_twist.json's tube at each twist: every
/// vertex's position, against the double reference (the candy wrapper: at 180 degrees the evenly
/// weighted ring collapses onto the axis).
Check candy_wrapper_check(double points, const std::string& scenes) {
  Check check = values_check(
      check_header("08.8", points,
                   "skinned tube twisted 90 and 180 degrees: every vertex (the candy wrapper)"),
      GFXLAB_RUNS([scenes] {
        const Scene scene = load_scene(resolve_path(scenes + "skinned_twist.json"));
        const PreparedAnimation prepared = prepare_animation(scene, 4);
        Values out;
        for (const double degrees : kTwistDegrees) {
          Pose pose;
          for (const glm::dmat4& w : twisted_worlds(prepared.animation.animation, degrees))
            pose.nodes.push_back({glm::mat4(1.0f), glm::mat4(w)});
          const std::vector<glm::vec3> p = skinned_positions(prepared, prepared.animation.skins.at(0), pose);
          for (std::size_t v = 0; v < p.size(); ++v)
            put(out, text(degrees) + " degrees vertex " + std::to_string(v), glm::dvec3(p[v]));
        }
        return out;
      }),
      GFXLAB_EXPECTS([scenes] {
        const SceneAnimation a = load_animation(scenes, "skinned_twist");
        const SkinnedMesh& mesh = a.skins.at(0);
        const Scene scene = load_scene(resolve_path(scenes + "skinned_twist.json"));
        const SceneObject& object = cached_scene_objects(scene)->at(mesh.object);
        Values out;
        for (const double degrees : kTwistDegrees) {
          const std::vector<glm::dmat4> joints =
              reference_joint_matrices(mesh.skin, twisted_worlds(a.animation, degrees));
          for (std::size_t v = 0; v < object.mesh.positions.size(); ++v) {
            const glm::dvec4 p = reference_skinning_matrix(joints, mesh.weights[v]) *
                                 glm::dmat4(object.model) *
                                 glm::dvec4(glm::dvec3(object.mesh.positions[v]), 1.0);
            put(out, text(degrees) + " degrees vertex " + std::to_string(v), glm::dvec3(p));
          }
        }
        return out;
      }()));
  check.files = {scenes + "skinned_twist.json"};
  return check;
}

/// The student's GLSL skinning_matrix (the skinning pass) on skinned_twist.json's skin at t = 2 and 3,
/// for the skinning_matrix check's influences, against the double reference.
Check gl_skinning_check(double points, const std::string& scenes) {
  const std::vector<float> times = {2.0f, 3.0f};
  const auto label = [](float t, const SkinningCase& c) { return "t = " + text(t) + " " + c.what; };
  Values expected;
  GFXLAB_EXPECTS({
    const SceneAnimation a = load_animation(scenes, "skinned_twist");
    for (const float t : times) {
      std::vector<glm::dmat4> worlds;
      for (const ReferenceNodePose& p : reference_pose(a.animation, t, std::nullopt))
        worlds.push_back(p.world);
      const std::vector<glm::dmat4> joints = reference_joint_matrices(a.skins.at(0).skin, worlds);
      for (const SkinningCase& c : skinning_cases())
        put(expected, label(t, c), reference_skinning_matrix(joints, c.vertex));
    }
  });
  Check check = named_values_check(
      check_header("08.8", points,
                   "GLSL skinning pass: skinning_matrix on skinned_twist.json's joints at t = 2 and 3, the "
                   "renormalised and rejected weights"),
      {}, expected, ValueTolerance{kGlAbsolute, kGlRelative});
  check.backend = "gl";
  check.files = {scenes + "skinned_twist.json"};
  check.produce = GFXLAB_RUNS([times, scenes, label](ProduceContext& context) {
    const Scene scene = load_scene(resolve_path(scenes + "skinned_twist.json"));
    const PreparedAnimation prepared = prepare_animation(scene, 4);
    std::vector<VertexWeights> influences;
    for (const SkinningCase& c : skinning_cases()) influences.push_back(c.vertex);
    const std::vector<glm::mat4> m = gl_skin_pass(prepared, prepared.animation.skins.at(0), times, influences,
                                                  context.gl(), context.module().info().folder());
    Values v;
    const std::vector<SkinningCase> cases = skinning_cases();
    for (std::size_t t = 0; t < times.size(); ++t)
      for (std::size_t i = 0; i < cases.size(); ++i) {
        const std::size_t k = t * cases.size() + i;
        put(v, label(times[t], cases[i]), k < m.size() ? glm::dmat4(m[k]) : glm::dmat4(0.0));
      }
    Artifact a;
    for (const auto& [name, value] : v) a.values[name] = travelling_value(value);
    return a;
  });
  return check;
}

/// Module 08's image checks: each version's animated scene at a time, against its golden.
ImageCheckTable image_table(const std::string& folder) {
  return {
      scenes_folder(folder),
      {2, 0.002},
      {2, 0.005},
      {
          {"08.6", 2, "robot arm at t = 1.7 (cpu)", "cpu", "robot_arm", {"time=1.7"}, "robot_arm-cpu-t1.7"},
          {"08.6",
           2,
           "interpolation test at t = 2.6 (cpu)",
           "cpu",
           "interpolation_test",
           {"time=2.6"},
           "interpolation_test-cpu-t2.6",
           Visibility::AfterDueDate},
          // 08.7 The GL version (the student's keyframing.vert / keyframing.frag).
          {"08.7", 4, "GLSL robot arm at t = 1.7 (gl)", "gl", "robot_arm", {"time=1.7"}, "robot_arm-gl-t1.7"},
          {"08.7",
           3,
           "GLSL interpolation test at t = 2.6 (gl)",
           "gl",
           "interpolation_test",
           {"time=2.6"},
           "interpolation_test-gl-t2.6"},
          {"08.7",
           3,
           "GLSL analytic motions, cubic, 4 keys/s, t = 1.3 (gl)",
           "gl",
           "analytic_motions",
           {"time=1.3", "interpolation=cubic", "keys_per_second=4"},
           "analytic_motions-gl-cubic-k4",
           Visibility::Hidden},
          // 08.8 Skinning, both versions.
          {"08.8",
           2,
           "skinned tube twisting at t = 1.5 (cpu)",
           "cpu",
           "skinned_twist",
           {"time=1.5"},
           "skinned_twist-cpu-t1.5"},
          {"08.8",
           2,
           "GLSL skinned tube, twisted and bent, at t = 3 (gl)",
           "gl",
           "skinned_twist",
           {"time=3"},
           "skinned_twist-gl-t3",
           Visibility::AfterDueDate},
      }};
}

}  // namespace

std::vector<Check> keyframing_checks(const ModuleName& name) {
  const std::string scenes = scenes_folder(name.folder());
  std::vector<Check> checks = {
      // 08.1 The key interval; 08.2 step and linear; 08.3 cubic Hermite and Catmull-Rom.
      interval_check(6, "find_key_interval: clamping, exact key times, one key, t = +-1e9, NaN",
                     small_interval_cases()),
      interval_check(4, "find_key_interval: 1000 unevenly spaced keys, 200 queries", large_interval_cases()),
      step_check(2),
      linear_check(3),
      hermite_check(5),
      catmull_check(5, 0.0f, "catmull_rom uniform (alpha 0): tangents (p2 - p0) / 2, coincident points"),
      catmull_check(5, 0.5f, "catmull_rom centripetal (alpha 0.5): uneven spacing, coincident points"),
      // 08.4 Slerp; 08.5 easing; 08.6 the scene graph (cpu).
      slerp_check(7, "slerp: angles up to 170 degrees, unit results", slerp_cases(), false),
      slerp_check(8, "slerp: q and -q, the shortest path, nearly identical keys; normalize_quaternion",
                  slerp_edge_cases(), true),
      ease_check(5),
      matrices_check(4),
      sample_track_check(4),
      evaluate_pose_check(3, scenes),
      // 08.7 The GL version: the pose pass.
      gl_pose_check(6, "GLSL pose pass: robot arm and interpolation test, authored methods", scenes,
                    {{"robot_arm", {0.0f, 0.5f, 1.7f, 3.2f, 4.0f, 6.0f}, std::nullopt},
                     {"interpolation_test", {-1.0f, 0.4f, 1.0f, 2.6f, 3.3f}, std::nullopt}}),
      gl_pose_check(4, "GLSL pose pass: every method forced, uneven keys and stiff quaternions", scenes,
                    {{"uneven_keys", {0.5f, 1.5f, 2.5f}, Interpolation::CatmullRom},
                     {"uneven_keys", {0.5f, 1.5f, 2.5f}, Interpolation::Centripetal},
                     {"interpolation_test", {0.7f, 2.6f}, Interpolation::CubicSpline},
                     {"interpolation_test", {0.7f, 2.6f}, Interpolation::Step},
                     {"stability_quaternions", {0.3f, 1.0f, 2.9f}, std::nullopt}}),
      // 08.8 Linear blend skinning (cpu; the GL version in the image checks).
      joint_matrices_check(3),
      skinning_matrix_check(3),
      candy_wrapper_check(3, scenes),
      gl_skinning_check(2, scenes),
  };
  append(checks, image_checks(image_table(name.folder())));
  return in_task_order(std::move(checks));
}

}  // namespace gfxlab
