#include "scene/view.h"

#include <sstream>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "scene/lights.h"
#include "scene/objects.h"

namespace gfxlab {

namespace {

nlohmann::json to_json(glm::vec3 v) {
  return nlohmann::json::array({v.x, v.y, v.z});
}

std::string point_text(glm::vec3 v) {
  std::ostringstream out;
  out << "(" << v.x << ", " << v.y << ", " << v.z << ")";
  return out.str();
}

/// The named view's camera keys written over the scene's camera.
void apply_named_view(Scene& scene, const std::string& name) {
  const nlohmann::json& views = *scene.views;
  const auto found = views.is_object() ? views.find(name) : views.end();
  if (found == views.end()) {
    std::string known;
    for (const std::string& n : view_names(scene)) known += (known.empty() ? "" : ", ") + n;
    throw UsageError("--view " + name + ": " + scene.file + " has no such view (" +
                     (known.empty() ? "it names none" : "it names: " + known) + ")");
  }
  if (scene.camera->is_null()) *scene.camera = nlohmann::json::object();
  for (const auto& [key, value] : found->items()) (*scene.camera)[key] = value;
}

/// Moves one of `scene`'s lights; `parsed` are its lights as scene_lights gives them (for their types).
void move_light(Scene& scene, const std::vector<Light>& parsed, const LightMove& move) {
  nlohmann::json& lights = *scene.lights;
  if (move.index >= parsed.size())
    throw UsageError("light " + std::to_string(move.index) + ": " + scene.file + " has " +
                     std::to_string(parsed.size()) + " light(s)");
  const Light& light = parsed[move.index];
  const bool positioned = light.type == LightType::Point || light.type == LightType::Spot;
  const bool aimed = light.type == LightType::Directional || light.type == LightType::Spot;
  const std::string which =
      "light " + std::to_string(move.index) + " (" + light.name + ", " + light_type_name(light.type) + ")";
  if (move.position && !positioned) throw UsageError(which + " has no position to move");
  if (move.direction && !aimed) throw UsageError(which + " has no direction to turn");
  if (move.position) lights[move.index]["position"] = to_json(*move.position);
  if (move.direction) lights[move.index]["direction"] = to_json(*move.direction);
}

}  // namespace

bool ViewOverride::empty() const {
  return view.empty() && !eye && !target && lights.empty();
}

std::string ViewOverride::describe() const {
  std::string out;
  auto add = [&out](const std::string& part) { out += (out.empty() ? "" : ", ") + part; };
  if (!view.empty()) add("view \"" + view + "\"");
  if (eye) add("eye " + point_text(*eye));
  if (target) add("target " + point_text(*target));
  for (const LightMove& m : lights) {
    if (m.position) add("light " + std::to_string(m.index) + " at " + point_text(*m.position));
    if (m.direction) add("light " + std::to_string(m.index) + " towards " + point_text(*m.direction));
  }
  return out.empty() ? "as in the scene file" : out;
}

std::vector<std::string> view_names(const Scene& scene) {
  std::vector<std::string> names;
  if (scene.views->is_object())
    for (const auto& [name, value] : scene.views->items()) names.push_back(name);
  return names;
}

Scene staged_scene(const Scene& scene, const ViewOverride& view) {
  Scene staged = scene;
  if (view.empty()) return staged;
  const bool moves_camera = !view.view.empty() || view.eye || view.target;
  if (moves_camera && !scene.needs().depth)
    throw UsageError(scene.file + " has no 3D objects: --view, --eye and --target move the 3D camera");
  if (!view.view.empty()) apply_named_view(staged, view.view);
  if (view.eye || view.target) {
    if (staged.camera->is_null()) *staged.camera = nlohmann::json::object();
    if (view.eye) (*staged.camera)["eye"] = to_json(*view.eye);
    if (view.target) (*staged.camera)["target"] = to_json(*view.target);
  }
  if (!view.lights.empty()) {
    const std::vector<Light> parsed = scene_lights(scene);
    for (const LightMove& move : view.lights) move_light(staged, parsed, move);
  }
  if (moves_camera) scene_camera(staged);          // throws InputError for a camera that cannot be
  if (!view.lights.empty()) scene_lights(staged);  // and for a light that cannot be
  staged.staging = view.describe();
  return staged;
}

}  // namespace gfxlab
