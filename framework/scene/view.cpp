#include "scene/view.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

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

/// The `fit` view: the camera moved back along its view direction until the sphere around every
/// object's vertices (centred on their world-space box) fills the narrower of its two fields of
/// view (5% to spare), looking at the sphere's centre, its near and far planes just around it.
void apply_fit_view(Scene& scene) {
  const auto objects = cached_scene_objects(scene);
  const std::optional<WorldBounds> bounds = objects_bounds(*objects);
  if (!bounds) throw UsageError("--view fit: " + scene.file + " has no objects to frame");
  const Camera camera = scene_camera(scene);
  const glm::vec3 centre = 0.5f * (bounds->lo + bounds->hi);
  float reach = 0;
  for (const SceneObject& object : *objects)
    for (const glm::vec3& p : object.mesh.positions)
      reach = std::max(reach, glm::length(glm::vec3(object.model * glm::vec4(p, 1.0f)) - centre));
  const float radius = std::max(reach, 1e-6f) * 1.05f;
  const glm::vec3 direction = glm::normalize(camera.target - camera.eye);
  const float aspect = static_cast<float>(scene.width) / static_cast<float>(std::max(scene.height, 1));
  const float tan_half_y = std::tan(glm::radians(camera.fov_y_degrees) / 2.0f);
  const float tan_half = std::min(tan_half_y, tan_half_y * aspect);
  const bool orthographic = camera.projection == Camera::Projection::Orthographic;
  // The sphere touches the view's sides at distance r / sin(half angle) = r sqrt(1 + 1 / tan^2).
  const float distance =
      orthographic ? 2.0f * radius : radius * std::sqrt(1.0f + 1.0f / (tan_half * tan_half));
  nlohmann::json& out = *scene.camera;
  if (out.is_null()) out = nlohmann::json::object();
  out["eye"] = to_json(centre - distance * direction);
  out["target"] = to_json(centre);
  out["near"] = std::max(distance - radius, 1e-4f * distance);
  out["far"] = distance + radius;
  if (orthographic) out["ortho_height"] = 2.0f * radius / std::min(1.0f, aspect);
}

/// The named view's camera keys written over the scene's camera (`fit`, unless the scene names a
/// view so: apply_fit_view).
void apply_named_view(Scene& scene, const std::string& name) {
  const nlohmann::json& views = *scene.views;
  const auto found = views.is_object() ? views.find(name) : views.end();
  if (found == views.end() && name == kFitView) return apply_fit_view(scene);
  if (found == views.end()) {
    std::string known;
    for (const std::string& n : view_names(scene)) known += (known.empty() ? "" : ", ") + n;
    throw UsageError("--view " + name + ": " + scene.file + " has no such view (" +
                     (known.empty() ? "it names none" : "it names: " + known) + "; and " + kFitView +
                     " frames every object)");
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
