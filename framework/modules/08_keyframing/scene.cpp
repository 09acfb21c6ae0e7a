// Module 08: the `animation` section, the analytic motions and the parameters (see keyframing_scene.h).
#include "modules/08_keyframing/scene.h"

#include "modules/08_keyframing/body.h"
#include "modules/08_keyframing/bvh.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/errors.h"
#include "core/paths.h"
#include "core/recent_cache.h"
#include "scene/gltf.h"
#include "scene/json_reader.h"
#include "scene/normals.h"

namespace gfxlab::keyframing {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::size_t kMaxKeys = std::size_t{1} << 24;  // a track's keys: 16.7 million (a sanity bound)

/// The quaternion (x, y, z, w) of a rotation by `radians` about unit `axis`.
glm::dvec4 axis_angle(glm::dvec3 axis, double radians) {
  const double s = std::sin(radians / 2);
  return {axis.x * s, axis.y * s, axis.z * s, std::cos(radians / 2)};
}

/// The Hamilton product a * b of quaternions (x, y, z, w): rotate by b, then by a.
glm::dvec4 multiply(glm::dvec4 a, glm::dvec4 b) {
  return {a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y, a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w, a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z};
}

/// A track's paths as the scene names them (glTF's three and the colour).
constexpr EnumName<Path> kPathNames[] = {{Path::Translation, "translation"},
                                         {Path::Rotation, "rotation"},
                                         {Path::Scale, "scale"},
                                         {Path::Color, "color"}};
static_assert(one_to_one(kPathNames));

/// A track's easings as the scene names them.
constexpr EnumName<Easing> kEasingNames[] = {{Easing::None, "none"}, {Easing::EaseInOut, "ease_in_out"}};
static_assert(one_to_one(kEasingNames));

/// The analytic motions' kinds as the scene names them.
constexpr EnumName<Motion::Kind> kMotionKindNames[] = {{Motion::Kind::Circle, "circle"},
                                                       {Motion::Kind::Helix, "helix"},
                                                       {Motion::Kind::SpinningTop, "spinning_top"}};
static_assert(one_to_one(kMotionKindNames));

/// The value `table` names `node`'s text; fails naming the `what` and the names otherwise.
template <typename Enum, std::size_t N>
Enum parse_named(const EnumName<Enum> (&table)[N], const JsonNode& node, const char* what) {
  const std::string name = node.string();
  if (const std::optional<Enum> value = parse_name(table, name)) return *value;
  node.fail("unknown " + std::string(what) + " \"" + name + "\" (" + name_list(table) + ")");
}

Interpolation parse_interpolation(const JsonNode& node) {
  return parse_named(kInterpolationNames, node, "interpolation");
}

Path parse_path(const JsonNode& node) {
  return parse_named(kPathNames, node, "path");
}

const char* path_name(Path path) {
  return name_of(kPathNames, path);
}

glm::vec4 unit_quaternion(const JsonNode& node) {
  if (node.array_size() != 4) node.fail("expected a quaternion [x, y, z, w]");
  glm::dvec4 q(node.at(0).number(), node.at(1).number(), node.at(2).number(), node.at(3).number());
  const double length = std::sqrt(glm::dot(q, q));
  if (!(length > 1e-10)) node.fail("the zero quaternion is no rotation");
  return glm::vec4(q / length);
}

glm::vec3 scale_of(const JsonNode& node) {
  if (node.value().is_number()) return glm::vec3(static_cast<float>(node.number()));
  return node.vec3();
}

/// A key value of `path`: translation and scale [x, y, z] (scale also a number), rotation [x, y, z, w]
/// (normalised), colour [r, g, b] or [r, g, b, a]. `tangent`: any vec3 / vec4, not normalised.
glm::vec4 key_value(const JsonNode& node, Path path, bool tangent) {
  switch (path) {
    case Path::Translation:
      return glm::vec4(node.vec3(), 0.0f);
    case Path::Scale:
      return glm::vec4(scale_of(node), 0.0f);
    case Path::Rotation:
      if (tangent) {
        if (node.array_size() != 4) node.fail("expected a quaternion tangent [x, y, z, w]");
        return glm::vec4(
            glm::dvec4(node.at(0).number(), node.at(1).number(), node.at(2).number(), node.at(3).number()));
      }
      return unit_quaternion(node);
    case Path::Color:
      break;
  }
  return node.color();
}

std::vector<glm::vec4> key_values(const JsonNode& node, Path path, bool tangent, std::size_t count) {
  if (node.array_size() != count)
    node.fail("expected " + std::to_string(count) + " values (one per key time), got " +
              std::to_string(node.array_size()));
  std::vector<glm::vec4> out;
  for (std::size_t i = 0; i < count; ++i) out.push_back(key_value(node.at(i), path, tangent));
  return out;
}

/// Key times checked: at least one, at most kMaxKeys, within +-1e30 seconds, strictly increasing once
/// rounded to float. `fail(key, message)` throws (key: the offending key, or kAllKeys for the list).
constexpr std::size_t kAllKeys = static_cast<std::size_t>(-1);
template <class Fail>
std::vector<float> checked_key_times(const std::vector<double>& seconds, const std::string& track,
                                     Fail fail) {
  const std::size_t n = seconds.size();
  if (n == 0) fail(kAllKeys, "track \"" + track + "\" has no keys");
  if (n > kMaxKeys)
    fail(kAllKeys, "track \"" + track + "\" has more than " + std::to_string(kMaxKeys) + " keys");
  std::vector<float> times;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(std::abs(seconds[i]) <= 1e30)) fail(i, "track \"" + track + "\": key time outside +-1e30 seconds");
    const float t = static_cast<float>(seconds[i]);
    if (i > 0 && t == times.back())
      fail(i, "track \"" + track + "\": key " + std::to_string(i) + " has the same time as key " +
                  std::to_string(i - 1) + " (duplicate key time)");
    if (i > 0 && t < times.back())
      fail(i, "track \"" + track + "\": key " + std::to_string(i) + " is earlier than key " +
                  std::to_string(i - 1) + " (key times must increase)");
    times.push_back(t);
  }
  return times;
}

/// A JSON list of key times (checked_key_times; errors name the key's JSON path).
std::vector<float> key_times(const JsonNode& node, const std::string& track) {
  std::vector<double> seconds;
  for (std::size_t i = 0; i < node.array_size(); ++i) seconds.push_back(node.at(i).number());
  return checked_key_times(seconds, track, [&node](std::size_t key, const std::string& message) {
    if (key == kAllKeys) node.fail(message);
    node.at(key).fail(message);
  });
}

int node_index(const JsonNode& node, const std::map<std::string, int>& names, const std::string& what) {
  const std::string name = node.string();
  const auto it = names.find(name);
  if (it == names.end()) node.fail(what + " \"" + name + "\" is not an earlier node");
  return it->second;
}

Node parse_node(const JsonNode& node, const std::map<std::string, int>& names,
                const std::vector<SceneObject>& objects) {
  node.check_keys({"name", "parent", "mesh", "translation", "rotation", "scale"});
  Node out;
  out.name = node["name"].string();
  if (names.count(out.name)) node["name"].fail("a second node named \"" + out.name + "\"");
  if (node.has("parent")) out.parent = node_index(node["parent"], names, "parent");
  if (node.has("mesh")) {
    const std::string mesh = node["mesh"].string();
    for (std::size_t i = 0; i < objects.size(); ++i)
      if (objects[i].name == mesh) out.mesh = static_cast<int>(i);
    if (out.mesh < 0) node["mesh"].fail("the scene has no object named \"" + mesh + "\"");
  }
  if (node.has("translation")) out.translation = node["translation"].vec3();
  if (node.has("rotation")) out.rotation = unit_quaternion(node["rotation"]);
  if (node.has("scale")) out.scale = scale_of(node["scale"]);
  return out;
}

Track parse_track(const JsonNode& node, const Animation& animation, const std::map<std::string, int>& names) {
  node.check_keys(
      {"node", "path", "interpolation", "easing", "times", "values", "in_tangents", "out_tangents"});
  Track track;
  track.node = node_index(node["node"], names, "node");
  track.path = parse_path(node["path"]);
  track.name = animation.nodes[static_cast<std::size_t>(track.node)].name + "." + path_name(track.path);
  if (node.has("interpolation")) track.interpolation = parse_interpolation(node["interpolation"]);
  if (node.has("easing")) track.easing = parse_named(kEasingNames, node["easing"], "easing");
  track.times = key_times(node["times"], track.name);
  track.values = key_values(node["values"], track.path, false, track.times.size());
  if (node.has("in_tangents") != node.has("out_tangents"))
    node.fail("track \"" + track.name + "\": give both in_tangents and out_tangents, or neither");
  if (node.has("in_tangents")) {
    track.in_tangents = key_values(node["in_tangents"], track.path, true, track.times.size());
    track.out_tangents = key_values(node["out_tangents"], track.path, true, track.times.size());
  } else if (track.interpolation == Interpolation::CubicSpline) {
    node.fail("track \"" + track.name + "\": CUBICSPLINE needs in_tangents and out_tangents");
  }
  return track;
}

Motion parse_motion(const JsonNode& node, const std::map<std::string, int>& names) {
  node.check_keys({"node", "kind", "center", "radius", "period", "rise", "tilt_degrees", "spin_period",
                   "precession_period", "interpolation"});
  Motion m;
  m.node = node_index(node["node"], names, "node");
  m.kind = parse_named(kMotionKindNames, node["kind"], "motion");
  const auto positive = [&node](const char* key, double fallback) {
    if (!node.has(key)) return fallback;
    const double v = node[key].number();
    if (!(v > 0)) node[key].fail("expected a positive number");
    return v;
  };
  if (node.has("center")) m.center = glm::dvec3(node["center"].vec3());
  m.radius = positive("radius", m.radius);
  m.period = positive("period", m.period);
  m.spin_period = positive("spin_period", m.spin_period);
  m.precession_period = positive("precession_period", m.precession_period);
  if (node.has("rise")) m.rise = node["rise"].number();
  if (node.has("tilt_degrees")) m.tilt_degrees = node["tilt_degrees"].number();
  if (node.has("interpolation")) m.interpolation = parse_interpolation(node["interpolation"]);
  return m;
}

/// The motion sampled at keys_per_second over [0, duration], with exact tangents (central differences
/// of the analytic function in double precision, step 1e-5 s).
Track motion_track(const Motion& m, const Animation& animation, int keys_per_second) {
  Track track;
  track.node = m.node;
  track.path = motion_rotates(m) ? Path::Rotation : Path::Translation;
  track.name = animation.nodes[static_cast<std::size_t>(m.node)].name + "." + path_name(track.path);
  track.interpolation = m.interpolation;
  const auto value = [&m](double t) {
    return motion_rotates(m) ? motion_rotation(m, t) : glm::dvec4(motion_translation(m, t), 0.0);
  };
  const double k = static_cast<double>(keys_per_second);
  const auto count = static_cast<std::size_t>(std::ceil(animation.duration * k - 1e-9)) + 1;
  const double h = 1e-5;
  for (std::size_t i = 0; i < count; ++i) {
    const double t = static_cast<double>(i) / k;
    track.times.push_back(static_cast<float>(t));
    track.values.push_back(glm::vec4(value(t)));
    const glm::vec4 derivative((value(t + h) - value(t - h)) / (2 * h));
    track.in_tangents.push_back(derivative);
    track.out_tangents.push_back(derivative);
  }
  return track;
}

}  // namespace

glm::dvec3 motion_translation(const Motion& m, double t) {
  const double angle = 2 * kPi * t / m.period;
  switch (m.kind) {
    case Motion::Kind::Circle:
      return m.center + glm::dvec3(m.radius * std::cos(angle), 0, m.radius * std::sin(angle));
    case Motion::Kind::Helix:
      return m.center + glm::dvec3(m.radius * std::cos(angle), m.rise * t, m.radius * std::sin(angle));
    case Motion::Kind::SpinningTop:
      break;
  }
  return m.center;
}

glm::dvec4 motion_rotation(const Motion& m, double t) {
  if (!motion_rotates(m)) return {0, 0, 0, 1};
  const glm::dvec4 precession = axis_angle({0, 1, 0}, 2 * kPi * t / m.precession_period);
  const glm::dvec4 tilt = axis_angle({1, 0, 0}, m.tilt_degrees * kPi / 180);
  const glm::dvec4 spin = axis_angle({0, 1, 0}, 2 * kPi * t / m.spin_period);
  return multiply(precession, multiply(tilt, spin));
}

bool motion_rotates(const Motion& motion) {
  return motion.kind == Motion::Kind::SpinningTop;
}

namespace {

/// The inverse of each joint's rest world matrix (bind pose = rest pose); `fail` names the joint whose
/// matrix has no inverse.
std::vector<glm::mat4> rest_inverse_binds(const Animation& animation, const std::vector<int>& joints,
                                          const std::function<void(const std::string&)>& fail) {
  const std::vector<glm::mat4> worlds = rest_worlds(animation);
  std::vector<glm::mat4> out;
  for (const int joint : joints) {
    const glm::mat4& world = worlds[static_cast<std::size_t>(joint)];
    const float det = glm::determinant(glm::mat3(world));
    if (!(std::abs(det) > 1e-12f) || !std::isfinite(det))
      fail("joint \"" + animation.nodes[static_cast<std::size_t>(joint)].name +
           "\": its rest world matrix has no inverse (a zero scale?)");
    out.push_back(glm::inverse(world));
  }
  return out;
}

/// `"skins": [{"mesh": OBJECT, "joints": [NODE, ...], "weight_sum": S}]`: each object drawn by its
/// skin, weighted by bone_weights (scaled to sum to S, default 1), bound at the rest pose.
std::vector<SkinnedMesh> parse_skins(const JsonNode& list, const Animation& animation,
                                     const std::map<std::string, int>& names,
                                     const std::vector<SceneObject>& objects) {
  std::vector<SkinnedMesh> out;
  std::map<std::size_t, std::string> skinned;  // object -> the skin's path
  for (std::size_t i = 0; i < list.array_size(); ++i) {
    const JsonNode node = list.at(i);
    node.check_keys({"mesh", "joints", "weight_sum"});
    SkinnedMesh mesh;
    const std::string object = node["mesh"].string();
    const auto found =
        std::find_if(objects.begin(), objects.end(), [&](const SceneObject& o) { return o.name == object; });
    if (found == objects.end()) node["mesh"].fail("the scene has no object named \"" + object + "\"");
    mesh.object = static_cast<std::size_t>(found - objects.begin());
    for (const Node& n : animation.nodes)
      if (n.mesh == static_cast<int>(mesh.object))
        node["mesh"].fail("node \"" + n.name + "\" draws \"" + object +
                          "\" too: a skinned mesh is drawn by its skin alone");
    if (const auto [it, fresh] = skinned.emplace(mesh.object, node.path()); !fresh)
      node["mesh"].fail("\"" + object + "\" is skinned already by " + it->second);
    const JsonNode joints = node["joints"];
    if (joints.array_size() == 0 || joints.array_size() > static_cast<std::size_t>(kMaxJoints))
      joints.fail(std::to_string(joints.array_size()) + " joints: a skin has 1 to " +
                  std::to_string(kMaxJoints));
    for (std::size_t j = 0; j < joints.array_size(); ++j) {
      const int joint = node_index(joints.at(j), names, "joint");
      if (std::find(mesh.skin.joints.begin(), mesh.skin.joints.end(), joint) != mesh.skin.joints.end())
        joints.at(j).fail("joint \"" + joints.at(j).string() + "\" is named twice");
      mesh.skin.joints.push_back(joint);
    }
    mesh.skin.name = node.path();
    mesh.skin.inverse_binds = rest_inverse_binds(animation, mesh.skin.joints,
                                                 [&](const std::string& message) { node.fail(message); });
    mesh.weights = bone_weights(objects[mesh.object].mesh.positions, objects[mesh.object].model,
                                skeleton_bones(animation, mesh.skin.joints));
    if (node.has("weight_sum")) {  // as exported weights that do not sum to one: skinning renormalises
      const double sum = node["weight_sum"].number();
      if (!(sum > 0.01 && sum <= 100)) node["weight_sum"].fail("expected a weight sum in (0.01, 100]");
      for (VertexWeights& w : mesh.weights) w.weights *= static_cast<float>(sum);
    }
    out.push_back(std::move(mesh));
  }
  return out;
}

/// The BVH file `path` (cached: the viewer asks each frame, and a long capture takes a while to read).
std::shared_ptr<const BvhClip> cached_bvh(const std::filesystem::path& path) {
  static RecentCache<BvhClip> cache(2);
  std::error_code ec;
  const auto stamp = std::filesystem::last_write_time(path, ec).time_since_epoch().count();
  return cache.get(path.string() + "\n" + std::to_string(stamp), [&] { return load_bvh(path.string()); });
}

/// A body for a motion capture that brings no mesh (`"body": {"radius": R, "color": C}`): a capsule
/// around each of the clip's bones, skinned on every joint (capsule_body). The radius defaults to a
/// fifth of the mean bone length.
SkinnedMesh bvh_body(const JsonNode& node, const BvhClip& clip, const Animation& animation, double scale,
                     std::size_t scene_objects, std::vector<SceneObject>& objects) {
  if (node.value().is_object()) node.check_keys({"radius", "color"});
  if (clip.joints.size() > static_cast<std::size_t>(kMaxJoints))
    node.fail(std::to_string(clip.joints.size()) + " joints, a skin takes at most " +
              std::to_string(kMaxJoints));
  const std::vector<Bone> bones = bvh_bones(clip, scale);
  double mean = 0;
  for (const Bone& b : bones) mean += glm::length(b.tail - b.head) / static_cast<double>(bones.size());
  double radius = mean > 0 ? mean / 5 : 0.05 * scale;
  glm::vec3 color(0.85f, 0.62f, 0.5f);
  if (node.value().is_object() && node.has("radius")) {
    radius = node["radius"].number();
    if (!(radius > 0) || radius > 1e6) node["radius"].fail("expected a radius > 0");
  }
  if (node.value().is_object() && node.has("color")) color = node["color"].vec3();
  SkinnedMesh body;
  body.object = scene_objects + objects.size();
  objects.push_back(capsule_body(bones, static_cast<float>(radius), color, "body", body.weights));
  for (std::size_t j = 0; j < clip.joints.size(); ++j) body.skin.joints.push_back(static_cast<int>(j));
  body.skin.name = "the capsule body";
  body.skin.inverse_binds = rest_inverse_binds(animation, body.skin.joints,
                                               [&](const std::string& message) { node.fail(message); });
  return body;
}

/// `"animation": {"bvh": FILE or {"generated": "walk", "frames": N}, "mesh": OBJECT, "body": {...},
/// "scale": S}`: the motion capture's joints as nodes, each drawn with the object named `mesh` (if
/// any), a capsule body skinned on them (if `body`), lengths times S; the file's notes as warnings.
SceneAnimation bvh_scene_animation(const JsonNode& root, const Scene& scene,
                                   const std::vector<SceneObject>& objects) {
  root.check_keys({"bvh", "mesh", "body", "scale"});
  const JsonNode source = root["bvh"];
  BvhClip clip;
  std::string file;
  if (source.value().is_object()) {
    source.check_keys({"generated", "frames"});
    if (source["generated"].string() != "walk") source["generated"].fail("expected \"walk\"");
    const int frames = source.has("frames") ? source["frames"].integer(1, static_cast<int>(kMaxKeys)) : 32;
    file = scene.file + ": the generated walk";
    clip = parse_bvh(walk_bvh(frames), file);
  } else {
    const std::filesystem::path relative = source.string();
    std::filesystem::path path = std::filesystem::path(scene.file).parent_path() / relative;
    if (!std::filesystem::exists(path)) path = resolve_path(relative);
    file = path.string();
    clip = *cached_bvh(path);
  }
  if (clip.frames.size() > static_cast<std::size_t>(kMaxKeys))
    source.fail(std::to_string(clip.frames.size()) + " frames, a track takes at most " +
                std::to_string(kMaxKeys));
  if (!root.has("mesh") && !root.has("body")) root.fail("give a `mesh` for the joints, a `body`, or both");
  int mesh = -1;
  if (root.has("mesh")) {
    const std::string name = root["mesh"].string();
    for (std::size_t i = 0; i < objects.size(); ++i)
      if (objects[i].name == name) mesh = static_cast<int>(i);
    if (mesh < 0) root["mesh"].fail("the scene has no object named \"" + name + "\"");
  }
  const double scale = root.has("scale") ? root["scale"].number() : 1.0;
  if (!(scale > 0) || scale > 1e6) root["scale"].fail("expected a scale > 0");
  SceneAnimation out;
  out.animation = bvh_animation(clip, mesh, scale, file);
  out.notes = clip.notes;
  out.source = "BVH " + file + " (" + std::to_string(clip.joints.size()) + " joints, " +
               std::to_string(clip.frames.size()) + " frames)";
  if (root.has("body"))
    out.skins.push_back(bvh_body(root["body"], clip, out.animation, scale, objects.size(), out.objects));
  return out;
}

/// The node names of a glTF file made unique (a repeated name gets "#" and its node index).
std::vector<std::string> unique_node_names(const GltfScene& file) {
  std::vector<std::string> names;
  std::map<std::string, int> seen;
  for (const GltfNode& node : file.nodes)
    names.push_back(seen[node.name]++ == 0 ? node.name : node.name + "#" + std::to_string(node.index));
  return names;
}

/// A glTF mesh's primitives as one scene object in the mesh's own space: each primitive's vertices
/// coloured with its base colour factor (white without a material), normals computed where a
/// primitive has none.
SceneObject gltf_mesh_object(std::vector<MeshFilePart> parts, const std::string& name) {
  SceneObject object;
  object.name = name;
  Mesh& mesh = object.mesh;
  bool normals = true;
  for (const MeshFilePart& part : parts) normals = normals && part.mesh.has_normals();
  for (const MeshFilePart& part : parts) {
    const auto base = static_cast<std::uint32_t>(mesh.positions.size());
    mesh.positions.insert(mesh.positions.end(), part.mesh.positions.begin(), part.mesh.positions.end());
    if (normals) mesh.normals.insert(mesh.normals.end(), part.mesh.normals.begin(), part.mesh.normals.end());
    for (std::uint32_t index : part.mesh.indices) mesh.indices.push_back(base + index);
    const Color kd(part.material ? part.material->kd : glm::vec3(1.0f), 1.0f);
    object.colors.insert(object.colors.end(), part.mesh.positions.size(), kd);
  }
  validate_mesh(mesh, name);
  if (!normals) object.normals_computed = compute_normals(mesh).describe();
  object.colors.resize(mesh.positions.size(), object.colors.empty() ? Color(1.0f) : object.colors.back());
  return object;
}

/// The file's animation `clip` (a name or an index; default the first), or none when the file has none
/// and the scene names none.
const GltfAnimation* gltf_clip(const GltfScene& file, const JsonNode& root) {
  if (!root.has("clip")) return file.animations.empty() ? nullptr : &file.animations[0];
  const JsonNode clip = root["clip"];
  if (clip.value().is_number()) {
    const int count = static_cast<int>(file.animations.size());
    if (count == 0) clip.fail("the glTF file has no animations");
    return &file.animations[static_cast<std::size_t>(clip.integer(0, count - 1))];
  }
  const std::string name = clip.string();
  std::string names;
  for (const GltfAnimation& a : file.animations) {
    if (a.name == name) return &a;
    names += (names.empty() ? "" : ", ") + ("\"" + a.name + "\"");
  }
  clip.fail("the glTF file has no animation \"" + name + "\" (it has " + (names.empty() ? "none" : names) +
            ")");
}

/// A glTF channel as a track on node `channel.node` named `name`; errors name the file and channel.
Track gltf_track(const GltfChannel& channel, const std::string& name, const std::string& file) {
  const auto fail = [&](const std::string& message) -> void {
    throw InputError(file + ": " + channel.element + ": " + message);
  };
  Track track;
  track.node = channel.node;
  track.path = parse_name(kPathNames, channel.path).value_or(Path::Translation);
  track.name = name + "." + path_name(track.path);
  track.interpolation =
      parse_name(kInterpolationNames, channel.interpolation).value_or(Interpolation::Linear);
  track.times = checked_key_times(std::vector<double>(channel.times.begin(), channel.times.end()), track.name,
                                  [&](std::size_t, const std::string& message) { fail(message); });
  track.values = channel.values;
  if (track.path == Path::Rotation)
    for (std::size_t k = 0; k < track.values.size(); ++k) {
      const glm::dvec4 q(track.values[k]);
      const double length = std::sqrt(glm::dot(q, q));
      if (!(length > 1e-10)) fail("key " + std::to_string(k) + ": the zero quaternion is no rotation");
      track.values[k] = glm::vec4(q / length);
    }
  track.in_tangents = channel.in_tangents;
  track.out_tangents = channel.out_tangents;
  return track;
}

/// Node `i`'s skinned mesh: its skin's joints and inverse bind matrices, and its primitives' JOINTS_0
/// and WEIGHTS_0 in the order gltf_mesh_object joins them (zero weights, unskinned, for a primitive
/// without them).
SkinnedMesh gltf_skinned_mesh(const GltfScene& file, std::size_t i, std::size_t scene_objects,
                              const std::string& path) {
  const GltfNode& node = file.nodes[i];
  const GltfSkin& skin = file.skins[static_cast<std::size_t>(node.skin)];
  if (skin.joints.empty() || skin.joints.size() > static_cast<std::size_t>(kMaxJoints))
    throw InputError(path + ": skins[" + std::to_string(node.skin) +
                     "]: " + std::to_string(skin.joints.size()) + " joints, module 08 takes 1 to " +
                     std::to_string(kMaxJoints));
  SkinnedMesh out;
  out.node = static_cast<int>(i);
  out.object = scene_objects + static_cast<std::size_t>(node.mesh);
  out.skin.name = skin.name;
  out.skin.joints = skin.joints;
  out.skin.inverse_binds = skin.inverse_binds;
  for (const MeshFilePart& part : file.meshes[static_cast<std::size_t>(node.mesh)])
    for (std::size_t v = 0; v < part.mesh.positions.size(); ++v) {
      VertexWeights w;
      if (v < part.joints.size()) {
        w.joints = glm::ivec4(part.joints[v]);
        w.weights = part.weights[v];
      }
      out.weights.push_back(w);
    }
  return out;
}

/// The glTF file `gltf_path` (cached: the viewer asks each frame) as a scene graph.
std::shared_ptr<const GltfScene> cached_gltf_scene(const std::filesystem::path& gltf_path) {
  static RecentCache<GltfScene> cache(2);
  std::error_code ec;
  const auto stamp = std::filesystem::last_write_time(gltf_path, ec).time_since_epoch().count();
  return cache.get(gltf_path.string() + "\n" + std::to_string(stamp),
                   [&] { return load_gltf_scene(gltf_path); });
}

/// `"animation": {"gltf": FILE, "clip": NAME or INDEX}`: the file's default scene as 08's nodes (at
/// most kMaxNodes), its meshes as objects the nodes draw, its animation's channels as tracks; the
/// duration is the last key time.
SceneAnimation gltf_scene_animation(const JsonNode& root, const Scene& scene, std::size_t scene_objects) {
  root.check_keys({"gltf", "clip"});
  const std::filesystem::path relative = root["gltf"].string();
  std::filesystem::path path = std::filesystem::path(scene.file).parent_path() / relative;
  if (!std::filesystem::exists(path)) path = resolve_path(relative);
  const std::string file = path.string();
  const std::shared_ptr<const GltfScene> gltf = cached_gltf_scene(path);
  if (gltf->nodes.size() > static_cast<std::size_t>(kMaxNodes))
    throw InputError(file + ": " + std::to_string(gltf->nodes.size()) +
                     " nodes in the default scene, module 08 takes at most " + std::to_string(kMaxNodes));
  SceneAnimation out;
  out.notes = gltf->notes;
  const std::vector<std::string> names = unique_node_names(*gltf);
  for (std::size_t m = 0; m < gltf->meshes.size(); ++m)
    out.objects.push_back(
        gltf_mesh_object(gltf->meshes[m], path.filename().string() + "/" + gltf->mesh_names[m]));
  for (std::size_t i = 0; i < gltf->nodes.size(); ++i) {
    const GltfNode& g = gltf->nodes[i];
    Node node;
    node.name = names[i];
    node.parent = g.parent;
    node.translation = g.translation;
    node.rotation = g.rotation;
    node.scale = g.scale;
    const bool drawn = g.mesh >= 0 && !out.objects[static_cast<std::size_t>(g.mesh)].mesh.indices.empty();
    node.mesh = drawn ? static_cast<int>(scene_objects) + g.mesh : -1;
    out.animation.nodes.push_back(std::move(node));
  }
  for (std::size_t i = 0; i < gltf->nodes.size(); ++i)
    if (gltf->nodes[i].skin >= 0 && out.animation.nodes[i].mesh >= 0)
      out.skins.push_back(gltf_skinned_mesh(*gltf, i, scene_objects, file));
  out.source = "glTF " + file;
  const GltfAnimation* clip = gltf_clip(*gltf, root);
  if (!clip) return out;
  out.source += ", animation \"" + clip->name + "\"";
  std::map<std::pair<int, Path>, std::string> animated;
  for (const GltfChannel& channel : clip->channels) {
    Track track = gltf_track(channel, names[static_cast<std::size_t>(channel.node)], file);
    const auto [it, fresh] = animated.emplace(std::pair{track.node, track.path}, channel.element);
    if (!fresh)
      throw InputError(file + ": " + channel.element + ": a second " + channel.path + " channel for node \"" +
                       names[static_cast<std::size_t>(track.node)] + "\" (the first is " + it->second + ")");
    out.animation.duration = std::max(out.animation.duration, track.times.back());
    out.animation.tracks.push_back(std::move(track));
  }
  return out;
}

}  // namespace

SceneAnimation parse_animation(const Scene& scene, const std::vector<SceneObject>& objects,
                               int keys_per_second) {
  SceneAnimation out;
  if (scene.animation->is_null()) return out;
  const JsonNode root(scene.animation, scene.file, "animation");
  if (root.has("bvh")) return bvh_scene_animation(root, scene, objects);
  if (root.has("gltf")) return gltf_scene_animation(root, scene, objects.size());
  root.check_keys({"duration", "nodes", "tracks", "motions", "skins"});
  Animation& animation = out.animation;
  if (root.has("duration")) {
    const double duration = root["duration"].number();
    if (!(duration >= 0) || duration > 1e6) root["duration"].fail("expected a duration in [0, 1e6] seconds");
    animation.duration = static_cast<float>(duration);
  }
  std::map<std::string, int> names;
  const JsonNode nodes = root["nodes"];
  if (nodes.array_size() > static_cast<std::size_t>(kMaxNodes))
    nodes.fail(std::to_string(nodes.array_size()) + " nodes, module 08 takes at most " +
               std::to_string(kMaxNodes));
  for (std::size_t i = 0; i < nodes.array_size(); ++i) {
    animation.nodes.push_back(parse_node(nodes.at(i), names, objects));
    names[animation.nodes.back().name] = static_cast<int>(i);
  }
  std::map<std::pair<int, Path>, std::string> animated;
  const auto add = [&](Track track, const JsonNode& where) {
    const auto [it, fresh] = animated.emplace(std::pair{track.node, track.path}, where.path());
    if (!fresh)
      where.fail("a second " + std::string(path_name(track.path)) + " track for node \"" +
                 animation.nodes[static_cast<std::size_t>(track.node)].name + "\" (the first is " +
                 it->second + ")");
    animation.tracks.push_back(std::move(track));
  };
  if (root.has("tracks")) {
    const JsonNode tracks = root["tracks"];
    for (std::size_t i = 0; i < tracks.array_size(); ++i)
      add(parse_track(tracks.at(i), animation, names), tracks.at(i));
  }
  if (root.has("motions")) {
    const JsonNode motions = root["motions"];
    for (std::size_t i = 0; i < motions.array_size(); ++i) {
      out.motions.push_back(parse_motion(motions.at(i), names));
      if (static_cast<double>(animation.duration) * keys_per_second >= static_cast<double>(kMaxKeys))
        motions.at(i).fail("duration * keys_per_second gives more than " + std::to_string(kMaxKeys) +
                           " keys");
      add(motion_track(out.motions.back(), animation, keys_per_second), motions.at(i));
    }
  }
  if (root.has("skins")) out.skins = parse_skins(root["skins"], animation, names, objects);
  return out;
}

std::vector<glm::mat4> rest_worlds(const Animation& animation) {
  std::vector<glm::mat4> worlds;
  for (const Node& node : animation.nodes) {
    const glm::quat q(node.rotation.w, node.rotation.x, node.rotation.y, node.rotation.z);
    const glm::mat4 local = glm::translate(glm::mat4(1.0f), node.translation) *
                            glm::mat4_cast(glm::normalize(q)) * glm::scale(glm::mat4(1.0f), node.scale);
    worlds.push_back(node.parent < 0 ? local : worlds[static_cast<std::size_t>(node.parent)] * local);
  }
  return worlds;
}

KeyframingSetup keyframing_setup(const ParameterValues& parameters) {
  KeyframingSetup setup;
  setup.time = static_cast<float>(parameters.number("time"));
  setup.keys_per_second = parameters.integer("keys_per_second");
  setup.method = parse_name(kInterpolationParameterNames, parameters.text("interpolation"));
  return setup;
}

}  // namespace gfxlab::keyframing
