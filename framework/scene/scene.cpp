#include "scene/scene.h"

#include <cmath>

#include "core/errors.h"
#include "scene/json_reader.h"
#include "scene/objects.h"
#include "scene/sections.h"

namespace gfxlab {

namespace {

Line parse_line(const JsonNode& node) {
  node.check_keys({"from", "to", "color", "colors"});
  Line line;
  line.start.position = node["from"].vec2();
  line.end.position = node["to"].vec2();
  if (node.has("color") && node.has("colors")) node.fail("give either \"color\" or \"colors\", not both");
  if (node.has("colors")) {
    const JsonNode colors = node["colors"];
    if (colors.array_size() != 2) colors.fail("expected two colours [start, end]");
    line.start.color = colors.at(0).color();
    line.end.color = colors.at(1).color();
  } else {
    const Color c = node.has("color") ? node["color"].color() : Color(1, 1, 1, 1);
    line.start.color = c;
    line.end.color = c;
  }
  return line;
}

/// The colours that fans and grids cycle through when a triangle gives none.
const std::array<Color, 8> kPalette = {Color(0.90f, 0.30f, 0.25f, 1), Color(0.25f, 0.65f, 0.35f, 1),
                                       Color(0.25f, 0.45f, 0.90f, 1), Color(0.95f, 0.80f, 0.25f, 1),
                                       Color(0.70f, 0.35f, 0.80f, 1), Color(0.25f, 0.80f, 0.85f, 1),
                                       Color(0.95f, 0.55f, 0.20f, 1), Color(0.85f, 0.85f, 0.85f, 1)};

std::vector<Color> parse_palette(const JsonNode& node) {
  std::vector<Color> palette;
  if (!node.has("palette")) return {kPalette.begin(), kPalette.end()};
  const JsonNode list = node["palette"];
  for (std::size_t i = 0; i < list.array_size(); ++i) palette.push_back(list.at(i).color());
  if (palette.empty()) list.fail("expected at least one colour");
  return palette;
}

Triangle2D flat_triangle(glm::vec2 a, glm::vec2 b, glm::vec2 c, Color color) {
  return {{{{a, color}, {b, color}, {c, color}}}};
}

/// `{"fan": {"center": [x, y], "radius": r, "count": n, "start_degrees": a}}`: n triangles around
/// the centre, neighbours sharing an edge and all sharing the centre.
void parse_fan(const JsonNode& node, std::vector<Triangle2D>& out) {
  node.check_keys({"fan", "palette"});
  const JsonNode fan = node["fan"];
  fan.check_keys({"center", "radius", "count", "start_degrees"});
  const glm::vec2 centre = fan["center"].vec2();
  const double radius = fan["radius"].number();
  const int count = fan["count"].integer(1, 100000);
  const double start = fan.has("start_degrees") ? fan["start_degrees"].number() : 0.0;
  const std::vector<Color> palette = parse_palette(node);
  auto corner = [&](int k) {
    const double a = (start + 360.0 * k / count) * 3.14159265358979323846 / 180.0;
    return glm::vec2(static_cast<float>(centre.x + radius * std::cos(a)),
                     static_cast<float>(centre.y + radius * std::sin(a)));
  };
  for (int k = 0; k < count; ++k)
    out.push_back(flat_triangle(centre, corner(k), corner(k + 1), palette[k % palette.size()]));
}

/// `{"grid": {"origin": [x, y], "size": [w, h], "cells": [nx, ny]}}`: nx x ny cells of two triangles
/// each, every inner edge shared by two triangles.
void parse_grid(const JsonNode& node, std::vector<Triangle2D>& out) {
  node.check_keys({"grid", "palette"});
  const JsonNode grid = node["grid"];
  grid.check_keys({"origin", "size", "cells"});
  const glm::vec2 origin = grid["origin"].vec2();
  const glm::vec2 size = grid["size"].vec2();
  const JsonNode cells = grid["cells"];
  if (cells.array_size() != 2) cells.fail("expected [columns, rows]");
  const int nx = cells.at(0).integer(1, 4096), ny = cells.at(1).integer(1, 4096);
  const std::vector<Color> palette = parse_palette(node);
  auto corner = [&](int i, int j) {
    return origin + glm::vec2(size.x * static_cast<float>(i) / static_cast<float>(nx),
                              size.y * static_cast<float>(j) / static_cast<float>(ny));
  };
  std::size_t k = 0;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const glm::vec2 a = corner(i, j), b = corner(i + 1, j), c = corner(i + 1, j + 1), d = corner(i, j + 1);
      out.push_back(flat_triangle(a, b, c, palette[k++ % palette.size()]));
      out.push_back(flat_triangle(a, c, d, palette[k++ % palette.size()]));
    }
  }
}

/// `{"corners": [[x, y], [x, y], [x, y]], "color": c}` or `"colors": [c0, c1, c2]`; or a fan or a grid.
void parse_triangle(const JsonNode& node, std::vector<Triangle2D>& out) {
  if (node.has("fan")) return parse_fan(node, out);
  if (node.has("grid")) return parse_grid(node, out);
  node.check_keys({"corners", "color", "colors"});
  const JsonNode corners = node["corners"];
  if (corners.array_size() != 3) corners.fail("expected three corners [[x, y], [x, y], [x, y]]");
  if (node.has("color") && node.has("colors")) node.fail("give either \"color\" or \"colors\", not both");
  Triangle2D triangle;
  for (std::size_t i = 0; i < 3; ++i) {
    triangle.corners[i].position = corners.at(i).vec2();
    triangle.corners[i].color = node.has("color") ? node["color"].color() : Color(1, 1, 1, 1);
  }
  if (node.has("colors")) {
    const JsonNode colors = node["colors"];
    if (colors.array_size() != 3) colors.fail("expected three colours, one per corner");
    for (std::size_t i = 0; i < 3; ++i) triangle.corners[i].color = colors.at(i).color();
  }
  out.push_back(triangle);
}

void expect_array(const JsonNode& node) {
  node.array_size();
}

/// `"views": {"top": {"eye": [0, 5, 0.01], "up": [0, 0, -1]}, ...}`: each a camera's keys, checked
/// here by the camera's own parser with the view written over the file's camera.
void parse_views(const JsonNode& views, Scene& scene) {
  if (!views.value().is_object()) views.fail("expected an object: view name -> camera keys");
  if (scene.objects->empty()) views.fail("views move the 3D camera, and this scene has no objects");
  for (const auto& [name, value] : views.value().items()) {
    const JsonNode view = views[name.c_str()];
    if (!value.is_object()) view.fail("expected an object of camera keys");
    Scene with_view;
    with_view.file = scene.file + " (views." + name + ")";
    with_view.camera = scene.camera->is_null() ? nlohmann::json::object() : *scene.camera;
    for (const auto& [key, v] : value.items()) (*with_view.camera)[key] = v;
    scene_camera(with_view);
  }
  scene.views = views.value();
}

}  // namespace

JsonSection::JsonSection() : value_(std::make_unique<nlohmann::json>()) {}
JsonSection::JsonSection(nlohmann::json value) : value_(std::make_unique<nlohmann::json>(std::move(value))) {}
JsonSection JsonSection::array() {
  return JsonSection(nlohmann::json::array());
}
JsonSection::JsonSection(const JsonSection& other) : JsonSection(*other.value_) {}
JsonSection& JsonSection::operator=(const JsonSection& other) {
  *value_ = *other.value_;
  return *this;
}
JsonSection::JsonSection(JsonSection&& other) : JsonSection(std::move(*other.value_)) {
  *other.value_ = nullptr;
}
JsonSection& JsonSection::operator=(JsonSection&& other) {
  if (this == &other) return *this;
  *value_ = std::move(*other.value_);
  *other.value_ = nullptr;
  return *this;
}
JsonSection::~JsonSection() = default;

std::string SceneNeeds::describe() const {
  std::string out;
  auto add = [&out](bool on, const char* name) {
    if (on) out += (out.empty() ? "" : ", ") + std::string(name);
  };
  add(lines, "lines");
  add(triangles, "triangles");
  add(depth, "depth");
  add(normals, "normals");
  add(uvs, "uvs");
  add(textures, "textures");
  add(lights, "lights");
  add(shadows, "shadows");
  add(animation, "animation");
  for (const std::string& section : sections) add(true, section.c_str());
  return out.empty() ? "nothing" : out;
}

SceneNeeds Scene::needs() const {
  SceneNeeds n;
  n.lines = !lines.empty();
  n.triangles = !triangles.empty();
  // 3D objects: the scene's own, or the meshes an animation brings (a glTF file's, a capture's body).
  n.depth = !objects->empty() ||
            (animation->is_object() && (animation->contains("gltf") || animation->contains("body")));
  for (const auto& [key, unused] : sections) {
    const ModuleSection& declared = module_sections().at(key);
    n.sections.push_back(declared.need);
    n.depth = n.depth || declared.draws_3d;
  }
  n.lights = !lights->empty();
  n.normals = n.depth && n.lights;
  for (const auto& light : *lights) {
    if (!light.is_object()) continue;
    const auto casts = light.find("casts_shadows");
    if (casts != light.end() && casts->is_boolean() && casts->get<bool>()) n.shadows = true;
  }
  n.textures = !textures->empty();
  n.uvs = n.depth && n.textures;
  n.animation = !animation->is_null();
  return n;
}

const JsonSection& Scene::section(const std::string& key) const {
  static const JsonSection kNone;
  const auto it = sections.find(key);
  return it == sections.end() ? kNone : it->second;
}

Scene parse_scene(const nlohmann::json& document, const std::string& file) {
  const JsonNode root(document, file, "");
  std::vector<std::string> keys = {"description", "size",      "background", "lines",
                                   "triangles",   "objects",   "lights",     "textures",
                                   "camera",      "animation", "views"};
  for (const auto& [key, unused] : module_sections()) keys.push_back(key);
  root.check_keys(keys);
  Scene scene;
  scene.file = file;
  scene.name = std::filesystem::path(file).stem().string();
  if (root.has("description")) scene.description = root["description"].string();
  if (root.has("size")) {
    const JsonNode size = root["size"];
    if (size.array_size() != 2) size.fail("expected [width, height]");
    scene.width = size.at(0).integer(1, 16384);
    scene.height = size.at(1).integer(1, 16384);
  }
  if (root.has("background")) scene.background = root["background"].color();
  if (root.has("lines")) {
    const JsonNode lines = root["lines"];
    for (std::size_t i = 0; i < lines.array_size(); ++i) scene.lines.push_back(parse_line(lines.at(i)));
  }
  if (root.has("triangles")) {
    const JsonNode triangles = root["triangles"];
    for (std::size_t i = 0; i < triangles.array_size(); ++i) parse_triangle(triangles.at(i), scene.triangles);
  }
  for (const char* section : {"objects", "lights", "textures"}) {
    if (!root.has(section)) continue;
    expect_array(root[section]);
  }
  if (root.has("objects")) scene.objects = root["objects"].value();
  if (root.has("lights")) scene.lights = root["lights"].value();
  if (root.has("textures")) scene.textures = root["textures"].value();
  if (root.has("camera")) scene.camera = root["camera"].value();
  if (root.has("animation")) scene.animation = root["animation"].value();
  for (const auto& [key, unused] : module_sections()) {  // kept for the module that reads each
    if (!root.has(key.c_str())) continue;
    if (!root[key.c_str()].value().is_object()) root[key.c_str()].fail("expected an object");
    scene.sections[key] = root[key.c_str()].value();
  }
  if (root.has("views")) parse_views(root["views"], scene);
  return scene;
}

Scene load_scene(const std::filesystem::path& file) {
  return parse_scene(JsonNode::parse_file(file), file.string());
}

}  // namespace gfxlab
