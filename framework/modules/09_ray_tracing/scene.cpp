// Module 09: the scene as the ray tracers see it (see scene.h).
#include "modules/09_ray_tracing/scene.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/mat3x3.hpp>
#include <glm/trigonometric.hpp>

#include "core/errors.h"
#include "core/recent_cache.h"
#include "scene/json_reader.h"
#include "scene/lights.h"
#include "scene/objects.h"
#include "scene/sections.h"
#include "scene/shapes.h"

namespace gfxlab::ray_tracing {

namespace {

/// Module 09's section of a scene file: analytic spheres and planes, a generated mesh, the epsilon.
const char* const kSection = "ray_tracing";
[[maybe_unused]] const bool kSectionDeclared =
    declare_module_section({kSection, "ray tracing primitives", false});

constexpr int kMinGenerated = 12, kMaxGenerated = 4000000;

/// A material from a `color` and a `material` entry.
RtMaterial parse_rt_material(const JsonNode& node, const std::string& file) {
  RtMaterial m;
  if (node.has("color")) m.kd = glm::vec3(node["color"].color());
  const Material base = parse_material(node.has("material") ? node["material"].value() : nlohmann::json(),
                                       file, node.path() + ".material");
  m.ks = base.specular;
  m.shininess = base.shininess;
  m.reflectivity = base.reflectivity;
  return m;
}

/// The index of `m` in `materials`, added when new.
int material_index(std::vector<RtMaterial>& materials, const RtMaterial& m) {
  for (std::size_t i = 0; i < materials.size(); ++i)
    if (materials[i].kd == m.kd && materials[i].ks == m.ks && materials[i].shininess == m.shininess &&
        materials[i].reflectivity == m.reflectivity)
      return static_cast<int>(i);
  materials.push_back(m);
  return static_cast<int>(materials.size()) - 1;
}

/// Adds `mesh` (taken to world space by `model`) with one material.
void add_mesh(TracedScene& out, const Mesh& mesh, const glm::mat4& model, int material) {
  const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(model)));
  const bool normals = mesh.has_normals();
  for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    std::array<glm::vec3, 3> p, n;
    for (std::size_t k = 0; k < 3; ++k) {
      const std::uint32_t v = mesh.indices[i + k];
      p[k] = glm::vec3(model * glm::vec4(mesh.positions[v], 1.0f));
      n[k] = normals ? normal_matrix * mesh.normals[v] : glm::vec3(0.0f);
    }
    const glm::vec3 face = glm::cross(p[1] - p[0], p[2] - p[0]);
    for (glm::vec3& c : n) {
      const float length = glm::length(c);
      c = length > 0.0f ? c / length : (glm::length(face) > 0.0f ? glm::normalize(face) : glm::vec3(0, 0, 1));
    }
    out.triangles.push_back({p[0], p[1], p[2]});
    out.normals.push_back(n);
    out.triangle_material.push_back(material);
  }
}

/// A (2, 3) torus knot with a round tube: about `triangles` triangles, `size` across.
Mesh torus_knot(int triangles, float size) {
  const int around = std::max(6, static_cast<int>(std::lround(std::sqrt(triangles / 2.0) / 4.0)));
  const int along = std::max(8, triangles / (2 * around));
  const float scale = size / 6.0f, tube = 0.4f * scale;
  const auto curve = [scale](float u) {
    const float r = 2.0f + std::cos(3.0f * u);
    return scale * glm::vec3(r * std::cos(2.0f * u), r * std::sin(2.0f * u), std::sin(3.0f * u));
  };
  Mesh mesh;
  const float h = 1e-3f;
  for (int i = 0; i < along; ++i) {
    const float u = glm::two_pi<float>() * static_cast<float>(i) / static_cast<float>(along);
    const glm::vec3 c = curve(u);
    const glm::vec3 t = glm::normalize(curve(u + h) - curve(u - h));
    const glm::vec3 n = glm::normalize(glm::cross(t, glm::cross(curve(u + h) + curve(u - h) - 2.0f * c, t)));
    const glm::vec3 b = glm::cross(t, n);
    for (int j = 0; j < around; ++j) {
      const float v = glm::two_pi<float>() * static_cast<float>(j) / static_cast<float>(around);
      const glm::vec3 radial = std::cos(v) * n + std::sin(v) * b;
      mesh.positions.push_back(c + tube * radial);
      mesh.normals.push_back(radial);
    }
  }
  for (int i = 0; i < along; ++i)
    for (int j = 0; j < around; ++j) {
      const auto at = [&](int a, int b) {
        return static_cast<std::uint32_t>((a % along) * around + (b % around));
      };
      mesh.indices.insert(mesh.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      mesh.indices.insert(mesh.indices.end(), {at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return mesh;
}

/// `triangles` random triangles in a cube `size` wide, each about two mean spacings across
/// (overlapping, intersecting: a hard case for every tree). A fixed seed: the same soup every run.
Mesh triangle_soup(int triangles, float size) {
  std::uint64_t state = 0x9E3779B97F4A7C15ull;
  const auto uniform = [&state] {  // splitmix64: the same numbers on every platform
    state += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = state;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return static_cast<float>(static_cast<double>(z ^ (z >> 31)) / 18446744073709551616.0);
  };
  const auto uniform3 = [&uniform] {  // x, then y, then z: argument order is each compiler's own
    const float x = uniform(), y = uniform();
    return glm::vec3(x, y, uniform());
  };
  const float spread = 2.0f * size / std::cbrt(static_cast<float>(triangles));
  Mesh mesh;
  for (int t = 0; t < triangles; ++t) {
    const glm::vec3 center = size * (uniform3() - 0.5f);
    for (int k = 0; k < 3; ++k) {
      mesh.positions.push_back(center + spread * (uniform3() - 0.5f));
      mesh.indices.push_back(static_cast<std::uint32_t>(mesh.indices.size()));
    }
  }
  return mesh;
}

/// The icosphere whose 20 * 4^k triangles come nearest `triangles`.
Mesh icosphere(int triangles, float size) {
  int k = 0;
  while (k < 9 &&
         std::abs(20.0 * std::pow(4.0, k + 1) - triangles) < std::abs(20.0 * std::pow(4.0, k) - triangles))
    ++k;
  return make_icosphere(size / 2.0f, k);
}

void add_generated(TracedScene& out, const JsonNode& node, const std::string& file, int triangles) {
  node.check_keys({"kind", "center", "size", "color", "material"});
  const int n = std::clamp(triangles, kMinGenerated, kMaxGenerated);
  const std::string kind = node["kind"].string();
  const float size = node.has("size") ? static_cast<float>(node["size"].number()) : 2.0f;
  if (!(size > 0.0f) || size > 1e7f) node["size"].fail("expected a size > 0");
  const glm::vec3 center = node.has("center") ? node["center"].vec3() : glm::vec3(0.0f);
  Mesh mesh;
  if (kind == "torus_knot")
    mesh = torus_knot(n, size);
  else if (kind == "soup")
    mesh = triangle_soup(n, size);
  else if (kind == "icosphere")
    mesh = icosphere(n, size);
  else
    node["kind"].fail("unknown generator \"" + kind + "\" (torus_knot, soup or icosphere)");
  glm::mat4 model(1.0f);
  model[3] = glm::vec4(center, 1.0f);
  add_mesh(out, mesh, model, material_index(out.materials, parse_rt_material(node, file)));
  out.generated = kind + ", " + std::to_string(mesh.triangle_count()) + " triangles";
}

void add_spheres(TracedScene& out, const JsonNode& list, const std::string& file) {
  if (list.array_size() > static_cast<std::size_t>(kMaxSpheres))
    list.fail(std::to_string(list.array_size()) + " spheres, module 09 takes at most " +
              std::to_string(kMaxSpheres));
  for (std::size_t i = 0; i < list.array_size(); ++i) {
    const JsonNode node = list.at(i);
    node.check_keys({"center", "radius", "color", "material"});
    RtSphere s;
    s.center = node["center"].vec3();
    s.radius = static_cast<float>(node["radius"].number());
    if (!(s.radius > 0.0f) || !std::isfinite(s.radius)) node["radius"].fail("expected a radius > 0");
    s.material = material_index(out.materials, parse_rt_material(node, file));
    out.spheres.push_back(s);
  }
}

void add_planes(TracedScene& out, const JsonNode& list, const std::string& file) {
  if (list.array_size() > static_cast<std::size_t>(kMaxPlanes))
    list.fail(std::to_string(list.array_size()) + " planes, module 09 takes at most " +
              std::to_string(kMaxPlanes));
  for (std::size_t i = 0; i < list.array_size(); ++i) {
    const JsonNode node = list.at(i);
    node.check_keys({"point", "normal", "color", "material"});
    RtPlane p;
    p.point = node["point"].vec3();
    const glm::vec3 normal = node["normal"].vec3();
    if (!(glm::length(normal) > 0.0f)) node["normal"].fail("the zero vector is no normal");
    p.normal = glm::normalize(normal);
    p.material = material_index(out.materials, parse_rt_material(node, file));
    out.planes.push_back(p);
  }
}

/// The bounds of the triangles and spheres, and the epsilon: 1e-4 of the extent plus 1e-6 of the
/// largest coordinate (a few float steps there: a scene far from the origin needs more).
void finish(TracedScene& out, const JsonNode& section) {
  for (const Triangle& t : out.triangles) out.bounds = enclose(enclose(enclose(out.bounds, t.a), t.b), t.c);
  for (const RtSphere& s : out.spheres)
    out.bounds = enclose(enclose(out.bounds, s.center - s.radius), s.center + s.radius);
  const bool empty = !(out.bounds.lo.x <= out.bounds.hi.x);
  const glm::vec3 extent = empty ? glm::vec3(1.0f) : out.bounds.hi - out.bounds.lo;
  const glm::vec3 far = empty ? glm::vec3(1.0f) : glm::max(glm::abs(out.bounds.lo), glm::abs(out.bounds.hi));
  out.epsilon =
      1e-4f * std::max({extent.x, extent.y, extent.z, 1e-3f}) + 1e-6f * std::max({far.x, far.y, far.z});
  if (!section.value().is_null() && section.has("epsilon")) {
    out.epsilon = static_cast<float>(section["epsilon"].number());
    if (!(out.epsilon >= 0.0f) || !std::isfinite(out.epsilon))
      section["epsilon"].fail("expected an epsilon >= 0");
  }
}

TracedScene build(const Scene& scene, int generated_triangles) {
  TracedScene out;
  out.background = glm::vec3(scene.background);
  out.camera = scene_camera(scene);
  out.lights = scene_lights(scene);
  for (const SceneObject& object : *cached_scene_objects(scene)) {
    RtMaterial m;
    m.kd = object.colors.empty() ? glm::vec3(0.8f) : glm::vec3(object.colors.front());
    m.ks = object.material.specular;
    m.shininess = object.material.shininess;
    m.reflectivity = object.material.reflectivity;
    add_mesh(out, object.mesh, object.model, material_index(out.materials, m));
  }
  const JsonNode section(scene.section(kSection), scene.file, kSection);
  if (!scene.section(kSection)->is_null()) {
    section.check_keys({"spheres", "planes", "generated", "epsilon"});
    if (section.has("spheres")) add_spheres(out, section["spheres"], scene.file);
    if (section.has("planes")) add_planes(out, section["planes"], scene.file);
    if (section.has("generated")) add_generated(out, section["generated"], scene.file, generated_triangles);
  }
  finish(out, section);
  return out;
}

}  // namespace

std::shared_ptr<const TracedScene> traced_scene(const Scene& scene, int generated_triangles) {
  static RecentCache<TracedScene> cache(4);
  const std::string key = scene.file + "\n" + scene.objects->dump() + scene.section(kSection)->dump() +
                          scene.lights->dump() + scene.camera->dump() + std::to_string(generated_triangles) +
                          std::to_string(scene.background.r) + std::to_string(scene.background.g) +
                          std::to_string(scene.background.b);
  return cache.get(key, [&] {
    TracedScene traced = build(scene, generated_triangles);
    traced.key = key;
    return traced;
  });
}

RayCamera ray_camera(const Camera& camera) {
  RayCamera out;
  out.eye = camera.eye;
  out.forward = glm::normalize(camera.target - camera.eye);
  out.right = glm::normalize(glm::cross(out.forward, camera.up));
  out.up = glm::cross(out.right, out.forward);
  out.orthographic = camera.projection == Camera::Projection::Orthographic;
  out.tan_half_fov_y = std::tan(glm::radians(camera.fov_y_degrees) / 2.0f);
  out.half_height = camera.ortho_height / 2.0f;
  out.near_plane = camera.near_plane;
  return out;
}

const char* accel_name(Accel accel) {
  switch (accel) {
    case Accel::None:
      return "none";
    case Accel::BvhMedian:
      return "bvh_median";
    case Accel::BvhSah:
      return "bvh_sah";
    case Accel::KdTreeSah:
      break;
  }
  return "kdtree_sah";
}

RayTracingSetup ray_tracing_setup(const ParameterValues& parameters) {
  RayTracingSetup setup;
  const std::string& accel = parameters.text("accel");
  for (Accel a : {Accel::None, Accel::BvhMedian, Accel::BvhSah, Accel::KdTreeSah})
    if (accel == accel_name(a)) setup.accel = a;
  setup.watertight = parameters.text("triangle_test") == "watertight";
  setup.triangles = std::stoi(parameters.text("triangles"));
  setup.checked_reads = parameters.flag("checked_reads");
  setup.trace.max_depth = parameters.integer("max_depth");
  const std::string& guard = parameters.text("guard");
  setup.trace.guard = guard == "offset"  ? SelfIntersection::Offset
                      : guard == "t_min" ? SelfIntersection::TMin
                                         : SelfIntersection::None;
  setup.bvh.split = setup.accel == Accel::BvhMedian ? BvhSplit::Median : BvhSplit::Sah;
  setup.bvh.bins = parameters.integer("bins");
  setup.bvh.max_leaf = parameters.integer("max_leaf");
  return setup;
}

}  // namespace gfxlab::ray_tracing
