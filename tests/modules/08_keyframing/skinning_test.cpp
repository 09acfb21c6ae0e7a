// Linear blend skinning in module 08 (08.8, issue 31): the candy wrapper measured against its closed
// form, a skinned glTF (JOINTS_0, WEIGHTS_0, inverseBindMatrices) that walks in both versions, and
// bad skins as errors naming the file and the element.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "contracts/keyframing.h"
#include "core/errors.h"
#include "core/paths.h"
#include "module_api/gl_session.h"
#include "module_api/render.h"
#include "modules/08_keyframing/pipeline.h"
#include "modules/registry.h"
#include "scene/scene.h"
#include "support/build_paths.h"
#include "support/gltf_fixture.h"

namespace gfxlab::keyframing {
namespace {

namespace fs = std::filesystem;
using gfxlab::testing::GltfBuilder;
using nlohmann::json;
using ::testing::HasSubstr;

constexpr double kPi = 3.14159265358979323846;
const char* const kTwistScene = "data/scenes/08_keyframing/skinned_twist.json";

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(testing::test_tmp()) / "skinning";
  fs::create_directories(dir);
  return dir / name;
}

/// The pose of skinned_twist.json at rest with its upper joint (the last node) turned `degrees` about
/// its own y axis: the tube's axis.
Pose twisted(const Animation& animation, double degrees) {
  Pose pose;
  for (const glm::mat4& w : rest_worlds(animation)) pose.nodes.push_back({glm::mat4(1.0f), w});
  pose.nodes.back().world =
      pose.nodes.back().world *
      glm::rotate(glm::mat4(1.0f), static_cast<float>(glm::radians(degrees)), {0, 1, 0});
  return pose;
}

// The candy wrapper: where the two bones' weights are even (the ring at the joint, y = 0), linear
// blend skinning averages the two joints' matrices, and a twist of theta shrinks the ring to
// |cos(theta / 2)| of its radius (0.5 (I + R) takes a radial vector r to r cos(theta / 2) turned by
// theta / 2): nothing at 180 degrees. The student's functions (here the solutions) must give that
// within float rounding, and the table is the measure the README shows.
TEST(KeyframingSkinning, TheCandyWrapperRingShrinksToCosineOfHalfTheTwist) {
  const Scene scene = load_scene(resolve_path(kTwistScene));
  const PreparedAnimation prepared = prepare_animation(scene, 4);
  ASSERT_EQ(prepared.animation.skins.size(), 1u);
  const SkinnedMesh& mesh = prepared.animation.skins[0];
  const SceneObject& tube = (*prepared.objects)[mesh.object];
  std::vector<std::size_t> ring;
  for (std::size_t v = 0; v < tube.mesh.positions.size(); ++v)
    if (std::abs(tube.mesh.positions[v].y) < 1e-6f) ring.push_back(v);
  ASSERT_EQ(ring.size(), 25u) << "the middle ring of a 24-segment tube with 20 rings";
  for (std::size_t v : ring)
    EXPECT_NEAR(mesh.weights[v].weights[0], mesh.weights[v].weights[1], 1e-6f) << "even weights at the joint";
  std::printf("[ skinning ] twist  ring radius / rest  |cos(theta/2)|\n");
  for (int degrees = 0; degrees <= 180; degrees += 30) {
    const std::vector<glm::vec3> p =
        skinned_positions(prepared, mesh, twisted(prepared.animation.animation, degrees));
    double radius = 0;
    for (std::size_t v : ring) radius += std::hypot(p[v].x, p[v].z) / static_cast<double>(ring.size());
    const double ratio = radius / 0.3, expected = std::abs(std::cos(degrees * kPi / 360.0));
    std::printf("[ skinning ] %3d    %.5f             %.5f\n", degrees, ratio, expected);
    EXPECT_NEAR(ratio, expected, 1e-5) << degrees << " degrees";
  }
}

/// The tube of skinned_twist.json as a skinned glTF: its mesh with JOINTS_0 (unsigned short) and
/// WEIGHTS_0 from the scene's bone weights, a skin of the two joint nodes with inverse bind matrices,
/// a mesh node that bears the skin (its own transform, which glTF says a skinned mesh ignores, a
/// translation), and an animation bending the upper joint 60 degrees about z and back over 2 s.
fs::path write_skinned_gltf(const PreparedAnimation& prepared, const fs::path& path) {
  const SkinnedMesh& mesh = prepared.animation.skins[0];
  const SceneObject& tube = (*prepared.objects)[mesh.object];
  GltfBuilder b;
  std::vector<float> positions, normals, weights, binds;
  std::vector<std::uint16_t> joints;
  for (std::size_t v = 0; v < tube.mesh.positions.size(); ++v) {
    const glm::vec3 p = tube.mesh.positions[v], n = tube.mesh.normals[v];
    positions.insert(positions.end(), {p.x, p.y, p.z});
    normals.insert(normals.end(), {n.x, n.y, n.z});
    for (int k = 0; k < 4; ++k) {
      joints.push_back(static_cast<std::uint16_t>(mesh.weights[v].joints[k]));
      weights.push_back(mesh.weights[v].weights[k]);
    }
  }
  for (const glm::mat4& m : mesh.skin.inverse_binds)
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) binds.push_back(m[c][r]);
  const json attributes = {{"POSITION", b.add_floats(positions, 3)},
                           {"NORMAL", b.add_floats(normals, 3)},
                           {"JOINTS_0", b.add_joints(joints)},
                           {"WEIGHTS_0", b.add_floats(weights, 4)}};
  b.doc["meshes"] = {
      {{"name", "tube"},
       {"primitives", {{{"attributes", attributes}, {"indices", b.add_indices(tube.mesh.indices)}}}}}};
  b.doc["nodes"] = json::parse(R"([
    {"name": "lower", "translation": [0, -1, 0], "children": [1]},
    {"name": "upper", "translation": [0, 1, 0]},
    {"name": "body", "mesh": 0, "skin": 0, "translation": [5, 0, 0]}])");
  b.doc["skins"] = {{{"joints", {0, 1}}, {"inverseBindMatrices", b.add_mat4s(binds)}}};
  b.doc["scenes"] = json::parse(R"([{"nodes": [0, 2]}])");
  b.doc["scene"] = 0;
  const float s = std::sin(static_cast<float>(kPi) / 6.0f), c = std::cos(static_cast<float>(kPi) / 6.0f);
  const int input = b.add_floats({0, 1, 2}, 1);
  const int output = b.add_floats({0, 0, 0, 1, 0, 0, s, c, 0, 0, 0, 1}, 4);
  b.doc["animations"] = {
      {{"name", "bend"},
       {"channels", {{{"sampler", 0}, {"target", {{"node", 1}, {"path", "rotation"}}}}}},
       {"samplers", {{{"input", input}, {"output", output}, {"interpolation", "LINEAR"}}}}}};
  return b.write(path);
}

Scene scene_with_gltf(const fs::path& gltf, const std::string& name) {
  std::ifstream in(resolve_path(kTwistScene));
  json doc = json::parse(in);
  doc.erase("objects");
  doc["animation"] = {{"gltf", gltf.filename().string()}};
  const fs::path file = scratch(name);
  std::ofstream(file) << doc.dump();
  return load_scene(file.string());
}

// A skinned glTF loads into 08.8: its skin, joints and weights arrive as the scene's own bone
// weights (unsigned short joints, float weights, one MAT4 a joint), the mesh node's translation is
// ignored (glTF: a skinned mesh follows its joints alone), and the bend plays in both versions: the
// frames differ over time, and the CPU and GL pictures agree within two 8-bit steps.
TEST(KeyframingSkinning, ASkinnedGltfBendsInBothVersionsAndTheyAgree) {
  const Scene twist = load_scene(resolve_path(kTwistScene));
  const PreparedAnimation authored = prepare_animation(twist, 4);
  const Scene scene =
      scene_with_gltf(write_skinned_gltf(authored, scratch("skinned_tube.gltf")), "gltf_skin.json");
  const PreparedAnimation prepared = prepare_animation(scene, 4);
  ASSERT_EQ(prepared.animation.skins.size(), 1u);
  const SkinnedMesh& loaded = prepared.animation.skins[0];
  EXPECT_EQ(loaded.node, 2);
  EXPECT_EQ(loaded.skin.joints, (std::vector<int>{0, 1}));
  ASSERT_EQ(loaded.weights.size(), authored.animation.skins[0].weights.size());
  for (std::size_t v = 0; v < loaded.weights.size(); ++v) {
    EXPECT_EQ(loaded.weights[v].joints, authored.animation.skins[0].weights[v].joints);
    EXPECT_EQ(loaded.weights[v].weights, authored.animation.skins[0].weights[v].weights);
  }
  for (const std::string& note : prepared.animation.notes)
    EXPECT_THAT(note, ::testing::Not(HasSubstr("skins")));

  std::unique_ptr<Module> module = find_module("08");
  GlSession gl;
  std::vector<Image> frames;
  for (const char* time : {"0", "1", "2"}) {
    ParameterValues params(module->info().parameters);
    params.set("time", time);
    const RenderOutput cpu = render_cpu(*module, scene, 96, 96, params);
    const RenderOutput on_gl = render_gl(*module, scene, 96, 96, params, gl);
    int worst = 0;
    for (int y = 0; y < 96; ++y)
      for (int x = 0; x < 96; ++x)
        for (int k = 0; k < 3; ++k)
          worst = std::max(worst, std::abs(int{quantize_channel(cpu.image.at(x, y)[k])} -
                                           int{quantize_channel(on_gl.image.at(x, y)[k])}));
    EXPECT_LE(worst, 2) << "t = " << time;
    std::printf("[ skinning ] glTF tube at t = %s: CPU and GL differ by at most %d 8-bit steps\n", time,
                worst);
    frames.push_back(cpu.image);
  }
  const auto differ = [](const Image& a, const Image& b) {
    for (int y = 0; y < a.height(); ++y)
      for (int x = 0; x < a.width(); ++x)
        if (quantize_channel(a.at(x, y)[0]) != quantize_channel(b.at(x, y)[0])) return true;
    return false;
  };
  EXPECT_TRUE(differ(frames[0], frames[1])) << "the skinned mesh bends";
  EXPECT_FALSE(differ(frames[0], frames[2])) << "and comes back";
}

/// The error of loading `doc` as the skinned glTF of a scene.
std::string gltf_error(json doc, const std::string& name) {
  std::ofstream(scratch(name + ".gltf")) << doc.dump();
  const Scene scene = scene_with_gltf(scratch(name + ".gltf"), name + ".json");
  try {
    prepare_animation(scene, 4);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(KeyframingSkinning, BadSkinsAreErrorsNamingTheFileAndTheElement) {
  const PreparedAnimation authored = prepare_animation(load_scene(resolve_path(kTwistScene)), 4);
  std::ifstream in(write_skinned_gltf(authored, scratch("good.gltf")));
  const json good = json::parse(in);
  json no_weights = good;
  no_weights["meshes"][0]["primitives"][0]["attributes"].erase("WEIGHTS_0");
  EXPECT_THAT(
      gltf_error(no_weights, "no_weights"),
      HasSubstr("no_weights.gltf: meshes[0].primitives[0]: has JOINTS_0 or WEIGHTS_0 without the other"));
  json float_joints = good;
  float_joints["meshes"][0]["primitives"][0]["attributes"]["JOINTS_0"] =
      good["meshes"][0]["primitives"][0]["attributes"]["WEIGHTS_0"];
  EXPECT_THAT(gltf_error(float_joints, "float_joints"),
              HasSubstr("JOINTS_0 must be VEC4 of unsigned byte or short"));
  json outside = good;
  outside["skins"][0]["joints"] = {0, 7};
  EXPECT_THAT(gltf_error(outside, "outside"),
              HasSubstr("skins[0]: joint nodes[7] is not in the default scene"));
  json binds = good;
  binds["skins"][0]["joints"] = {0};
  EXPECT_THAT(gltf_error(binds, "binds"), HasSubstr("skins[0]: 2 inverse bind matrices for 1 joints"));

  // A scene's own skins.
  std::ifstream twist_in(resolve_path(kTwistScene));
  const json twist = json::parse(twist_in);
  const auto scene_error = [&](json doc, const std::string& name) -> std::string {
    std::ofstream(scratch(name)) << doc.dump();
    try {
      prepare_animation(load_scene(scratch(name).string()), 4);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  json unknown = twist;
  unknown["animation"]["skins"][0]["joints"] = {"lower", "elbow"};
  EXPECT_THAT(
      scene_error(unknown, "unknown.json"),
      HasSubstr("unknown.json: animation.skins[0].joints[1]: joint \"elbow\" is not an earlier node"));
  json twice = twist;
  twice["animation"]["nodes"][1]["mesh"] = "tube";
  EXPECT_THAT(scene_error(twice, "twice.json"),
              HasSubstr("node \"upper\" draws \"tube\" too: a skinned mesh is drawn by its skin alone"));
  json flat = twist;
  flat["animation"]["nodes"][0]["scale"] = {1, 0, 1};
  EXPECT_THAT(scene_error(flat, "flat.json"),
              HasSubstr("joint \"lower\": its rest world matrix has no inverse"));
}

}  // namespace
}  // namespace gfxlab::keyframing
