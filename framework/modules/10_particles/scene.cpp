// Module 10: the scene's `simulation` section (see scene.h).
#include "modules/10_particles/scene.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/recent_cache.h"
#include "scene/json_reader.h"
#include "scene/objects.h"
#include "scene/sections.h"

namespace gfxlab::particles {

namespace {

/// Module 10's section of a scene file: particles, springs, a cloth, colliders, forces, the integrator
/// and its step. Its particles are 3D objects to draw (a depth buffer).
const char* const kSection = "simulation";
[[maybe_unused]] const bool kSectionDeclared = declare_module_section({kSection, "simulation", true});

Vec3 dvec3(const JsonNode& node) {
  return Vec3(node.vec3());
}

/// A number in [lo, hi] (the message names the range).
double number_in(const JsonNode& node, double lo, double hi, const std::string& what) {
  const double v = node.number();
  if (!(v >= lo && v <= hi)) node.fail("expected " + what);
  return v;
}

double positive(const JsonNode& node, const std::string& what) {
  const double v = node.number();
  if (!(v > 0.0)) node.fail("expected " + what + " > 0, got " + std::to_string(v));
  return v;
}

void add_particles(SimScene& out, const JsonNode& list) {
  for (std::size_t i = 0; i < list.array_size(); ++i) {
    const JsonNode p = list.at(i);
    p.check_keys({"position", "velocity", "mass", "pinned"});
    out.start.x.push_back(dvec3(p["position"]));
    out.start.v.push_back(p.has("velocity") ? dvec3(p["velocity"]) : Vec3(0.0));
    out.system.mass.push_back(p.has("mass") ? positive(p["mass"], "a mass") : 1.0);
    const bool pinned = p.has("pinned") && p["pinned"].boolean();
    out.system.pinned.push_back(pinned ? 1 : 0);
    if (pinned && out.start.v.back() != Vec3(0.0))
      p["velocity"].fail("a pinned particle's velocity must be zero");
  }
}

void add_springs(SimScene& out, const JsonNode& list) {
  const int count = static_cast<int>(out.start.x.size());
  for (std::size_t i = 0; i < list.array_size(); ++i) {
    const JsonNode s = list.at(i);
    s.check_keys({"a", "b", "stiffness", "damping", "rest_length"});
    Spring spring;
    spring.a = s["a"].integer(0, count - 1);
    spring.b = s["b"].integer(0, count - 1);
    if (spring.a == spring.b) s["b"].fail("a spring joins two different particles");
    spring.stiffness = number_in(s["stiffness"], 0.0, 1e12, "a stiffness in [0, 1e12] N/m");
    spring.damping =
        s.has("damping") ? number_in(s["damping"], 0.0, 1e9, "a damping in [0, 1e9] N s/m") : 0.0;
    const auto a = static_cast<std::size_t>(spring.a), b = static_cast<std::size_t>(spring.b);
    spring.rest_length = s.has("rest_length")
                             ? number_in(s["rest_length"], 0.0, 1e6, "a rest length in [0, 1e6] m")
                             : glm::length(out.start.x[b] - out.start.x[a]);
    out.system.springs.push_back(spring);
  }
}

/// The cloth's rest grid, its pins and its springs (through the student's cloth_springs, 10.5).
void add_cloth(SimScene& out, const JsonNode& c) {
  c.check_keys({"columns", "rows", "corner", "across", "up", "mass", "pins", "structural", "shear", "bend",
                "damping"});
  ClothGrid& grid = out.cloth;
  grid.columns = c["columns"].integer(2, 256);
  grid.rows = c["rows"].integer(2, 256);
  grid.first = static_cast<int>(out.start.x.size());
  const Vec3 corner = dvec3(c["corner"]), across = dvec3(c["across"]), up = dvec3(c["up"]);
  if (!(glm::length(glm::cross(across, up)) > 0.0)) c["up"].fail("across and up must span a plane");
  const double mass = c.has("mass") ? positive(c["mass"], "a total mass") : 1.0;
  const int n = grid.columns * grid.rows;
  std::vector<Vec3> rest;
  for (int r = 0; r < grid.rows; ++r)
    for (int k = 0; k < grid.columns; ++k)
      rest.push_back(corner + across * (k / double(grid.columns - 1)) + up * (r / double(grid.rows - 1)));
  for (const Vec3& p : rest) {
    out.start.x.push_back(p);
    out.start.v.push_back(Vec3(0.0));
    out.system.mass.push_back(mass / n);
    out.system.pinned.push_back(0);
  }
  if (c.has("pins")) {
    const JsonNode pins = c["pins"];
    std::vector<int> chosen;
    if (pins.value().is_string()) {
      if (pins.string() != "top_corners") pins.fail("expected \"top_corners\" or a list of particle indices");
      chosen = {n - grid.columns, n - 1};
    } else {
      for (std::size_t i = 0; i < pins.array_size(); ++i) chosen.push_back(pins.at(i).integer(0, n - 1));
    }
    for (int i : chosen) out.system.pinned[static_cast<std::size_t>(grid.first + i)] = 1;
  }
  ClothSettings& k = grid.springs;
  if (c.has("structural"))
    k.structural = number_in(c["structural"], 0.0, 1e12, "a stiffness in [0, 1e12] N/m");
  if (c.has("shear")) k.shear = number_in(c["shear"], 0.0, 1e12, "a stiffness in [0, 1e12] N/m");
  if (c.has("bend")) k.bend = number_in(c["bend"], 0.0, 1e12, "a stiffness in [0, 1e12] N/m");
  if (c.has("damping")) k.damping = number_in(c["damping"], 0.0, 1e9, "a damping in [0, 1e9] N s/m");
  for (Spring s : cloth_springs(grid.columns, grid.rows, rest, k)) {
    if (s.a < 0 || s.b < 0 || s.a >= n || s.b >= n || s.a == s.b)
      c.fail("cloth_springs (10.5) returned a spring joining " + std::to_string(s.a) + " and " +
             std::to_string(s.b) + " of a grid of " + std::to_string(n));
    s.a += grid.first;
    s.b += grid.first;
    out.system.springs.push_back(s);
  }
}

void add_colliders(SimScene& out, const JsonNode& list) {
  if (list.array_size() > static_cast<std::size_t>(kMaxColliders))
    list.fail(std::to_string(list.array_size()) + " colliders, module 10 takes at most " +
              std::to_string(kMaxColliders));
  for (std::size_t i = 0; i < list.array_size(); ++i) {
    const JsonNode c = list.at(i);
    SceneCollider sc;
    Collider& col = sc.collider;
    const std::string type = c["type"].string();
    if (type == "plane") {
      c.check_keys({"type", "point", "normal", "size", "restitution", "friction"});
      col.shape = Collider::Shape::Plane;
      col.point = dvec3(c["point"]);
      const Vec3 normal = dvec3(c["normal"]);
      if (!(glm::length(normal) > 0.0)) c["normal"].fail("the zero vector is no normal");
      col.normal = glm::normalize(normal);
      if (c.has("size")) sc.size = positive(c["size"], "a size");
    } else if (type == "sphere") {
      c.check_keys({"type", "center", "radius", "restitution", "friction"});
      col.shape = Collider::Shape::Sphere;
      col.point = dvec3(c["center"]);
      col.radius = positive(c["radius"], "a radius");
    } else {
      c["type"].fail("unknown collider \"" + type + "\" (plane or sphere)");
    }
    if (c.has("restitution"))
      col.restitution = number_in(c["restitution"], 0.0, 1.0, "a restitution in [0, 1]");
    if (c.has("friction")) col.friction = number_in(c["friction"], 0.0, 100.0, "a friction in [0, 100]");
    out.colliders.push_back(sc);
  }
}

void add_settings(SimScene& out, const JsonNode& s) {
  if (s.has("gravity")) out.system.gravity = dvec3(s["gravity"]);
  if (s.has("drag")) out.system.drag = number_in(s["drag"], 0.0, 1e9, "a drag in [0, 1e9] N s/m");
  if (s.has("integrator")) {
    const std::string name = s["integrator"].string();
    const std::optional<Integrator> integrator = parse_integrator(name);
    if (!integrator)
      s["integrator"].fail("unknown integrator \"" + name + "\" (" + name_list(kIntegratorNames) + ")");
    out.integrator = *integrator;
  }
  if (s.has("h")) out.h = number_in(s["h"], 1e-7, 1.0, "a step h in (0, 1] s");
  if (s.has("h") && !(s["h"].number() > 0.0)) s["h"].fail("expected a step h > 0");
  if (s.has("end_time")) out.end_time = number_in(s["end_time"], 1e-9, 600.0, "an end time in (0, 600] s");
  if (out.end_time / out.h > static_cast<double>(kMaxSteps))
    s["end_time"].fail("end_time / h is over " + std::to_string(kMaxSteps) + " steps");
  if (s.has("cg")) {
    const JsonNode cg = s["cg"];
    cg.check_keys({"tolerance", "max_iterations"});
    if (cg.has("tolerance"))
      out.cg.tolerance = number_in(cg["tolerance"], 1e-15, 1.0, "a tolerance in [1e-15, 1]");
    if (cg.has("max_iterations")) out.cg.max_iterations = cg["max_iterations"].integer(1, 10000);
  }
  if (s.has("particle_radius")) out.particle_radius = positive(s["particle_radius"], "a radius");
  if (s.has("color")) out.color = glm::vec3(s["color"].color());
}

SimScene build(const Scene& scene) {
  SimScene out;
  out.camera = scene_camera(scene);
  out.background = glm::vec3(scene.background);
  const JsonNode s(scene.section(kSection), scene.file, kSection);
  if (scene.section(kSection)->is_null()) s.fail("module 10 needs a \"simulation\" section");
  s.check_keys({"particles", "springs", "cloth", "colliders", "gravity", "drag", "integrator", "h",
                "end_time", "cg", "particle_radius", "color"});
  if (s.has("particles")) add_particles(out, s["particles"]);
  if (s.has("springs")) add_springs(out, s["springs"]);
  if (s.has("cloth")) add_cloth(out, s["cloth"]);
  if (out.start.x.empty()) s.fail("the simulation has no particles");
  if (out.start.x.size() > static_cast<std::size_t>(kMaxParticles))
    s.fail(std::to_string(out.start.x.size()) + " particles, module 10 takes at most " +
           std::to_string(kMaxParticles));
  if (s.has("colliders")) add_colliders(out, s["colliders"]);
  add_settings(out, s);
  return out;
}

}  // namespace

std::shared_ptr<const SimScene> sim_scene(const Scene& scene) {
  static RecentCache<SimScene> cache(4);
  const std::string key = scene.file + "\n" + scene.section(kSection)->dump() + scene.camera->dump() +
                          std::to_string(scene.background.r) + std::to_string(scene.background.g) +
                          std::to_string(scene.background.b);
  return cache.get(key, [&] {
    SimScene sim = build(scene);
    sim.key = key;
    return sim;
  });
}

SimSetup sim_setup(const ParameterValues& parameters) {
  SimSetup setup;
  setup.integrator = parse_integrator(parameters.text("integrator"));
  setup.beside = parse_integrator(parameters.text("beside"));
  setup.halvings = parameters.integer("h_halvings");
  setup.time = parameters.number("time");
  setup.reuse_runs = parameters.flag("reuse_runs");
  return setup;
}

}  // namespace gfxlab::particles
