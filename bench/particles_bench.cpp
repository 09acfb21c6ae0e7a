// Module 10 — Particles and springs: run time per step of each integrator, CPU (double, the
// reference solutions) against GL (float, the transform feedback loop), on cloths of 20 x 20 and
// 64 x 64 particles (the bundled cloth_drape scene, its grid changed), and the implicit solve's
// share of backward Euler.
//   cpu/<integrator>/<n>x<n>   run_cpu: kSteps steps (springs, colliders, bounds check each step)
//   gl/<integrator>/<n>x<n>    run_gl: kSteps steps (read back every kGlCheckEvery steps), glFinish
// The time is for kSteps steps; after the usual output, a table of the fastest step, GL against CPU. The
// cloth's total mass grows with its particles (each keeps the bundled one's), so it is as stiff and
// stays bounded; a run that blows up is reported as an error.
//
// Run: build/bench/particles_bench [--benchmark_min_time=0.2]
#include <benchmark/benchmark.h>

#include <glad/gl.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/paths.h"
#include "core/timing.h"
#include "module_api/gl_session.h"
#include "modules/10_particles/gl.h"
#include "scene/json_reader.h"

namespace gfxlab::particles {
namespace {

constexpr long long kSteps = 60;
const int kGrids[] = {20, 64};

/// The bundled cloth with an n x n grid.
std::shared_ptr<const SimScene> cloth(int n) {
  static std::map<int, std::pair<Scene, std::shared_ptr<const SimScene>>> made;
  auto it = made.find(n);
  if (it == made.end()) {
    nlohmann::json doc = JsonNode::parse_file(resolve_path("data/scenes/10_particles/cloth_drape.json"));
    doc["simulation"]["cloth"]["columns"] = n;
    doc["simulation"]["cloth"]["rows"] = n;
    doc["simulation"]["cloth"]["mass"] = n * n / 400.0;  // the bundled particle's mass: as stiff, as stable
    Scene scene = parse_scene(doc, "cloth_" + std::to_string(n) + ".json");
    auto sim = sim_scene(scene);
    it = made.emplace(n, std::make_pair(std::move(scene), std::move(sim))).first;
  }
  return it->second.second;
}

std::string name_of(const char* version, Integrator integrator, int n) {
  return std::string(version) + "/" + integrator_name(integrator) + "/" + std::to_string(n) + "x" +
         std::to_string(n);
}

/// The fastest step each benchmark measured, in microseconds (for the table after the run).
std::map<std::string, double>& fastest_step() {
  static std::map<std::string, double> us;
  return us;
}

void keep_fastest(const std::string& name, double ms) {
  double& best = fastest_step().try_emplace(name, 1e300).first->second;
  best = std::min(best, ms * 1000.0 / kSteps);
}

GlSession& session() {
  static GlSession gl;
  return gl;
}

void cpu_steps(benchmark::State& state, Integrator integrator, int n) {
  const std::shared_ptr<const SimScene> scene = cloth(n);
  for (auto _ : state) {
    Stopwatch watch;
    const Trajectory run = run_cpu(*scene, integrator, scene->h, kSteps);
    benchmark::DoNotOptimize(run.state.x.data());
    state.SetIterationTime(watch.elapsed_ms() / 1000.0);
    keep_fastest(name_of("cpu", integrator, n), watch.elapsed_ms());
    if (run.blow_up) state.SkipWithError("blew up");
  }
  state.counters["particles"] = static_cast<double>(scene->start.x.size());
  state.counters["springs"] = static_cast<double>(scene->system.springs.size());
}

void gl_steps(benchmark::State& state, Integrator integrator, int n) {
  const std::shared_ptr<const SimScene> scene = cloth(n);
  GlSession& gl = session();
  run_gl(*scene, integrator, scene->h, 2, nullptr, gl, "10_particles");  // compile the program
  for (auto _ : state) {
    Stopwatch watch;
    const Trajectory run = run_gl(*scene, integrator, scene->h, kSteps, nullptr, gl, "10_particles");
    glFinish();
    benchmark::DoNotOptimize(run.state.x.data());
    state.SetIterationTime(watch.elapsed_ms() / 1000.0);
    keep_fastest(name_of("gl", integrator, n), watch.elapsed_ms());
    if (run.blow_up) state.SkipWithError("blew up");
  }
  state.counters["particles"] = static_cast<double>(scene->start.x.size());
}

void register_all() {
  const Integrator all[] = {Integrator::ExplicitEuler, Integrator::SymplecticEuler,
                            Integrator::VelocityVerlet, Integrator::Rk4, Integrator::BackwardEuler};
  for (const int n : kGrids)
    for (const Integrator integrator : all) {
      benchmark::RegisterBenchmark(name_of("cpu", integrator, n).c_str(), cpu_steps, integrator, n)
          ->UseManualTime()
          ->Unit(benchmark::kMillisecond);
      if (gl_stages(integrator) > 0)
        benchmark::RegisterBenchmark(name_of("gl", integrator, n).c_str(), gl_steps, integrator, n)
            ->UseManualTime()
            ->Unit(benchmark::kMillisecond);
    }
}

void print_ratios() {
  const std::map<std::string, double>& times = fastest_step();
  std::printf("\nthe fastest step, GL against CPU (one run, this machine):\n");
  for (const int n : kGrids)
    for (int i = 0; i <= static_cast<int>(Integrator::BackwardEuler); ++i) {
      const auto integrator = static_cast<Integrator>(i);
      const auto cpu = times.find(name_of("cpu", integrator, n));
      const auto gl = times.find(name_of("gl", integrator, n));
      if (cpu == times.end()) continue;
      if (gl == times.end())
        std::printf("  %-18s %3dx%-3d cpu %9.1f us   gl: CPU only\n", integrator_name(integrator), n, n,
                    cpu->second);
      else
        std::printf("  %-18s %3dx%-3d cpu %9.1f us   gl %9.1f us   gl / cpu %.2f\n",
                    integrator_name(integrator), n, n, cpu->second, gl->second, gl->second / cpu->second);
    }
}

}  // namespace
}  // namespace gfxlab::particles

int main(int argc, char** argv) {
  gfxlab::particles::register_all();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  gfxlab::particles::print_ratios();
  benchmark::Shutdown();
  return 0;
}
