// Module 08's ground truth (module_api/ground_truth.h): the analytic motions' exact pose of truth.h,
// drawn by the framework, and the pose error of each version against it.
#include <algorithm>
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "contracts/keyframing.h"
#include "module_api/ground_truth.h"
#include "modules/08_keyframing/pipeline.h"
#include "modules/08_keyframing/scene.h"
#include "modules/08_keyframing/truth.h"

namespace gfxlab {

namespace {

using namespace keyframing;

/// evaluate_pose (the student's C++) at each time.
std::vector<Pose> cpu_poses(const Animation& animation, const std::vector<float>& times,
                            std::optional<Interpolation> method) {
  std::vector<Pose> poses;
  poses.reserve(times.size());
  for (float t : times) poses.push_back(evaluate_pose(animation, t, method));
  return poses;
}

/// The poses the student's keyframing.vert evaluates at each time (the GL pose pass): world matrices
/// and colours; the local and normal matrices are left at identity (the pose error reads the world).
std::vector<Pose> gl_poses(const PreparedAnimation& prepared, const std::vector<float>& times,
                           std::optional<Interpolation> method, GlSession& gl, const std::string& folder) {
  const std::size_t nodes = prepared.animation.animation.nodes.size();
  const std::vector<glm::vec4> columns = gl_pose_pass(prepared, times, method, gl, folder);
  std::vector<Pose> poses(times.size());
  for (std::size_t t = 0; t < times.size(); ++t) {
    poses[t].nodes.resize(nodes);
    for (std::size_t n = 0; n < nodes; ++n) {
      const std::size_t base = (t * nodes + n) * 5;
      NodePose& node = poses[t].nodes[n];
      for (int c = 0; c < 4; ++c) node.world[c] = columns[base + static_cast<std::size_t>(c)];
      node.has_color = columns[base + 4].x >= 0.0f;
      if (node.has_color) node.color = columns[base + 4];
    }
  }
  return poses;
}

/// The framework's normal matrix (truth.h's, in double) for the truth's picture.
glm::mat3 reference_normals(const glm::mat4& model) {
  return glm::mat3(reference_normal_matrix(glm::dmat4(model)));
}

/// The framework's joint matrices and skinning (truth.h's, in double) for the truth's picture.
std::vector<glm::mat4> reference_joints(const Skin& skin, const Pose& pose) {
  std::vector<glm::dmat4> worlds;
  for (const NodePose& node : pose.nodes) worlds.emplace_back(node.world);
  std::vector<glm::mat4> out;
  for (const glm::dmat4& j : reference_joint_matrices(skin, worlds)) out.emplace_back(j);
  return out;
}
glm::mat4 reference_skinning(const std::vector<glm::mat4>& joints, const VertexWeights& vertex) {
  return glm::mat4(reference_skinning_matrix(std::vector<glm::dmat4>(joints.begin(), joints.end()), vertex));
}

class KeyframingTruth final : public GroundTruth {
 public:
  /// The truth of the module named `name` (its GL pose pass reads the student's keyframing.vert
  /// from that module's folder).
  explicit KeyframingTruth(const ModuleName& name) : folder_(name.folder()) {}

  /// The analytic motions' exact pose at `time`, drawn by the framework (scenes with `motions` only).
  std::optional<Image> image(const RenderRequest& request) const override {
    const KeyframingSetup setup = keyframing_setup(request.parameters);
    const PreparedAnimation prepared = prepare_animation(request.scene, setup.keys_per_second);
    if (prepared.animation.motions.empty()) return std::nullopt;
    Framebuffer framebuffer(request.width, request.height, true, request.scene.background);
    StageLog log;
    draw_pose_cpu(prepared, to_pose(analytic_pose(prepared.animation, setup.time)), framebuffer, log,
                  PoseDrawing{reference_normals, reference_joints, reference_skinning});
    return framebuffer.color;
  }

  /// The pose error over the whole animation (97 evenly spaced times) against the analytic motions,
  /// and the time per pose: for the CPU image, evaluate_pose's poses; for the GL image, the poses the
  /// student's keyframing.vert evaluates (the GL pose pass, read back; its time includes the key upload
  /// and the read-back). Each version's image error is truth_error, the frame at `time`.
  std::vector<Metric> details(const RenderRequest& request, const Image& image, const Image& truth,
                              GlSession* gl) const override {
    (void)image, (void)truth;
    const KeyframingSetup setup = keyframing_setup(request.parameters);
    const PreparedAnimation prepared = prepare_animation(request.scene, setup.keys_per_second);
    if (prepared.animation.motions.empty()) return {};
    const Animation& animation = prepared.animation.animation;
    constexpr int kSamples = 97;
    std::vector<float> times;
    for (int s = 0; s < kSamples; ++s)
      times.push_back(static_cast<float>(static_cast<double>(animation.duration) * s / (kSamples - 1)));
    const auto start = std::chrono::steady_clock::now();
    const std::vector<Pose> poses = gl ? gl_poses(prepared, times, setup.method, *gl, folder_)
                                       : cpu_poses(animation, times, setup.method);
    const double us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
    std::size_t next = 0;
    const MotionError e = motion_error(
        prepared.animation, [&](float) { return poses[std::min(next++, poses.size() - 1)]; }, kSamples);
    return {{"max_position_error", e.max_position, "world units"},
            {"mean_position_error", e.mean_position, "world units"},
            {"max_rotation_error", e.max_rotation_degrees, "degrees"},
            {"eval_time", us / kSamples, "us per pose"}};
  }

 private:
  std::string folder_;  ///< its module's folder, where the GL pose pass finds keyframing.vert
};

}  // namespace

std::unique_ptr<GroundTruth> make_keyframing_truth(const ModuleName& name) {
  return std::make_unique<KeyframingTruth>(name);
}

}  // namespace gfxlab
