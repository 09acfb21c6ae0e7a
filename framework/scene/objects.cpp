#include "scene/objects.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <glm/common.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "core/errors.h"
#include "core/paths.h"
#include "core/recent_cache.h"
#include "scene/assimp_mesh.h"
#include "scene/gltf.h"
#include "scene/json_reader.h"
#include "scene/normals.h"
#include "scene/obj.h"
#include "scene/shapes.h"

namespace gfxlab {

namespace {

glm::vec3 vec3(const JsonNode& node) {
  if (node.array_size() != 3) node.fail("expected [x, y, z]");
  return {static_cast<float>(node.at(0).number()), static_cast<float>(node.at(1).number()),
          static_cast<float>(node.at(2).number())};
}

float number_or(const JsonNode& node, const char* key, float fallback) {
  return node.has(key) ? static_cast<float>(node[key].number()) : fallback;
}

int integer_or(const JsonNode& node, const char* key, int fallback) {
  return node.has(key) ? node[key].integer(0, 1 << 20) : fallback;
}

/// `"shape": "triangles"` with inline `positions` and `indices`.
Mesh inline_mesh(const JsonNode& node) {
  Mesh mesh;
  const JsonNode positions = node["positions"];
  for (std::size_t i = 0; i < positions.array_size(); ++i) mesh.positions.push_back(vec3(positions.at(i)));
  if (node.has("indices")) {
    const JsonNode indices = node["indices"];
    for (std::size_t i = 0; i < indices.array_size(); ++i)
      mesh.indices.push_back(static_cast<std::uint32_t>(indices.at(i).integer(0, 1 << 30)));
  } else {
    for (std::uint32_t i = 0; i < mesh.positions.size(); ++i) mesh.indices.push_back(i);
  }
  return mesh;
}

Mesh shape_mesh(const JsonNode& node) {
  const std::string shape = node["shape"].string();
  try {
    if (shape == "plane") return make_plane(number_or(node, "size", 2), integer_or(node, "subdivisions", 1));
    if (shape == "cube") return make_cube(number_or(node, "size", 1));
    if (shape == "uv_sphere")
      return make_uv_sphere(number_or(node, "radius", 1), integer_or(node, "slices", 32),
                            integer_or(node, "stacks", 16));
    if (shape == "icosphere")
      return make_icosphere(number_or(node, "radius", 1), integer_or(node, "subdivisions", 2));
    if (shape == "torus")
      return make_torus(number_or(node, "major_radius", 1), number_or(node, "minor_radius", 0.35f),
                        integer_or(node, "major_segments", 48), integer_or(node, "minor_segments", 24));
    if (shape == "tube")
      return make_tube(number_or(node, "radius", 0.25f), number_or(node, "length", 2),
                       integer_or(node, "segments", 24), integer_or(node, "rings", 16));
  } catch (const InputError& e) {
    node.fail(e.what());
  }
  if (shape == "triangles") return inline_mesh(node);
  node["shape"].fail("unknown shape \"" + shape +
                     "\" (known: plane, cube, uv_sphere, icosphere, torus, tube, triangles)");
}

/// The mesh file formats, by extension, and their readers.
struct MeshFormat {
  const char* extensions;  ///< as the error lists them
  bool (*reads)(const std::filesystem::path&);
  std::vector<MeshFilePart> (*load)(const std::filesystem::path&);
};

bool is_obj_path(const std::filesystem::path& path) {
  return lower_extension(path) == ".obj";
}

const std::vector<MeshFormat>& mesh_formats() {
  static const std::vector<MeshFormat> formats = {{".obj", is_obj_path, load_obj_parts},
                                                  {".gltf, .glb", is_gltf_path, load_gltf_parts},
                                                  {".ply, .stl", is_assimp_path, load_assimp_parts}};
  return formats;
}

/// The object's meshes: a shape's one, or a mesh file's parts (an OBJ's faces split by the material
/// they use, obj.h; a glTF's primitives, gltf.h; a PLY's or an STL's meshes, assimp_mesh.h). The file
/// is looked for beside the scene, then from the project root; a missing one names both places.
std::vector<MeshFilePart> object_parts(const JsonNode& node, const Scene& scene) {
  if (!node.has("mesh")) return {MeshFilePart{shape_mesh(node), std::nullopt, {}, {}, {}}};
  const JsonNode mesh = node["mesh"];
  const std::filesystem::path relative = mesh.string();
  const std::filesystem::path beside = std::filesystem::path(scene.file).parent_path() / relative;
  const std::filesystem::path from_root = relative.is_absolute() ? relative : project_root() / relative;
  std::error_code ec;
  const std::filesystem::path path = std::filesystem::exists(beside, ec) ? beside : from_root;
  if (!std::filesystem::exists(path, ec))
    mesh.fail("no such file: looked for " + beside.string() + " (beside the scene) and " +
              from_root.string() + " (from the project root)");
  std::string known;
  for (const MeshFormat& format : mesh_formats()) {
    if (format.reads(path)) return format.load(path);
    known += (known.empty() ? "" : ", ") + std::string(format.extensions);
  }
  mesh.fail("unknown mesh format \"" + path.extension().string() + "\" (gfxlab reads " + known + ")");
}

/// What a mesh file's material gives a scene material: Ks, Ns and map_Kd where the file has them (Kd is the
/// vertex colour). Ns must be >= 0.
Material material_of(const std::optional<MeshFileMaterial>& file) {
  Material m;
  if (!file) return m;
  if (file->has_ks) m.specular = glm::max(file->ks, glm::vec3(0));
  if (file->has_ns) {
    if (!(file->ns >= 0)) throw InputError(file->used_at + ": material " + file->name + ": Ns must be >= 0");
    m.shininess = file->ns;
  }
  m.texture_file = file->map_kd;
  m.texture_bytes = file->map_kd_bytes;
  return m;
}

/// The object's normals: `normals` "file" (the default: the mesh's own) or "computed"
/// (scene/normals.h, angle-weighted), with `crease_degrees` in (0, 180] for computed ones. A mesh
/// without normals gets computed ones when the scene needs normals (it is lit) or `color_by` is
/// "normal"; otherwise it is left without. Returns what was computed, if anything.
std::optional<NormalReport> object_normals(const JsonNode& node, const Scene& scene, Mesh& mesh) {
  const std::string mode = node.has("normals") ? node["normals"].string() : "file";
  if (mode != "file" && mode != "computed") node["normals"].fail("expected \"file\" or \"computed\"");
  const bool coloured_by_normal = node.has("color_by") && node["color_by"].string() == "normal";
  const bool wanted = scene.needs().normals || coloured_by_normal || mode == "computed";
  const bool compute = mode == "computed" || (!mesh.has_normals() && wanted);
  NormalOptions options;
  if (node.has("crease_degrees")) {
    const JsonNode crease = node["crease_degrees"];
    if (mesh.has_normals() && mode != "computed")
      crease.fail(
          "the mesh has normals of its own: add \"normals\": \"computed\" to compute them with a crease");
    options.crease_degrees = crease.number();
    if (!(options.crease_degrees > 0 && options.crease_degrees <= 180))
      crease.fail("expected an angle in degrees in (0, 180]");
  }
  if (!compute) return std::nullopt;
  return compute_normals(mesh, options);
}

/// Per-vertex colours: `color` (one for all), `colors` (one per vertex of the file; vertices added at
/// creases, `copy_of`, take their original's) or `color_by` ("position": the object-space position
/// mapped from the bounding box to [0, 1]^3; "normal": n / 2 + 1/2; "uv": (u, v, 0.5)).
std::vector<Color> object_colors(const JsonNode& node, const Mesh& mesh,
                                 const std::vector<std::uint32_t>& copy_of) {
  const std::size_t n = mesh.positions.size();
  if (node.has("colors")) {
    const JsonNode list = node["colors"];
    const std::size_t given = n - copy_of.size();
    if (list.array_size() != given)
      list.fail("expected one colour per vertex (" + std::to_string(given) + "), got " +
                std::to_string(list.array_size()));
    std::vector<Color> colors;
    for (std::size_t i = 0; i < given; ++i) colors.push_back(list.at(i).color());
    for (std::uint32_t original : copy_of) colors.push_back(colors[original]);
    return colors;
  }
  if (node.has("color_by")) {
    const std::string by = node["color_by"].string();
    std::vector<Color> colors(n);
    const Aabb box = bounds(mesh);
    for (std::size_t i = 0; i < n; ++i) {
      if (by == "position") {
        const glm::vec3 extent = glm::max(box.size(), glm::vec3(1e-20f));
        colors[i] = Color((mesh.positions[i] - box.min) / extent, 1.0f);
      } else if (by == "normal" && mesh.has_normals()) {
        colors[i] = Color(mesh.normals[i] * 0.5f + 0.5f, 1.0f);
      } else if (by == "uv" && mesh.has_uvs()) {
        colors[i] = Color(mesh.uvs[i], 0.5f, 1.0f);
      } else {
        node["color_by"].fail(
            "expected \"position\", \"normal\" (meshes with normals) or \"uv\" (meshes with uvs)");
      }
    }
    return colors;
  }
  return std::vector<Color>(n, node.has("color") ? node["color"].color() : Color(1, 1, 1, 1));
}

glm::mat4 object_model(const JsonNode& node) {
  glm::mat4 model(1.0f);
  if (node.has("translate")) model = glm::translate(model, vec3(node["translate"]));
  if (node.has("rotate_degrees")) {
    const glm::vec3 r = glm::radians(vec3(node["rotate_degrees"]));
    model = glm::rotate(model, r.z, {0, 0, 1});
    model = glm::rotate(model, r.y, {0, 1, 0});
    model = glm::rotate(model, r.x, {1, 0, 0});
  }
  if (node.has("scale")) {
    const JsonNode scale = node["scale"];
    const glm::vec3 s =
        scale.value().is_array() ? vec3(scale) : glm::vec3(static_cast<float>(scale.number()));
    model = glm::scale(model, s);
  }
  return model;
}

/// The world-space box around `object`'s vertices (its model matrix applied), or none for no vertex.
std::optional<WorldBounds> object_bounds(const SceneObject& object) {
  if (object.mesh.positions.empty()) return std::nullopt;
  WorldBounds b;
  b.lo = glm::vec3(std::numeric_limits<float>::infinity());
  b.hi = -b.lo;
  for (const glm::vec3& p : object.mesh.positions) {
    const glm::vec3 w(object.model * glm::vec4(p, 1.0f));
    b.lo = glm::min(b.lo, w);
    b.hi = glm::max(b.hi, w);
  }
  return b;
}

}  // namespace

std::vector<SceneObject> scene_objects(const Scene& scene) {
  std::vector<SceneObject> objects;
  const JsonNode list(scene.objects, scene.file, "objects");
  for (std::size_t i = 0; i < list.array_size(); ++i) {
    const JsonNode node = list.at(i);
    node.check_keys({"name",           "shape",          "mesh",           "size",           "radius",
                     "slices",         "stacks",         "subdivisions",   "major_radius",   "minor_radius",
                     "major_segments", "minor_segments", "positions",      "indices",        "color",
                     "colors",         "color_by",       "translate",      "rotate_degrees", "scale",
                     "material",       "normals",        "crease_degrees", "length",         "segments",
                     "rings"});
    std::vector<MeshFilePart> parts = object_parts(node, scene);
    const std::string name = node.has("name") ? node["name"].string() : "objects[" + std::to_string(i) + "]";
    const bool scene_colours = node.has("color") || node.has("colors") || node.has("color_by");
    if (parts.size() > 1 && node.has("colors"))
      node["colors"].fail("one colour per vertex does not fit a mesh file split into " +
                          std::to_string(parts.size()) + " parts by material: use color or color_by");
    for (MeshFilePart& part : parts) {
      SceneObject object;
      object.name = parts.size() == 1 ? name : name + "/" + part_name(part);
      for (const SceneObject& earlier : objects)  // two glTF primitives with one material: number them
        if (earlier.name == object.name) object.name.append(1, '#').append(std::to_string(objects.size()));
      object.mesh = std::move(part.mesh);
      validate_mesh(object.mesh, scene.file + ": " + node.path());
      const std::optional<NormalReport> normals = object_normals(node, scene, object.mesh);
      if (normals) object.normals_computed = normals->describe();
      const std::vector<std::uint32_t> no_copies;
      object.colors = part.material && !scene_colours
                          ? std::vector<Color>(object.mesh.positions.size(), Color(part.material->kd, 1.0f))
                          : object_colors(node, object.mesh, normals ? normals->copy_of : no_copies);
      object.model = object_model(node);
      object.material = parse_material(node.has("material") ? node["material"].value() : nlohmann::json(),
                                       scene.file, node.path() + ".material", material_of(part.material));
      if (part.material) object.file_material = part.material->name + " (" + part.material->used_at + ")";
      object.notes = std::move(part.notes);
      object.bounds = object_bounds(object);
      objects.push_back(std::move(object));
    }
  }
  return objects;
}

std::shared_ptr<const std::vector<SceneObject>> cached_scene_objects(const Scene& scene) {
  static RecentCache<std::vector<SceneObject>> cache(4);
  return cache.get(scene.file + "\n" + scene.objects->dump(), [&scene] { return scene_objects(scene); });
}

std::optional<WorldBounds> objects_bounds(const std::vector<SceneObject>& objects) {
  std::optional<WorldBounds> all;
  for (const SceneObject& object : objects)
    if (const std::optional<WorldBounds>& b = object.bounds)
      all = all ? WorldBounds{glm::min(all->lo, b->lo), glm::max(all->hi, b->hi)} : *b;
  return all;
}

std::string bounds_text(const WorldBounds& bounds) {
  const auto point = [](glm::vec3 v) {
    char text[96];
    std::snprintf(text, sizeof text, "(%.4g, %.4g, %.4g)", static_cast<double>(v.x), static_cast<double>(v.y),
                  static_cast<double>(v.z));
    return std::string(text);
  };
  return point(bounds.lo) + " .. " + point(bounds.hi);
}

Camera scene_camera(const Scene& scene) {
  Camera camera;
  if (scene.camera->is_null()) return camera;
  const JsonNode node(scene.camera, scene.file, "camera");
  node.check_keys({"eye", "target", "up", "projection", "fov_y_degrees", "ortho_height", "near", "far"});
  if (node.has("eye")) camera.eye = vec3(node["eye"]);
  if (node.has("target")) camera.target = vec3(node["target"]);
  if (node.has("up")) camera.up = vec3(node["up"]);
  if (node.has("projection")) {
    const std::string p = node["projection"].string();
    if (p == "perspective")
      camera.projection = Camera::Projection::Perspective;
    else if (p == "orthographic")
      camera.projection = Camera::Projection::Orthographic;
    else
      node["projection"].fail("expected \"perspective\" or \"orthographic\"");
  }
  camera.fov_y_degrees = number_or(node, "fov_y_degrees", camera.fov_y_degrees);
  camera.ortho_height = number_or(node, "ortho_height", camera.ortho_height);
  camera.near_plane = number_or(node, "near", camera.near_plane);
  camera.far_plane = number_or(node, "far", camera.far_plane);
  validate_camera(camera, scene.file + ": camera");
  return camera;
}

}  // namespace gfxlab
