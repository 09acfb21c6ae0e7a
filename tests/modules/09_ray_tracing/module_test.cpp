// Module 09 with the reference solutions: every acceleration structure gives brute force's hits,
// camera rays see what module 04 rasterizes, the double-precision truth, the sweep's numbers, the
// heat map, and what a scene leaves out.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "contracts/ray_tracing.h"
#include "core/paths.h"
#include "image/compare.h"
#include "module_api/gl_session.h"
#include "module_api/render.h"
#include "module_api/sweep.h"
#include "modules/09_ray_tracing/pipeline.h"
#include "modules/09_ray_tracing/truth.h"
#include "modules/registry.h"
#include "support/build_paths.h"

namespace gfxlab::ray_tracing {
namespace {

namespace fs = std::filesystem;

const std::string kDir = "data/scenes/09_ray_tracing/";

Scene bundled(const std::string& name) {
  return load_scene(resolve_path(kDir + name + ".json"));
}

RayTracingSetup setup_for(Accel accel, int triangles) {
  RayTracingSetup setup;
  setup.accel = accel;
  setup.triangles = triangles;
  setup.bvh.split = accel == Accel::BvhMedian ? BvhSplit::Median : BvhSplit::Sah;
  return setup;
}

// The issue's rule: any pixel whose hit differs from brute force's is a defect.
TEST(RayTracing, EveryAccelerationStructureGivesBruteForcesHitsExactly) {
  for (const char* name : {"torus_knot", "triangle_soup", "cornell_box"})
    for (int triangles : {1000, 10000}) {
      const std::shared_ptr<const TracedScene> scene = traced_scene(bundled(name), triangles);
      const PrimaryHits brute = primary_hits(*scene, Accelerator{}, true, 64, 48);
      for (Accel accel : {Accel::BvhMedian, Accel::BvhSah, Accel::KdTreeSah}) {
        const Accelerator built = build_accelerator(*scene, setup_for(accel, triangles));
        const PrimaryHits hits = primary_hits(*scene, built, true, 64, 48);
        std::size_t differ = 0;
        for (std::size_t i = 0; i < hits.hits.size(); ++i)
          differ +=
              hits.hits[i].primitive != brute.hits[i].primitive || hits.hits[i].t != brute.hits[i].t ? 1 : 0;
        EXPECT_EQ(differ, 0u) << name << ", " << triangles << " triangles, " << accel_name(accel);
        if (scene->triangles.size() > 1000) {
          EXPECT_LT(hits.stats.primitives, brute.stats.primitives / 20)
              << name << ": " << accel_name(accel) << " tests far fewer triangles than brute force";
        }
      }
    }
}

// Against the framework's double-precision brute force: the float watertight test agrees on all but
// a few edge pixels (the stated bound).
TEST(RayTracing, FloatHitsAgreeWithTheDoubleBruteForceOnAllButAFewEdgePixels) {
  for (const char* name : {"torus_knot", "cornell_box", "whitted_spheres", "far_from_origin"}) {
    const std::shared_ptr<const TracedScene> scene = traced_scene(bundled(name), 10000);
    const PrimaryHits hits =
        primary_hits(*scene, build_accelerator(*scene, setup_for(Accel::BvhSah, 10000)), true, 96, 72);
    const std::vector<ReferenceHit> truth = reference_primary_hits(*scene, 96, 72);
    std::size_t miss_mismatch = 0, far_t = 0;
    for (std::size_t i = 0; i < truth.size(); ++i) {
      const bool hit = hits.hits[i].found(), expected = truth[i].primitive >= 0;
      if (hit != expected) {
        ++miss_mismatch;
        continue;
      }
      if (hit && std::abs(hits.hits[i].t - truth[i].t) > 1e-4 * truth[i].t) ++far_t;
    }
    std::printf(
        "[ rt       ] %s: %zu of %zu camera rays hit where the double truth misses or the other way, "
        "%zu hit at another depth (> 1e-4 relative)\n",
        name, miss_mismatch, truth.size(), far_t);
    EXPECT_LE(miss_mismatch, 3u) << name;
    EXPECT_LE(far_t, 6u) << name;
  }
}

// 09.1: a ray-traced pixel sees what module 04's rasterizer draws at its centre.
TEST(RayTracing, CameraRaysCoverWhatModule04Rasterizes) {
  const nlohmann::json doc = nlohmann::json::parse(R"({
    "size": [96, 72], "background": [0, 0, 0],
    "camera": {"eye": [0.4, 1.2, 4], "target": [0, 0, 0], "fov_y_degrees": 45, "near": 0.1, "far": 20},
    "objects": [
      {"shape": "torus", "major_radius": 1, "minor_radius": 0.35, "color": [1, 1, 1], "rotate_degrees": [60, 0, 0]},
      {"shape": "icosphere", "radius": 0.5, "subdivisions": 3, "color": [1, 1, 1], "translate": [1.4, 0.3, -0.5]}]})");
  const Scene scene = parse_scene(doc, "coverage.json");
  const std::unique_ptr<Module> zbuffer = find_module("04");
  const RenderOutput raster =
      render_cpu(*zbuffer, scene, 96, 72, ParameterValues(zbuffer->info().parameters));
  const std::shared_ptr<const TracedScene> traced = traced_scene(scene, 1000);
  const PrimaryHits hits =
      primary_hits(*traced, build_accelerator(*traced, setup_for(Accel::BvhSah, 1000)), true, 96, 72);
  std::size_t covered = 0, differ = 0;
  for (int y = 0; y < 72; ++y)
    for (int x = 0; x < 96; ++x) {
      const bool drawn = raster.image.at(x, y) != Color(0, 0, 0, 1);
      const bool hit = hits.hits[static_cast<std::size_t>(y) * 96 + static_cast<std::size_t>(x)].found();
      covered += drawn ? 1 : 0;
      differ += drawn != hit ? 1 : 0;
    }
  std::printf(
      "[ rt       ] coverage: %zu pixels rasterized by 04, %zu differ from the camera rays' hits (%.2f%%)\n",
      covered, differ, 100.0 * static_cast<double>(differ) / (96.0 * 72.0));
  EXPECT_GT(covered, 1500u);
  EXPECT_LE(differ, 4u) << "only pixel centres exactly on an edge may differ (the rasterizer's fill rule)";
}

// The sweep: every point's image error against the double truth, its hits identical to brute force.
TEST(RayTracing, TheSweepReportsBuildTraceAndVisitsAndNoPointDiffersFromBruteForce) {
  const std::unique_ptr<Module> module = find_module("09");
  SweepOptions options;
  options.values = {"1000", "10000"};
  options.runs = 1;
  options.gl = false;
  const SweepResult result =
      run_sweep(*module, find_truth("09").get(), bundled("torus_knot"), 48, 36, options, nullptr);
  ASSERT_EQ(result.points.size(), 8u) << "two triangle counts for each of four structures";
  std::map<std::string, double> visits_at_10k;
  for (const SweepPoint& p : result.points) {
    std::map<std::string, double> m;
    for (const Metric& metric : p.cpu_details) m[metric.name] = metric.value;
    EXPECT_EQ(m["hits_unlike_brute_force"], 0) << p.series << " at " << p.value;
    EXPECT_GT(m["rays_per_second"], 0) << p.series;
    ASSERT_TRUE(p.cpu_error);
    EXPECT_LE(*p.cpu_error, 12) << p.series << " " << p.value
                                << ": pixels over 2 steps from the double truth";
    if (p.value == "10000") visits_at_10k[p.series] = m["triangles_per_ray"];
  }
  // The cost plot: run time against the triangle count, one line per structure.
  const std::optional<std::string> cost = sweep_cost_svg(result);
  ASSERT_TRUE(cost);
  std::size_t lines = 0;
  for (std::size_t at = cost->find("<polyline"); at != std::string::npos;
       at = cost->find("<polyline", at + 1))
    ++lines;
  EXPECT_EQ(lines, 4u);
  EXPECT_NE(cost->find("triangles"), std::string::npos);
  EXPECT_GT(visits_at_10k["none"], 9000);
  for (const char* tree : {"bvh_median", "bvh_sah", "kdtree_sah"})
    EXPECT_LT(visits_at_10k[tree], 100) << tree << ": triangle tests per camera ray";
}

// The heat map: each structure's boxes tested per pixel, in both versions.
TEST(RayTracing, TheNodesVisitedHeatMapComesFromEachStructureInBothVersions) {
  const std::unique_ptr<Module> module = find_module("09");
  const Scene scene = bundled("torus_knot");
  GlSession gl;
  for (const char* accel : {"bvh_median", "bvh_sah", "kdtree_sah"}) {
    ParameterValues params(module->info().parameters);
    params.set("accel", accel);
    params.set("triangles", "10000");
    BufferRequest cpu("nodes_visited"), on_gl("nodes_visited");
    render_cpu(*module, scene, 64, 48, params, &cpu);
    render_gl(*module, scene, 64, 48, params, gl, &on_gl);
    ASSERT_TRUE(cpu.picture() && on_gl.picture()) << accel;
    std::size_t lit = 0;
    for (const Color& c : cpu.picture()->pixels()) lit += c != Color(0, 0, 0, 1) ? 1 : 0;
    EXPECT_GT(lit, 64u * 48u / 2) << accel << ": boxes are tested for most pixels";
    if (std::string(accel) != "kdtree_sah") {  // the GL version traverses BVHs only
      EXPECT_LT(compare_images(*cpu.picture(), *on_gl.picture()).mean_abs_rgb(), 4.0) << accel;
    }
  }
}

// Leave out what a scene does not need: --verbose says which rays and structures ran.
TEST(RayTracing, ASceneWithoutLightsOrMirrorsCastsNoShadowOrReflectionRays) {
  const std::unique_ptr<Module> module = find_module("09");
  nlohmann::json doc = nlohmann::json::parse(R"({"size": [32, 24],
      "camera": {"eye": [0, 0, 3], "target": [0, 0, 0]},
      "ray_tracing": {"spheres": [{"center": [0, 0, 0], "radius": 1, "color": [1, 0, 0]}]}})");
  const RenderOutput plain =
      render_cpu(*module, parse_scene(doc, "plain.json"), 32, 24, ParameterValues(module->info().parameters));
  EXPECT_TRUE(plain.log.mentions("shadow rays: none"));
  EXPECT_TRUE(plain.log.mentions("reflection rays: none (no reflective material)"));
  EXPECT_TRUE(plain.log.mentions("no acceleration structure (no triangles)"));
  doc["lights"] = {{{"type", "point"}, {"position", {0, 2, 2}}, {"intensity", 5}}};
  doc["ray_tracing"]["spheres"][0]["material"] = {{"reflectivity", 0.5}};
  const RenderOutput lit =
      render_cpu(*module, parse_scene(doc, "lit.json"), 32, 24, ParameterValues(module->info().parameters));
  EXPECT_TRUE(lit.log.mentions("shadow rays: towards 1 light(s)"));
  EXPECT_TRUE(lit.log.mentions("reflection rays: up to 4 bounces"));
  ParameterValues none(module->info().parameters);
  none.set("accel", "none");
  EXPECT_TRUE(render_cpu(*module, bundled("torus_knot"), 32, 24, none)
                  .log.mentions("no acceleration structure (accel=none)"));
}

}  // namespace
}  // namespace gfxlab::ray_tracing
