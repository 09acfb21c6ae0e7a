// Module 12 with the reference solutions: the rules the checks cannot see whole (the flattening
// within its tolerance, measured densely, on every bundled curve; the adaptive tessellation of
// every bundled patch scene crack-free; the normals of the saddle against the analytic ones at
// every rate), the pictures of both versions, --verbose naming what ran and what was left out, and
// the bad input a scene can hold, each refused naming its file and place.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <glm/geometric.hpp>

#include "core/errors.h"
#include "core/paths.h"
#include "image/compare.h"
#include "module_api/gl_session.h"
#include "module_api/render.h"
#include "modules/12_bezier/cases.h"
#include "modules/12_bezier/pipeline.h"
#include "modules/12_bezier/scene.h"
#include "modules/12_bezier/truth.h"
#include "modules/registry.h"
#include "support/build_paths.h"

namespace gfxlab::bezier {
namespace {

namespace fs = std::filesystem;
const std::string kDir = "data/scenes/12_bezier/";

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

TEST(BezierFlattening, EveryBundledCurveIsWithinTheToleranceMeasuredDensely) {
  for (const char* name : {"curves", "degree_30", "point_cloud"}) {
    const Scene scene = load_scene(resolve_path(kDir + name + ".json"));
    for (const SceneCurve& curve : bezier_scene(scene)->curves)
      for (const double tolerance : {2.0, 0.25, 0.01}) {
        const std::vector<Vec3> line = flatten_adaptive(curve.control, tolerance);
        ASSERT_GE(line.size(), 2u) << name;
        const double distance = curve_to_polyline_distance(curve.control, line);
        EXPECT_LE(distance, tolerance) << name << " at " << tolerance;
        // And not far below it: the subdivision stops as soon as the pieces are flat enough.
        EXPECT_GT(distance, tolerance / 64) << name << " at " << tolerance;
        // Uniform at edge_rate's count is within the tolerance too (its bound), with more segments.
        const std::vector<Vec3> uniform = flatten_uniform(curve.control, edge_rate(curve.control, tolerance));
        if (edge_rate(curve.control, tolerance) < kMaxRate) {
          EXPECT_LE(curve_to_polyline_distance(curve.control, uniform), tolerance)
              << name << " at " << tolerance;
        }
      }
  }
}

TEST(BezierTessellation, EveryBundledPatchSceneIsCrackFreeAtEveryTolerance) {
  for (const char* name : {"vase", "patch_grid"}) {
    const Scene scene = load_scene(resolve_path(kDir + name + ".json"));
    const std::vector<Patch>& patches = bezier_scene(scene)->patches;
    for (const double tolerance : {0.1, 0.01, 0.001}) {
      std::vector<Vec3> positions;
      std::vector<std::array<int, 3>> triangles;
      for (const Patch& p : patches) {
        const PatchMesh mesh = tessellate_adaptive(p, tolerance);
        EXPECT_NEAR(uv_area(mesh), 1.0, 1e-12) << name;
        EXPECT_EQ(repeated_vertices(mesh), 0u) << name;
        const int first = static_cast<int>(positions.size());
        positions.insert(positions.end(), mesh.positions.begin(), mesh.positions.end());
        for (const auto& t : mesh.triangles) triangles.push_back({t[0] + first, t[1] + first, t[2] + first});
      }
      // The vase is closed; the grid is open only along its square's border: the outer edges of
      // its four patches, each in as many segments as its edge rate.
      std::size_t border = 0;
      if (std::string(name) == "patch_grid") {
        const auto edge = [&](const Patch& q, bool row, int at) {
          return static_cast<std::size_t>(edge_rate(row ? row_of(q, at) : column_of(q, at), tolerance));
        };
        border = edge(patches[0], true, 0) + edge(patches[0], false, 0) +
                 edge(patches[1], true, patches[1].m) + edge(patches[1], false, 0) +
                 edge(patches[2], true, 0) + edge(patches[2], false, patches[2].n) +
                 edge(patches[3], true, patches[3].m) + edge(patches[3], false, patches[3].n);
      }
      EXPECT_EQ(unmatched_edges(positions, triangles, 1e-9), border) << name << " at " << tolerance;
    }
  }
}

TEST(BezierPatches, SaddleNormalsMatchTheAnalyticOnesAndTheTessellationErrorFallsAsRateSquared) {
  const Patch saddle = saddle_patch();
  double previous = 0;
  for (const int rate : {2, 4, 8, 16, 32}) {
    const PatchMesh mesh = tessellate_uniform(saddle, rate);
    ASSERT_EQ(mesh.uvs.size(), static_cast<std::size_t>((rate + 1) * (rate + 1)));
    double normal_error = 0, position_error = 0;
    for (std::size_t v = 0; v < mesh.uvs.size(); ++v)
      normal_error =
          std::max(normal_error, glm::length(mesh.normals[v] - saddle_normal(mesh.uvs[v].x, mesh.uvs[v].y)));
    for (const auto& t : mesh.triangles) {
      const Vec2 uv = (mesh.uvs[t[0]] + mesh.uvs[t[1]] + mesh.uvs[t[2]]) / 3.0;
      const Vec3 centre = (mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3.0;
      position_error =
          std::max(position_error, glm::length(centre - reference_patch_frame(saddle, uv.x, uv.y).position));
    }
    EXPECT_LT(normal_error, 1e-14) << rate;
    if (previous > 0) {
      EXPECT_NEAR(previous / position_error, 4.0, 0.5) << rate;
    }
    previous = position_error;
  }
}

/// The fallback at a collapsed edge is the limit of the normals just inside it: the vase's bottom
/// centre (v = 0 collapsed), its top centre (v = 1), and the same patches transposed (u = 0, u = 1).
TEST(BezierPatches, TheFallbackIsTheLimitOfTheNormalsInside) {
  const std::vector<Patch> vase = vase_patches();
  for (const double u : {0.0, 0.3, 0.77, 1.0}) {
    const PatchFrame bottom = patch_frame(vase.front(), u, 0.0), top = patch_frame(vase.back(), u, 1.0);
    EXPECT_NEAR(glm::length(bottom.normal - patch_frame(vase.front(), u, 1e-7).normal), 0.0, 1e-5) << u;
    EXPECT_NEAR(glm::length(top.normal - patch_frame(vase.back(), u, 1.0 - 1e-7).normal), 0.0, 1e-5) << u;
    EXPECT_NEAR(bottom.normal.z, -1.0, 1e-12) << "the bottom faces down";
    EXPECT_NEAR(top.normal.z, 1.0, 1e-12) << "the top faces up";
    const Patch b = transposed(vase.front()), t = transposed(vase.back());
    EXPECT_NEAR(glm::length(patch_frame(b, 0.0, u).normal - patch_frame(b, 1e-7, u).normal), 0.0, 1e-5) << u;
    EXPECT_NEAR(glm::length(patch_frame(t, 1.0, u).normal - patch_frame(t, 1.0 - 1e-7, u).normal), 0.0, 1e-5)
        << u;
  }
  // No tangent plane at all: (0, 0, 0), not a NaN.
  EXPECT_EQ(patch_frame(point_patch(), 0.5, 0.5).normal, Vec3(0.0));
}

TEST(BezierModule, EveryBundledSceneDrawsInBothVersionsAndTheyAgree) {
  const auto module = find_module("12");
  GlSession gl;
  for (const std::string& file : module->info().scenes) {
    const Scene scene = load_scene(resolve_path(file));
    for (const char* method : {"method=adaptive", "method=uniform"}) {
      const ParameterValues p =
          params_with(*module, {method, "points=arc_length", "construction_t=0.4", "tree=true"});
      const RenderOutput cpu = render_cpu(*module, scene, scene.width, scene.height, p);
      const RenderOutput glr = render_gl(*module, scene, scene.width, scene.height, p, gl);
      for (const Color& c : cpu.image.pixels()) ASSERT_TRUE(std::isfinite(c.r) && std::isfinite(c.g)) << file;
      const ImageDiff diff = compare_images(cpu.image, glr.image, 8);
      const double share =
          static_cast<double>(diff.differing_pixels) / static_cast<double>(cpu.image.pixels().size());
      std::cout << file << " " << method << ": CPU " << cpu.milliseconds << " ms, GL " << glr.milliseconds
                << " ms, " << diff.differing_pixels << " pixels over 8 steps\n";
      // Lines: DDA against GL's diamond rule differ by a pixel here and there.
      EXPECT_LT(share, 0.02) << file << " " << method;
    }
  }
}

TEST(BezierModule, VerboseNamesTheStagesThatRanAndThoseLeftOut) {
  const auto module = find_module("12");
  const Scene curves = load_scene(resolve_path(kDir + "curves.json"));
  const RenderOutput out =
      render_cpu(*module, curves, 64, 64, params_with(*module, {"control_polygon=false"}));
  const std::string log = log_of(out);
  EXPECT_NE(log.find("stage: 12.2 adaptive flattening: 4 curves"), std::string::npos) << log;
  EXPECT_NE(log.find("skip: patches: none in the scene"), std::string::npos) << log;
  EXPECT_NE(log.find("skip: control polygons"), std::string::npos) << log;
  EXPECT_FALSE(out.depth.has_value()) << "a 2D scene has no depth buffer";
  const RenderOutput stepped = render_cpu(
      *module, curves, 64, 64, params_with(*module, {"construction_t=0.3", "construction_rounds=2"}));
  EXPECT_NE(
      log_of(stepped).find("stage: 12.1 de Casteljau's construction at t = 0.300000, its first 2 rounds"),
      std::string::npos)
      << log_of(stepped);
  // Round by round the picture grows: the first round's segments, then the second's, then every round.
  std::size_t drawn[3] = {0, 0, 0};
  for (int k = 0; k < 3; ++k) {
    const std::string rounds = "construction_rounds=" + std::to_string(k == 2 ? -1 : k + 1);
    const RenderOutput r =
        render_cpu(*module, curves, 128, 128,
                   params_with(*module, {"construction_t=0.3", "control_polygon=false", rounds}));
    for (const Color& c : r.image.pixels()) drawn[k] += c.r + c.g + c.b > 0.4f ? 1 : 0;
  }
  EXPECT_LT(drawn[0], drawn[1]);
  EXPECT_LT(drawn[1], drawn[2]);
  const Scene vase = load_scene(resolve_path(kDir + "vase.json"));
  const RenderOutput lit =
      render_cpu(*module, vase, 64, 64, params_with(*module, {"method=uniform", "rate=4"}));
  EXPECT_NE(
      log_of(lit).find("stage: 12.4 uniform tessellation with 12.3's normals: 16 patches, 512 triangles"),
      std::string::npos)
      << log_of(lit);
}

/// A scene file with `body` in the test's own directory (never the source tree).
fs::path scene_file(const std::string& name, const std::string& body) {
  const fs::path dir = fs::path(testing::test_tmp()) / "bezier-scenes";
  fs::create_directories(dir);
  std::ofstream(dir / name) << body;
  return dir / name;
}

std::string load_error(const fs::path& file) {
  try {
    const Scene scene = load_scene(file);
    (void)bezier_scene(scene);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(BezierScene, BadInputIsRefusedNamingTheFileAndThePlace) {
  // A patch file with a NaN, one short, and a degree too high.
  std::string rows;
  for (int k = 0; k < 16; ++k) rows += k == 7 ? "0 nan 1\n" : "0 0 1\n";
  scene_file("nan.bpt", "1\n3 3\n" + rows);
  scene_file("short.bpt", "1\n3 3\n0 0 1\n0 0 2\n");
  scene_file("degree.bpt", "1\n31 1\n");
  const auto wrap = [](const char* file) {
    std::string body = R"({"camera": {"eye": [0, -3, 1], "target": [0, 0, 0]}, "patches": {"file": ")";
    body.append(file).append("\"}}");
    return body;
  };
  EXPECT_NE(
      load_error(scene_file("a.json", wrap("nan.bpt"))).find("nan.bpt:10: a control point is not finite"),
      std::string::npos);
  EXPECT_NE(
      load_error(scene_file("b.json", wrap("short.bpt"))).find("short.bpt:4: the file ends inside a patch"),
      std::string::npos);
  EXPECT_NE(
      load_error(scene_file("c.json", wrap("degree.bpt"))).find("degree.bpt:2: expected a patch's degrees"),
      std::string::npos);
  EXPECT_NE(load_error(scene_file("d.json", wrap("missing.bpt")))
                .find("d.json: patches.file: cannot read the patch file missing.bpt"),
            std::string::npos);
  EXPECT_NE(load_error(scene_file("e.json", R"({"curves": {"list": [{"control": [[0, 0]]}]}})"))
                .find("e.json: curves.list[0].control: a curve has 2 to 31 control points, not 1"),
            std::string::npos)
      << load_error(scene_file("e.json", R"({"curves": {"list": [{"control": [[0, 0]]}]}})"));
  EXPECT_NE(load_error(scene_file("f.json",
                                  R"({"patches": {"list": [{"degree": [3, 3], "control": [[0, 0, 0]]}]}})"))
                .find("a 3 x 3 patch has 16 control points, not 1"),
            std::string::npos);
  EXPECT_NE(load_error(scene_file("g.json", R"({"curves": {"colour": [1, 1, 1]}})")).find("colour"),
            std::string::npos);
  EXPECT_NE(load_error(scene_file("h.json", R"({"size": [8, 8]})"))
                .find("module 12 needs a \"curves\" or a \"patches\""),
            std::string::npos);
}

}  // namespace
}  // namespace gfxlab::bezier
