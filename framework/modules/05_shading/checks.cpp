// Module 05's graded checks: which task each tests, its points, what it runs (GFXLAB_RUNS: the
// check runner's side) and what it expects (GFXLAB_EXPECTS: the grader's side); see module_api/check.h.
#include <cmath>
#include <limits>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>

#include "contracts/shading.h"
#include "core/timing.h"
#include "module_api/check_kinds.h"
#include "module_api/module.h"
#include "modules/05_shading/truth.h"

namespace gfxlab {

namespace {

using namespace shading;

constexpr double kAbsolute = 1e-5, kRelative = 1e-3;  // float results against the double reference

using Values = NamedValues;

/// A function-level check of values within kAbsolute + kRelative |expected| of the framework's
/// double-precision reference (module_api/check_kinds.h).
Check values_check(const CheckHeader& h, std::function<Values()> compute, Values expected) {
  return named_values_check(h, std::move(compute), std::move(expected), ValueTolerance{kAbsolute, kRelative});
}

void put(Values& out, const std::string& name, glm::dvec3 v) {
  out.push_back({name + ".r", v.x});
  out.push_back({name + ".g", v.y});
  out.push_back({name + ".b", v.z});
}

std::string text(glm::vec3 v) {
  std::ostringstream s;
  s.precision(4);
  s << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return s.str();
}

const float kNan = std::numeric_limits<float>::quiet_NaN();

/// One case of a reflection term: inputs and a label.
struct TermCase {
  std::string label;
  glm::vec3 k{0};
  float shininess = 0;
  glm::vec3 n{0}, l{0}, v{0}, radiance{0};
};

/// `v` at unit length: a case's input, the same on the runner's side and the grader's.
glm::vec3 unit(glm::vec3 v) {
  return glm::normalize(v);
}

std::vector<TermCase> term_cases() {
  const glm::vec3 up(0, 1, 0);
  return {
      {"lit from above", {0.8f, 0.4f, 0.2f}, 32, up, up, unit({0, 1, 1}), {1, 1, 1}},
      {"oblique light", {0.8f, 0.4f, 0.2f}, 32, up, unit({1, 1, 0}), unit({-1, 1, 0.2f}), {2, 1.5f, 0.5f}},
      {"grazing light", {1, 1, 1}, 8, up, unit({1, 1e-3f, 0}), unit({-1, 1, 0}), {1, 1, 1}},
      {"light behind (N.L < 0)", {1, 1, 1}, 8, up, unit({0.3f, -1, 0}), unit({-0.3f, 1, 0}), {5, 5, 5}},
      // N.L < 0, yet without the N.L guard R.V = 0.88 and N.H = 0.97: both lobes would be bright.
      {"below the horizon, R.V > 0", {1, 1, 1}, 8, up, unit({1, -0.2f, 0}), unit({-1, 0.3f, 0}), {2, 2, 2}},
      // N.L < 0 and R.V < 0 (Phong gives 0 either way), but N.H = 0.67: Blinn-Phong's guard matters.
      {"below the horizon, N.H > 0", {1, 1, 1}, 4, up, unit({1, -0.3f, 0}), unit({-0.2f, 1, 0}), {2, 2, 2}},
      {"mirror direction", {0.5f, 0.5f, 0.5f}, 16, up, unit({1, 1, 0}), unit({-1, 1, 0}), {1, 1, 1}},
      {"shininess 0", {0.5f, 0.6f, 0.7f}, 0, up, unit({1, 1, 0}), unit({1, -0.2f, 0}), {1, 1, 1}},
      {"shininess 1", {0.5f, 0.6f, 0.7f}, 1, up, unit({1, 1, 0}), unit({-1, 2, 0}), {1, 1, 1}},
      {"shininess 1e4", {0.5f, 0.6f, 0.7f}, 1e4f, up, unit({1, 1, 0}), unit({-1, 1.0002f, 0}), {3, 3, 3}},
      {"zero normal", {1, 1, 1}, 8, {0, 0, 0}, up, up, {1, 1, 1}},
      {"viewer below the surface", {1, 1, 1}, 4, up, unit({1, 1, 0}), unit({-1, -1, 0}), {1, 1, 1}},
  };
}

enum class Term { Diffuse, Phong, Blinn };

Check term_check(const std::string& task, double points, Term term, const std::string& what) {
  const std::vector<TermCase> cases = term_cases();
  const auto name = [term](const TermCase& c) {
    const char* f = term == Term::Diffuse ? "diffuse"
                    : term == Term::Phong ? "phong_specular"
                                          : "blinn_phong_specular";
    return std::string(f) + "(" + c.label + ", N = " + text(c.n) + ", L = " + text(c.l) +
           (term == Term::Diffuse ? "" : ", V = " + text(c.v)) + ")";
  };
  const Values expected = GFXLAB_EXPECTS([&] {
    Values values;
    for (const TermCase& c : cases) {
      const glm::dvec3 k(c.k), n(c.n), l(c.l), v(c.v), r(c.radiance);
      put(values, name(c),
          term == Term::Diffuse ? reference_diffuse(k, n, l, r)
          : term == Term::Phong ? reference_phong_specular(k, c.shininess, n, l, v, r)
                                : reference_blinn_phong_specular(k, c.shininess, n, l, v, r));
    }
    return values;
  }());
  return values_check(
      check_header(task, points, what), GFXLAB_RUNS([cases, term, name] {
        Values out;
        for (const TermCase& c : cases)
          put(out, name(c),
              glm::dvec3(term == Term::Diffuse ? diffuse(c.k, c.n, c.l, c.radiance)
                         : term == Term::Phong
                             ? phong_specular(c.k, c.shininess, c.n, c.l, c.v, c.radiance)
                             : blinn_phong_specular(c.k, c.shininess, c.n, c.l, c.v, c.radiance)));
        return out;
      }),
      expected);
}

Light make_light(LightType type, glm::vec3 color, float intensity, glm::vec3 position = {0, 0, 0},
                 glm::vec3 direction = {0, -1, 0}, float inner = 20, float outer = 30) {
  Light l;
  l.type = type;
  l.name = light_type_name(type);
  l.color = color;
  l.intensity = intensity;
  l.position = position;
  l.direction = unit(direction);
  l.inner_degrees = inner;
  l.outer_degrees = outer;
  return l;
}

struct ArrivalCase {
  std::string label;
  Light light;
  glm::vec3 point{0};
};

std::vector<ArrivalCase> arrival_cases() {
  const glm::vec3 white(1, 1, 1), warm(1, 0.8f, 0.6f);
  return {
      {"ambient", make_light(LightType::Ambient, warm, 0.25f), {1, 2, 3}},
      {"directional", make_light(LightType::Directional, warm, 2, {}, {-1, -2, -0.5f}), {3, 0, 1}},
      {"point at distance 2", make_light(LightType::Point, white, 8, {0, 2, 0}), {0, 0, 0}},
      {"point at distance 5 (1/d^2)", make_light(LightType::Point, warm, 10, {3, 4, 0}), {0, 0, 0}},
      {"point on the surface (d = 0)", make_light(LightType::Point, white, 3, {1, 1, 1}), {1, 1, 1}},
      {"point at d = 1e-3 (d^2 clamped)", make_light(LightType::Point, white, 1, {0, 1e-3f, 0}), {0, 0, 0}},
      {"huge point light (radiance clamp)",
       make_light(LightType::Point, white, 3e38f, {0, 1e-3f, 0}),
       {0, 0, 0}},
      {"spot on its axis", make_light(LightType::Spot, white, 4, {0, 2, 0}, {0, -1, 0}, 15, 30), {0, 0, 0}},
      {"spot inside the inner cone",
       make_light(LightType::Spot, white, 4, {0, 2, 0}, {0, -1, 0}, 15, 30),
       {0.4f, 0, 0}},
      {"spot between the cones",
       make_light(LightType::Spot, white, 4, {0, 2, 0}, {0, -1, 0}, 15, 30),
       {0.8f, 0, 0}},
      {"spot outside the outer cone",
       make_light(LightType::Spot, white, 4, {0, 2, 0}, {0, -1, 0}, 15, 30),
       {1.5f, 0, 0}},
      {"spot, inner == outer, inside",
       make_light(LightType::Spot, warm, 4, {0, 2, 0}, {0, -1, 0}, 25, 25),
       {0.8f, 0, 0}},
      {"spot, inner == outer, outside",
       make_light(LightType::Spot, warm, 4, {0, 2, 0}, {0, -1, 0}, 25, 25),
       {1.0f, 0, 0}},
      {"spot at the point", make_light(LightType::Spot, white, 4, {0, 2, 0}, {0, -1, 0}, 15, 30), {0, 2, 0}},
  };
}

Check arrival_check(double points, const std::string& what, std::size_t first, std::size_t last) {
  std::vector<ArrivalCase> cases = arrival_cases();
  cases = std::vector<ArrivalCase>(cases.begin() + static_cast<std::ptrdiff_t>(first),
                                   cases.begin() + static_cast<std::ptrdiff_t>(last));
  const Values expected = GFXLAB_EXPECTS([&] {
    Values values;
    for (const ArrivalCase& c : cases) {
      const ReferenceArrival a = reference_light_arriving(c.light, glm::dvec3(c.point));
      put(values, "light_arriving(" + c.label + ").to_light", a.to_light);
      put(values, "light_arriving(" + c.label + ").radiance", a.radiance);
    }
    return values;
  }());
  return values_check(check_header("05.4", points, what), GFXLAB_RUNS([cases] {
                        Values out;
                        for (const ArrivalCase& c : cases) {
                          const LightArrival a = light_arriving(c.light, c.point);
                          put(out, "light_arriving(" + c.label + ").to_light", glm::dvec3(a.to_light));
                          put(out, "light_arriving(" + c.label + ").radiance", glm::dvec3(a.radiance));
                        }
                        return out;
                      }),
                      expected);
}

struct ShadeCase {
  std::string label;
  SurfacePoint surface;
  std::vector<Light> lights;
  SpecularModel model = SpecularModel::Phong;
};

std::vector<ShadeCase> shade_cases() {
  SurfacePoint s;
  s.position = {0.2f, 0.1f, 0.3f};
  s.normal = {0.1f, 0.9f, 0.2f};  // not unit: shade_point normalises
  s.kd = {0.7f, 0.3f, 0.2f};
  s.ka = {0.1f, 0.05f, 0.05f};
  s.ks = {0.5f, 0.5f, 0.5f};
  s.shininess = 24;
  const std::vector<Light> lights = {
      make_light(LightType::Ambient, {1, 1, 1}, 0.3f),
      make_light(LightType::Directional, {1, 0.9f, 0.8f}, 0.6f, {}, {-0.3f, -1, -0.2f}),
      make_light(LightType::Point, {0.8f, 0.8f, 1}, 6, {1, 2, 2}),
      make_light(LightType::Spot, {1, 1, 1}, 5, {0, 2, 0}, {0.05f, -1, 0.1f}, 10, 25)};
  SurfacePoint zero = s, nan = s, behind = s;
  zero.normal = {0, 0, 0};
  nan.normal = {kNan, 0, 1};
  behind.normal = {0, -1, 0};
  SurfacePoint shiny0 = s, shiny1 = s, shiny1e4 = s;
  shiny0.shininess = 0, shiny1.shininess = 1, shiny1e4.shininess = 1e4f;
  const std::vector<Light> blinding = {make_light(LightType::Point, {1, 1, 1}, 1e30f, {0.2f, 0.6f, 0.3f}),
                                       make_light(LightType::Directional, {1, 1, 1}, 3e38f, {}, {0, -1, 0})};
  return {
      {"all four light types, Phong", s, lights, SpecularModel::Phong},
      {"all four light types, Blinn-Phong", s, lights, SpecularModel::BlinnPhong},
      {"ambient only", s, {lights[0]}, SpecularModel::Phong},
      {"no lights", s, {}, SpecularModel::Phong},
      {"zero normal (ambient only)", zero, lights, SpecularModel::Phong},
      {"NaN normal (ambient only)", nan, lights, SpecularModel::BlinnPhong},
      {"lights behind the surface", behind, lights, SpecularModel::Phong},
      {"shininess 0", shiny0, {lights[1]}, SpecularModel::Phong},
      {"shininess 1", shiny1, {lights[1], lights[2]}, SpecularModel::BlinnPhong},
      {"shininess 1e4", shiny1e4, lights, SpecularModel::Phong},
      {"overflowing lights (clamped to 1)", s, blinding, SpecularModel::Phong},
  };
}

Check shade_check(double points) {
  const std::vector<ShadeCase> cases = shade_cases();
  const glm::vec3 eye(0.5f, 1.5f, 3);
  const Values expected = GFXLAB_EXPECTS([&] {
    Values values;
    for (const ShadeCase& c : cases)
      put(values, "shade_point(" + c.label + ")",
          reference_shade_point(c.surface, glm::dvec3(eye), c.lights, c.model));
    return values;
  }());
  return values_check(
      check_header("05.3", points,
                   "shade_point: ambient + diffuse + specular over all lights, the edge-case rules"),
      GFXLAB_RUNS([cases, eye] {
        Values out;
        for (const ShadeCase& c : cases)
          put(out, "shade_point(" + c.label + ")",
              glm::dvec3(shade_point(c.surface, eye, c.lights, c.model)));
        return out;
      }),
      expected);
}

void put_matrix(Values& out, const std::string& name, const glm::dmat3& m) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      out.push_back({name + "[" + std::to_string(c) + "][" + std::to_string(r) + "]", m[c][r]});
}

glm::mat4 trs(glm::vec3 t, glm::vec3 degrees, glm::vec3 s) {
  glm::mat4 m = glm::translate(glm::mat4(1.0f), t);
  m = glm::rotate(m, glm::radians(degrees.z), {0, 0, 1});
  m = glm::rotate(m, glm::radians(degrees.y), {0, 1, 0});
  m = glm::rotate(m, glm::radians(degrees.x), {1, 0, 0});
  return glm::scale(m, s);
}

Check normal_matrix_check(double points) {
  const std::vector<std::pair<std::string, glm::mat4>> models = {
      {"identity", glm::mat4(1.0f)},
      {"translation only", trs({3, -2, 5}, {0, 0, 0}, {1, 1, 1})},
      {"rotation", trs({0, 0, 0}, {30, 45, 10}, {1, 1, 1})},
      {"uniform scale 2", trs({1, 0, 0}, {0, 0, 0}, {2, 2, 2})},
      {"non-uniform scale (3, 0.5, 1), rotated", trs({0, 1, 0}, {20, -35, 5}, {3, 0.5f, 1})},
      {"singular (scale y 0)", trs({0, 0, 0}, {0, 0, 0}, {1, 0, 1})},
  };
  const Values expected = GFXLAB_EXPECTS([&] {
    Values values;
    for (const auto& [label, m] : models)
      put_matrix(values, "normal_matrix(" + label + ")", reference_normal_matrix(glm::dmat4(m)));
    put(values, "face_normal(xy-plane, CCW)", reference_normalize(glm::dvec3(0, 0, 1)));
    put(values, "face_normal(xy-plane, CW)", reference_normalize(glm::dvec3(0, 0, -1)));
    put(values, "face_normal(tilted)",
        reference_normalize(glm::cross(glm::dvec3(1, 2, 0.5) - glm::dvec3(0.5, 0, 0),
                                       glm::dvec3(-1, 0.25, 2) - glm::dvec3(0.5, 0, 0))));
    put(values, "face_normal(degenerate)", glm::dvec3(0));
    return values;
  }());
  return values_check(
      check_header("05.5", points,
                   "normal_matrix (inverse transpose, non-uniform scale, singular) and face_normal"),
      GFXLAB_RUNS([models] {
        const glm::vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0), d(2, 0, 0);
        Values out;
        for (const auto& [label, m] : models)
          put_matrix(out, "normal_matrix(" + label + ")", glm::dmat3(normal_matrix(m)));
        put(out, "face_normal(xy-plane, CCW)", glm::dvec3(face_normal(a, b, c)));
        put(out, "face_normal(xy-plane, CW)", glm::dvec3(face_normal(a, c, b)));
        put(out, "face_normal(tilted)", glm::dvec3(face_normal({0.5f, 0, 0}, {1, 2, 0.5f}, {-1, 0.25f, 2})));
        put(out, "face_normal(degenerate)", glm::dvec3(face_normal(a, b, d)));
        return out;
      }),
      expected);
}

/// Module 05's image checks: the three modes and the light types, each version against its golden.
ImageCheckTable image_table(const std::string& folder) {
  return {scenes_folder(folder),
          {2, 0.002},
          {2, 0.005},
          {
              // 05.5 Normals and the three modes (CPU).
              {"05.5",
               4,
               "flat shading: sphere, point light (cpu)",
               "cpu",
               "sphere_point",
               {"shading=flat"},
               "sphere_point-cpu-flat"},
              {"05.5",
               4,
               "Gouraud shading: sphere, point light (cpu)",
               "cpu",
               "sphere_point",
               {"shading=gouraud"},
               "sphere_point-cpu-gouraud"},
              {"05.5",
               4,
               "Phong shading: sphere, point light (cpu)",
               "cpu",
               "sphere_point",
               {"shading=phong"},
               "sphere_point-cpu-phong"},
              {"05.5",
               3,
               "normal matrix: non-uniform scale, Phong shading (cpu)",
               "cpu",
               "non_uniform_scale",
               {"shading=phong"},
               "non_uniform_scale-cpu-phong"},
              {"05.5",
               2,
               "all light types, Blinn-Phong, Phong shading (cpu)",
               "cpu",
               "lights_all_types",
               {"shading=phong", "specular=blinn_phong"},
               "lights_all_types-cpu-phong-blinn_phong",
               Visibility::AfterDueDate},
              // 05.6 The GL version (the student's lighting.glsl, shading.vert and shading.frag).
              {"05.6",
               5,
               "GLSL flat shading: sphere, point light (gl)",
               "gl",
               "sphere_point",
               {"shading=flat"},
               "sphere_point-gl-flat"},
              {"05.6",
               5,
               "GLSL Gouraud shading: sphere, point light (gl)",
               "gl",
               "sphere_point",
               {"shading=gouraud"},
               "sphere_point-gl-gouraud"},
              {"05.6",
               3,
               "GLSL Phong shading: sphere, point light (gl)",
               "gl",
               "sphere_point",
               {"shading=phong"},
               "sphere_point-gl-phong"},
              {"05.6",
               2,
               "GLSL Phong shading: rim light behind the sphere (N.L < 0, R.V > 0) (gl)",
               "gl",
               "sphere_rim_light",
               {"shading=phong"},
               "sphere_rim_light-gl-phong"},
              {"05.6",
               5,
               "GLSL all light types, Blinn-Phong, Phong shading (gl)",
               "gl",
               "lights_all_types",
               {"shading=phong", "specular=blinn_phong"},
               "lights_all_types-gl-phong-blinn_phong"},
              {"05.6",
               5,
               "GLSL normal matrix: non-uniform scale, Gouraud shading (gl)",
               "gl",
               "non_uniform_scale",
               {"shading=gouraud"},
               "non_uniform_scale-gl-gouraud",
               Visibility::Hidden},
          }};
}

}  // namespace

std::vector<Check> shading_checks(const ModuleName& name) {
  std::vector<Check> checks = {
      term_check("05.1", 10, Term::Diffuse, "diffuse: kd max(0, N.L) radiance, light behind gives 0"),
      term_check("05.2", 10, Term::Phong, "phong_specular: R.V, shininess 0, 1 and 1e4, N.L < 0"),
      term_check("05.3", 7, Term::Blinn,
                 "blinn_phong_specular: the half vector, shininess 0, 1, 1e4, N.L < 0"),
      shade_check(8),
      arrival_check(7, "light_arriving: ambient, directional, point (1/d^2, d -> 0, clamp)", 0, 7),
      arrival_check(8, "light_arriving: spot cone, smooth edge, inner == outer", 7, 14),
      normal_matrix_check(8),
  };
  append(checks, image_checks(image_table(name.folder())));
  return in_task_order(std::move(checks));
}

}  // namespace gfxlab
