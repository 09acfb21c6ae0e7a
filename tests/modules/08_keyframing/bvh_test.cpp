// Motion capture (issue 17): a BVH file's skeleton and channels become 08's nodes and tracks, with
// the Euler angles in the order the file gives them. Joint positions against hand-computed ones,
// 08's own pose evaluation against the file's numbers, the generated walk rendered in both
// versions, and the stability cases (gimbal-aligned angles, one frame, zero frame time, bad input).
#include "modules/08_keyframing/bvh.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "module_api/gl_session.h"
#include "module_api/render.h"
#include "modules/08_keyframing/truth.h"
#include "modules/registry.h"
#include "scene/scene.h"
#include "support/build_paths.h"

namespace gfxlab::keyframing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// A chain root -> upper -> lower; the upper joint turns Z then X, the lower X then Y then Z.
const char* kChain = R"(HIERARCHY
ROOT Root
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT Upper
  {
    OFFSET 0 10 0
    CHANNELS 3 Zrotation Xrotation Yrotation
    JOINT Lower
    {
      OFFSET 0 5 0
      CHANNELS 3 Xrotation Yrotation Zrotation
      End Site
      {
        OFFSET 0 1 0
      }
    }
  }
}
MOTION
Frames: 3
Frame Time: 0.5
1 2 3 0 0 0 90 0 0 0 0 0
0 0 0 0 90 0 0 0 0 0 90 0
0 0 0 0 0 0 90 90 0 0 0 0
)";

void expect_near(glm::dvec3 a, glm::dvec3 b, double tolerance, const std::string& what) {
  EXPECT_LT(glm::length(a - b), tolerance) << what << ": (" << a.x << ", " << a.y << ", " << a.z
                                           << ") against (" << b.x << ", " << b.y << ", " << b.z << ")";
}

TEST(Bvh, JointPositionsAreTheHandComputedOnesWithTheFilesChannelOrder) {
  const BvhClip clip = parse_bvh(kChain, "chain.bvh");
  ASSERT_EQ(clip.joints.size(), 3u) << "the End Site is not a joint";
  ASSERT_EQ(clip.frames.size(), 3u);
  // Frame 0: root at (1, 2, 3); Upper turns 90 degrees about z, so Lower's offset (0, 5, 0) points -x.
  const std::vector<glm::dvec3> f0 = bvh_joint_positions(clip, 0);
  expect_near(f0[1], {1, 12, 3}, 1e-12, "frame 0 Upper");
  expect_near(f0[2], {-4, 12, 3}, 1e-12, "frame 0 Lower");
  // Frame 1: the root turns 90 about x: (0, 10, 0) -> (0, 0, 10); Lower's own turn moves only its children.
  const std::vector<glm::dvec3> f1 = bvh_joint_positions(clip, 1);
  expect_near(f1[1], {0, 0, 10}, 1e-12, "frame 1 Upper");
  expect_near(f1[2], {0, 0, 15}, 1e-12, "frame 1 Lower");
  // Frame 2: Upper "Zrotation Xrotation" 90 90: R = Rz Rx, so (0, 5, 0) -> Rz (0, 0, 5) = (0, 0, 5).
  // (The other order, Rx Rz, would give (-5, 0, 0).)
  const std::vector<glm::dvec3> f2 = bvh_joint_positions(clip, 2, 0.01);
  expect_near(f2[2], {0, 0.10, 0.05}, 1e-12, "frame 2 Lower, scaled to metres");
}

TEST(Bvh, ModuleEightsPoseAtEveryFrameIsTheFilesAndSlerpTakesTheShortWay) {
  const BvhClip clip = parse_bvh(walk_bvh(24), "walk.bvh");
  ASSERT_EQ(clip.joints.size(), 15u);
  const Animation animation = bvh_animation(clip, -1, 0.01, "walk.bvh");
  EXPECT_EQ(animation.tracks.size(), 16u) << "15 rotation tracks and the hips' translation";
  EXPECT_NEAR(animation.duration, 23.0 / 30.0, 1e-6);
  double worst = 0;
  for (std::size_t f = 0; f < clip.frames.size(); ++f) {
    const std::vector<glm::dvec3> truth = bvh_joint_positions(clip, f, 0.01);
    const Pose pose = evaluate_pose(animation, static_cast<float>(clip.frame_time * static_cast<double>(f)));
    for (std::size_t j = 0; j < truth.size(); ++j)
      worst = std::max(worst, glm::length(glm::dvec3(pose.nodes[j].world[3]) - truth[j]));
  }
  std::printf("[ bvh      ] walk, 24 frames: 08's float pose within %.3g m of the file's joint positions\n",
              worst);
  EXPECT_LT(worst, 1e-5);
  for (const Track& track : animation.tracks) {
    if (track.path != Path::Rotation) continue;
    for (std::size_t k = 1; k < track.values.size(); ++k)
      EXPECT_GE(glm::dot(track.values[k], track.values[k - 1]), 0.0f) << track.name;
  }
}

TEST(Bvh, GimbalAlignedAnglesAndOneFrameGiveFiniteExactPoses) {
  // X at 90 degrees lines Z up with Y (gimbal lock in Z X Y): the pose is still exact, never NaN.
  std::string text = kChain;
  const std::string motion = "MOTION\nFrames: 1\nFrame Time: 0.04\n0 0 0 0 0 0 45 90 45 0 0 0\n";
  text = text.substr(0, text.find("MOTION")) + motion;
  const BvhClip clip = parse_bvh(text, "gimbal.bvh");
  const Animation animation = bvh_animation(clip, -1, 1, "gimbal.bvh");
  EXPECT_FLOAT_EQ(animation.duration, 0.0f) << "one frame: a still pose";
  for (float t : {0.0f, 0.5f, -1.0f}) {
    const Pose pose = evaluate_pose(animation, t);
    const glm::dvec3 lower(pose.nodes[2].world[3]);
    ASSERT_TRUE(std::isfinite(lower.x) && std::isfinite(lower.y) && std::isfinite(lower.z));
    // Rz(45) Rx(90) Ry(45) (0, 5, 0): Ry leaves it, Rx(90) gives (0, 0, 5), Rz leaves that.
    expect_near(lower, {0, 10, 5}, 1e-5, "gimbal-aligned Lower");
  }
}

std::string error_of(const std::string& text) {
  try {
    parse_bvh(text, "bad.bvh");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Bvh, BadFilesAreClearErrorsNamingTheLine) {
  const std::string chain = kChain;
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string text = chain;
    return text.replace(text.find(from), from.size(), to);
  };
  EXPECT_THAT(error_of(with("Frame Time: 0.5", "Frame Time: 0")),
              HasSubstr("bad.bvh:23: Frame Time: must be > 0"));
  EXPECT_THAT(error_of(with("Frame Time: 0.5", "Frame Time: nan")), HasSubstr("is not a finite number"));
  const BvhClip miscounted = parse_bvh(with("Frames: 3", "Frames: 4"), "miscounted.bvh");
  EXPECT_EQ(miscounted.frames.size(), 3u) << "a Frames: count that does not hold: the frames held are played";
  EXPECT_THAT(miscounted.notes,
              ::testing::ElementsAre(
                  "miscounted.bvh:22: Frames: says 4, the file has 3: the 3 frames it has are played"));
  EXPECT_THAT(error_of(with("1 2 3 0 0 0 90 0 0 0 0 0", "1 2 3 0 0 0 90")),
              HasSubstr("bad.bvh:24: frame 1 has 7 values, the hierarchy has 12 channels"));
  EXPECT_THAT(error_of(with("Xrotation Yrotation Zrotation", "Xrotation Yrotation Wrotation")),
              HasSubstr("bad.bvh:13: unknown channel 'Wrotation'"));
  EXPECT_THAT(error_of(with("OFFSET 0 10 0", "OFFSET 0 ten 0")),
              HasSubstr("bad.bvh:8: an OFFSET value 'ten'"));
  EXPECT_THAT(error_of(chain.substr(0, chain.find("MOTION"))),
              HasSubstr("the file ends where MOTION should be"));
  EXPECT_THAT(error_of("ROOT x"), HasSubstr("bad.bvh:1: expected HIERARCHY"));
}

TEST(Bvh, TheGeneratedWalkPlaysInASceneAndRendersInBothVersions) {
  const fs::path dir = fs::path(testing::test_tmp()) / "bvh";
  fs::create_directories(dir);
  std::ofstream(dir / "walk.bvh") << walk_bvh(32);
  nlohmann::json doc = nlohmann::json::parse(R"({"size": [64, 64], "background": [0, 0, 0],
      "objects": [{"name": "joint", "shape": "icosphere", "radius": 0.05, "subdivisions": 1, "color": [1, 0.8, 0.3]}],
      "camera": {"eye": [0, 1, 3], "target": [0, 0.9, 0.3], "fov_y_degrees": 50, "near": 0.1, "far": 20},
      "animation": {"bvh": "walk.bvh", "mesh": "joint", "scale": 0.01}})");
  const fs::path file = dir / "walk.json";
  std::ofstream(file) << doc.dump();
  const Scene scene = load_scene(file.string());
  std::unique_ptr<Module> module = find_module("08");
  GlSession gl;
  Image first_cpu, first_gl;
  for (const char* time : {"0", "0.5"}) {
    ParameterValues params(module->info().parameters);
    params.set("time", time);
    const RenderOutput cpu = render_cpu(*module, scene, 64, 64, params);
    const RenderOutput gpu = render_gl(*module, scene, 64, 64, params, gl);
    std::size_t drawn = 0, differ = 0;
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 64; ++x) {
        drawn += quantize_channel(cpu.image.at(x, y).r) > 0 ? 1 : 0;
        differ += quantize_channel(cpu.image.at(x, y).r) != quantize_channel(gpu.image.at(x, y).r) ? 1 : 0;
      }
    EXPECT_GT(drawn, 40u) << "the joints are drawn at t = " << time;
    EXPECT_LT(differ, 20u) << "CPU and GL agree at t = " << time;
    if (std::string(time) == "0") {
      first_cpu = cpu.image;
    } else {
      std::size_t moved = 0;
      for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) moved += first_cpu.at(x, y) != cpu.image.at(x, y) ? 1 : 0;
      EXPECT_GT(moved, 20u) << "it walks";
    }
  }
  // The generated walk is also there without a file.
  doc["animation"]["bvh"] = {{"generated", "walk"}, {"frames", 16}};
  EXPECT_NO_THROW(render_cpu(*module, parse_scene(doc, "generated.json"), 32, 32,
                             ParameterValues(module->info().parameters)));
  doc["animation"]["bvh"] = "missing.bvh";
  EXPECT_THROW(render_cpu(*module, parse_scene(doc, file.string()), 32, 32,
                          ParameterValues(module->info().parameters)),
               InputError);
}

}  // namespace
}  // namespace gfxlab::keyframing
