// Module 13 with the reference solutions: every bundled scene in both versions (and they agree),
// --verbose naming what ran and what was left out, the buffer views, and the bad input a scene can
// hold, each refused naming its file and place.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "core/errors.h"
#include "core/paths.h"
#include "image/compare.h"
#include "module_api/gl_session.h"
#include "module_api/render.h"
#include "module_api/sweep.h"
#include "modules/13_implicit/pipeline.h"
#include "modules/13_implicit/scene.h"
#include "modules/registry.h"
#include "support/build_paths.h"

namespace gfxlab::implicit {
namespace {

namespace fs = std::filesystem;
const std::string kDir = "data/scenes/13_implicit/";

ParameterValues params_with(const Module& module, const std::vector<std::string>& sets) {
  ParameterValues p(module.info().parameters);
  for (const std::string& s : sets) p.set_assignment(s);
  return p;
}

std::string log_of(const RenderOutput& out) {
  std::string log;
  for (const StageEntry& e : out.log.entries()) log += e.kind + ": " + e.detail + "\n";
  return log;
}

TEST(ImplicitModule, EveryBundledSceneDrawsInBothVersionsAndTheyAgree) {
  const auto module = find_module("13");
  GlSession gl;
  for (const std::string& file : module->info().scenes)
    for (const char* method : {"method=sphere_trace", "method=marching_cubes"}) {
      const Scene scene = load_scene(resolve_path(file));
      const ParameterValues p = params_with(*module, {method, "resolution=32"});
      const RenderOutput cpu = render_cpu(*module, scene, 80, 60, p);
      const RenderOutput glr = render_gl(*module, scene, 80, 60, p, gl);
      std::size_t lit = 0;
      for (const Color& c : cpu.image.pixels()) {
        ASSERT_TRUE(std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b)) << file;
        lit += c.r + c.g + c.b > 0.5f ? 1 : 0;
      }
      EXPECT_GT(lit, 200u) << file << " " << method << ": the surface is drawn";
      const ImageDiff diff = compare_images(cpu.image, glr.image, 3);
      std::cout << file << " " << method << ": CPU " << cpu.milliseconds << " ms, GL " << glr.milliseconds
                << " ms, " << diff.differing_pixels << " pixels over 3 steps\n";
      // Float against double: a silhouette pixel here and there (the marching-cubes mesh: the
      // software rasteriser's edges against GL's).
      EXPECT_LT(static_cast<double>(diff.differing_pixels) / static_cast<double>(cpu.image.pixels().size()),
                0.02)
          << file << " " << method;
    }
}

TEST(ImplicitModule, VerboseNamesTheStagesThatRanAndThoseLeftOut) {
  const auto module = find_module("13");
  const Scene csg = load_scene(resolve_path(kDir + "csg.json"));
  const RenderOutput traced = render_cpu(*module, csg, 48, 36, params_with(*module, {}));
  const std::string log = log_of(traced);
  EXPECT_NE(log.find("stage: 13.3 sphere_trace a pixel: 1728 rays"), std::string::npos) << log;
  EXPECT_NE(log.find("skip: depth buffer: none (sphere tracing"), std::string::npos) << log;
  EXPECT_NE(log.find("soft shadows (13.3, k 8"), std::string::npos) << log;
  EXPECT_FALSE(traced.depth.has_value()) << "sphere tracing needs no depth buffer";
  const RenderOutput unshadowed = render_cpu(*module, csg, 48, 36, params_with(*module, {"shadows=false"}));
  EXPECT_NE(log_of(unshadowed).find("no shadows"), std::string::npos) << log_of(unshadowed);
  const RenderOutput meshed =
      render_cpu(*module, csg, 48, 36, params_with(*module, {"method=marching_cubes", "resolution=16"}));
  const std::string mesh_log = log_of(meshed);
  EXPECT_NE(mesh_log.find("stage: 13.4 marching cubes: 16^3 samples"), std::string::npos) << mesh_log;
  EXPECT_NE(mesh_log.find("skip: sphere tracing, soft shadows: not run"), std::string::npos) << mesh_log;
  EXPECT_EQ(mesh_log.find("13.3 sphere_trace"), std::string::npos) << mesh_log;
  const Scene twisted = load_scene(resolve_path(kDir + "twisted.json"));
  const std::string over = log_of(render_cpu(*module, twisted, 32, 24, params_with(*module, {"safety=1"})));
  EXPECT_NE(over.find("(over 1 / L: it may overstep)"), std::string::npos) << over;
}

TEST(ImplicitModule, TheStepsAndSliceViewsShowTheMarchAndTheField) {
  const auto module = find_module("13");
  const Scene csg = load_scene(resolve_path(kDir + "csg.json"));
  GlSession gl;
  BufferRequest cpu_steps("steps"), gl_steps("steps"), slice("slice");
  (void)render_cpu(*module, csg, 64, 48, params_with(*module, {"shadows=false"}), &cpu_steps);
  (void)render_gl(*module, csg, 64, 48, params_with(*module, {"shadows=false"}), gl, &gl_steps);
  (void)render_cpu(*module, csg, 64, 48, params_with(*module, {}), &slice);
  ASSERT_TRUE(cpu_steps.picture() && gl_steps.picture() && slice.picture());
  // The same steps counted on both versions: the pictures within a ramp step or so.
  const ImageDiff diff = compare_images(*cpu_steps.picture(), *gl_steps.picture(), 12);
  EXPECT_LT(diff.differing_pixels, 64u * 48u / 50u);
  // The slice: the surface (white) and both sides.
  std::size_t white = 0, inside = 0, outside = 0;
  for (const Color& c : slice.picture()->pixels()) {
    if (c.r > 0.99f && c.g > 0.99f && c.b > 0.99f)
      ++white;
    else if (c.r > c.b)
      ++inside;
    else
      ++outside;
  }
  EXPECT_GT(white, 20u);
  EXPECT_GT(inside, 100u);
  EXPECT_GT(outside, 100u);
}

TEST(ImplicitModule, ThePanelEditsTheTreesRootOperationAndItsSmoothness) {
  const auto module = find_module("13");
  const Scene csg = load_scene(resolve_path(kDir + "csg.json"));
  const RenderOutput plain = render_cpu(*module, csg, 48, 36, params_with(*module, {"shadows=false"}));
  const RenderOutput cut =
      render_cpu(*module, csg, 48, 36, params_with(*module, {"shadows=false", "operation=difference"}));
  EXPECT_NE(log_of(cut).find("stage: tree edited: the root's operation made difference"), std::string::npos)
      << log_of(cut);
  EXPECT_GT(compare_images(plain.image, cut.image, 8).differing_pixels, 500u) << "the floor is cut away";
  const RenderOutput smooth =
      render_cpu(*module, csg, 48, 36, params_with(*module, {"shadows=false", "smoothness=0.8"}));
  EXPECT_NE(log_of(smooth).find("every smooth union's k set to 0.8"), std::string::npos) << log_of(smooth);
  EXPECT_GT(compare_images(plain.image, smooth.image, 8).differing_pixels, 20u) << "a wider blend";
  // Both versions render the edited tree.
  GlSession gl;
  const ParameterValues p =
      params_with(*module, {"shadows=false", "operation=smooth_union", "smoothness=0.5"});
  const ImageDiff diff = compare_images(render_cpu(*module, csg, 48, 36, p).image,
                                        render_gl(*module, csg, 48, 36, p, gl).image, 3);
  EXPECT_LT(diff.differing_pixels, 20u);
  const Scene torus = load_scene(resolve_path(kDir + "torus.json"));
  const std::string leaf =
      log_of(render_cpu(*module, torus, 16, 12, params_with(*module, {"operation=union"})));
  EXPECT_NE(leaf.find("the root is a primitive: no operation to make union"), std::string::npos) << leaf;
}

TEST(ImplicitModule, TheSweepTurnsTheToleranceOrTheGridResolutionAgainstTheTruth) {
  const auto module = find_module("13");
  const auto truth = find_truth("13");
  ASSERT_TRUE(truth);
  const Scene csg = load_scene(resolve_path(kDir + "csg.json"));
  SweepOptions traced;
  traced.values = {"0.01", "0.0001"};
  traced.series_values = {"256"};
  traced.runs = 1;
  traced.gl = false;
  const SweepResult t = run_sweep(*module, truth.get(), csg, 64, 48, traced, nullptr);
  ASSERT_EQ(t.points.size(), 2u);
  ASSERT_TRUE(t.points[0].cpu_error && t.points[1].cpu_error);
  EXPECT_LT(*t.points[1].cpu_error, *t.points[0].cpu_error / 10)
      << "the mean depth error falls with the tolerance";
  const Scene marching = load_scene(resolve_path(kDir + "marching.json"));
  SweepOptions meshed;
  meshed.knob = "resolution";
  meshed.values = {"12", "24", "48"};
  meshed.sets = {"method=marching_cubes", "max_steps=256"};
  meshed.runs = 1;
  meshed.gl = false;
  const SweepResult m = run_sweep(*module, truth.get(), marching, 64, 48, meshed, nullptr);
  EXPECT_EQ(m.knob, "resolution");
  ASSERT_EQ(m.points.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) ASSERT_TRUE(m.points[i].cpu_error) << i;
  // Second order: the mesh's distance from the surface falls by about 4 each doubling.
  EXPECT_LT(*m.points[1].cpu_error, *m.points[0].cpu_error / 2.5);
  EXPECT_LT(*m.points[2].cpu_error, *m.points[1].cpu_error / 2.5);
  SweepOptions wrong = meshed;
  wrong.knob = "no_such_knob";
  EXPECT_THROW((void)run_sweep(*module, truth.get(), marching, 16, 12, wrong, nullptr), UsageError);
}

/// A scene file with `body` in the test's own directory (never the source tree).
fs::path scene_file(const std::string& name, const std::string& body) {
  const fs::path dir = fs::path(testing::test_tmp()) / "implicit-scenes";
  fs::create_directories(dir);
  std::ofstream(dir / name) << body;
  return dir / name;
}

std::string load_error(const fs::path& file) {
  try {
    const Scene scene = load_scene(file);
    (void)implicit_scene(scene);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string with_section(const std::string& section) {
  return R"({"camera": {"eye": [0, 1, 3], "target": [0, 0, 0]}, "implicit": )" + section + "}";
}

TEST(ImplicitScene, BadInputIsRefusedNamingTheFileAndThePlace) {
  const std::pair<const char*, const char*> cases[] = {
      {R"({"primitives": [{"name": "a", "shape": "blob", "radius": 1}]})",
       "implicit.primitives[0].shape: unknown shape \"blob\""},
      {R"({"primitives": [{"name": "a", "shape": "sphere", "radius": 0}]})",
       "implicit.primitives[0].radius: must be > 0"},
      {R"({"primitives": [{"name": "a", "shape": "sphere", "radius": -1}]})", "must be > 0"},
      {R"({"primitives": [{"name": "a", "shape": "box", "half_size": [1, 0, 1]}]})",
       "a box's half sizes must be > 0"},
      {R"({"primitives": [{"name": "a", "shape": "plane", "normal": [0, 0, 0]}]})",
       "a plane's normal must not be zero"},
      {R"({"primitives": [{"name": "a", "shape": "sphere", "radius": 1}], "tree": "b"})",
       "no primitive is named \"b\""},
      {R"({"primitives": [{"name": "a", "shape": "sphere", "radius": 1}], "tree": {"op": "xor", "of": ["a", "a"]}})",
       "unknown operation \"xor\""},
      {R"({"primitives": [{"name": "a", "shape": "sphere", "radius": 1}], "tree": {"op": "union", "of": ["a"]}})",
       "an operation takes two operands"},
      {R"({"primitives": [{"name": "a", "shape": "sphere", "radius": 1}], "tree": {"op": "union", "k": 1, "of": ["a", "a"]}})",
       "only smooth_union takes k"},
      {R"({"primitives": [{"name": "a", "shape": "sphere", "radius": 1}, {"name": "a", "shape": "sphere", "radius": 2}]})",
       "a second primitive named \"a\""},
      {R"({"primitives": [{"name": "a", "shape": "sphere", "radius": 1, "center": [0, "x", 0]}]})",
       "implicit.primitives[0].center"},
      {R"({"primitives": [{"name": "a", "shape": "sphere", "radius": 1, "colour": [1, 0, 0]}]})", "colour"},
      {R"({"primitives": [{"name": "a", "shape": "sphere", "radius": 1}], "bounds": {"lo": [1, 1, 1], "hi": [0, 2, 2]}})",
       "lo must be below hi"},
      {R"({"primitives": []})", "1 to 16 primitives"},
  };
  int k = 0;
  for (const auto& [section, expected] : cases) {
    const std::string file = "bad" + std::to_string(k++) + ".json";
    const std::string error = load_error(scene_file(file, with_section(section)));
    EXPECT_NE(error.find(expected), std::string::npos) << section << "\n  gave: " << error;
    EXPECT_NE(error.find(file), std::string::npos) << error;
  }
  // Seventeen primitives are more than the GL version's arrays hold.
  std::string primitives = "[";
  for (int i = 0; i < 17; ++i)
    primitives += std::string(i ? ", " : "") + R"({"name": "p)" + std::to_string(i) +
                  R"(", "shape": "sphere", "radius": 1})";
  EXPECT_NE(load_error(scene_file("many.json", with_section(R"({"primitives": )" + primitives + "]}")))
                .find("1 to 16 primitives"),
            std::string::npos);
  // A chain of 17 unions of one primitive: leaning right its postfix stack reaches 17 (refused, saying
  // how to mend it); leaning left, 2; its program of 33 entries is over 32 either way.
  const std::string one = R"([{"name": "p", "shape": "sphere", "radius": 1}])";
  std::string right = "\"p\"", left = "\"p\"";
  for (int i = 0; i < 16; ++i) {
    right = R"({"op": "union", "of": ["p", )" + right + "]}";
    left = R"({"op": "union", "of": [)" + left + R"(, "p"]})";
  }
  const std::string deep = load_error(
      scene_file("deep.json", with_section(R"({"primitives": )" + one + R"(, "tree": )" + right + "}")));
  EXPECT_NE(deep.find("a stack of 17: the GL version holds 32 and 16 (put the larger operand first)"),
            std::string::npos)
      << deep;
  const std::string shallow = load_error(
      scene_file("shallow.json", with_section(R"({"primitives": )" + one + R"(, "tree": )" + left + "}")));
  EXPECT_NE(shallow.find("the tree has 33 entries and a stack of 2"), std::string::npos) << shallow;
  // No implicit section at all.
  EXPECT_NE(load_error(scene_file("none.json", R"({"camera": {"eye": [0, 1, 3]}})"))
                .find("module 13 needs an \"implicit\" section"),
            std::string::npos);
}

TEST(ImplicitScene, APrimitiveTheTreeLeavesOutIsSaidInOneLine) {
  const fs::path file = scene_file("unused.json", with_section(R"({"primitives": [
      {"name": "a", "shape": "sphere", "radius": 1}, {"name": "spare", "shape": "box", "half_size": [1, 1, 1]}],
      "tree": "a"})"));
  const Scene scene = load_scene(file);
  ASSERT_EQ(implicit_scene(scene)->notes.size(), 1u);
  EXPECT_EQ(implicit_scene(scene)->notes[0], "primitive \"spare\" is not in the tree: not drawn");
  const auto module = find_module("13");
  const std::string log = log_of(render_cpu(*module, scene, 16, 12, params_with(*module, {})));
  EXPECT_NE(log.find("warning: primitive \"spare\" is not in the tree"), std::string::npos) << log;
}

}  // namespace
}  // namespace gfxlab::implicit
