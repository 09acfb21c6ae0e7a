// Motion capture at full size in module 08 (issue 31): a skeleton of 40 joints with End Sites and a
// capture of 4600 frames (longer than one row of the GL key texture, so its rows wrap), its Frames:
// line one short as real files often are, played with a capsule body skinned on the joints: the GL
// pose pass gives the CPU's pose at the clip's last seconds, and both versions draw the same body.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "contracts/keyframing.h"
#include "core/paths.h"
#include "module_api/gl_session.h"
#include "module_api/render.h"
#include "modules/08_keyframing/pipeline.h"
#include "modules/registry.h"
#include "scene/scene.h"
#include "support/build_paths.h"

namespace gfxlab::keyframing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

constexpr int kJoints = 40;
constexpr int kFrames = 4600;  // 1 + 4 * 4600 key texels a track: five rows of the key texture
constexpr double kFrameTime = 1.0 / 120.0;

/// A capture written as CMU's are laid out: a root with position channels, then two arms of
/// (kJoints - 1) / 2 joints each, and a tail, each leaf ending in an End Site; every joint swings
/// with its own phase. Its Frames: line says one frame fewer than it holds.
std::string long_capture() {
  std::ostringstream text;
  text << "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation "
          "Xrotation Yrotation\n";
  const int arm = (kJoints - 1) / 2;
  int written = 1;
  for (int side = 0; side < 2; ++side) {
    for (int j = 0; j < arm; ++j, ++written)
      text << "JOINT Limb" << side << "_" << j << "\n{\n  OFFSET " << (j == 0 ? (side ? -6 : 6) : 0) << " "
           << (j == 0 ? 4 : 5) << " 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n";
    text << "End Site\n{\n  OFFSET 0 4 0\n}\n";
    for (int j = 0; j < arm; ++j) text << "}\n";
  }
  for (; written < kJoints; ++written)
    text << "JOINT Tail" << written << "\n{\n  OFFSET 0 -6 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n"
         << "End Site\n{\n  OFFSET 0 -3 0\n}\n}\n";
  text << "}\nMOTION\nFrames: " << kFrames - 1 << "\nFrame Time: " << kFrameTime << "\n";
  for (int f = 0; f < kFrames; ++f) {
    const double t = f * kFrameTime;
    text << 10 * std::sin(0.3 * t) << " " << 2 * std::sin(2 * t) << " 0 0 " << 20 * std::sin(0.5 * t) << " 0";
    for (int j = 1; j < kJoints; ++j)
      text << " " << 25 * std::sin(1.7 * t + 0.4 * j) << " " << 15 * std::cos(1.1 * t + 0.3 * j) << " "
           << 10 * std::sin(0.7 * t + j);
    text << "\n";
  }
  return text.str();
}

Scene capture_scene() {
  const fs::path dir = fs::path(testing::test_tmp()) / "capture";
  fs::create_directories(dir);
  std::ofstream(dir / "long.bvh") << long_capture();
  const nlohmann::json doc = nlohmann::json::parse(R"({"size": [96, 96], "background": [0, 0, 0],
      "camera": {"eye": [0, 0.5, 1.8], "target": [0, 0.5, 0], "fov_y_degrees": 50, "near": 0.1, "far": 20},
      "animation": {"bvh": "long.bvh", "body": {"radius": 0.05}, "scale": 0.01}})");
  std::ofstream(dir / "long.json") << doc.dump();
  return load_scene((dir / "long.json").string());
}

/// The largest RGB difference of pixel (x, y) between two pictures, in 8-bit steps.
int pixel_steps(const Image& a, const Image& b, int x, int y) {
  int d = 0;
  for (int k = 0; k < 3; ++k)
    d = std::max(d, std::abs(int{quantize_channel(a.at(x, y)[k])} - int{quantize_channel(b.at(x, y)[k])}));
  return d;
}

TEST(KeyframingCapture, FortyJointsAndFortySixHundredFramesPlayToTheEndWithABodyInBothVersions) {
  const Scene scene = capture_scene();
  const PreparedAnimation prepared = prepare_animation(scene, 4);
  const Animation& animation = prepared.animation.animation;
  ASSERT_EQ(animation.nodes.size(), static_cast<std::size_t>(kJoints));
  EXPECT_NEAR(animation.duration, (kFrames - 1) * kFrameTime, 1e-4) << "the frames held, not the count said";
  ASSERT_EQ(prepared.animation.notes.size(), 1u);
  EXPECT_THAT(prepared.animation.notes[0], HasSubstr("long.bvh:"));
  EXPECT_THAT(prepared.animation.notes[0], HasSubstr("Frames: says 4599, the file has 4600"));
  ASSERT_EQ(prepared.animation.skins.size(), 1u) << "the capsule body";
  EXPECT_EQ(prepared.animation.skins[0].skin.joints.size(), static_cast<std::size_t>(kJoints));

  // The GL pose pass reads the wrapped key texture: the last seconds' poses match the CPU's.
  const std::vector<float> times = {0.5f, 20.0f, 37.0f, static_cast<float>(animation.duration)};
  GlSession gl;
  std::unique_ptr<Module> module = find_module("08");
  const std::vector<glm::vec4> texels =
      gl_pose_pass(prepared, times, std::nullopt, gl, module->info().folder());
  double worst = 0;
  for (std::size_t t = 0; t < times.size(); ++t) {
    const Pose pose = evaluate_pose(animation, times[t]);
    for (std::size_t n = 0; n < animation.nodes.size(); ++n)
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
          worst = std::max(worst,
                           static_cast<double>(std::abs(
                               texels[(t * animation.nodes.size() + n) * 5 + static_cast<std::size_t>(c)][r] -
                               pose.nodes[n].world[c][r])));
  }
  std::printf("[ capture  ] %d joints, %d frames (%.1f s): GL pose pass vs CPU world matrices within %.3g\n",
              kJoints, kFrames, static_cast<double>(animation.duration), worst);
  EXPECT_LT(worst, 1e-3);

  // Both versions draw the body at the clip's end (beyond the old 10 s limit of `time`).
  ParameterValues params(module->info().parameters);
  params.set("time", "38");
  const RenderOutput cpu = render_cpu(*module, scene, 96, 96, params);
  const RenderOutput on_gl = render_gl(*module, scene, 96, 96, params, gl);
  std::size_t drawn = 0, apart = 0;
  for (int y = 0; y < 96; ++y)
    for (int x = 0; x < 96; ++x) {
      drawn += quantize_channel(cpu.image.at(x, y).r) > 0 ? 1 : 0;
      apart += pixel_steps(cpu.image, on_gl.image, x, y) > 2 ? 1 : 0;
    }
  std::printf("[ capture  ] body at t = 38 s: %zu pixels drawn, %zu more than 2 steps apart (CPU vs GL)\n",
              drawn, apart);
  EXPECT_GT(drawn, 200u) << "the body is in view";
  EXPECT_LE(apart, drawn / 100) << "at most 1% of the body's pixels";
}

// The bundled walk_bvh.json: the generated walk with a capsule body, a skinned character walking in
// both versions. Over a stride the body moves, and CPU and GL agree but for a few silhouette pixels.
TEST(KeyframingCapture, TheBundledWalkWithItsBodyWalksInBothVersions) {
  const Scene scene = load_scene(resolve_path("data/scenes/08_keyframing/walk_bvh.json"));
  std::unique_ptr<Module> module = find_module("08");
  GlSession gl;
  Image first;
  for (const char* time : {"0", "0.35", "0.7"}) {
    ParameterValues params(module->info().parameters);
    params.set("time", time);
    const RenderOutput cpu = render_cpu(*module, scene, 160, 120, params);
    const RenderOutput on_gl = render_gl(*module, scene, 160, 120, params, gl);
    std::size_t apart = 0, moved = 0;
    for (int y = 0; y < 120; ++y)
      for (int x = 0; x < 160; ++x) {
        apart += pixel_steps(cpu.image, on_gl.image, x, y) > 2 ? 1 : 0;
        if (first.width() > 0)
          moved += quantize_channel(first.at(x, y).r) != quantize_channel(cpu.image.at(x, y).r) ? 1 : 0;
      }
    std::printf(
        "[ capture  ] walk at t = %s s: %zu pixels more than 2 steps apart, %zu changed since t = 0\n", time,
        apart, moved);
    EXPECT_LE(apart, 30u) << "t = " << time;
    if (first.width() == 0)
      first = cpu.image;
    else
      EXPECT_GT(moved, 200u) << "the body walks";
  }
}

}  // namespace
}  // namespace gfxlab::keyframing
