// Module 07's graded checks: which task each tests, its points, what it runs (GFXLAB_RUNS: the
// check runner's side) and what it expects (GFXLAB_EXPECTS: the grader's side); see module_api/check.h.
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "contracts/shadow_maps.h"
#include "core/errors.h"
#include "module_api/check_kinds.h"
#include "module_api/module.h"
#include "modules/07_shadow_maps/pipeline.h"
#include "modules/07_shadow_maps/truth.h"

namespace gfxlab {

namespace {

using namespace shadow_maps;

constexpr double kAbsolute = 2e-5, kRelative = 1e-4;  // float results against the double reference

using Values = NamedValues;

Check values_check(const CheckHeader& h, std::function<Values()> compute, Values expected) {
  return named_values_check(h, std::move(compute), std::move(expected), ValueTolerance{kAbsolute, kRelative});
}

const float kNan = std::numeric_limits<float>::quiet_NaN();
const float kInf = std::numeric_limits<float>::infinity();

std::string text(glm::vec3 v) {
  std::ostringstream s;
  s.precision(4);
  s << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return s.str();
}

Light directional(glm::vec3 direction) {
  Light l;
  l.name = "sun";
  l.type = LightType::Directional;
  l.direction = glm::normalize(direction);
  l.casts_shadows = true;
  return l;
}

Light spot(glm::vec3 position, glm::vec3 direction, float outer, float near = 0.1f, float far = 100.0f) {
  Light l;
  l.name = "spot";
  l.type = LightType::Spot;
  l.position = position;
  l.direction = glm::normalize(direction);
  l.inner_degrees = std::min(outer, 10.0f);
  l.outer_degrees = outer;
  l.shadow_near = near;
  l.shadow_far = far;
  l.casts_shadows = true;
  return l;
}

const ShadowBounds kBounds{{0.5f, 0.25f, -0.5f}, 2.5f};

void put_matrix(Values& out, const std::string& name, const glm::dmat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      out.push_back({name + "[" + std::to_string(c) + "][" + std::to_string(r) + "]", m[c][r]});
}

void put4(Values& out, const std::string& name, glm::dvec4 v) {
  out.push_back({name + ".u", v.x});
  out.push_back({name + ".v", v.y});
  out.push_back({name + ".d", v.z});
  out.push_back({name + ".w", v.w});
}

/// A check whose produce() reads what the grader made with the references (Check::given): the
/// lights' matrices and depth maps the lookups after 07.1 are tested on, which the check runner
/// cannot make (it holds no reference: issue 29).
Check given_values_check(const CheckHeader& h, std::function<Values(const Artifact&)> compute,
                         std::function<Artifact()> given, Values expected) {
  std::function<Values(ProduceContext&)> with_given;
  if (compute) with_given = [compute](ProduceContext& context) { return compute(context.given()); };
  Check check = named_values_check(h, "cpu", std::move(with_given), std::move(expected),
                                   ValueTolerance{kAbsolute, kRelative});
  check.given = std::move(given);
  return check;
}

#if !defined(GFXLAB_CHECK_RUNNER)
/// `m` into a given artifact, as the 16 values "<name>[c][r]".
void give_matrix(Artifact& given, const std::string& name, const glm::dmat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      given.values[name + "[" + std::to_string(c) + "][" + std::to_string(r) + "]"] = m[c][r];
}
#endif

/// The matrix give_matrix put under `name`; throws InputError when the grader gave none.
[[maybe_unused]] glm::mat4 given_matrix(const Artifact& given, const std::string& name) {
  glm::mat4 m(0.0f);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) {
      const std::string key = name + "[" + std::to_string(c) + "][" + std::to_string(r) + "]";
      const auto it = given.values.find(key);
      if (it == given.values.end()) throw InputError("the grader gave no " + key);
      m[c][r] = static_cast<float>(it->second);
    }
  return m;
}

// ---- 07.1

Check matrix_check(double points) {
  const std::vector<std::pair<std::string, Light>> lights = {
      {"directional, oblique", directional({-1, -2, -0.5f})},
      {"directional, straight down (up = x)", directional({0, -1, 0})},
      {"spot, 30 degree cone", spot({1, 3, 0.5f}, {-0.2f, -1, 0.1f}, 30, 0.2f, 20)},
      {"spot, 89 degree cone (clamped to 85)", spot({0, 2, 0}, {0, -1, 0.3f}, 89, 0.1f, 10)},
      {"spot, 0 degree cone (clamped to 1)", spot({0, 2, 0}, {0.1f, -1, 0}, 0, 0.5f, 5)},
  };
  Values expected;
  GFXLAB_EXPECTS({
    for (const auto& [label, light] : lights)
      put_matrix(expected, "light_view_projection(" + label + ")",
                 reference_light_view_projection(light, kBounds));
  });
  return values_check(
      check_header("07.1", points,
                   "light_view_projection: orthographic fitted to the bounds, spot perspective"),
      GFXLAB_RUNS([lights] {
        Values out;
        for (const auto& [label, light] : lights)
          put_matrix(out, "light_view_projection(" + label + ")",
                     glm::dmat4(light_view_projection(light, kBounds)));
        return out;
      }),
      expected);
}

/// A floor quad and a raised quad (a table top) with a tilted triangle: the depth pass's test scene,
/// seen from `light` (its matrix is the grader's, given: reference_light_view_projection).
struct DepthScene {
  Light light;
  std::vector<glm::vec3> positions;
  std::vector<std::uint32_t> indices;
  int size = 24;
  /// The framework's matrix of the light over the scene (the grader's side).
#if !defined(GFXLAB_CHECK_RUNNER)
  glm::dmat4 reference_matrix() const {
    return reference_light_view_projection(light, shadow_bounds(positions));
  }
#endif
};

DepthScene depth_scene(const Light& light, int size) {
  DepthScene s;
  s.light = light;
  s.positions = {{-1, 0, -1},          {1, 0, -1},          {1, 0, 1},          {-1, 0, 1},
                 {-0.4f, 0.5f, -0.4f}, {0.4f, 0.5f, -0.4f}, {0.4f, 0.5f, 0.4f}, {-0.4f, 0.5f, 0.4f},
                 {0.5f, 0.1f, 0.6f},   {0.9f, 0.6f, 0.6f},  {0.7f, 0.3f, 0.9f}};
  s.indices = {0, 2, 1, 0, 3, 2, 4, 6, 5, 4, 7, 6, 8, 9, 10};
  s.size = size;
  return s;
}

#if !defined(GFXLAB_CHECK_RUNNER)
/// The depth pass's matrix as the grader gives it ("light"): the framework's, rounded to float.
Artifact depth_pass_matrix(const DepthScene& scene) {
  Artifact given;
  give_matrix(given, "light", glm::dmat4(glm::mat4(scene.reference_matrix())));
  return given;
}
#endif

Check depth_pass_check(double points, const std::string& label, const Light& light, int size) {
  const DepthScene scene = depth_scene(light, size);
  const auto name = [label](int x, int y) {
    return "render_shadow_map(" + label + ").depth[" + std::to_string(x) + ", " + std::to_string(y) + "]";
  };
  Values expected;
  GFXLAB_EXPECTS({
    const ReferenceDepthMap truth = reference_depth_map(
        scene.positions, scene.indices, glm::dmat4(given_matrix(depth_pass_matrix(scene), "light")), size);
    expected.push_back({"render_shadow_map(" + label + ").size", size});
    // Only texels whose 3 x 3 neighbourhood sees one triangle (or nothing): away from every edge, so
    // the rasterized depth must equal the ray-cast one up to float rounding.
    for (int y = 1; y + 1 < size; ++y)
      for (int x = 1; x + 1 < size; ++x) {
        bool same = true;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
            same = same && truth.triangle[static_cast<std::size_t>(y + dy) * size + x + dx] ==
                               truth.triangle[static_cast<std::size_t>(y) * size + x];
        if (same) expected.push_back({name(x, y), truth.depth[static_cast<std::size_t>(y) * size + x]});
      }
  });
  return given_values_check(
      check_header("07.1", points, "render_shadow_map: the depth pass from the light (" + label + ")"),
      // Every texel: which ones are judged follows from the ray-cast truth, the grader's alone.
      GFXLAB_RUNS([scene, name, label](const Artifact& given) {
        const ShadowMap map =
            render_shadow_map(scene.positions, scene.indices, given_matrix(given, "light"), scene.size);
        const bool complete =
            map.size == scene.size && map.depth.size() == static_cast<std::size_t>(map.size) * map.size;
        Values out;
        out.push_back({"render_shadow_map(" + label + ").size", map.size});
        for (int y = 0; y < scene.size; ++y)
          for (int x = 0; x < scene.size; ++x)
            out.push_back({name(x, y), complete ? map.depth[static_cast<std::size_t>(y) * map.size + x]
                                                : kNotFiniteValue});
        return out;
      }),
      GFXLAB_EXPECTS([scene] { return depth_pass_matrix(scene); }), expected);
}

// ---- 07.2

#if !defined(GFXLAB_CHECK_RUNNER)
/// The 07.2 cases' lights' matrices, the grader's (the runner holds no 07.1 reference).
Artifact light_space_matrices() {
  Artifact given;
  give_matrix(given, "sun",
              glm::dmat4(glm::mat4(reference_light_view_projection(directional({-1, -2, -0.5f}), kBounds))));
  give_matrix(given, "cone",
              glm::dmat4(glm::mat4(reference_light_view_projection(
                  spot({1, 3, 0.5f}, {-0.2f, -1, 0.1f}, 30, 0.2f, 20), kBounds))));
  return given;
}
#endif

Check light_space_check(double points) {
  const std::vector<std::tuple<std::string, std::string, glm::vec3>> cases = {
      {"sun, bounds centre", "sun", kBounds.center},
      {"sun, off centre", "sun", {1.5f, -0.5f, 0.2f}},
      {"sun, outside the bounds", "sun", {6, 1, -4}},
      {"spot, on its axis", "cone",
       glm::vec3(1, 3, 0.5f) + 2.0f * glm::normalize(glm::vec3(-0.2f, -1, 0.1f))},
      {"spot, off axis", "cone", {0.3f, 0.2f, 0.1f}},
      {"spot, behind the light (w < 0)", "cone", {1.2f, 4, 0.4f}},
  };
  Values expected;
  GFXLAB_EXPECTS({
    const Artifact given = light_space_matrices();
    for (const auto& [label, light, p] : cases)
      put4(expected, "to_light_space(" + label + ", p = " + text(p) + ")",
           reference_to_light_space(glm::dmat4(given_matrix(given, light)), glm::dvec3(p)));
  });
  return given_values_check(check_header("07.2", points, "to_light_space: map coordinates, depth and w"),
                            GFXLAB_RUNS([cases](const Artifact& given) {
                              Values out;
                              for (const auto& [label, light, p] : cases)
                                put4(out, "to_light_space(" + label + ", p = " + text(p) + ")",
                                     glm::dvec4(to_light_space(given_matrix(given, light), p)));
                              return out;
                            }),
                            GFXLAB_EXPECTS(light_space_matrices), expected);
}

Check texel_check(double points) {
  const std::vector<std::pair<std::string, glm::vec2>> cases = {
      {"inside", {0.3f, 0.71f}},          {"u = 0, v = 0.999", {0.0f, 0.999f}},
      {"u = 1 (one past)", {1.0f, 0.5f}}, {"slightly negative", {-0.01f, 0.2f}},
      {"far outside", {-3.5f, 7.25f}},    {"huge", {1e30f, -1e30f}},
      {"infinite", {kInf, -kInf}},        {"NaN", {kNan, 0.5f}},
  };
  constexpr int size = 64;  // a constant: the lambdas below use it without capturing it
  Values expected;
  GFXLAB_EXPECTS({
    const auto texel = [](double c) {
      const double t = std::floor(c * size);
      return !(t >= -1.0) ? -1.0 : std::min(t, static_cast<double>(size));
    };
    for (const auto& [label, uv] : cases) {
      expected.push_back({"shadow_texel(" + label + ", size 64).x", texel(uv.x)});
      expected.push_back({"shadow_texel(" + label + ", size 64).y", texel(uv.y)});
    }
  });
  return values_check(
      check_header("07.2", points, "shadow_texel: floor(uv size), outside stays outside, NaN -1"),
      GFXLAB_RUNS([cases] {
        Values out;
        for (const auto& [label, uv] : cases) {
          const glm::ivec2 t = shadow_texel(uv, size);
          out.push_back({"shadow_texel(" + label + ", size 64).x", t.x});
          out.push_back({"shadow_texel(" + label + ", size 64).y", t.y});
        }
        return out;
      }),
      expected);
}

/// A 4 x 4 map: depth 0.1 (x + 4 y) / 16 + 0.2 (row 0 nearest), texel (3, 3) empty (1).
ShadowMap small_map() {
  ShadowMap map;
  map.size = 4;
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) map.depth.push_back(0.2f + 0.1f * static_cast<float>(x + 4 * y) / 16.0f);
  map.depth[15] = 1.0f;
  return map;
}

Check shadow_test_check(double points) {
  struct Case {
    std::string label;
    int x, y;
    float depth, bias;
  };
  const ShadowMap map = small_map();
  const std::vector<Case> cases = {
      {"in front of the stored depth", 1, 1, 0.2f, 0},
      {"behind the stored depth", 1, 1, 0.5f, 0},
      {"exactly at the stored depth (a tie is lit)", 1, 1, map.depth[1 * 4 + 1], 0},
      {"behind, bias too small", 2, 0, 0.22f, 0.005f},
      {"behind, bias large enough", 2, 0, 0.22f, 0.01f},
      {"empty texel (stored 1)", 3, 3, 0.99f, 0},
      {"beyond the far plane, empty texel", 3, 3, 1.2f, 0},
      {"outside the map (border 1)", 5, 1, 0.9f, 0},
      {"outside the map, negative", -1, -2, 0.9f, 0},
  };
  Values expected;
  GFXLAB_EXPECTS({
    for (const Case& c : cases) {
      const double stored = (c.x < 0 || c.y < 0 || c.x >= 4 || c.y >= 4)
                                ? 1.0
                                : map.depth[static_cast<std::size_t>(c.y * 4 + c.x)];
      expected.push_back({"shadow_test(" + c.label + ")", double{c.depth} - c.bias <= stored ? 1.0 : 0.0});
    }
  });
  return values_check(check_header("07.2", points, "shadow_test: lit when depth - bias <= stored depth"),
                      GFXLAB_RUNS([cases, map] {
                        Values out;
                        for (const Case& c : cases)
                          out.push_back({"shadow_test(" + c.label + ")",
                                         shadow_test(map, c.x, c.y, c.depth, c.bias) ? 1.0 : 0.0});
                        return out;
                      }),
                      expected);
}

// ---- 07.3

Check bias_check(double points) {
  const std::vector<std::pair<std::string, float>> angles = {
      {"N.L = 1", 1.0f},
      {"30 degrees", std::cos(glm::radians(30.0f))},
      {"60 degrees", 0.5f},
      {"80 degrees", std::cos(glm::radians(80.0f))},
      {"89.9 degrees (clamped)", std::cos(glm::radians(89.9f))},
      {"N.L = 0", 0.0f},
      {"N.L < 0", -0.4f},
      {"N.L NaN", kNan},
  };
  const std::vector<std::pair<std::string, BiasMode>> modes = {{"none", BiasMode::None},
                                                               {"constant", BiasMode::Constant},
                                                               {"slope_scaled", BiasMode::SlopeScaled},
                                                               {"normal_offset", BiasMode::NormalOffset}};
  Values expected;
  GFXLAB_EXPECTS({
    for (const auto& [mode_name, mode] : modes)
      for (const auto& [label, c] : angles)
        expected.push_back(
            {"shadow_bias(" + mode_name + ", 0.003, " + label + ")", reference_shadow_bias(mode, 0.003, c)});
  });
  return values_check(
      check_header("07.3", points, "shadow_bias: constant and slope-scaled (tan clamped to [1, 10])"),
      GFXLAB_RUNS([angles, modes] {
        Values out;
        for (const auto& [mode_name, mode] : modes)
          for (const auto& [label, c] : angles)
            out.push_back(
                {"shadow_bias(" + mode_name + ", 0.003, " + label + ")", shadow_bias(mode, 0.003f, c)});
        return out;
      }),
      expected);
}

Check offset_check(double points) {
  const Light sun = directional({-1, -2, -0.5f});
  const Light cone = spot({1, 3, 0.5f}, {0, -1, 0}, 30, 0.2f, 20);
  Light point;
  point.type = LightType::Point;
  const std::vector<std::tuple<std::string, Light, glm::vec3, int>> cases = {
      {"directional, 512", sun, {0, 0, 0}, 512},
      {"directional, 2048", sun, {3, 1, 2}, 2048},
      {"spot, 2 below", cone, {1, 1, 0.5f}, 1024},
      {"spot, off axis", cone, {2, 0, 1}, 256},
      {"spot, nearer than shadow_near", cone, {1, 2.95f, 0.5f}, 1024},
      {"spot, behind the light", cone, {1, 4, 0.5f}, 1024},
      {"point light (no map)", point, {0, 0, 0}, 1024},
      {"size 0", sun, {0, 0, 0}, 0},
  };
  const std::vector<std::tuple<std::string, glm::vec3, glm::vec3, float, float>> offsets = {
      {"up, 1.5 texels of 0.01", {1, 2, 3}, {0, 1, 0}, 1.5f, 0.01f},
      {"tilted, 2 texels of 0.004", {0, 0, 0}, glm::normalize(glm::vec3(1, 1, 0)), 2, 0.004f},
      {"zero normal", {1, 1, 1}, {0, 0, 0}, 3, 0.1f},
  };
  Values expected;
  GFXLAB_EXPECTS({
    for (const auto& [label, light, p, size] : cases)
      expected.push_back({"texel_world_size(" + label + ")",
                          reference_texel_world_size(light, kBounds, glm::dvec3(p), size)});
    for (const auto& [label, p, n, k, t] : offsets) {
      const glm::dvec3 e = glm::dvec3(p) + glm::dvec3(n) * (double{k} * t);
      expected.push_back({"normal_offset_point(" + label + ").x", e.x});
      expected.push_back({"normal_offset_point(" + label + ").y", e.y});
      expected.push_back({"normal_offset_point(" + label + ").z", e.z});
    }
  });
  return values_check(
      check_header("07.3", points, "texel_world_size (directional, spot) and normal_offset_point"),
      GFXLAB_RUNS([cases, offsets] {
        Values out;
        for (const auto& [label, light, p, size] : cases)
          out.push_back({"texel_world_size(" + label + ")", texel_world_size(light, kBounds, p, size)});
        for (const auto& [label, p, n, k, t] : offsets) {
          const glm::vec3 e = normal_offset_point(p, n, k, t);
          out.push_back({"normal_offset_point(" + label + ").x", e.x});
          out.push_back({"normal_offset_point(" + label + ").y", e.y});
          out.push_back({"normal_offset_point(" + label + ").z", e.z});
        }
        return out;
      }),
      expected);
}

// ---- 07.4

/// An 8 x 8 map: a blocker of depth 0.3 over x in [2, 5], y in [3, 6], the floor at 0.7 elsewhere.
ShadowMap blocker_map() {
  ShadowMap map;
  map.size = 8;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) map.depth.push_back(x >= 2 && x <= 5 && y >= 3 && y <= 6 ? 0.3f : 0.7f);
  return map;
}

Check pcf_check(double points) {
  struct Case {
    std::string label;
    glm::vec2 uv;
    int radius;
  };
  const std::vector<Case> cases = {
      {"inside the blocker, r 0", {0.45f, 0.6f}, 0},
      {"inside the blocker, r 1", {0.45f, 0.6f}, 1},
      {"blocker edge, r 1", {0.3f, 0.6f}, 1},
      {"blocker corner, r 1", {0.3f, 0.45f}, 1},
      {"blocker edge, r 2", {0.3f, 0.6f}, 2},
      {"blocker centre, r 3", {0.5f, 0.6f}, 3},
      {"map corner (border taps), r 2", {0.01f, 0.99f}, 2},
      {"outside the map, r 1", {1.2f, 0.5f}, 1},
      {"negative radius (0)", {0.45f, 0.6f}, -2},
      {"radius 20 (clamped to 8)", {0.45f, 0.6f}, 20},
  };
  const ShadowMap map = blocker_map();
  Values expected;
  GFXLAB_EXPECTS({
    for (const Case& c : cases)
      expected.push_back({"pcf_visibility(" + c.label + ", depth 0.7, bias 0.01)",
                          reference_pcf_visibility(map, glm::dvec2(c.uv), 0.7, 0.01, c.radius)});
  });
  return values_check(
      check_header("07.4", points, "pcf_visibility: the fraction of lit taps, border taps lit"),
      GFXLAB_RUNS([cases, map] {
        Values out;
        for (const Case& c : cases)
          out.push_back({"pcf_visibility(" + c.label + ", depth 0.7, bias 0.01)",
                         pcf_visibility(map, c.uv, 0.7f, 0.01f, c.radius)});
        return out;
      }),
      expected);
}

// ---- 07.5

Check border_check(double points) {
  const ShadowMap map = small_map();
  const std::vector<std::pair<std::string, glm::ivec2>> texels = {
      {"(0, 0)", {0, 0}}, {"(2, 3)", {2, 3}}, {"(-1, 0)", {-1, 0}}, {"(4, 2)", {4, 2}}, {"(1, 99)", {1, 99}}};
  const std::vector<std::pair<std::string, glm::vec4>> frustum_points = {
      {"inside", {0.5f, 0.5f, 0.5f, 1}},
      {"on the edges", {0, 1, 1, 2}},
      {"u < 0", {-0.01f, 0.5f, 0.5f, 1}},
      {"v > 1", {0.5f, 1.01f, 0.5f, 1}},
      {"beyond far (d > 1)", {0.5f, 0.5f, 1.2f, 1}},
      {"before near (d < 0)", {0.5f, 0.5f, -0.1f, 1}},
      {"behind the light (w < 0)", {0.5f, 0.5f, 0.5f, -1}},
      {"w = 0", {0.5f, 0.5f, 0.5f, 0}},
      {"NaN", {kNan, 0.5f, 0.5f, 1}},
      {"infinite", {0.5f, kInf, 0.5f, 1}},
  };
  Values expected;
  GFXLAB_EXPECTS({
    for (const auto& [label, t] : texels)
      expected.push_back({"stored_depth" + label, (t.x < 0 || t.y < 0 || t.x >= 4 || t.y >= 4)
                                                      ? 1.0
                                                      : map.depth[static_cast<std::size_t>(t.y * 4 + t.x)]});
    expected.push_back({"stored_depth(empty map)", 1.0});
    for (const auto& [label, p] : frustum_points)
      expected.push_back(
          {"inside_light_frustum(" + label + ")", reference_inside_light_frustum(glm::dvec4(p)) ? 1.0 : 0.0});
  });
  return values_check(
      check_header("07.5", points, "stored_depth (border depth 1) and inside_light_frustum"),
      GFXLAB_RUNS([map, texels, frustum_points] {
        Values out;
        for (const auto& [label, t] : texels)
          out.push_back({"stored_depth" + label, stored_depth(map, t.x, t.y)});
        out.push_back({"stored_depth(empty map)", stored_depth(ShadowMap{}, 0, 0)});
        for (const auto& [label, p] : frustum_points)
          out.push_back({"inside_light_frustum(" + label + ")", inside_light_frustum(p) ? 1.0 : 0.0});
        return out;
      }),
      expected);
}

/// The 07.5 casters' lights: the sun and the spot over the depth scene, 64 x 64 maps.
const Light kVisibilitySun = directional({0.3f, -1, 0.2f});
const Light kVisibilitySpot = spot({0.2f, 2.5f, 0.1f}, {0, -1, 0}, 35, 0.5f, 6);
constexpr int kVisibilityMap = 64;

#if !defined(GFXLAB_CHECK_RUNNER)
/// A caster over the depth scene with the framework's own matrix and map (ray-cast, stored as
/// floats): the grader's side.
ShadowCaster reference_caster(const Light& light, int size) {
  const DepthScene scene = depth_scene(light, size);
  ShadowCaster caster;
  caster.light = light;
  caster.bounds = shadow_bounds(scene.positions);
  caster.view_projection = glm::mat4(scene.reference_matrix());
  const ReferenceDepthMap truth =
      reference_depth_map(scene.positions, scene.indices, glm::dmat4(caster.view_projection), size);
  caster.map.size = size;
  for (double d : truth.depth) caster.map.depth.push_back(static_cast<float>(d));
  return caster;
}

/// The two reference casters as the grader gives them: "<name>" a matrix, "<name>_map" the depths
/// (in red, texel (x, y) at pixel (x, y)).
Artifact visibility_casters() {
  Artifact given;
  for (const auto& [name, light] : {std::pair{"sun", kVisibilitySun}, std::pair{"cone", kVisibilitySpot}}) {
    const ShadowCaster c = reference_caster(light, kVisibilityMap);
    give_matrix(given, name, glm::dmat4(c.view_projection));
    Image map(c.map.size, c.map.size);
    for (int y = 0; y < c.map.size; ++y)
      for (int x = 0; x < c.map.size; ++x)
        map.at(x, y) = Color(c.map.depth[static_cast<std::size_t>(y) * c.map.size + x], 0, 0, 1);
    given.images[std::string(name) + "_map"] = map;
  }
  return given;
}
#endif

/// The caster `name` of visibility_casters, as the runner reads it from what the grader gave.
[[maybe_unused]] ShadowCaster given_caster(const Artifact& given, const std::string& name) {
  const auto it = given.images.find(name + "_map");
  if (it == given.images.end()) throw InputError("the grader gave no " + name + "_map");
  ShadowCaster caster;
  caster.light = name == "sun" ? kVisibilitySun : kVisibilitySpot;
  caster.bounds = shadow_bounds(depth_scene(caster.light, kVisibilityMap).positions);
  caster.view_projection = given_matrix(given, name);
  caster.map.size = it->second.width();
  for (int y = 0; y < it->second.height(); ++y)
    for (int x = 0; x < it->second.width(); ++x) caster.map.depth.push_back(it->second.at(x, y).r);
  return caster;
}

Check visibility_check(double points) {
  ShadowSettings plain;
  plain.bias = BiasMode::Constant;
  plain.bias_amount = 0.004f;
  ShadowSettings filtered = plain;
  filtered.pcf_radius = 2;
  ShadowSettings offset;
  offset.bias = BiasMode::NormalOffset;
  offset.normal_offset_texels = 2;
  const glm::vec3 up(0, 1, 0);
  struct Case {
    std::string label;
    std::string caster;  ///< "sun" or "cone" (visibility_casters)
    glm::vec3 p, n;
    ShadowSettings settings;
  };
  const std::vector<Case> cases = {
      {"sun, floor under the table", "sun", {-0.1f, 0, 0.05f}, up, plain},
      {"sun, floor in the open", "sun", {-0.8f, 0, 0.8f}, up, plain},
      {"sun, table top", "sun", {0, 0.5f, 0}, up, plain},
      {"sun, shadow edge, pcf 2", "sun", {-0.2f, 0, -0.48f}, up, filtered},
      {"sun, floor under the table, normal offset", "sun", {-0.1f, 0, 0.05f}, up, offset},
      {"sun, table top, normal offset", "sun", {0.1f, 0.5f, 0.1f}, {0, 3, 0}, offset},
      {"sun, outside the bounds", "sun", {9, 0, 9}, up, plain},
      {"spot, floor under the table", "cone", {0.1f, 0, 0.05f}, up, plain},
      {"spot, floor in the light", "cone", {0.85f, 0, -0.2f}, up, filtered},
      {"spot, behind the light", "cone", {0.2f, 4, 0.1f}, up, plain},
      {"spot, beyond its far plane", "cone", {0.2f, -5, 0.1f}, up, plain},
      {"NaN point", "sun", {kNan, 0, 0}, up, plain},
      {"infinite point", "cone", {0, -kInf, 0}, up, filtered},
      {"NaN normal", "sun", {-0.1f, 0, 0.05f}, {kNan, 1, 0}, offset},
  };
  Values expected;
  GFXLAB_EXPECTS({
    const Artifact given = visibility_casters();
    const ShadowCaster sun = given_caster(given, "sun"), cone = given_caster(given, "cone");
    for (const Case& c : cases)
      expected.push_back({"shadow_visibility(" + c.label + ")",
                          reference_shadow_visibility(c.caster == "sun" ? sun : cone, glm::dvec3(c.p),
                                                      glm::dvec3(c.n), c.settings)});
  });
  return given_values_check(
      check_header("07.5", points, "shadow_visibility: bias, offset, PCF; outside the frustum and NaN lit"),
      GFXLAB_RUNS([cases](const Artifact& given) {
        const ShadowCaster sun = given_caster(given, "sun"), cone = given_caster(given, "cone");
        Values out;
        for (const Case& c : cases)
          out.push_back({"shadow_visibility(" + c.label + ")",
                         shadow_visibility(c.caster == "sun" ? sun : cone, c.p, c.n, c.settings)});
        return out;
      }),
      GFXLAB_EXPECTS(visibility_casters), expected);
}

/// Module 07's image checks: each version's shadows against its golden.
ImageCheckTable image_table(const std::string& folder) {
  return {scenes_folder(folder),
          {2, 0.002},
          {2, 0.005},
          {
              {"07.3",
               5,
               "slope-scaled bias at a grazing light, visibility (cpu)",
               "cpu",
               "grazing_light",
               {"view=visibility", "bias=slope_scaled", "pcf_radius=0"},
               "grazing_light-cpu-visibility-slope_scaled"},
              {"07.4",
               5,
               "PCF radius 2: box and sphere in the sun (cpu)",
               "cpu",
               "box_sphere_sun",
               {"pcf_radius=2"},
               "box_sphere_sun-cpu-pcf2"},
              // 07.6 The GL version (the student's shadow_maps.vert / shadow_maps.frag).
              {"07.6",
               8,
               "GLSL shadows: box and sphere in the sun, PCF 1 (gl)",
               "gl",
               "box_sphere_sun",
               {},
               "box_sphere_sun-gl-pcf1"},
              {"07.6",
               8,
               "GLSL spot light shadows, visibility, PCF 2, constant bias (gl)",
               "gl",
               "spot_columns",
               {"view=visibility", "pcf_radius=2", "bias=constant"},
               "spot_columns-gl-visibility-pcf2-constant"},
              {"07.6",
               7,
               "GLSL normal offset at a grazing light, visibility (gl)",
               "gl",
               "grazing_light",
               {"view=visibility", "bias=normal_offset", "pcf_radius=0"},
               "grazing_light-gl-visibility-normal_offset"},
              {"07.6",
               7,
               "GLSL shaded spot light, slope-scaled bias, PCF 1 (gl)",
               "gl",
               "spot_columns",
               {},
               "spot_columns-gl-pcf1",
               Visibility::Hidden},
          }};
}

}  // namespace

std::vector<Check> shadow_maps_checks(const ModuleName& name) {
  std::vector<Check> checks = {
      // 07.1 The light's frustum and the depth pass. Lights of their own: 07.4's visibility check hands
      // the child ray-cast depth maps of this scene, which must not be 07.1's expected maps seen from
      // another size.
      matrix_check(6),
      depth_pass_check(5, "directional light", directional({-0.35f, -1, 0.25f}), 24),
      depth_pass_check(4, "spot light", spot({-0.15f, 2.4f, 0.2f}, {0.05f, -1, 0}, 35, 0.5f, 6), 24),
      // 07.2 Light space and the shadow test; 07.3 biases; 07.4 PCF; 07.5 the border rule and visibility.
      light_space_check(6),
      texel_check(4),
      shadow_test_check(5),
      bias_check(6),
      offset_check(4),
      pcf_check(10),
      border_check(4),
      visibility_check(6),
  };
  append(checks, image_checks(image_table(name.folder())));
  return in_task_order(std::move(checks));
}

}  // namespace gfxlab
