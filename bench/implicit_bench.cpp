// Module 13 — Implicit surfaces: marching cubes on grids of 32^3 to 256^3 samples beside
// scikit-image's measure.marching_cubes (Lewiner's method; Debian's python3-skimage, the outside
// anchor), and the sphere tracer's tolerance against its time and depth error.
//   mc/<n>          the reference solutions' marching_cubes of the bundled marching scene (a sphere
//                   smoothly blended with a torus) sampled at n^3 (sample_grid, once, outside the timing)
//   lewiner/<n>     skimage on the same samples (written to a file once; bench/marching_cubes_anchor.py
//                   times its own runs, the median of 3, reported as manual time; python's start-up
//                   and the file are outside it)
//   trace/<tol>     march_pixels of the CSG scene at 320 x 240 (the solutions' sphere_trace), each
//                   pixel's depth error against the reference's first hit (truth.h) as a counter
// After the usual output: each grid's times (one more run of ours, timed alone, beside Lewiner's
// median) and their ratio from this one run, the vertices (ours: one a crossed edge plus one a loop
// of more than kFanLimit; Lewiner: one a crossed edge plus its interior points), and the ratio of
// the two meshes' areas.
//
// Run: build/bench/implicit_bench [--benchmark_min_time=0.2]
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "core/paths.h"
#include "core/timing.h"
#include "modules/13_implicit/cases.h"
#include "modules/13_implicit/pipeline.h"
#include "modules/13_implicit/scene.h"
#include "modules/13_implicit/truth.h"
#include "scene/objects.h"
#include "scene/scene.h"

namespace {

using namespace gfxlab;
using namespace gfxlab::implicit;

const int kSizes[] = {32, 64, 128, 256};

const ImplicitScene& marching_scene() {
  static const std::shared_ptr<const ImplicitScene> scene =
      implicit_scene(load_scene(resolve_path("data/scenes/13_implicit/marching.json")));
  return *scene;
}

const Grid& grid_of(int n) {
  static std::map<int, Grid> grids;
  auto it = grids.find(n);
  if (it == grids.end()) {
    const ImplicitScene& s = marching_scene();
    const Sdf f = [&s](const Vec3& p) { return tree_distance(s.tree, s.tree.root, p); };
    it = grids.emplace(n, sample_grid(f, s.lo, s.hi, n)).first;
  }
  return it->second;
}

struct Row {
  double ours_ms = 0, lewiner_ms = 0;
  std::size_t ours_vertices = 0, ours_centres = 0, ours_triangles = 0;
  AnchorMesh lewiner;
  double ours_area = 0;
};
std::map<int, Row>& rows() {
  static std::map<int, Row> r;
  return r;
}

void BM_MarchingCubes(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Grid& grid = grid_of(n);
  TriangleMesh mesh;
  for (auto _ : state) {
    mesh = marching_cubes(grid, 0.0);
    benchmark::DoNotOptimize(mesh.triangles.data());
  }
  Row& row = rows()[n];
  const Stopwatch once;
  mesh = marching_cubes(grid, 0.0);
  row.ours_ms = once.elapsed_ms();
  row.ours_vertices = mesh.vertices.size();
  row.ours_centres = edge_and_cube_vertices(mesh, grid).second;
  row.ours_triangles = mesh.triangles.size();
  row.ours_area = measure_mesh(mesh).area;
  state.counters["triangles"] = static_cast<double>(mesh.triangles.size());
}

void BM_Lewiner(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const AnchorMesh anchor = lewiner_anchor(grid_of(n), 0.0, 3);
  for (auto _ : state) state.SetIterationTime(anchor.ms / 1000.0);
  rows()[n].lewiner = anchor;
  state.counters["triangles"] = static_cast<double>(anchor.triangles);
}

void BM_Trace(benchmark::State& state) {
  const double tolerance = std::pow(10.0, -static_cast<double>(state.range(0)));
  static const Scene scene = load_scene(resolve_path("data/scenes/13_implicit/csg.json"));
  const std::shared_ptr<const ImplicitScene> s = implicit_scene(scene);
  ImplicitSettings settings;
  settings.march.tolerance = tolerance;
  settings.march.safety = 1.0 / s->lipschitz;
  const Camera camera = scene_camera(scene);
  PixelMarches marches;
  for (auto _ : state) marches = march_pixels(*s, settings, camera, 320, 240);
  const CameraFrame frame = camera_frame(camera);
  double worst = 0;
  for (int y = 0; y < 240; y += 2)
    for (int x = 0; x < 320; x += 2) {
      const Ray ray = camera_ray(frame, x + 0.5, y + 0.5, 320, 240, s->lo, s->hi);
      const std::optional<double> t =
          ray.t_max < ray.t_min ? std::nullopt : reference_first_hit(s->tree, ray, s->lipschitz);
      const MarchResult& m = marches.results[static_cast<std::size_t>(y * 320 + x)];
      if (t && m.status == MarchStatus::Hit) worst = std::max(worst, std::abs(m.t - *t));
    }
  state.counters["depth_error_max"] = worst;
  state.counters["evaluations_per_ray"] = static_cast<double>(marches.evaluations) / (320.0 * 240.0);
}

}  // namespace

BENCHMARK(BM_MarchingCubes)->Name("mc")->Arg(32)->Arg(64)->Arg(128)->Arg(256)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Lewiner)
    ->Name("lewiner")
    ->Arg(32)
    ->Arg(64)
    ->Arg(128)
    ->Arg(256)
    ->UseManualTime()
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Trace)->Name("trace")->DenseRange(2, 8, 2)->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::printf("\n%6s %10s %11s %7s %10s %10s %10s %10s %12s\n", "grid", "ours ms", "Lewiner ms", "ratio",
              "ours V", "(centres)", "Lewiner V", "(inside)", "area ratio");
  for (const auto& [n, r] : rows()) {
    if (r.lewiner.vertices == 0 || r.ours_vertices == 0) continue;
    std::printf("%5d^3 %10.2f %11.2f %7.3f %10zu %10zu %10zu %10zu %12.6f\n", n, r.ours_ms, r.lewiner.ms,
                r.ours_ms / r.lewiner.ms, r.ours_vertices, r.ours_centres, r.lewiner.vertices,
                r.lewiner.cube_vertices, r.ours_area / r.lewiner.area);
  }
  return 0;
}
