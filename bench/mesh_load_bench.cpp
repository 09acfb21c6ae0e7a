// Loading big OBJ meshes: gfxlab's load_obj (its checks that name the bad line, tinyobjloader's parse,
// one vertex per distinct corner, validation) against tinyobjloader's own parse of the same file, and
// what computing normals for a mesh without them adds (scene/normals.h).
//
//   load_obj/<mesh>            framework/scene/obj.h load_obj
//   tinyobj_parse/<mesh>       tinyobj::LoadObj on the file, triangulating (its parse alone)
//   compute_normals/<mesh>     angle-weighted normals for the loaded mesh
//   meshes: torus100k, torus1m (a torus of 100k / 1M triangles, positions and faces only, as the
//   Stanford bunny's OBJ comes), written once into the system's temporary folder.
//
// Then it prints each one's peak memory, measured in a child process of its own (the child's peak
// resident set from wait4) before the timings, and the ratio of the two loaders' times.
//
// Run: build/bench/mesh_load_bench [--benchmark_min_time=0.5]
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <tiny_obj_loader.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "recorder.h"
#include "scene/normals.h"
#include "scene/obj.h"

namespace gfxlab {
namespace {

namespace fs = std::filesystem;

struct MeshFile {
  const char* name;
  int major, minor;  ///< torus segments: 2 * major * minor triangles
};

const MeshFile kMeshes[] = {{"torus100k", 500, 100}, {"torus1m", 1000, 500}};

/// The torus as an OBJ of v and f lines only (written once; kept between runs).
fs::path mesh_path(const MeshFile& mesh) {
  const fs::path dir = fs::temp_directory_path() / "gfxlab_mesh_load_bench";
  const fs::path path = dir / (std::string(mesh.name) + ".obj");
  if (fs::exists(path)) return path;
  fs::create_directories(dir);
  const fs::path partial = dir / (std::string(mesh.name) + ".obj.partial");
  {
    std::ofstream out(partial);
    constexpr double kPi = 3.14159265358979323846;
    char line[96];
    for (int i = 0; i < mesh.major; ++i)
      for (int j = 0; j < mesh.minor; ++j) {
        const double u = 2 * kPi * i / mesh.major, v = 2 * kPi * j / mesh.minor;
        const double ring = 1.0 + 0.45 * std::cos(v);
        std::snprintf(line, sizeof line, "v %.6f %.6f %.6f\n", ring * std::cos(u), ring * std::sin(u),
                      0.45 * std::sin(v));
        out << line;
      }
    for (int i = 0; i < mesh.major; ++i)
      for (int j = 0; j < mesh.minor; ++j) {
        const int a = i * mesh.minor + j + 1, b = ((i + 1) % mesh.major) * mesh.minor + j + 1;
        const int c = ((i + 1) % mesh.major) * mesh.minor + (j + 1) % mesh.minor + 1;
        const int d = i * mesh.minor + (j + 1) % mesh.minor + 1;
        out << "f " << a << ' ' << b << ' ' << c << "\nf " << a << ' ' << c << ' ' << d << '\n';
      }
  }
  fs::rename(partial, path);
  return path;
}

/// tinyobjloader's parse of the file alone.
std::size_t tinyobj_parse(const fs::path& path) {
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warnings, errors;
  std::ifstream in(path);
  tinyobj::LoadObj(&attrib, &shapes, &materials, &warnings, &errors, &in, nullptr, true, false);
  return shapes.empty() ? 0 : shapes[0].mesh.indices.size() / 3;
}

std::size_t gfxlab_load(const fs::path& path) {
  return load_obj(path).triangle_count();
}

std::size_t load_and_compute_normals(const fs::path& path) {
  Mesh mesh = load_obj(path);
  compute_normals(mesh);
  return mesh.normals.size();
}

void load_obj_bench(benchmark::State& state, const MeshFile* mesh) {
  const fs::path path = mesh_path(*mesh);
  for (auto _ : state) benchmark::DoNotOptimize(gfxlab_load(path));
}

void tinyobj_bench(benchmark::State& state, const MeshFile* mesh) {
  const fs::path path = mesh_path(*mesh);
  for (auto _ : state) benchmark::DoNotOptimize(tinyobj_parse(path));
}

void normals_bench(benchmark::State& state, const MeshFile* mesh) {
  const Mesh loaded = load_obj(mesh_path(*mesh));
  for (auto _ : state) {
    Mesh copy = loaded;
    benchmark::DoNotOptimize(compute_normals(copy).degenerate_faces);
  }
}

/// Runs `work` once in a child process; its peak resident set in MiB (-1 when the child failed).
double peak_mib(const std::function<std::size_t()>& work) {
  const pid_t pid = fork();
  if (pid == 0) _exit(work() > 0 ? 0 : 1);
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return -1;
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // kilobytes on Linux
}

/// Each mesh's peak memory for each way of loading it, measured before the timings (while this
/// process is still small, so that a child's peak is its own work's); `empty` is a child doing nothing.
struct Peaks {
  double empty = 0;
  std::map<std::string, double> of;  ///< "load_obj/torus1m" -> MiB
};

Peaks measure_peaks() {
  Peaks peaks;
  peaks.empty = peak_mib([] { return std::size_t{1}; });
  for (const MeshFile& mesh : kMeshes) {
    const fs::path path = mesh_path(mesh);
    const std::string suffix = std::string("/") + mesh.name;
    peaks.of["load_obj" + suffix] = peak_mib([&] { return gfxlab_load(path); });
    peaks.of["tinyobj_parse" + suffix] = peak_mib([&] { return tinyobj_parse(path); });
    peaks.of["compute_normals" + suffix] = peak_mib([&] { return load_and_compute_normals(path); });
  }
  return peaks;
}

void print_summary(const std::map<std::string, double>& times, const Peaks& peaks) {
  std::printf(
      "\nOBJ loading, same run (ms; peak resident memory of a child process doing it once, MiB; a child\n"
      "doing nothing peaks at %.1f MiB)\n",
      peaks.empty);
  for (const MeshFile& mesh : kMeshes) {
    const std::string suffix = std::string("/") + mesh.name;
    const auto time = [&](const std::string& what) {
      const auto it = times.find(what + suffix);
      return it == times.end() ? -1.0 : it->second;
    };
    const auto peak = [&](const std::string& what) { return peaks.of.at(what + suffix); };
    const double ours = time("load_obj"), theirs = time("tinyobj_parse");
    std::printf(
        "  %-10s %5.1f MB: load_obj %7.1f ms (%6.1f MiB), tinyobj parse %7.1f ms (%6.1f MiB), ratio %.2f;"
        " computed normals +%.1f ms (load and normals %6.1f MiB)\n",
        mesh.name, static_cast<double>(fs::file_size(mesh_path(mesh))) / 1e6, ours, peak("load_obj"), theirs,
        peak("tinyobj_parse"), theirs > 0 ? ours / theirs : 0.0, time("compute_normals"),
        peak("compute_normals"));
  }
}

}  // namespace
}  // namespace gfxlab

int main(int argc, char** argv) {
  for (const gfxlab::MeshFile& mesh : gfxlab::kMeshes) {
    const std::string suffix = std::string("/") + mesh.name;
    benchmark::RegisterBenchmark(("load_obj" + suffix).c_str(), gfxlab::load_obj_bench, &mesh)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("tinyobj_parse" + suffix).c_str(), gfxlab::tinyobj_bench, &mesh)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("compute_normals" + suffix).c_str(), gfxlab::normals_bench, &mesh)
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::Initialize(&argc, argv);
  const gfxlab::Peaks peaks = gfxlab::measure_peaks();
  gfxlab::bench::Recorder recorder;
  benchmark::RunSpecifiedBenchmarks(&recorder);
  gfxlab::print_summary(recorder.times, peaks);
  benchmark::Shutdown();
  return 0;
}
