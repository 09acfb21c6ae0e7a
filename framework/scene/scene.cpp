#include "scene/scene.h"

#include "core/errors.h"
#include "scene/json_reader.h"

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

void expect_array(const JsonNode& node) {
  node.array_size();
}

}  // namespace

std::string SceneNeeds::describe() const {
  std::string out;
  auto add = [&out](bool on, const char* name) {
    if (on) out += (out.empty() ? "" : ", ") + std::string(name);
  };
  add(lines, "lines");
  add(depth, "depth");
  add(normals, "normals");
  add(uvs, "uvs");
  add(textures, "textures");
  add(lights, "lights");
  add(animation, "animation");
  return out.empty() ? "nothing" : out;
}

SceneNeeds Scene::needs() const {
  SceneNeeds n;
  n.lines = !lines.empty();
  n.depth = !objects.empty();
  n.lights = !lights.empty();
  n.normals = n.depth && n.lights;
  n.textures = !textures.empty();
  n.uvs = n.depth && n.textures;
  n.animation = !animation.is_null();
  return n;
}

Scene parse_scene(const nlohmann::json& document, const std::string& file) {
  const JsonNode root(document, file, "");
  root.check_keys(
      {"description", "size", "background", "lines", "objects", "lights", "textures", "camera", "animation"});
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
  for (const char* section : {"objects", "lights", "textures"}) {
    if (!root.has(section)) continue;
    expect_array(root[section]);
  }
  if (root.has("objects")) scene.objects = root["objects"].value();
  if (root.has("lights")) scene.lights = root["lights"].value();
  if (root.has("textures")) scene.textures = root["textures"].value();
  if (root.has("camera")) scene.camera = root["camera"].value();
  if (root.has("animation")) scene.animation = root["animation"].value();
  return scene;
}

Scene load_scene(const std::filesystem::path& file) {
  return parse_scene(JsonNode::parse_file(file), file.string());
}

}  // namespace gfxlab
