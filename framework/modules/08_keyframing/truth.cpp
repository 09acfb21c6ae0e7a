// Module 08's double-precision references and the analytic pose (see keyframing_truth.h).
#include "modules/08_keyframing/truth.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace gfxlab::keyframing {

ReferenceInterval reference_key_interval(const std::vector<float>& times, double t) {
  const std::size_t n = times.size();
  if (n < 2 || !(t > times.front())) return {0, 0.0};
  if (t >= times.back()) return {n - 2, 1.0};
  // upper_bound: the first key after t; the interval starts one before it.
  const auto after = std::upper_bound(times.begin(), times.end(), t, [](double value, float key) {
    return value < static_cast<double>(key);
  });
  const auto k = static_cast<std::size_t>(after - times.begin()) - 1;
  const double a = times[k], b = times[k + 1];
  return {k, std::clamp((t - a) / (b - a), 0.0, 1.0)};
}

glm::dvec4 reference_hermite(glm::dvec4 p0, glm::dvec4 m0, glm::dvec4 p1, glm::dvec4 m1, double u) {
  const double u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * m0 + (-2 * u3 + 3 * u2) * p1 + (u3 - u2) * m1;
}

glm::dvec4 reference_catmull_rom(glm::dvec4 p0, glm::dvec4 p1, glm::dvec4 p2, glm::dvec4 p3, double u,
                                 double alpha) {
  const double d1 = std::pow(glm::length(p2 - p1), alpha);
  if (!(d1 > 0)) return p1;
  double d0 = std::pow(glm::length(p1 - p0), alpha), d2 = std::pow(glm::length(p3 - p2), alpha);
  if (!(d0 > 0)) d0 = d1;
  if (!(d2 > 0)) d2 = d1;
  const glm::dvec4 m1 = d1 * ((p1 - p0) / d0 - (p2 - p0) / (d0 + d1) + (p2 - p1) / d1);
  const glm::dvec4 m2 = d1 * ((p2 - p1) / d1 - (p3 - p1) / (d1 + d2) + (p3 - p2) / d2);
  return reference_hermite(p1, m1, p2, m2, u);
}

glm::dvec4 reference_normalize_quaternion(glm::dvec4 q) {
  const double len2 = glm::dot(q, q);
  if (!(len2 > static_cast<double>(kMinQuaternionLength2)) || !std::isfinite(len2)) return {0, 0, 0, 1};
  return q / std::sqrt(len2);
}

glm::dvec4 reference_slerp(glm::dvec4 a, glm::dvec4 b, double u) {
  double c = glm::dot(a, b);
  if (c < 0) b = -b, c = -c;
  if (c > static_cast<double>(kSlerpDotThreshold)) return reference_normalize_quaternion((1 - u) * a + u * b);
  const double theta = std::acos(std::min(c, 1.0));
  return reference_normalize_quaternion((std::sin((1 - u) * theta) * a + std::sin(u * theta) * b) /
                                        std::sin(theta));
}

double reference_ease_in_out(double u) {
  const double x = std::clamp(u, 0.0, 1.0);
  return x * x * (3 - 2 * x);
}

namespace {

glm::dvec4 value(const Track& track, std::size_t k) {
  return glm::dvec4(track.values[k]);
}

glm::dvec4 tangent(const std::vector<glm::vec4>& tangents, std::size_t k) {
  return k < tangents.size() ? glm::dvec4(tangents[k]) : glm::dvec4(0.0);
}

glm::dvec4 hemisphere(glm::dvec4 v, glm::dvec4 reference) {
  return glm::dot(v, reference) < 0 ? -v : v;
}

}  // namespace

glm::dvec4 reference_sample_track(const Track& track, double t, std::optional<Interpolation> method) {
  const bool rotation = track.path == Path::Rotation;
  const std::size_t n = track.times.size();
  glm::dvec4 out = value(track, 0);
  if (n > 1) {
    const ReferenceInterval interval = reference_key_interval(track.times, t);
    const std::size_t k = interval.index;
    const double u = track.easing == Easing::EaseInOut ? reference_ease_in_out(interval.u) : interval.u;
    const glm::dvec4 a = value(track, k), b = value(track, k + 1);
    switch (method.value_or(track.interpolation)) {
      case Interpolation::Step:
        out = u < 1 ? a : b;
        break;
      case Interpolation::Linear:
        out = rotation ? reference_slerp(a, b, u) : (1 - u) * a + u * b;
        break;
      case Interpolation::CubicSpline: {
        const double dt = static_cast<double>(track.times[k + 1]) - static_cast<double>(track.times[k]);
        out = reference_hermite(a, dt * tangent(track.out_tangents, k), b,
                                dt * tangent(track.in_tangents, k + 1), u);
        break;
      }
      case Interpolation::CatmullRom:
      case Interpolation::Centripetal: {
        const glm::dvec4 p2 = rotation ? hemisphere(b, a) : b;
        glm::dvec4 p0 = k > 0 ? value(track, k - 1) : 2.0 * a - p2;
        glm::dvec4 p3 = k + 2 < n ? value(track, k + 2) : 2.0 * p2 - a;
        if (rotation) p0 = hemisphere(p0, a), p3 = hemisphere(p3, p2);
        out = reference_catmull_rom(
            p0, a, p2, p3, u, method.value_or(track.interpolation) == Interpolation::Centripetal ? 0.5 : 0.0);
        break;
      }
    }
  }
  return rotation ? reference_normalize_quaternion(out) : out;
}

glm::dmat4 reference_local_matrix(glm::dvec3 translation, glm::dvec4 q, glm::dvec3 scale) {
  const double x = q.x, y = q.y, z = q.z, w = q.w;
  glm::dmat4 m(1.0);
  m[0] = glm::dvec4(1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y), 0) * scale.x;
  m[1] = glm::dvec4(2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x), 0) * scale.y;
  m[2] = glm::dvec4(2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y), 0) * scale.z;
  m[3] = glm::dvec4(translation, 1);
  return m;
}

glm::dmat3 reference_normal_matrix(const glm::dmat4& world) {
  const glm::dmat3 upper(world);
  const double det = glm::determinant(upper);
  if (det == 0 || !std::isfinite(det)) return glm::dmat3(0.0);
  return glm::transpose(glm::inverse(upper));
}

std::vector<glm::dmat4> reference_joint_matrices(const Skin& skin, const std::vector<glm::dmat4>& worlds) {
  std::vector<glm::dmat4> out;
  for (std::size_t j = 0; j < skin.joints.size(); ++j)
    out.push_back(worlds[static_cast<std::size_t>(skin.joints[j])] * glm::dmat4(skin.inverse_binds[j]));
  return out;
}

glm::dmat4 reference_skinning_matrix(const std::vector<glm::dmat4>& joints, const VertexWeights& vertex) {
  glm::dmat4 sum(0.0);
  double total = 0;
  for (int i = 0; i < 4; ++i) {
    const double w = vertex.weights[i];
    const int joint = vertex.joints[i];
    if (!(w > 0) || !std::isfinite(w) || joint < 0 || static_cast<std::size_t>(joint) >= joints.size())
      continue;
    sum += w * joints[static_cast<std::size_t>(joint)];
    total += w;
  }
  return total > static_cast<double>(kMinWeightSum) ? sum / total : glm::dmat4(1.0);
}

namespace {

/// The pose from per-node T, R, S (and colours), composed from the roots.
std::vector<ReferenceNodePose> compose(const Animation& animation, const std::vector<glm::dvec3>& translation,
                                       const std::vector<glm::dvec4>& rotation,
                                       const std::vector<glm::dvec3>& scale,
                                       std::vector<ReferenceNodePose> out) {
  for (std::size_t i = 0; i < animation.nodes.size(); ++i) {
    const glm::dmat4 local =
        reference_local_matrix(translation[i], reference_normalize_quaternion(rotation[i]), scale[i]);
    const int parent = animation.nodes[i].parent;
    out[i].world = parent < 0 ? local : out[static_cast<std::size_t>(parent)].world * local;
  }
  return out;
}

struct Channels {
  std::vector<glm::dvec3> translation, scale;
  std::vector<glm::dvec4> rotation;
  std::vector<ReferenceNodePose> poses;
};

Channels rest(const Animation& animation) {
  Channels c;
  for (const Node& node : animation.nodes) {
    c.translation.emplace_back(node.translation);
    c.rotation.emplace_back(node.rotation);
    c.scale.emplace_back(node.scale);
  }
  c.poses.resize(animation.nodes.size());
  return c;
}

void apply(Channels& c, const Track& track, glm::dvec4 v) {
  const auto i = static_cast<std::size_t>(track.node);
  switch (track.path) {
    case Path::Translation:
      c.translation[i] = glm::dvec3(v);
      break;
    case Path::Rotation:
      c.rotation[i] = v;
      break;
    case Path::Scale:
      c.scale[i] = glm::dvec3(v);
      break;
    case Path::Color:
      c.poses[i].has_color = true;
      c.poses[i].color = v;
      break;
  }
}

}  // namespace

std::vector<ReferenceNodePose> reference_pose(const Animation& animation, double t,
                                              std::optional<Interpolation> method) {
  Channels c = rest(animation);
  for (const Track& track : animation.tracks) apply(c, track, reference_sample_track(track, t, method));
  return compose(animation, c.translation, c.rotation, c.scale, std::move(c.poses));
}

std::vector<ReferenceNodePose> analytic_pose(const SceneAnimation& scene, double t) {
  const Animation& animation = scene.animation;
  Channels c = rest(animation);
  for (const Track& track : animation.tracks) apply(c, track, reference_sample_track(track, t, std::nullopt));
  for (const Motion& m : scene.motions) {
    const auto i = static_cast<std::size_t>(m.node);
    if (motion_rotates(m))
      c.rotation[i] = motion_rotation(m, t);
    else
      c.translation[i] = motion_translation(m, t);
  }
  return compose(animation, c.translation, c.rotation, c.scale, std::move(c.poses));
}

Pose to_pose(const std::vector<ReferenceNodePose>& reference) {
  Pose pose;
  for (const ReferenceNodePose& r : reference) {
    NodePose p;
    p.world = glm::mat4(r.world);
    p.local = p.world;
    p.normal = glm::mat3(reference_normal_matrix(r.world));
    p.has_color = r.has_color;
    p.color = glm::vec4(r.color);
    pose.nodes.push_back(p);
  }
  return pose;
}

namespace {

/// The rotation part of an affine matrix: its upper 3x3 with unit columns (zero columns stay zero).
glm::dmat3 rotation_part(const glm::dmat4& m) {
  glm::dmat3 r(m);
  for (int c = 0; c < 3; ++c) {
    const double length = glm::length(r[c]);
    if (length > 0) r[c] /= length;
  }
  return r;
}

double angle_degrees(const glm::dmat3& a, const glm::dmat3& b) {
  const glm::dmat3 d = glm::transpose(a) * b;
  const double c = std::clamp((d[0][0] + d[1][1] + d[2][2] - 1) / 2, -1.0, 1.0);
  return std::acos(c) * 180 / 3.14159265358979323846;
}

}  // namespace

MotionError motion_error(const SceneAnimation& scene, const std::function<Pose(float)>& pose_at,
                         int samples) {
  MotionError e;
  const Animation& animation = scene.animation;
  std::vector<bool> moved(animation.nodes.size(), false);
  for (const Motion& m : scene.motions) moved[static_cast<std::size_t>(m.node)] = true;
  for (std::size_t i = 0; i < animation.nodes.size(); ++i)
    if (animation.nodes[i].parent >= 0 && moved[static_cast<std::size_t>(animation.nodes[i].parent)])
      moved[i] = true;
  double position_sum = 0, rotation_sum = 0;
  for (int s = 0; s < samples; ++s) {
    const double t = samples > 1 ? static_cast<double>(animation.duration) * s / (samples - 1) : 0.0;
    const std::vector<ReferenceNodePose> truth = analytic_pose(scene, t);
    const Pose pose = pose_at(static_cast<float>(t));
    for (std::size_t i = 0; i < animation.nodes.size() && i < pose.nodes.size(); ++i) {
      if (!moved[i]) continue;
      const glm::dmat4 world(pose.nodes[i].world);
      const double dp = glm::length(glm::dvec3(world[3]) - glm::dvec3(truth[i].world[3]));
      const double dr = angle_degrees(rotation_part(world), rotation_part(truth[i].world));
      e.max_position = std::max(e.max_position, std::isfinite(dp) ? dp : 1e300);
      e.max_rotation_degrees = std::max(e.max_rotation_degrees, std::isfinite(dr) ? dr : 180.0);
      position_sum += std::isfinite(dp) ? dp : 0;
      rotation_sum += std::isfinite(dr) ? dr : 0;
      ++e.samples;
    }
  }
  if (e.samples > 0) {
    e.mean_position = position_sum / static_cast<double>(e.samples);
    e.mean_rotation_degrees = rotation_sum / static_cast<double>(e.samples);
  }
  return e;
}

}  // namespace gfxlab::keyframing
