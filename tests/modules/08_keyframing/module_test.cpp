// Module 08: the `animation` section (nodes, tracks, motions, its input errors), glTF 2.0's
// interpolation semantics on the bundled InterpolationTest scene (the spec's formulas written here,
// apart from the solution), and the student's evaluation against the framework's double reference.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "contracts/keyframing.h"
#include "core/errors.h"
#include "core/paths.h"
#include "module_api/render.h"
#include "modules/08_keyframing/pipeline.h"
#include "modules/08_keyframing/truth.h"
#include "modules/registry.h"

namespace gfxlab {
namespace {

using namespace keyframing;

const std::string kDir = "data/scenes/08_keyframing/";

SceneAnimation load(const std::string& name, int keys_per_second = 4) {
  const Scene scene = load_scene(resolve_path(kDir + name + ".json"));
  return parse_animation(scene, *cached_scene_objects(scene), keys_per_second);
}

/// A scene with one cube object and `animation` (JSON text).
SceneAnimation parse_inline(const std::string& animation) {
  const Scene scene = parse_scene(nlohmann::json::parse(R"({"objects": [{"name": "box", "shape": "cube"}],
      "animation": )" + animation + "}"),
                                  "inline.json");
  return parse_animation(scene, *cached_scene_objects(scene), 4);
}

std::string error_of(const std::string& animation) {
  try {
    parse_inline(animation);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// ---- glTF 2.0 Appendix C, written from the spec ------------------------------------------------------

/// The spec's key search: the last key with t_k <= t, clamped to the first and last key.
std::size_t spec_key(const std::vector<float>& times, double t, double& u) {
  if (t <= times.front()) {
    u = 0;
    return 0;
  }
  if (t >= times.back()) {
    u = 1;
    return times.size() - 2;
  }
  std::size_t k = 0;
  while (times[k + 1] <= t) ++k;  // a linear scan, independent of the binary search
  u = (t - times[k]) / (static_cast<double>(times[k + 1]) - times[k]);
  return k;
}

/// glTF's STEP, LINEAR (slerp for rotations) and CUBICSPLINE:
/// p(t) = (2t^3 - 3t^2 + 1) p0 + (t^3 - 2t^2 + t) m0 + (-2t^3 + 3t^2) p1 + (t^3 - t^2) m1,
/// m0 = (t_{k+1} - t_k) b_k (out-tangent), m1 = (t_{k+1} - t_k) a_{k+1} (in-tangent).
glm::dvec4 spec_sample(const Track& track, double t) {
  double u = 0;
  const std::size_t k = spec_key(track.times, t, u);
  const glm::dvec4 v0(track.values[k]), v1(track.values[k + 1]);
  glm::dvec4 out(0.0);
  if (track.interpolation == Interpolation::Step) {
    out = u < 1 ? v0 : v1;
  } else if (track.interpolation == Interpolation::Linear) {
    if (track.path != Path::Rotation) {
      out = v0 + u * (v1 - v0);
    } else {
      double d = glm::dot(v0, v1);
      const glm::dvec4 b = d < 0 ? -v1 : v1;
      d = std::abs(d);
      if (d > 0.9995) {
        out = glm::normalize(v0 + u * (b - v0));
      } else {
        const double a = std::acos(d);
        out = (std::sin(a * (1 - u)) / std::sin(a)) * v0 + (std::sin(a * u) / std::sin(a)) * b;
      }
    }
  } else {
    const double dt = static_cast<double>(track.times[k + 1]) - track.times[k];
    const glm::dvec4 m0 = dt * glm::dvec4(track.out_tangents[k]),
                     m1 = dt * glm::dvec4(track.in_tangents[k + 1]);
    const double t2 = u * u, t3 = t2 * u;
    out = (2 * t3 - 3 * t2 + 1) * v0 + (t3 - 2 * t2 + u) * m0 + (-2 * t3 + 3 * t2) * v1 + (t3 - t2) * m1;
    if (track.path == Path::Rotation) out = glm::normalize(out);
  }
  return out;
}

TEST(KeyframingGltf, InterpolationTestSceneHasNineTracksStepLinearCubicTimesTranslationRotationScale) {
  const Animation animation = load("interpolation_test").animation;
  ASSERT_EQ(animation.tracks.size(), 9u);
  int seen[5][3] = {};
  for (const Track& track : animation.tracks)
    ++seen[static_cast<int>(track.interpolation)][static_cast<int>(track.path)];
  for (Interpolation m : {Interpolation::Step, Interpolation::Linear, Interpolation::CubicSpline})
    for (Path p : {Path::Translation, Path::Rotation, Path::Scale})
      EXPECT_EQ(seen[static_cast<int>(m)][static_cast<int>(p)], 1) << interpolation_name(m);
}

TEST(KeyframingGltf, SampledValuesFollowTheSpecFormulas) {
  const Animation animation = load("interpolation_test").animation;
  double worst = 0;
  for (const Track& track : animation.tracks)
    for (int i = -10; i <= 50; ++i) {
      const float t = 0.1f * static_cast<float>(i);
      const glm::dvec4 spec = spec_sample(track, t);
      const glm::dvec4 got(sample_track(track, t));
      for (int k = 0; k < 4; ++k) {
        const double d = std::abs(got[k] - spec[k]);
        worst = std::max(worst, d);
        ASSERT_LE(d, 2e-6) << track.name << " " << interpolation_name(track.interpolation) << " t = " << t
                           << " component " << k << ": " << got[k] << " vs the spec's " << spec[k];
      }
    }
  std::cout << "glTF spec formulas vs sample_track (float): max abs difference " << worst << "\n";
}

TEST(KeyframingGltf, ExactKeyTimesGiveTheKeysAndTheEndsClamp) {
  for (const Track& track : load("interpolation_test").animation.tracks) {
    for (std::size_t k = 0; k < track.times.size(); ++k) {
      const glm::vec4 v = sample_track(track, track.times[k]);
      for (int c = 0; c < 4; ++c) EXPECT_NEAR(v[c], track.values[k][c], 1e-6) << track.name << " key " << k;
    }
    const glm::vec4 before = sample_track(track, -100.0f), after = sample_track(track, 100.0f);
    for (int c = 0; c < 4; ++c) {
      EXPECT_NEAR(before[c], track.values.front()[c], 1e-6) << track.name;
      EXPECT_NEAR(after[c], track.values.back()[c], 1e-6) << track.name;
    }
  }
}

// ---- the section --------------------------------------------------------------------------------------

TEST(KeyframingScene, RobotArmHasAHierarchyInstancingAndAColourTrack) {
  const SceneAnimation scene = load("robot_arm");
  const Animation& a = scene.animation;
  ASSERT_EQ(a.nodes.size(), 6u);
  EXPECT_EQ(a.nodes[3].parent, 2);
  EXPECT_EQ(a.nodes[4].mesh, a.nodes[5].mesh) << "the two fingers instance one mesh";
  EXPECT_EQ(a.nodes[1].mesh, a.nodes[2].mesh);
  bool color = false;
  for (const Track& t : a.tracks) color = color || t.path == Path::Color;
  EXPECT_TRUE(color);
}

TEST(KeyframingScene, MotionsBecomeTracksAtKeysPerSecond) {
  for (int k : {1, 4, 32}) {
    const SceneAnimation scene = load("analytic_motions", k);
    ASSERT_EQ(scene.motions.size(), 3u);
    ASSERT_EQ(scene.animation.tracks.size(), 3u);
    for (const Track& t : scene.animation.tracks) {
      EXPECT_EQ(t.times.size(), static_cast<std::size_t>(4 * k + 1));
      EXPECT_FLOAT_EQ(t.times.back(), 4.0f);
      EXPECT_EQ(t.in_tangents.size(), t.times.size());
    }
  }
}

TEST(KeyframingScene, DuplicateKeyTimesNameTheTrackAndTheKey) {
  const std::string e = error_of(R"({"nodes": [{"name": "a", "mesh": "box"}], "tracks": [
      {"node": "a", "path": "translation", "times": [0, 1, 1], "values": [[0,0,0], [1,0,0], [2,0,0]]}]})");
  EXPECT_TRUE(contains(e, "inline.json: animation.tracks[0].times[2]")) << e;
  EXPECT_TRUE(contains(e, "a.translation")) << e;
  EXPECT_TRUE(contains(e, "duplicate")) << e;
}

TEST(KeyframingScene, UnsortedKeysNameTheTrackAndTheKey) {
  const std::string e = error_of(R"({"nodes": [{"name": "a"}], "tracks": [
      {"node": "a", "path": "rotation", "times": [0, 2, 1], "values": [[0,0,0,1], [0,0,0,1], [0,0,0,1]]}]})");
  EXPECT_TRUE(contains(e, "animation.tracks[0].times[2]")) << e;
  EXPECT_TRUE(contains(e, "a.rotation")) << e;
  EXPECT_TRUE(contains(e, "key 2 is earlier than key 1")) << e;
}

TEST(KeyframingScene, BadInputIsAnErrorNamingTheJsonPath) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"nodes": [{"name": "a", "parent": "b"}, {"name": "b"}]})", "animation.nodes[0].parent"},
      {R"({"nodes": [{"name": "a", "mesh": "ball"}]})", "animation.nodes[0].mesh"},
      {R"({"nodes": [{"name": "a", "rotation": [0, 0, 0, 0]}]})", "animation.nodes[0].rotation"},
      {R"({"nodes": [{"name": "a"}, {"name": "a"}]})", "animation.nodes[1].name"},
      {R"({"nodes": [{"name": "a", "colour": [1, 0, 0]}]})", "colour"},
      {R"({"nodes": [{"name": "a"}], "tracks": [{"node": "a", "path": "scale", "times": [0, 1], "values": [[1,1,1]]}]})",
       "animation.tracks[0].values"},
      {R"({"nodes": [{"name": "a"}], "tracks": [{"node": "a", "path": "scale", "interpolation": "CUBICSPLINE",
          "times": [0, 1], "values": [[1,1,1], [2,2,2]]}]})",
       "CUBICSPLINE needs"},
      {R"({"nodes": [{"name": "a"}], "tracks": [{"node": "a", "path": "scale", "interpolation": "BEZIER",
          "times": [0], "values": [[1,1,1]]}]})",
       "animation.tracks[0].interpolation"},
      {R"({"nodes": [{"name": "a"}], "tracks": [{"node": "a", "path": "size", "times": [0], "values": [[1,1,1]]}]})",
       "animation.tracks[0].path"},
      {R"({"nodes": [{"name": "a"}], "tracks": [{"node": "a", "path": "scale", "times": [], "values": []}]})",
       "has no keys"},
      {R"({"nodes": [{"name": "a"}], "tracks": [{"node": "a", "path": "scale", "times": [0], "values": [[1,1,1]]},
          {"node": "a", "path": "scale", "times": [0], "values": [[1,1,1]]}]})",
       "a second scale track"},
      {R"({"nodes": [{"name": "a"}], "motions": [{"node": "a", "kind": "circle", "period": 0}]})",
       "animation.motions[0].period"},
  };
  for (const auto& [json, expected] : cases) {
    const std::string e = error_of(json);
    EXPECT_TRUE(contains(e, "inline.json")) << e;
    EXPECT_TRUE(contains(e, expected)) << "expected '" << expected << "' in: " << e;
  }
}

// ---- the student's evaluation against the double reference --------------------------------------------

TEST(KeyframingEvaluation, PosesMatchTheDoubleReferenceOnEveryBundledScene) {
  const auto module = find_module("08");
  double worst = 0;
  for (const std::string& path : module->info().scenes) {
    const Scene scene = load_scene(resolve_path(path));
    const Animation animation = parse_animation(scene, *cached_scene_objects(scene), 8).animation;
    for (std::optional<Interpolation> method :
         {std::optional<Interpolation>(), std::optional(Interpolation::Step),
          std::optional(Interpolation::Linear), std::optional(Interpolation::CatmullRom),
          std::optional(Interpolation::Centripetal), std::optional(Interpolation::CubicSpline)})
      for (float t : {-1.0f, 0.0f, 0.35f, 1.3f, 2.0f, 2.6f, 3.99f, 4.0f, 6.0f}) {
        const Pose pose = evaluate_pose(animation, t, method);
        const std::vector<ReferenceNodePose> ref = reference_pose(animation, t, method);
        ASSERT_EQ(pose.nodes.size(), ref.size());
        for (std::size_t n = 0; n < ref.size(); ++n)
          for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) {
              const double d = std::abs(static_cast<double>(pose.nodes[n].world[c][r]) - ref[n].world[c][r]);
              worst = std::max(worst, d);
              ASSERT_LE(d, 1e-4 * (1 + std::abs(ref[n].world[c][r])))
                  << path << " t = " << t << " node " << animation.nodes[n].name;
            }
      }
  }
  std::cout << "CPU float pose vs double reference, every bundled scene and method: max abs " << worst
            << "\n";
}

TEST(KeyframingEvaluation, NormalsUseTheInverseTransposeAndZeroScaleGivesZero) {
  const glm::mat4 m = local_matrix({1, 2, 3}, {0, 0, 0.3826834f, 0.9238795f}, {2, 0.5f, 1});
  const glm::mat3 n = normal_matrix(m);
  const glm::vec3 tangent = glm::mat3(m) * glm::vec3(1, 1, 0), normal = n * glm::vec3(1, -1, 0);
  EXPECT_NEAR(glm::dot(tangent, normal), 0.0f, 1e-5f)
      << "the normal stays perpendicular under non-uniform scale";
  const glm::mat3 zero = normal_matrix(local_matrix({0, 0, 0}, {0, 0, 0, 1}, {0, 0, 0}));
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) EXPECT_EQ(zero[c][r], 0.0f);
}

TEST(KeyframingModuleInfo, VerboseShowsWhatRan) {
  const auto module = find_module("keyframing");
  const Scene scene = load_scene(resolve_path(kDir + "robot_arm.json"));
  ParameterValues params(module->info().parameters);
  params.set("time", "2");
  const RenderOutput out = render_cpu(*module, scene, 64, 64, params);
  EXPECT_TRUE(out.log.mentions("evaluate_pose")) << "the log names the pose evaluation";
  EXPECT_TRUE(out.log.mentions("6 node(s), 6 track(s)"));
  const Scene still = parse_scene(nlohmann::json::parse(R"({"objects": [{"shape": "cube"}]})"), "still.json");
  const RenderOutput plain = render_cpu(*module, still, 32, 32, params);
  EXPECT_TRUE(plain.log.mentions("no animation nodes")) << "a scene without animation evaluates nothing";
}

}  // namespace
}  // namespace gfxlab
