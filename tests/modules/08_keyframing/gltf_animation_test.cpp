// glTF animations in module 08 (issue 17): `"animation": {"gltf": FILE}` makes the file's node tree
// 08's nodes, its meshes the objects they draw and its channels 08's tracks. The nine tracks of the
// bundled interpolation_test.json, written out as glTF, give the same poses within 1e-6 and the same
// pictures; a hand-laid CUBICSPLINE sampler checks the spec's (in-tangent, value, out-tangent) order;
// bad files are errors naming the file and the element.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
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
#include "modules/08_keyframing/truth.h"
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

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::path(testing::test_tmp()) / "gltf_animation";
  fs::create_directories(dir);
  return dir / name;
}

std::vector<float> xyz(const std::vector<glm::vec4>& values, int components) {
  std::vector<float> out;
  for (const glm::vec4& v : values)
    for (int k = 0; k < components; ++k) out.push_back(v[k]);
  return out;
}

/// A scene object's mesh with its model matrix baked in, as a glTF mesh whose base colour is the
/// object's first vertex colour.
json mesh_of(const SceneObject& object, GltfBuilder& b, int material) {
  std::vector<float> positions, normals;
  const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(object.model)));
  for (std::size_t v = 0; v < object.mesh.positions.size(); ++v) {
    const glm::vec3 p(object.model * glm::vec4(object.mesh.positions[v], 1.0f));
    const glm::vec3 n = glm::normalize(normal_matrix * object.mesh.normals[v]);
    positions.insert(positions.end(), {p.x, p.y, p.z});
    normals.insert(normals.end(), {n.x, n.y, n.z});
  }
  const int position = b.add_floats(positions, 3), normal = b.add_floats(normals, 3);
  const int indices = b.add_indices(object.mesh.indices);
  const Color c = object.colors[0];
  b.doc["materials"].push_back({{"pbrMetallicRoughness", {{"baseColorFactor", {c.r, c.g, c.b, 1.0f}}}}});
  json primitive = {{"attributes", {{"POSITION", position}, {"NORMAL", normal}}},
                    {"indices", indices},
                    {"material", material}};
  return {{"name", object.name}, {"primitives", json::array({primitive})}};
}

/// `animation` and the objects its nodes draw, written as glTF 2.0: the nodes with their rest poses
/// and children, one mesh per object, one channel and sampler per track (CUBICSPLINE output as the
/// spec lays it out: in-tangent, value, out-tangent for each key).
fs::path write_as_gltf(const Animation& animation, const std::vector<SceneObject>& objects,
                       const fs::path& path) {
  GltfBuilder b;
  json& doc = b.doc;
  doc["materials"] = json::array();
  for (std::size_t o = 0; o < objects.size(); ++o)
    doc["meshes"].push_back(mesh_of(objects[o], b, static_cast<int>(o)));
  json roots = json::array();
  for (std::size_t i = 0; i < animation.nodes.size(); ++i) {
    const Node& n = animation.nodes[i];
    json node = {{"name", n.name},
                 {"translation", {n.translation.x, n.translation.y, n.translation.z}},
                 {"rotation", {n.rotation.x, n.rotation.y, n.rotation.z, n.rotation.w}},
                 {"scale", {n.scale.x, n.scale.y, n.scale.z}}};
    if (n.mesh >= 0) node["mesh"] = n.mesh;
    doc["nodes"].push_back(node);
    if (n.parent < 0)
      roots.push_back(i);
    else
      doc["nodes"][static_cast<std::size_t>(n.parent)]["children"].push_back(i);
  }
  doc["scenes"] = {{{"nodes", roots}}};
  doc["scene"] = 0;
  static const char* kInterpolations[] = {"STEP", "LINEAR", "", "", "CUBICSPLINE"};
  static const char* kPaths[] = {"translation", "rotation", "scale"};
  json channels = json::array(), samplers = json::array();
  for (const Track& track : animation.tracks) {
    const int components = track.path == Path::Rotation ? 4 : 3;
    std::vector<glm::vec4> output;
    for (std::size_t k = 0; k < track.times.size(); ++k) {
      if (track.interpolation != Interpolation::CubicSpline) {
        output.push_back(track.values[k]);
        continue;
      }
      output.insert(output.end(), {track.in_tangents[k], track.values[k], track.out_tangents[k]});
    }
    samplers.push_back({{"input", b.add_floats(track.times, 1)},
                        {"output", b.add_floats(xyz(output, components), components)},
                        {"interpolation", kInterpolations[static_cast<int>(track.interpolation)]}});
    channels.push_back({{"sampler", samplers.size() - 1},
                        {"target", {{"node", track.node}, {"path", kPaths[static_cast<int>(track.path)]}}}});
  }
  doc["animations"] = {{{"name", "nine tracks"}, {"channels", channels}, {"samplers", samplers}}};
  return b.write(path);
}

/// A scene like `base` (size, camera, background) whose animation is the glTF file and which has no
/// objects of its own.
Scene gltf_scene(const json& base, const fs::path& gltf, const std::string& name) {
  json doc = base;
  doc.erase("objects");
  doc["animation"] = {{"gltf", gltf.filename().string()}};
  const fs::path file = scratch(name);
  std::ofstream(file) << doc.dump();
  return load_scene(file.string());
}

json read_json(const std::string& path) {
  std::ifstream in(resolve_path(path));
  return json::parse(in);
}

double world_difference(const std::vector<ReferenceNodePose>& a, const std::vector<ReferenceNodePose>& b) {
  double worst = 0;
  for (std::size_t n = 0; n < a.size(); ++n)
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) worst = std::max(worst, std::abs(a[n].world[c][r] - b[n].world[c][r]));
  return worst;
}

TEST(GltfAnimation, TheNineInterpolationTestTracksAsGltfGiveTheJsonVersionsPosesAndPictures) {
  const std::string json_file = "data/scenes/08_keyframing/interpolation_test.json";
  const Scene json_scene = load_scene(resolve_path(json_file));
  const PreparedAnimation from_json = prepare_animation(json_scene, 8);
  const Animation& authored = from_json.animation.animation;
  ASSERT_EQ(authored.tracks.size(), 9u);
  const fs::path gltf = write_as_gltf(authored, *from_json.objects, scratch("interpolation_test.gltf"));
  const Scene scene = gltf_scene(read_json(json_file), gltf, "interpolation_test_gltf.json");
  const PreparedAnimation from_gltf = prepare_animation(scene, 8);
  const Animation& loaded = from_gltf.animation.animation;
  ASSERT_EQ(loaded.nodes.size(), authored.nodes.size());
  ASSERT_EQ(loaded.tracks.size(), 9u);
  ASSERT_EQ(from_gltf.objects->size(), 3u) << "the three cube meshes, each once";
  EXPECT_FLOAT_EQ(loaded.duration, 4.0f) << "the last key time";
  for (std::size_t n = 0; n < loaded.nodes.size(); ++n) {
    EXPECT_EQ(loaded.nodes[n].name, authored.nodes[n].name);
    EXPECT_EQ(loaded.nodes[n].mesh, authored.nodes[n].mesh);
  }
  for (std::size_t k = 0; k < loaded.tracks.size(); ++k) {
    EXPECT_EQ(loaded.tracks[k].name, authored.tracks[k].name);
    EXPECT_EQ(loaded.tracks[k].interpolation, authored.tracks[k].interpolation);
  }

  // Every method (as authored and each override), before, between, at and after the keys.
  const std::vector<std::optional<Interpolation>> methods = {std::nullopt,
                                                             Interpolation::Step,
                                                             Interpolation::Linear,
                                                             Interpolation::CatmullRom,
                                                             Interpolation::Centripetal,
                                                             Interpolation::CubicSpline};
  double reference_worst = 0, student_worst = 0;
  int times = 0;
  for (const std::optional<Interpolation>& method : methods)
    for (int s = 0; s <= 120; ++s, ++times) {
      const double t = -0.5 + 5.0 * s / 120.0;
      reference_worst = std::max(reference_worst, world_difference(reference_pose(authored, t, method),
                                                                   reference_pose(loaded, t, method)));
      const Pose a = evaluate_pose(authored, static_cast<float>(t), method);
      const Pose b = evaluate_pose(loaded, static_cast<float>(t), method);
      for (std::size_t n = 0; n < a.nodes.size(); ++n)
        for (int c = 0; c < 4; ++c)
          for (int r = 0; r < 4; ++r)
            student_worst =
                std::max(student_worst,
                         static_cast<double>(std::abs(a.nodes[n].world[c][r] - b.nodes[n].world[c][r])));
    }
  std::printf(
      "[ gltf     ] nine tracks, %d poses: JSON vs glTF world matrices differ by %.3g (reference, "
      "double) and %.3g (evaluate_pose, float)\n",
      times, reference_worst, student_worst);
  EXPECT_LE(reference_worst, 1e-6);
  EXPECT_LE(student_worst, 1e-6);

  // The same pictures in both versions: the glTF meshes carry the objects' model matrices baked in.
  std::unique_ptr<Module> module = find_module("08");
  ParameterValues params(module->info().parameters);
  params.set("time", "2.6");
  GlSession gl;
  const RenderOutput json_cpu = render_cpu(*module, json_scene, 160, 128, params);
  const RenderOutput gltf_cpu = render_cpu(*module, scene, 160, 128, params);
  const RenderOutput gltf_gl = render_gl(*module, scene, 160, 128, params, gl);
  std::size_t cpu_differ = 0, gl_differ = 0, drawn = 0;
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 160; ++x) {
      const auto apart = [&](const Image& a, const Image& b) {
        int d = 0;
        for (int k = 0; k < 3; ++k)
          d = std::max(d,
                       std::abs(int{quantize_channel(a.at(x, y)[k])} - int{quantize_channel(b.at(x, y)[k])}));
        return d > 1;
      };
      cpu_differ += apart(json_cpu.image, gltf_cpu.image) ? 1 : 0;
      gl_differ += apart(gltf_cpu.image, gltf_gl.image) ? 1 : 0;
      drawn += json_cpu.image.at(x, y) != json_cpu.image.at(0, 0) ? 1 : 0;
    }
  std::printf(
      "[ gltf     ] t = 2.6, 160x128: %zu pixels drawn; JSON vs glTF (CPU) %zu pixels over 1 step apart, "
      "glTF CPU vs GL %zu\n",
      drawn, cpu_differ, gl_differ);
  EXPECT_GT(drawn, 2000u);
  EXPECT_LE(cpu_differ, 20u) << "only edge pixels may round differently (model matrix baked into the mesh)";
  EXPECT_LE(gl_differ, 20u);
  EXPECT_TRUE(gltf_cpu.log.mentions("animation from glTF "));
  EXPECT_TRUE(gltf_cpu.log.mentions("animation \"nine tracks\": 9 node(s), 9 track(s), 3 mesh(es)"))
      << "--verbose says where the animation came from";
}

/// One node, one channel: a file laid out by hand.
json one_channel(const std::string& interpolation, const std::vector<float>& times,
                 const std::vector<float>& output, GltfBuilder& b, const std::string& path = "translation") {
  const int components = path == "rotation" ? 4 : 3;
  b.doc["nodes"] = {{{"name", "mover"}}};
  b.doc["scenes"] = {{{"nodes", {0}}}};
  b.doc["animations"] = {{{"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", path}}}}}},
                          {"samplers",
                           {{{"input", b.add_floats(times, 1)},
                             {"output", b.add_floats(output, components)},
                             {"interpolation", interpolation}}}}}};
  return b.doc;
}

SceneAnimation parse_file(const fs::path& gltf) {
  const json doc = {{"size", {16, 16}}, {"animation", {{"gltf", gltf.filename().string()}}}};
  const fs::path file = scratch("scene_" + gltf.stem().string() + ".json");
  std::ofstream(file) << doc.dump();
  return parse_animation(load_scene(file.string()), {}, 8);
}

TEST(GltfAnimation, CubicSplineOutputIsInTangentValueOutTangentPerKeyInUnitsPerSecond) {
  GltfBuilder b;
  // Keys at 0 and 2 s: a0 v0 b0 a1 v1 b1. a0 and b1 lie outside the interval and must not count.
  one_channel("CUBICSPLINE", {0, 2}, {100, 0, 0, 0, 0, 0, 1, 0, 0, 3, 0, 0, 2, 0, 0, 100, 0, 0}, b);
  const SceneAnimation a = parse_file(b.write(scratch("cubic.gltf")));
  ASSERT_EQ(a.animation.tracks.size(), 1u);
  const Track& track = a.animation.tracks[0];
  EXPECT_EQ(track.interpolation, Interpolation::CubicSpline);
  EXPECT_EQ(track.name, "mover.translation");
  // glTF Appendix C at u = 1/2, dt = 2: v0/2 + dt b0/8 + v1/2 - dt a1/8 = 0 + 0.25 + 1 - 0.75 = 0.5.
  EXPECT_NEAR(reference_sample_track(track, 1.0, std::nullopt).x, 0.5, 1e-12);
  EXPECT_NEAR(sample_track(track, 1.0f).x, 0.5f, 1e-6f);
  EXPECT_FLOAT_EQ(a.animation.duration, 2.0f);
}

TEST(GltfAnimation, NodesComeParentFirstAndAMatrixIsSplitIntoTranslationRotationScale) {
  GltfBuilder b;
  // The file lists the child first; the parent carries a matrix: translate (1, 2, 3) * Rz(90) * scale 2.
  const glm::dmat4 m = glm::scale(glm::rotate(glm::translate(glm::dmat4(1.0), glm::dvec3(1, 2, 3)),
                                              glm::radians(90.0), glm::dvec3(0, 0, 1)),
                                  glm::dvec3(2.0));
  json matrix = json::array();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) matrix.push_back(m[c][r]);
  b.doc["nodes"] = {{{"name", "child"}, {"translation", {1, 0, 0}}},
                    {{"name", "parent"}, {"matrix", matrix}, {"children", {0}}}};
  b.doc["scenes"] = {{{"nodes", {1}}}};
  const SceneAnimation a = parse_file(b.write(scratch("order.gltf")));
  ASSERT_EQ(a.animation.nodes.size(), 2u);
  EXPECT_EQ(a.animation.nodes[0].name, "parent");
  EXPECT_EQ(a.animation.nodes[1].parent, 0);
  const std::vector<ReferenceNodePose> pose = reference_pose(a.animation, 0, std::nullopt);
  // The child at (1, 0, 0) under the parent: 2 * Rz(90) (1, 0, 0) + (1, 2, 3) = (1, 4, 3).
  const glm::dvec3 child(pose[1].world[3]);
  EXPECT_NEAR(glm::length(child - glm::dvec3(1, 4, 3)), 0.0, 1e-6);
  EXPECT_TRUE(a.animation.tracks.empty()) << "a file without animations is a still pose";
}

std::string error_of(GltfBuilder& b, const std::string& name) {
  try {
    parse_file(b.write(scratch(name)));
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(GltfAnimation, BadFilesAreClearErrorsNamingTheFileAndTheElement) {
  {
    GltfBuilder b;
    one_channel("LINEAR", {0, 1, 1}, {0, 0, 0, 1, 0, 0, 2, 0, 0}, b);
    EXPECT_THAT(error_of(b, "duplicate.gltf"),
                HasSubstr("duplicate.gltf: animations[0].channels[0]: track \"mover.translation\": key 2 has "
                          "the same time as key 1"));
  }
  {
    GltfBuilder b;
    one_channel("CUBICSPLINE", {0, 1}, {0, 0, 0, 1, 0, 0}, b);
    EXPECT_THAT(
        error_of(b, "short.gltf"),
        HasSubstr("short.gltf: animations[0].samplers[0]: 2 output values for 2 key times (expected 6: "
                  "in-tangent, value and out-tangent a key)"));
  }
  {
    GltfBuilder b;
    one_channel("LINEAR", {0, 1}, {0, 0, 0, 1, 0, 0}, b, "weights");
    EXPECT_THAT(error_of(b, "weights.gltf"),
                HasSubstr("weights.gltf: animations[0].channels[0]: morph target weights are not supported"));
  }
  {
    GltfBuilder b;
    one_channel("LINEAR", {0, 1}, {0, 0, 0, 1, 0, 0}, b);
    b.doc["animations"][0]["samplers"][0]["input"] = 99;
    EXPECT_THAT(error_of(b, "range.gltf"),
                HasSubstr("range.gltf: animations[0].samplers[0] input (key times): "
                          "names accessor 99"));
  }
  {
    GltfBuilder b;
    one_channel("LINEAR", {0, 1}, {0, 0, 0, 1, 0, 0}, b);
    b.doc["animations"][0]["channels"][0]["target"]["node"] = 5;
    EXPECT_THAT(error_of(b, "target.gltf"),
                HasSubstr("target.gltf: animations[0].channels[0]: targets nodes[5]"));
  }
  {
    GltfBuilder b;
    one_channel("LINEAR", {0, 1}, {0, 0, 0, 0, 0, 0, 0, 0}, b, "rotation");
    EXPECT_THAT(error_of(b, "zero.gltf"),
                HasSubstr("zero.gltf: animations[0].channels[0]: key 0: the zero quaternion"));
  }
  {
    GltfBuilder b;
    one_channel("LINEAR", {0, 1}, {0, 0, 0, 1, 0, 0}, b);
    b.doc["nodes"][0]["matrix"] = {1, 0, 0, 0, 0.5, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};  // a shear
    EXPECT_THAT(error_of(b, "shear.gltf"), HasSubstr("shear.gltf: nodes[0]: the matrix is not translation * "
                                                     "rotation * scale"));
  }
  {
    GltfBuilder b;
    b.doc["nodes"] = json::array();
    for (int i = 0; i <= kMaxNodes; ++i)
      b.doc["nodes"].push_back({{"name", std::string("n").append(std::to_string(i))}});
    b.doc["scenes"] = {{{"nodes", json::array()}}};
    for (int i = 0; i <= kMaxNodes; ++i) b.doc["scenes"][0]["nodes"].push_back(i);
    EXPECT_THAT(error_of(b, "many.gltf"),
                HasSubstr("many.gltf: 65 nodes in the default scene, module 08 takes at most 64"));
  }
  {
    GltfBuilder b;
    one_channel("LINEAR", {0, 1}, {0, 0, 0, 1, 0, 0}, b);
    b.write(scratch("clip.gltf"));
    const json doc = {{"size", {16, 16}}, {"animation", {{"gltf", "clip.gltf"}, {"clip", "dance"}}}};
    std::ofstream(scratch("clip.json")) << doc.dump();
    try {
      parse_animation(load_scene(scratch("clip.json").string()), {}, 8);
      ADD_FAILURE() << "an animation the file does not have";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(),
                  HasSubstr("clip.json: animation.clip: the glTF file has no animation \"dance\" (it has "
                            "\"animations[0]\")"));
    }
  }
  {
    GltfBuilder b;
    one_channel("LINEAR", {0, 1}, {0, 0, 0, 1, 0, 0}, b);
    b.doc["buffers"] = {{{"byteLength", 64}, {"uri", "missing.bin"}}};
    std::ofstream(scratch("missing.gltf")) << b.doc.dump();
    try {
      parse_file(scratch("missing.gltf"));
      ADD_FAILURE() << "a missing buffer";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(),
                  HasSubstr("missing.gltf: buffers[0]: no such file " + scratch("missing.bin").string() +
                            " (the glTF's buffer \"missing.bin\", beside the glTF)"));
    }
  }
}

}  // namespace
}  // namespace gfxlab::keyframing
