#include "scene/lights.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "scene/json_reader.h"

namespace gfxlab {

namespace {

float nonnegative(const JsonNode& node) {
  const double value = node.number();
  if (value < 0) node.fail("expected a number >= 0, got " + std::to_string(value));
  return static_cast<float>(value);
}

glm::vec3 nonnegative_rgb(const JsonNode& node) {
  const glm::vec3 c = node.vec3();
  if (c.r < 0 || c.g < 0 || c.b < 0) node.fail("expected a colour with components >= 0");
  return c;
}

glm::vec3 unit_direction(const JsonNode& node) {
  const glm::vec3 d = node.vec3();
  const float length = glm::length(d);
  if (!(length > 1e-20f) || !std::isfinite(length)) node.fail("a direction must not be the zero vector");
  return d / length;
}

LightType light_type(const JsonNode& node) {
  const std::string name = node.string();
  for (LightType t : {LightType::Ambient, LightType::Directional, LightType::Point, LightType::Spot})
    if (name == light_type_name(t)) return t;
  node.fail("unknown light type \"" + name + "\" (expected ambient, directional, point or spot)");
}

Light parse_light(const JsonNode& node, std::size_t index) {
  node.check_keys({"name", "type", "color", "intensity", "position", "direction", "inner_degrees",
                   "outer_degrees", "casts_shadows", "shadow_near", "shadow_far"});
  Light light;
  light.name = node.has("name") ? node["name"].string() : "lights[" + std::to_string(index) + "]";
  if (!node.has("type")) node.fail("a light needs a \"type\" (ambient, directional, point or spot)");
  light.type = light_type(node["type"]);
  if (node.has("color")) light.color = nonnegative_rgb(node["color"]);
  if (node.has("intensity")) light.intensity = nonnegative(node["intensity"]);
  const bool positioned = light.type == LightType::Point || light.type == LightType::Spot;
  const bool aimed = light.type == LightType::Directional || light.type == LightType::Spot;
  if (node.has("position")) {
    if (!positioned) node["position"].fail("only point and spot lights have a position");
    light.position = node["position"].vec3();
  }
  if (node.has("direction")) {
    if (!aimed) node["direction"].fail("only directional and spot lights have a direction");
    light.direction = unit_direction(node["direction"]);
  }
  for (const char* key : {"inner_degrees", "outer_degrees"})
    if (node.has(key) && light.type != LightType::Spot) node[key].fail("only spot lights have a cone");
  if (node.has("inner_degrees")) light.inner_degrees = nonnegative(node["inner_degrees"]);
  if (node.has("outer_degrees")) light.outer_degrees = nonnegative(node["outer_degrees"]);
  if (light.outer_degrees > 90) node["outer_degrees"].fail("a spot's cone must be at most 90 degrees");
  if (light.inner_degrees > light.outer_degrees)
    node.fail("inner_degrees (" + std::to_string(light.inner_degrees) + ") must not exceed outer_degrees (" +
              std::to_string(light.outer_degrees) + ")");
  if (node.has("casts_shadows")) {
    light.casts_shadows = node["casts_shadows"].boolean();
    if (light.casts_shadows && light.type != LightType::Directional && light.type != LightType::Spot)
      node["casts_shadows"].fail("only directional and spot lights cast shadows (module 07)");
  }
  for (const char* key : {"shadow_near", "shadow_far"})
    if (node.has(key) && light.type != LightType::Spot)
      node[key].fail(
          "only spot lights have a shadow near and far plane (a directional light's frustum "
          "fits the scene)");
  if (node.has("shadow_near")) light.shadow_near = static_cast<float>(node["shadow_near"].number());
  if (node.has("shadow_far")) light.shadow_far = static_cast<float>(node["shadow_far"].number());
  if (!(light.shadow_near > 0)) node["shadow_near"].fail("shadow_near must be > 0");
  if (!(light.shadow_far > light.shadow_near) || !std::isfinite(light.shadow_far))
    node.fail("shadow_far (" + std::to_string(light.shadow_far) +
              ") must be finite and greater than shadow_near (" + std::to_string(light.shadow_near) + ")");
  return light;
}

}  // namespace

const char* light_type_name(LightType type) {
  switch (type) {
    case LightType::Ambient:
      return "ambient";
    case LightType::Directional:
      return "directional";
    case LightType::Point:
      return "point";
    case LightType::Spot:
      return "spot";
  }
  return "?";
}

std::vector<Light> scene_lights(const Scene& scene) {
  std::vector<Light> lights;
  const JsonNode list(scene.lights, scene.file, "lights");
  for (std::size_t i = 0; i < list.array_size(); ++i) lights.push_back(parse_light(list.at(i), i));
  return lights;
}

const char* uv_projection_name(UvProjection projection) {
  switch (projection) {
    case UvProjection::Mesh:
      return "mesh";
    case UvProjection::Planar:
      return "planar";
    case UvProjection::Cylindrical:
      return "cylindrical";
    case UvProjection::Spherical:
      return "spherical";
  }
  return "?";
}

Material parse_material(const nlohmann::json& material, const std::string& file, const std::string& path,
                        const Material& base) {
  Material m = base;
  if (material.is_null()) return m;
  const JsonNode node(material, file, path);
  node.check_keys({"ambient", "specular", "shininess", "texture", "uv_projection", "uv_scale", "environment",
                   "reflectivity"});
  if (node.has("ambient")) {
    m.has_ambient = true;
    m.ambient = nonnegative_rgb(node["ambient"]);
  }
  if (node.has("specular")) m.specular = nonnegative_rgb(node["specular"]);
  if (node.has("shininess")) m.shininess = nonnegative(node["shininess"]);
  if (node.has("texture")) m.texture = node["texture"].string();
  if (node.has("uv_projection")) {
    const std::string name = node["uv_projection"].string();
    bool found = false;
    for (UvProjection p :
         {UvProjection::Mesh, UvProjection::Planar, UvProjection::Cylindrical, UvProjection::Spherical})
      if (name == uv_projection_name(p)) m.uv_projection = p, found = true;
    if (!found)
      node["uv_projection"].fail("unknown projection \"" + name +
                                 "\" (expected mesh, planar, cylindrical or spherical)");
  }
  if (node.has("uv_scale")) m.uv_scale = node["uv_scale"].vec2();
  if (node.has("environment")) m.environment = node["environment"].string();
  if (node.has("reflectivity")) {
    m.reflectivity = nonnegative(node["reflectivity"]);
    if (m.reflectivity > 1) node["reflectivity"].fail("reflectivity must be in [0, 1]");
  }
  return m;
}

}  // namespace gfxlab
