// Modules 02-04 together — depth-tested, colour-interpolated triangle meshes — with the CPU
// reference (module 04's render_cpu: vertex stage, clipping, 02's traversal, 03's interpolation, 04's
// depth test) against the GL version on llvmpipe (render_gl: upload, draw, glFinish), in one run.
//
//   <version>/<mesh>/<size>   version cpu | gl (Mesa's default threads) | gl1 (LP_NUM_THREADS=1)
//   cpu_shadow_depth_pass/torus100k/<map size>: module 07's depth pass alone (07.1 render_shadow_map)
//   meshes: torus10k, torus100k, torus1m (a torus of 10k / 100k / 1M triangles filling a 1280x720
//   view), sphere2500 (a 2,500-triangle sphere at 800x800); sizes 640x360, 1280x720, 2560x1440.
// Times are the module's render call only (as `gfxlab compare` reports them), not image allocation
// or GL read-back. llvmpipe reads LP_NUM_THREADS once per process, so the gl1 rows are measured by a
// child run of this binary with LP_NUM_THREADS=1; the parent then prints the ratio table.
//
// Run: build/bench/pipeline_bench [--benchmark_min_time=0.5]
#include <benchmark/benchmark.h>

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include "contracts/shadow_maps.h"
#include "module_api/gl_session.h"
#include "module_api/render.h"
#include "modules/registry.h"
#include "recorder.h"
#include "scene/scene.h"
#include "scene/shapes.h"

namespace gfxlab {
namespace {

struct MeshCase {
  const char* name;
  const char* object;  ///< the scene's one object, JSON
};

const MeshCase kTorus10k{"torus10k", R"({"shape": "torus", "major_segments": 100, "minor_segments": 50,
    "major_radius": 1.0, "minor_radius": 0.45, "color_by": "normal", "rotate_degrees": [60, 0, 20]})"};
const MeshCase kTorus100k{"torus100k", R"({"shape": "torus", "major_segments": 500, "minor_segments": 100,
    "major_radius": 1.0, "minor_radius": 0.45, "color_by": "normal", "rotate_degrees": [60, 0, 20]})"};
const MeshCase kTorus1m{"torus1m", R"({"shape": "torus", "major_segments": 1000, "minor_segments": 500,
    "major_radius": 1.0, "minor_radius": 0.45, "color_by": "normal", "rotate_degrees": [60, 0, 20]})"};
const MeshCase kSphere2500{"sphere2500", R"({"shape": "uv_sphere", "slices": 50, "stacks": 26, "radius": 1.0,
    "color_by": "normal", "rotate_degrees": [20, 30, 0]})"};

Scene mesh_scene(const MeshCase& mesh, int width, int height) {
  nlohmann::json doc;
  doc["size"] = {width, height};
  doc["background"] = {0.1, 0.1, 0.12};
  doc["objects"] = nlohmann::json::array({nlohmann::json::parse(mesh.object)});
  doc["camera"] = {
      {"eye", {0, 0, 3.0}}, {"target", {0, 0, 0}}, {"fov_y_degrees", 50}, {"near", 0.5}, {"far", 10}};
  return parse_scene(doc, std::string("bench:") + mesh.name);
}

/// One GL session per process (llvmpipe's thread count is fixed when the first context is made).
GlSession& session() {
  static GlSession gl;
  return gl;
}

void render(benchmark::State& state, bool gl, const MeshCase* mesh, int width, int height) {
  std::unique_ptr<Module> module = find_module("04");
  const Scene scene = mesh_scene(*mesh, width, height);
  const ParameterValues params(module->info().parameters);
  auto render_once = [&] {
    return gl ? render_gl(*module, scene, width, height, params, session())
              : render_cpu(*module, scene, width, height, params);
  };
  render_once();  // warm-up: builds (and caches) the mesh, compiles GL programs and llvmpipe's variants
  for (auto _ : state) state.SetIterationTime(render_once().milliseconds / 1000.0);
  state.counters["pixels"] = static_cast<double>(width) * height;
}

/// Module 07's depth pass (07.1 render_shadow_map: software::draw, depth only) of the 100k-triangle
/// torus filling a map of `size` x `size` texels, seen by an orthographic light.
void shadow_depth_pass(benchmark::State& state, int size) {
  const Mesh torus = make_torus(1.0f, 0.45f, 500, 100);
  const glm::mat4 view_projection = glm::ortho(-1.5f, 1.5f, -1.5f, 1.5f, 1.0f, 5.0f) *
                                    glm::lookAt(glm::vec3(1, 2, 2), glm::vec3(0), glm::vec3(0, 1, 0));
  for (auto _ : state) {
    const shadow_maps::ShadowMap map =
        shadow_maps::render_shadow_map(torus.positions, torus.indices, view_projection, size);
    benchmark::DoNotOptimize(map.depth.data());
  }
  state.counters["texels"] = static_cast<double>(size) * size;
}

void register_all(bool gl_only, const char* gl_prefix) {
  if (!gl_only)
    for (int size : {512, 2048})
      benchmark::RegisterBenchmark(("cpu_shadow_depth_pass/torus100k/" + std::to_string(size)).c_str(),
                                   shadow_depth_pass, size)
          ->Unit(benchmark::kMillisecond);
  struct Case {
    const MeshCase* mesh;
    int width, height;
    bool gl;  // also measured on GL
  };
  const Case cases[] = {{&kTorus100k, 1280, 720, true}, {&kSphere2500, 800, 800, true},
                        {&kTorus10k, 1280, 720, false}, {&kTorus1m, 1280, 720, false},
                        {&kTorus100k, 640, 360, false}, {&kTorus100k, 2560, 1440, false}};
  for (const Case& c : cases) {
    const std::string suffix =
        std::string("/") + c.mesh->name + "/" + std::to_string(c.width) + "x" + std::to_string(c.height);
    if (!gl_only)
      benchmark::RegisterBenchmark(("cpu" + suffix).c_str(), render, false, c.mesh, c.width, c.height)
          ->UseManualTime()
          ->Unit(benchmark::kMillisecond);
    if (c.gl)
      benchmark::RegisterBenchmark((gl_prefix + suffix).c_str(), render, true, c.mesh, c.width, c.height)
          ->UseManualTime()
          ->Unit(benchmark::kMillisecond);
  }
}

/// Runs this binary again with LP_NUM_THREADS=1, GL benchmarks only, and reads their times (ms).
std::map<std::string, double> single_thread_gl_times(const char* self, const std::vector<std::string>& args) {
  int pipe_fds[2];
  if (pipe(pipe_fds) != 0) return {};
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(pipe_fds[1], STDOUT_FILENO);
    close(pipe_fds[0]);
    close(pipe_fds[1]);
    setenv("LP_NUM_THREADS", "1", 1);
    setenv("GFXLAB_BENCH_CHILD", "1", 1);
    std::vector<std::string> child_args = {self, "--benchmark_format=json"};
    for (const std::string& a : args)
      if (a.rfind("--benchmark_min_time", 0) == 0 || a.rfind("--benchmark_repetitions", 0) == 0)
        child_args.push_back(a);
    std::vector<char*> argv;
    for (std::string& a : child_args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(self, argv.data());
    _exit(127);
  }
  close(pipe_fds[1]);
  std::string text;
  char buffer[4096];
  for (ssize_t n; (n = read(pipe_fds[0], buffer, sizeof buffer)) > 0;)
    text.append(buffer, static_cast<std::size_t>(n));
  close(pipe_fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  std::map<std::string, double> times;
  const nlohmann::json doc = nlohmann::json::parse(text, nullptr, false);
  if (doc.is_discarded() || !doc.contains("benchmarks")) {
    std::cerr << "pipeline_bench: the LP_NUM_THREADS=1 child run gave no results\n";
    return times;
  }
  for (const auto& b : doc["benchmarks"])
    if (b.value("run_type", "") == "iteration")
      times[bench::without_suffix(b["name"].get<std::string>())] = b["real_time"].get<double>();
  return times;
}

void print_ratios(const std::map<std::string, double>& parent, const std::map<std::string, double>& gl1) {
  auto find = [](const std::map<std::string, double>& m, const std::string& k) {
    const auto it = m.find(k);
    return it == m.end() ? -1.0 : it->second;
  };
  std::printf("\nCPU reference against llvmpipe, same run (time ratio cpu / gl; < 1: the CPU is faster)\n");
  for (const std::string mesh : {"torus100k/1280x720", "sphere2500/800x800"}) {
    const double cpu = find(parent, "cpu/" + mesh), gl = find(parent, "gl/" + mesh),
                 one = find(gl1, "gl1/" + mesh);
    std::printf(
        "  %-20s cpu %8.2f ms  gl(default threads) %8.2f ms  gl(LP_NUM_THREADS=1) %8.2f ms  "
        "cpu/gl %5.2f  cpu/gl1 %5.2f\n",
        mesh.c_str(), cpu, gl, one, gl > 0 ? cpu / gl : 0.0, one > 0 ? cpu / one : 0.0);
  }
  const double base = find(parent, "cpu/torus100k/1280x720");
  std::printf("CPU time growth (relative to torus100k at 1280x720)\n");
  for (const std::string name : {"torus10k/1280x720", "torus100k/1280x720", "torus1m/1280x720",
                                 "torus100k/640x360", "torus100k/2560x1440"}) {
    const double t = find(parent, "cpu/" + name);
    std::printf("  %-22s %8.2f ms  x%.2f\n", name.c_str(), t, base > 0 ? t / base : 0.0);
  }
}

}  // namespace
}  // namespace gfxlab

int main(int argc, char** argv) {
  const bool child = std::getenv("GFXLAB_BENCH_CHILD") != nullptr;
  std::vector<std::string> args(argv + 1, argv + argc);
  std::map<std::string, double> gl1;
  if (!child) gl1 = gfxlab::single_thread_gl_times("/proc/self/exe", args);
  gfxlab::register_all(child, child ? "gl1" : "gl");
  benchmark::Initialize(&argc, argv);
  if (child) {
    benchmark::RunSpecifiedBenchmarks();
    return 0;
  }
  gfxlab::bench::Recorder recorder;
  benchmark::RunSpecifiedBenchmarks(&recorder);
  gfxlab::print_ratios(recorder.times, gl1);
  benchmark::Shutdown();
  return 0;
}
