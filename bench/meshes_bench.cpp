// Module 11 — Polygon meshes: the half-edge build beside OpenMesh's (Debian's libopenmesh-dev, the
// outside anchor), on a triangulated grid of about a million faces, plus the weld that comes before
// it. Both builds get the same indexed mesh; both make every half-edge with its pair, next, prev,
// face and origin, and link the boundary.
//   weld/<faces>             the reference solutions' weld of the grid's soup (3 corners a face)
//   build/<faces>            the reference solutions' build_half_edge
//   openmesh/<faces>         OpenMesh::TriMesh_ArrayKernelT<>: add_vertex for each, add_face for each
//   walk/<faces>, openmesh_walk/<faces>  every vertex's one-ring walked once (valences summed)
// After the usual output: each build's time and memory growth, ours against OpenMesh's, in one run.
//
// Run: build/bench/meshes_bench [--benchmark_min_time=0.5]
#include <benchmark/benchmark.h>

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <cstdio>
#include <fstream>
#include <map>
#include <string>

#include "contracts/meshes.h"
#include "modules/11_meshes/cases.h"
#include "recorder.h"

namespace gfxlab::meshes {
namespace {

using OpenMeshTriangles = OpenMesh::TriMesh_ArrayKernelT<>;

const int kSides[] = {224, 708};  // 100,352 and 1,002,528 faces

const IndexedMesh& grid_of(int side) {
  static std::map<int, IndexedMesh> made;
  auto it = made.find(side);
  if (it == made.end()) it = made.emplace(side, grid(side, side, {{side / 3, side / 3}}, false)).first;
  return it->second;
}

std::string faces_text(int side) {
  return std::to_string(grid_of(side).faces.size());
}

/// The resident set now, in MiB (Linux /proc/self/statm).
double resident_mib() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return static_cast<double>(resident) * 4096.0 / (1024.0 * 1024.0);
}

std::map<std::string, double>& memory_growth() {
  static std::map<std::string, double> mib;
  return mib;
}

OpenMeshTriangles openmesh_of(const IndexedMesh& mesh) {
  OpenMeshTriangles m;
  m.reserve(mesh.positions.size(), 3 * mesh.faces.size() / 2 + 1, mesh.faces.size());
  std::vector<OpenMeshTriangles::VertexHandle> handles;
  handles.reserve(mesh.positions.size());
  for (const Vec3& p : mesh.positions)
    handles.push_back(m.add_vertex(
        OpenMeshTriangles::Point(static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z))));
  for (const std::vector<int>& f : mesh.faces) m.add_face(handles[f[0]], handles[f[1]], handles[f[2]]);
  return m;
}

void weld_bench(benchmark::State& state, int side) {
  const std::vector<Corner> soup = soup_of(grid_of(side), 1);
  for (auto _ : state) benchmark::DoNotOptimize(weld(soup, 0.0));
}

/// Times `build` on the grid of `side`, and keeps the resident set's growth while its mesh lives
/// under `name`.
template <class Build>
void build_with(benchmark::State& state, int side, const std::string& name, Build build) {
  const IndexedMesh& mesh = grid_of(side);
  double before = resident_mib(), grown = 0;
  for (auto _ : state) {
    auto m = build(mesh);
    grown = std::max(grown, resident_mib() - before);
    benchmark::DoNotOptimize(m);
  }
  memory_growth()[name + "/" + faces_text(side)] = grown;
}

void build_bench(benchmark::State& state, int side) {
  build_with(state, side, "build", [](const IndexedMesh& mesh) { return build_half_edge(mesh); });
}

void openmesh_bench(benchmark::State& state, int side) {
  build_with(state, side, "openmesh", openmesh_of);
}

void walk_bench(benchmark::State& state, int side) {
  const HalfEdgeMesh m = build_half_edge(grid_of(side));
  for (auto _ : state) {
    std::size_t valences = 0;
    for (int v = 0; v < static_cast<int>(m.vertices.size()); ++v) valences += one_ring(m, v).size();
    benchmark::DoNotOptimize(valences);
  }
}

void openmesh_walk_bench(benchmark::State& state, int side) {
  const OpenMeshTriangles m = openmesh_of(grid_of(side));
  for (auto _ : state) {
    std::size_t valences = 0;
    for (const auto v : m.vertices())
      for (auto it = m.cvv_iter(v); it.is_valid(); ++it) ++valences;
    benchmark::DoNotOptimize(valences);
  }
}

void register_all() {
  for (const int side : kSides) {
    const std::string n = faces_text(side);
    benchmark::RegisterBenchmark(("weld/" + n).c_str(), weld_bench, side)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("build/" + n).c_str(), build_bench, side)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("openmesh/" + n).c_str(), openmesh_bench, side)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("walk/" + n).c_str(), walk_bench, side)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("openmesh_walk/" + n).c_str(), openmesh_walk_bench, side)
        ->Unit(benchmark::kMillisecond);
  }
}

}  // namespace
}  // namespace gfxlab::meshes

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  gfxlab::meshes::register_all();
  gfxlab::bench::Recorder recorder;
  benchmark::RunSpecifiedBenchmarks(&recorder);
  std::printf(
      "\n| faces | weld ms | build ms | OpenMesh build ms | build / OpenMesh | walk ms | OpenMesh walk ms |"
      " build MiB | OpenMesh MiB |\n| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (const int side : gfxlab::meshes::kSides) {
    const std::string n = gfxlab::meshes::faces_text(side);
    auto& t = recorder.times;
    auto& mib = gfxlab::meshes::memory_growth();
    if (!t.count("build/" + n) || !t.count("openmesh/" + n)) continue;
    std::printf("| %s | %.1f | %.1f | %.1f | %.2f | %.1f | %.1f | %.0f | %.0f |\n", n.c_str(), t["weld/" + n],
                t["build/" + n], t["openmesh/" + n], t["build/" + n] / t["openmesh/" + n], t["walk/" + n],
                t["openmesh_walk/" + n], mib["build/" + n], mib["openmesh/" + n]);
  }
  benchmark::Shutdown();
  return 0;
}
