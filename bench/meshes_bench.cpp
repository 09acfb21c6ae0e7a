// Module 11 — Polygon meshes: the half-edge build beside OpenMesh's (Debian's libopenmesh-dev, the
// outside anchor), on a triangulated grid of about a million faces, plus the weld that comes before
// it. Both builds get the same indexed mesh; both make every half-edge with its pair, next, prev,
// face and origin, and link the boundary.
//   weld/<faces>             the reference solutions' weld of the grid's soup (3 corners a face)
//   build/<faces>            the reference solutions' build_half_edge
//   openmesh/<faces>         OpenMesh::TriMesh_ArrayKernelT<>: add_vertex for each, add_face for each
//   walk/<faces>, openmesh_walk/<faces>  every vertex's one-ring walked once (valences summed)
//   loop/<faces>             the reference solutions' loop_subdivide (one step, on a built mesh)
//   openmesh_loop/<faces>    OpenMesh::Subdivider::Uniform::LoopT, one step, on a double-precision
//                            TriMesh (its copy made outside the timing, as it subdivides in place)
// After the usual output: each build's time and memory growth, ours against OpenMesh's, in one run,
// and the Loop step's times with the largest distance between the two subdivided meshes' vertices
// (old vertices by number, each new one by the two old vertices it is joined to).
//
// Run: build/bench/meshes_bench [--benchmark_min_time=0.5]
#include <benchmark/benchmark.h>

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/LoopT.hh>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>

#include <glm/geometric.hpp>

#include "contracts/meshes.h"
#include "modules/11_meshes/cases.h"
#include "recorder.h"

namespace gfxlab::meshes {
namespace {

using OpenMeshTriangles = OpenMesh::TriMesh_ArrayKernelT<>;

/// OpenMesh's triangle mesh with double-precision points, so that the Loop steps compare to 1e-15.
struct DoubleTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using OpenMeshDoubles = OpenMesh::TriMesh_ArrayKernelT<DoubleTraits>;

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

OpenMeshDoubles openmesh_doubles_of(const IndexedMesh& mesh) {
  OpenMeshDoubles m;
  std::vector<OpenMeshDoubles::VertexHandle> handles;
  for (const Vec3& p : mesh.positions) handles.push_back(m.add_vertex(OpenMeshDoubles::Point(p.x, p.y, p.z)));
  for (const std::vector<int>& f : mesh.faces) m.add_face(handles[f[0]], handles[f[1]], handles[f[2]]);
  return m;
}

void loop_bench(benchmark::State& state, int side) {
  const HalfEdgeMesh m = build_half_edge(grid_of(side));
  for (auto _ : state) benchmark::DoNotOptimize(loop_subdivide(m, LoopOptions{}));
}

void openmesh_loop_bench(benchmark::State& state, int side) {
  const OpenMeshDoubles start = openmesh_doubles_of(grid_of(side));
  OpenMesh::Subdivider::Uniform::LoopT<OpenMeshDoubles> loop;
  for (auto _ : state) {
    state.PauseTiming();
    OpenMeshDoubles m = start;
    loop.attach(m);
    state.ResumeTiming();
    loop(1);
    state.PauseTiming();
    loop.detach();
    state.ResumeTiming();
  }
}

/// The largest distance between our one Loop step of `mesh` and OpenMesh's: the old vertices by
/// number, each new vertex by the old pair it sits between (its two old neighbours in OpenMesh's).
double loop_difference(const IndexedMesh& mesh) {
  const HalfEdgeMesh half = build_half_edge(mesh);
  const IndexedMesh ours = loop_subdivide(half, LoopOptions{});
  OpenMeshDoubles theirs = openmesh_doubles_of(mesh);
  OpenMesh::Subdivider::Uniform::LoopT<OpenMeshDoubles> loop;
  loop.attach(theirs);
  loop(1);
  loop.detach();
  const int V = static_cast<int>(mesh.positions.size());
  const auto distance = [](const Vec3& p, const OpenMeshDoubles::Point& q) {
    return glm::length(p - Vec3(q[0], q[1], q[2]));
  };
  double worst = 0;
  for (int v = 0; v < V; ++v)
    worst = std::max(worst, distance(ours.positions[v], theirs.point(theirs.vertex_handle(v))));
  std::map<std::pair<int, int>, OpenMeshDoubles::Point> new_vertex;
  for (const auto v : theirs.vertices()) {
    if (v.idx() < V) continue;
    std::vector<int> old;
    for (auto it = theirs.cvv_iter(v); it.is_valid(); ++it)
      if (it->idx() < V) old.push_back(it->idx());
    if (old.size() == 2) new_vertex[std::minmax(old[0], old[1])] = theirs.point(v);
  }
  for (int e = 0; e < static_cast<int>(half.edges.size()); ++e) {
    const int h = half.edges[e].halfedge;
    const auto it = new_vertex.find(std::minmax(half.origin(h), half.destination(h)));
    worst = std::max(worst, it == new_vertex.end() ? 1e300 : distance(ours.positions[V + e], it->second));
  }
  return worst;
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
    benchmark::RegisterBenchmark(("loop/" + n).c_str(), loop_bench, side)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("openmesh_loop/" + n).c_str(), openmesh_loop_bench, side)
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
  std::printf(
      "\n| faces | Loop step ms | OpenMesh LoopT ms | ours / OpenMesh | largest vertex distance |\n"
      "| --- | --- | --- | --- | --- |\n");
  for (const int side : gfxlab::meshes::kSides) {
    const std::string n = gfxlab::meshes::faces_text(side);
    auto& t = recorder.times;
    if (!t.count("loop/" + n) || !t.count("openmesh_loop/" + n)) continue;
    std::printf("| %s | %.1f | %.1f | %.2f | %.2g |\n", n.c_str(), t["loop/" + n], t["openmesh_loop/" + n],
                t["loop/" + n] / t["openmesh_loop/" + n],
                gfxlab::meshes::loop_difference(gfxlab::meshes::grid_of(side)));
  }
  std::printf("icosphere(4), 5,120 faces, closed: largest vertex distance %.2g\n",
              gfxlab::meshes::loop_difference(gfxlab::meshes::icosphere(4)));
  benchmark::Shutdown();
  return 0;
}
