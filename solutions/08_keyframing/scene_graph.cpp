// 08.6 — Sampling a track and evaluating the scene graph at time t: local T * R * S matrices,
// world matrices composed from the root, normals by the inverse transpose.
// See framework/contracts/keyframing.h.
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "contracts/keyframing.h"

namespace gfxlab::keyframing {

namespace {

/// v, or -v when it lies in the other hemisphere from `reference` (rotation keys only).
glm::vec4 same_hemisphere(glm::vec4 v, glm::vec4 reference) {
  return glm::dot(v, reference) < 0.0f ? -v : v;
}

glm::vec4 tangent(const std::vector<glm::vec4>& tangents, std::size_t k) {
  return k < tangents.size() ? tangents[k] : glm::vec4(0.0f);
}

glm::vec4 interpolate(const Track& track, Interpolation method, std::size_t k, float u) {
  const std::size_t n = track.times.size();
  const bool rotation = track.path == Path::Rotation;
  const glm::vec4 a = track.values[k];
  const glm::vec4 b = track.values[k + 1];
  switch (method) {
    case Interpolation::Step:
      return interpolate_step(a, b, u);
    case Interpolation::Linear:
      return rotation ? slerp(a, b, u) : interpolate_linear(a, b, u);
    case Interpolation::CubicSpline:
      return cubic_spline(a, tangent(track.out_tangents, k), b, tangent(track.in_tangents, k + 1),
                          track.times[k + 1] - track.times[k], u);
    case Interpolation::CatmullRom:
    case Interpolation::Centripetal:
      break;
  }
  const glm::vec4 p1 = a;
  const glm::vec4 p2 = rotation ? same_hemisphere(b, p1) : b;
  glm::vec4 p0 = k > 0 ? track.values[k - 1] : 2.0f * p1 - p2;
  glm::vec4 p3 = k + 2 < n ? track.values[k + 2] : 2.0f * p2 - p1;
  if (rotation) {
    p0 = same_hemisphere(p0, p1);
    p3 = same_hemisphere(p3, p2);
  }
  return catmull_rom(p0, p1, p2, p3, u, method == Interpolation::Centripetal ? 0.5f : 0.0f);
}

}  // namespace

glm::vec4 sample_track(const Track& track, float t, std::optional<Interpolation> method) {
  glm::vec4 value = track.values.front();
  if (track.times.size() > 1) {
    const KeyInterval interval = find_key_interval(track.times, t);
    const float u = track.easing == Easing::EaseInOut ? ease_in_out(interval.u) : interval.u;
    value = interpolate(track, method.value_or(track.interpolation), interval.index, u);
  }
  return track.path == Path::Rotation ? normalize_quaternion(value) : value;
}

glm::mat4 rotation_matrix(glm::vec4 q) {
  const float x = q.x, y = q.y, z = q.z, w = q.w;
  glm::mat4 r(1.0f);  // columns
  r[0] = {1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y), 0};
  r[1] = {2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x), 0};
  r[2] = {2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y), 0};
  return r;
}

glm::mat4 local_matrix(glm::vec3 translation, glm::vec4 rotation, glm::vec3 scale) {
  glm::mat4 m = rotation_matrix(rotation);
  m[0] *= scale.x;
  m[1] *= scale.y;
  m[2] *= scale.z;
  m[3] = glm::vec4(translation, 1.0f);
  return m;
}

glm::mat3 normal_matrix(const glm::mat4& world) {
  const glm::mat3 upper(world);
  const float det = glm::determinant(upper);
  if (det == 0.0f || !std::isfinite(det)) return glm::mat3(0.0f);
  return glm::transpose(glm::inverse(upper));
}

Pose evaluate_pose(const Animation& animation, float t, std::optional<Interpolation> method) {
  std::vector<glm::vec3> translation, scale;
  std::vector<glm::vec4> rotation;
  Pose pose;
  pose.nodes.resize(animation.nodes.size());
  for (const Node& node : animation.nodes) {
    translation.push_back(node.translation);
    rotation.push_back(node.rotation);
    scale.push_back(node.scale);
  }
  for (const Track& track : animation.tracks) {
    const auto i = static_cast<std::size_t>(track.node);
    const glm::vec4 value = sample_track(track, t, method);
    switch (track.path) {
      case Path::Translation:
        translation[i] = glm::vec3(value);
        break;
      case Path::Rotation:
        rotation[i] = value;
        break;
      case Path::Scale:
        scale[i] = glm::vec3(value);
        break;
      case Path::Color:
        pose.nodes[i].has_color = true;
        pose.nodes[i].color = value;
        break;
    }
  }
  for (std::size_t i = 0; i < animation.nodes.size(); ++i) {
    NodePose& p = pose.nodes[i];
    p.local = local_matrix(translation[i], normalize_quaternion(rotation[i]), scale[i]);
    const int parent = animation.nodes[i].parent;
    p.world = parent < 0 ? p.local : pose.nodes[static_cast<std::size_t>(parent)].world * p.local;
    p.normal = normal_matrix(p.world);
  }
  return pose;
}

}  // namespace gfxlab::keyframing
