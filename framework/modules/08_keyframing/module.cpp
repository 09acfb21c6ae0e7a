// Module 08 — Keyframing: the wiring between the framework and the student's functions and shaders.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include <glm/gtc/quaternion.hpp>

#include "contracts/keyframing.h"
#include "gl/render_target.h"
#include "module_api/gl_session.h"
#include "module_api/module.h"
#include "modules/08_keyframing/pipeline.h"

namespace gfxlab {

namespace {

using namespace keyframing;

/// The `time` parameter's end: an hour (a capture's clip may run that long; the viewer's timeline
/// stops at the clip's own end, time_span).
constexpr double kMaxTime = 3600;

std::string time_text(float t) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", static_cast<double>(t));
  return text;
}

/// The `interpolation` parameter's choices: "as_authored", then one method forced on every track.
std::vector<std::string> interpolation_choices() {
  std::vector<std::string> out = {"as_authored"};
  for (const std::string& name : names_of(kInterpolationParameterNames)) out.push_back(name);
  return out;
}

std::string method_text(const KeyframingSetup& setup) {
  return setup.method ? std::string("every track ") + interpolation_name(*setup.method) : "as authored";
}

/// For --verbose: where the nodes and tracks came from, when not from the scene file itself; and,
/// always, what that file holds that the module does not use.
void log_source(const PreparedAnimation& prepared, StageLog& log) {
  const SceneAnimation& a = prepared.animation;
  for (const std::string& note : a.notes) log.warn(note);
  if (a.source.empty()) return;
  log.stage("animation from " + a.source + ": " + std::to_string(a.animation.nodes.size()) + " node(s), " +
            std::to_string(a.animation.tracks.size()) + " track(s), " + std::to_string(a.objects.size()) +
            " mesh(es), duration " + time_text(a.animation.duration) + " s");
}

class KeyframingModule final : public Module {
 public:
  explicit KeyframingModule(const ModuleName& name) {
    info_.name_from(name);
    info_.tasks = {
        {"08.1", 10, "find the key interval of time t by binary search; clamping; exact key times"},
        {"08.2", 5, "step and linear interpolation"},
        {"08.3", 15,
         "cubic Hermite (glTF CUBICSPLINE, tangents scaled by the interval), Catmull-Rom uniform and "
         "centripetal"},
        {"08.4", 15, "quaternion slerp along the shortest path, nlerp for nearly parallel keys, normalised"},
        {"08.5", 5, "ease-in/out remapping of the interval parameter"},
        {"08.6", 15,
         "sampling tracks and evaluating the scene graph: T R S, world from the root, normal matrix"},
        {"08.7", 20, "GL version: the tracks and the world matrix in the vertex shader, pose for pose"},
        {"08.8", 15,
         "linear blend skinning: joint matrices from the scene graph, weights renormalised, CPU and GLSL; "
         "the "
         "candy wrapper"},
    };
    info_.parameters = {
        number_parameter("time", Parameter::Type::Float, 0, kMaxTime, "1.3",
                         "scrub animation time (seconds; the viewer's timeline runs to the clip's end)"),
        choice_parameter("interpolation", interpolation_choices(), "as_authored",
                         "every track's interpolation: as the scene says, or one method for all"),
        number_parameter("keys_per_second", Parameter::Type::Int, 1, 32, "4",
                         "keys a second the sweep scenes' analytic motions are sampled at"),
    };
    info_.quality_knob = "keys_per_second";
    info_.sweep_series = "interpolation";
    info_.buffers = {depth_buffer_view()};
    const std::string dir = scenes_folder(info_.folder());
    info_.scenes = {dir + "analytic_motions.json",      dir + "robot_arm.json",
                    dir + "interpolation_test.json",    dir + "uneven_keys.json",
                    dir + "stability_quaternions.json", dir + "stability_scale.json",
                    dir + "skinned_twist.json"};
  }

  const ModuleInfo& info() const override { return info_; }

  /// The pose track of the CPU version (evaluate_pose) over the whole clip, at time_span's step (at
  /// most kDataSamples times): each node's world position, rotation (x, y, z, w) and scale.
  std::optional<DataTable> data_out(const RenderRequest& request) const override {
    const KeyframingSetup setup = keyframing_setup(request.parameters);
    const PreparedAnimation prepared = prepare_animation(request.scene, setup.keys_per_second);
    const Animation& animation = prepared.animation.animation;
    const TimeSpan span = *time_span(request.scene, request.parameters);
    constexpr double kDataSamples = 10000;
    const double step = std::max(span.step, span.end / kDataSamples);
    DataTable table;
    table.what = "pose track of " + request.scene.file + ": " + std::to_string(animation.nodes.size()) +
                 " node(s), 0 to " + time_text(static_cast<float>(span.end)) + " s every " +
                 time_text(static_cast<float>(step)) + " s, " + method_text(setup);
    table.columns = {"t", "node", "x", "y", "z", "qx", "qy", "qz", "qw", "sx", "sy", "sz"};
    const auto samples = static_cast<long long>(std::floor(span.end / step + 1e-9));
    for (long long k = 0; k <= samples; ++k) {
      const double t = static_cast<double>(k) * step;
      const Pose pose = evaluate_pose(animation, static_cast<float>(t), setup.method);  // 08.6
      for (std::size_t n = 0; n < pose.nodes.size() && n < animation.nodes.size(); ++n) {
        const glm::mat4& w = pose.nodes[n].world;
        const glm::vec3 scale(glm::length(glm::vec3(w[0])), glm::length(glm::vec3(w[1])),
                              glm::length(glm::vec3(w[2])));
        glm::mat3 r(1.0f);
        for (int c = 0; c < 3; ++c)
          if (scale[c] > 0) r[c] = glm::vec3(w[c]) / scale[c];
        const glm::quat q = glm::quat_cast(r);
        table.rows.push_back({t, animation.nodes[n].name, w[3].x, w[3].y, w[3].z, q.x, q.y, q.z, q.w, scale.x,
                              scale.y, scale.z});
      }
    }
    return table;
  }

  /// The viewer's timeline: the animation's duration, a step of a 60th of a second or the shortest key
  /// interval of any track when shorter (a motion capture's frame).
  std::optional<TimeSpan> time_span(const Scene& scene, const ParameterValues& parameters) const override {
    // The animation alone (the viewer asks each frame): no copy of the objects, no draw list.
    const SceneAnimation parsed =
        parse_animation(scene, *cached_scene_objects(scene), keyframing_setup(parameters).keys_per_second);
    const Animation& animation = parsed.animation;
    double step = 1.0 / 60.0;
    for (const Track& track : animation.tracks)
      for (std::size_t k = 1; k < track.times.size(); ++k)
        step = std::min(step, static_cast<double>(track.times[k] - track.times[k - 1]));
    return TimeSpan{static_cast<double>(animation.duration), step};
  }

  void render_cpu(const RenderRequest& request, Framebuffer& framebuffer) override {
    const KeyframingSetup setup = keyframing_setup(request.parameters);
    const PreparedAnimation prepared = prepare_animation(request.scene, setup.keys_per_second);
    const Animation& animation = prepared.animation.animation;
    log_source(prepared, request.log);
    if (animation.nodes.empty())
      request.log.skip("pose evaluation: the scene has no animation nodes (objects drawn as placed)");
    const Pose pose = evaluate_pose(animation, setup.time, setup.method);  // 08.6
    request.log.stage("cpu pose: evaluate_pose (08.1-08.6) at t = " + time_text(setup.time) + ", " +
                      std::to_string(animation.nodes.size()) + " node(s), " +
                      std::to_string(animation.tracks.size()) + " track(s), " + method_text(setup));
    draw_pose_cpu(prepared, pose, framebuffer, request.log);
  }

  void render_gl(const RenderRequest& request, GlSession& gl, RenderTarget& target) override {
    const KeyframingSetup setup = keyframing_setup(request.parameters);
    const PreparedAnimation prepared = prepare_animation(request.scene, setup.keys_per_second);
    log_source(prepared, request.log);
    draw_gl(prepared, setup.time, setup.method, target.spec().width, target.spec().height, gl, info_.folder(),
            request.log);
  }

  /// CPU against GL: the largest channel difference and the share of pixels more than one step apart.
  std::vector<Metric> metrics(const RenderRequest& request, const Image& cpu,
                              const Image& gl) const override {
    (void)request;
    int max_steps = 0;
    std::size_t over = 0;
    for (int y = 0; y < cpu.height(); ++y)
      for (int x = 0; x < cpu.width(); ++x) {
        int pixel = 0;
        for (int k = 0; k < 3; ++k)
          pixel = std::max(pixel, std::abs(int{quantize_channel(cpu.at(x, y)[k])} -
                                           int{quantize_channel(gl.at(x, y)[k])}));
        max_steps = std::max(max_steps, pixel);
        over += pixel > 1 ? 1 : 0;
      }
    const double pixels = static_cast<double>(cpu.width()) * cpu.height();
    return {
        {"cpu_gl_max_channel", static_cast<double>(max_steps), "8-bit steps"},
        {"cpu_gl_over_1_step", pixels > 0 ? 100.0 * static_cast<double>(over) / pixels : 0, "% of pixels"}};
  }

 private:
  ModuleInfo info_;
};

}  // namespace

std::unique_ptr<Module> make_keyframing_module(const ModuleName& name) {
  return std::make_unique<KeyframingModule>(name);
}

}  // namespace gfxlab
