// Module 09's BVH (the reference solution's build_bvh, bvh_closest_hit and bvh_any_hit) against
// Embree 3 (Debian's libembree-dev), both single-threaded, on the same triangles and the same rays,
// in one run: the performance anchor for the module's acceleration structures.
//
//   build/<impl>/<mesh>             the acceleration structure's build alone: reference build_bvh
//                                   over one box per triangle (the boxes made beforehand) | Embree's
//                                   rtcCommitScene of a new scene holding the committed triangle mesh
//   primary/<impl>/<mesh>/1280x720  the nearest hit of every camera ray (bvh_closest_hit, not
//                                   watertight: Moller-Trumbore | rtcIntersect1)
//   shadow/<impl>/<mesh>/1280x720   whether anything blocks the ray from each primary hit (the
//                                   reference's) to one point light (bvh_any_hit | rtcOccluded1)
//   impl: reference (BvhSettings{Sah, 16 bins, max_leaf 4, traversal_cost 1});
//         embree (device "threads=1", scene build quality RTC_BUILD_QUALITY_MEDIUM: Embree's
//         default, a binned SAH build as the reference's); embree_high (RTC_BUILD_QUALITY_HIGH:
//         adds spatial splits)
//   meshes: torus100k, torus1m (make_torus, 100k / 1M triangles, tilted 35 degrees towards the camera
//   and filling most of a 1280x720 view: about 79% of the camera rays hit)
// Camera rays go through the pixel centres as the contract's camera_ray says (perspective, unit
// directions, t_min = near / dot(direction, forward)), built here; a shadow ray starts at the hit
// point moved 1e-4 along the geometric normal's side that faces the light, with a unit direction and
// t_max its distance to the light. Each benchmark reports rays (or triangles) per second of wall time.
// Before its timings each tracer runs every ray once, untimed, and the summary counts the rays where
// Embree and the reference disagree on hit or miss (a few rays through shared edges may: the
// reference's test is not watertight, Embree's is).
//
// Run: build/bench/ray_bench [--benchmark_min_time=0.5] [--benchmark_filter=torus100k]
#include <benchmark/benchmark.h>
#include <embree3/rtcore.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "contracts/ray_tracing.h"
#include "recorder.h"
#include "scene/mesh.h"
#include "scene/shapes.h"

namespace gfxlab {
namespace {

namespace rt = ray_tracing;

constexpr int kWidth = 1280, kHeight = 720;
constexpr float kShadowOffset = 1e-4f;
const glm::vec3 kEye{0.0f, 0.0f, 1.9f};
const glm::vec3 kTarget{0.0f, 0.0f, 0.0f};
constexpr float kFovYDegrees = 50.0f, kNear = 0.1f;
const glm::vec3 kLight{3.0f, 1.0f,
                       0.5f};  ///< the point light, right of the torus: a quarter of the hits in shadow
const rt::BvhSettings kBvhSettings{rt::BvhSplit::Sah, 16, 4, 1.0f};

struct MeshCase {
  const char* name;
  int major, minor;  ///< torus segments: 2 major minor triangles
};
const MeshCase kTorus100k{"torus100k", 500, 100};
const MeshCase kTorus1m{"torus1m", 1000, 500};

// --- Embree -----------------------------------------------------------------------------------

struct EmbreeVariant {
  const char* name;
  RTCBuildQuality quality;
};
const EmbreeVariant kEmbree{"embree", RTC_BUILD_QUALITY_MEDIUM};
const EmbreeVariant kEmbreeHigh{"embree_high", RTC_BUILD_QUALITY_HIGH};

void embree_error(void*, RTCError code, const char* message) {
  std::fprintf(stderr, "ray_bench: Embree error %d: %s\n", static_cast<int>(code), message ? message : "");
  std::exit(1);
}

/// One Embree device for the process, single-threaded.
RTCDevice embree_device() {
  static RTCDevice device = [] {
    RTCDevice d = rtcNewDevice("threads=1");
    if (d == nullptr) {
      std::fprintf(stderr, "ray_bench: rtcNewDevice failed (error %d)\n",
                   static_cast<int>(rtcGetDeviceError(nullptr)));
      std::exit(1);
    }
    rtcSetDeviceErrorFunction(d, embree_error, nullptr);
    return d;
  }();
  return device;
}

/// The mesh as one committed Embree triangle geometry (its own copy of positions and indices).
RTCGeometry embree_geometry(const Mesh& mesh) {
  RTCGeometry geometry = rtcNewGeometry(embree_device(), RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* positions = static_cast<float*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.positions.size()));
  for (std::size_t i = 0; i < mesh.positions.size(); ++i)
    for (int k = 0; k < 3; ++k) positions[3 * i + static_cast<std::size_t>(k)] = mesh.positions[i][k];
  auto* indices = static_cast<std::uint32_t*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(std::uint32_t),
                              mesh.triangle_count()));
  std::copy(mesh.indices.begin(), mesh.indices.end(), indices);
  rtcCommitGeometry(geometry);
  return geometry;
}

/// A new scene holding `geometry` (not yet committed: rtcCommitScene builds its BVH).
RTCScene embree_scene(RTCGeometry geometry, RTCBuildQuality quality) {
  RTCScene scene = rtcNewScene(embree_device());
  rtcSetSceneBuildQuality(scene, quality);
  rtcAttachGeometry(scene, geometry);
  return scene;
}

RTCRay embree_ray(const rt::Ray& ray) {
  RTCRay r{};
  r.org_x = ray.origin.x;
  r.org_y = ray.origin.y;
  r.org_z = ray.origin.z;
  r.tnear = ray.t_min;
  r.dir_x = ray.direction.x;
  r.dir_y = ray.direction.y;
  r.dir_z = ray.direction.z;
  r.time = 0.0f;
  r.tfar = ray.t_max;
  r.mask = 0xFFFFFFFFu;
  r.id = 0;
  r.flags = 0;
  return r;
}

/// rtcIntersect1: the primitive hit (-1: none) and, in *t, its distance.
int embree_closest(RTCScene scene, const rt::Ray& ray, float* t) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit ray_hit{};
  ray_hit.ray = embree_ray(ray);
  ray_hit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  ray_hit.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene, &context, &ray_hit);
  *t = ray_hit.ray.tfar;
  return ray_hit.hit.geomID == RTC_INVALID_GEOMETRY_ID ? -1 : static_cast<int>(ray_hit.hit.primID);
}

/// rtcOccluded1: whether anything is hit (Embree sets tfar to -infinity then).
bool embree_occluded(RTCScene scene, const rt::Ray& ray) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay r = embree_ray(ray);
  rtcOccluded1(scene, &context, &r);
  return r.tfar < 0.0f;
}

// --- The workload: one mesh, its rays, the reference's BVH and Embree's scenes ------------------

/// How one Embree variant's answers compare with the reference's, every ray once.
struct Agreement {
  std::size_t primary_hits = 0, shadow_occluded = 0;  ///< Embree's
  std::size_t primary_disagree = 0;                   ///< hit by one, missed by the other
  std::size_t primitive_differs = 0;                  ///< both hit, different triangles
  std::size_t other_surface = 0;                      ///< both hit, |t_embree - t_ref| > 1e-3 t_ref
  float max_t_difference = 0.0f;                      ///< the largest |t_embree - t_ref| / t_ref of the rest
  std::size_t shadow_disagree = 0;                    ///< occluded for one, not for the other
};

struct Workload {
  const MeshCase* mesh_case = nullptr;
  Mesh mesh;  ///< world space: positions and indices
  std::vector<rt::Triangle> triangles;
  std::vector<rt::Aabb> boxes;
  rt::Bvh bvh;
  std::vector<rt::Ray> primary, shadow;
  std::vector<rt::Hit> primary_hits;  ///< the reference's
  std::vector<char> occluded;         ///< the reference's, one per shadow ray
  std::size_t reference_hits = 0, reference_occluded = 0;
  RTCGeometry geometry = nullptr;
  std::map<std::string, RTCScene> scenes;  ///< committed, by Embree variant
  std::map<std::string, Agreement> agreement;

  Workload() = default;
  Workload(const Workload&) = delete;
  Workload& operator=(const Workload&) = delete;
  ~Workload() {
    for (auto& [name, scene] : scenes) rtcReleaseScene(scene);
    if (geometry != nullptr) rtcReleaseGeometry(geometry);
  }
};

/// The perspective camera ray through window position (x, y), as rt::camera_ray specifies it.
rt::Ray pinhole_ray(float x, float y) {
  const glm::vec3 forward = glm::normalize(kTarget - kEye);
  const glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0.0f, 1.0f, 0.0f)));
  const glm::vec3 up = glm::cross(right, forward);
  const float tan_half = std::tan(glm::radians(kFovYDegrees) / 2.0f);
  const float aspect = static_cast<float>(kWidth) / static_cast<float>(kHeight);
  const float s = 2.0f * x / static_cast<float>(kWidth) - 1.0f,
              r = 2.0f * y / static_cast<float>(kHeight) - 1.0f;
  rt::Ray ray;
  ray.origin = kEye;
  ray.direction = glm::normalize(forward + s * aspect * tan_half * right + r * tan_half * up);
  ray.t_min = kNear / glm::dot(ray.direction, forward);
  ray.t_max = rt::kInfinity;
  return ray;
}

/// The shadow ray from the point `hit` found on `ray` towards the light.
rt::Ray shadow_ray(const rt::Triangle& triangle, const rt::Ray& ray, const rt::Hit& hit) {
  const glm::vec3 point = ray.origin + hit.t * ray.direction;
  glm::vec3 normal = glm::normalize(glm::cross(triangle.b - triangle.a, triangle.c - triangle.a));
  if (glm::dot(normal, kLight - point) < 0.0f) normal = -normal;
  rt::Ray shadow;
  shadow.origin = point + kShadowOffset * normal;
  const glm::vec3 to_light = kLight - shadow.origin;
  shadow.t_max = glm::length(to_light);
  shadow.direction = to_light / shadow.t_max;
  shadow.t_min = 0.0f;
  return shadow;
}

void make_workload(const MeshCase& mesh_case, Workload& w) {
  w.mesh_case = &mesh_case;
  const glm::mat4 model = glm::rotate(glm::mat4(1.0f), glm::radians(35.0f), glm::vec3(1.0f, 0.0f, 0.0f));
  w.mesh = transformed(make_torus(1.0f, 0.45f, mesh_case.major, mesh_case.minor), model);
  w.mesh.normals.clear();
  w.mesh.uvs.clear();
  for (std::size_t i = 0; i < w.mesh.indices.size(); i += 3) {
    const rt::Triangle t{w.mesh.positions[w.mesh.indices[i]], w.mesh.positions[w.mesh.indices[i + 1]],
                         w.mesh.positions[w.mesh.indices[i + 2]]};
    w.triangles.push_back(t);
    w.boxes.push_back(rt::enclose(rt::enclose(rt::enclose(rt::Aabb{}, t.a), t.b), t.c));
  }
  w.bvh = rt::build_bvh(w.boxes, kBvhSettings);
  w.primary.reserve(static_cast<std::size_t>(kWidth) * kHeight);
  for (int j = 0; j < kHeight; ++j)
    for (int i = 0; i < kWidth; ++i)
      w.primary.push_back(pinhole_ray(static_cast<float>(i) + 0.5f, static_cast<float>(j) + 0.5f));
  for (const rt::Ray& ray : w.primary) {
    const rt::Hit hit = rt::bvh_closest_hit(w.bvh, w.triangles, ray, false, nullptr);
    w.primary_hits.push_back(hit);
    if (!hit.found()) continue;
    ++w.reference_hits;
    w.shadow.push_back(shadow_ray(w.triangles[static_cast<std::size_t>(hit.primitive)], ray, hit));
  }
  for (const rt::Ray& ray : w.shadow) {
    const bool blocked = rt::bvh_any_hit(w.bvh, w.triangles, ray, false, nullptr);
    w.occluded.push_back(blocked ? 1 : 0);
    w.reference_occluded += blocked ? 1 : 0;
  }
  w.geometry = embree_geometry(w.mesh);
}

/// The workloads made so far, by mesh name.
std::map<std::string, std::unique_ptr<Workload>>& workloads() {
  static std::map<std::string, std::unique_ptr<Workload>> cache;
  return cache;
}

/// The workload of `mesh_case`, made on first use (untimed) and kept for the process.
Workload& workload(const MeshCase& mesh_case) {
  std::unique_ptr<Workload>& slot = workloads()[mesh_case.name];
  if (!slot) {
    slot = std::make_unique<Workload>();
    make_workload(mesh_case, *slot);
  }
  return *slot;
}

/// Embree's committed scene for `variant`, with its agreement with the reference counted once.
RTCScene scene_for(Workload& w, const EmbreeVariant& variant) {
  RTCScene& scene = w.scenes[variant.name];
  if (scene != nullptr) return scene;
  scene = embree_scene(w.geometry, variant.quality);
  rtcCommitScene(scene);
  Agreement a;
  for (std::size_t i = 0; i < w.primary.size(); ++i) {
    float t = 0.0f;
    const int primitive = embree_closest(scene, w.primary[i], &t);
    const rt::Hit& ref = w.primary_hits[i];
    a.primary_hits += primitive >= 0 ? 1 : 0;
    if ((primitive >= 0) != ref.found()) {
      ++a.primary_disagree;
    } else if (primitive >= 0) {
      a.primitive_differs += primitive != ref.primitive ? 1 : 0;
      const float difference = std::fabs(t - ref.t) / ref.t;
      if (difference > 1e-3f)
        ++a.other_surface;
      else
        a.max_t_difference = std::max(a.max_t_difference, difference);
    }
  }
  for (std::size_t i = 0; i < w.shadow.size(); ++i) {
    const bool blocked = embree_occluded(scene, w.shadow[i]);
    a.shadow_occluded += blocked ? 1 : 0;
    a.shadow_disagree += blocked != (w.occluded[i] != 0) ? 1 : 0;
  }
  w.agreement[variant.name] = a;
  return scene;
}

// --- The benchmarks ---------------------------------------------------------------------------

void count_rays(benchmark::State& state, std::size_t rays, std::size_t hits) {
  state.counters["rays"] = benchmark::Counter(
      static_cast<double>(rays) * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["hits"] = static_cast<double>(hits);
}

void build_reference(benchmark::State& state, const MeshCase* mesh_case) {
  const Workload& w = workload(*mesh_case);
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    rt::Bvh bvh = rt::build_bvh(w.boxes, kBvhSettings);
    const auto stop = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(bvh.nodes.data());
    state.SetIterationTime(std::chrono::duration<double>(stop - start).count());
  }
  state.counters["triangles"] =
      benchmark::Counter(static_cast<double>(w.triangles.size()) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
  state.counters["nodes"] = static_cast<double>(w.bvh.nodes.size());
}

void build_embree(benchmark::State& state, const MeshCase* mesh_case, const EmbreeVariant* variant) {
  Workload& w = workload(*mesh_case);
  for (auto _ : state) {
    RTCScene scene = embree_scene(w.geometry, variant->quality);
    const auto start = std::chrono::steady_clock::now();
    rtcCommitScene(scene);
    const auto stop = std::chrono::steady_clock::now();
    rtcReleaseScene(scene);
    state.SetIterationTime(std::chrono::duration<double>(stop - start).count());
  }
  state.counters["triangles"] =
      benchmark::Counter(static_cast<double>(w.triangles.size()) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
}

void primary_reference(benchmark::State& state, const MeshCase* mesh_case) {
  const Workload& w = workload(*mesh_case);
  std::size_t hits = 0;
  for (auto _ : state) {
    hits = 0;
    for (const rt::Ray& ray : w.primary)
      hits += rt::bvh_closest_hit(w.bvh, w.triangles, ray, false, nullptr).found() ? 1 : 0;
    benchmark::DoNotOptimize(hits);
  }
  count_rays(state, w.primary.size(), hits);
}

void primary_embree(benchmark::State& state, const MeshCase* mesh_case, const EmbreeVariant* variant) {
  Workload& w = workload(*mesh_case);
  RTCScene scene = scene_for(w, *variant);
  std::size_t hits = 0;
  for (auto _ : state) {
    hits = 0;
    float t = 0.0f;
    for (const rt::Ray& ray : w.primary) hits += embree_closest(scene, ray, &t) >= 0 ? 1 : 0;
    benchmark::DoNotOptimize(hits);
  }
  count_rays(state, w.primary.size(), hits);
}

void shadow_reference(benchmark::State& state, const MeshCase* mesh_case) {
  const Workload& w = workload(*mesh_case);
  std::size_t occluded = 0;
  for (auto _ : state) {
    occluded = 0;
    for (const rt::Ray& ray : w.shadow)
      occluded += rt::bvh_any_hit(w.bvh, w.triangles, ray, false, nullptr) ? 1 : 0;
    benchmark::DoNotOptimize(occluded);
  }
  count_rays(state, w.shadow.size(), occluded);
}

void shadow_embree(benchmark::State& state, const MeshCase* mesh_case, const EmbreeVariant* variant) {
  Workload& w = workload(*mesh_case);
  RTCScene scene = scene_for(w, *variant);
  std::size_t occluded = 0;
  for (auto _ : state) {
    occluded = 0;
    for (const rt::Ray& ray : w.shadow) occluded += embree_occluded(scene, ray) ? 1 : 0;
    benchmark::DoNotOptimize(occluded);
  }
  count_rays(state, w.shadow.size(), occluded);
}

const MeshCase* const kMeshes[] = {&kTorus100k, &kTorus1m};
const EmbreeVariant* const kVariants[] = {&kEmbree, &kEmbreeHigh};
constexpr const char* kRays = "/1280x720";  ///< kWidth x kHeight, in the benchmarks' names

void register_all() {
  for (const MeshCase* m : kMeshes) {
    const std::string name = m->name;
    benchmark::RegisterBenchmark(("build/reference/" + name).c_str(), build_reference, m)
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond);
    for (const EmbreeVariant* v : kVariants)
      benchmark::RegisterBenchmark(("build/" + std::string(v->name) + "/" + name).c_str(), build_embree, m, v)
          ->UseManualTime()
          ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("primary/reference/" + name + kRays).c_str(), primary_reference, m)
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond);
    for (const EmbreeVariant* v : kVariants)
      benchmark::RegisterBenchmark(("primary/" + std::string(v->name) + "/" + name + kRays).c_str(),
                                   primary_embree, m, v)
          ->UseRealTime()
          ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("shadow/reference/" + name + kRays).c_str(), shadow_reference, m)
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond);
    for (const EmbreeVariant* v : kVariants)
      benchmark::RegisterBenchmark(("shadow/" + std::string(v->name) + "/" + name + kRays).c_str(),
                                   shadow_embree, m, v)
          ->UseRealTime()
          ->Unit(benchmark::kMillisecond);
  }
}

/// The ratio table: rays per second and build time per million triangles, reference against each
/// Embree variant, and the rays where their answers differ.
void print_summary(const std::map<std::string, double>& times) {
  auto find = [&](const std::string& key) {  // ms; the Recorder keeps "/real_time" in the name
    auto it = times.find(key);
    if (it == times.end()) it = times.find(key + "/real_time");
    return it == times.end() ? -1.0 : it->second;
  };
  std::printf(
      "\nModule 09 reference against Embree %d.%d.%d (threads=1), same run. Rays per second of wall time\n",
      RTC_VERSION_MAJOR, RTC_VERSION_MINOR, RTC_VERSION_PATCH);
  std::printf(
      "(ref/embree < 1: Embree is faster); build time per 1M triangles (ref/embree > 1: Embree is "
      "faster).\n");
  for (const MeshCase* m : kMeshes) {
    const std::string mesh = m->name;
    const double tris = static_cast<double>(2LL * m->major * m->minor);
    const auto found = workloads().find(mesh);
    if (found == workloads().end()) continue;  // filtered out
    const Workload* w = found->second.get();
    const double primary_rays = static_cast<double>(w->primary.size());
    const double shadow_rays = static_cast<double>(w->shadow.size());
    std::printf(
        "  %s: %.0f triangles, %.0f camera rays (reference: %zu hit), %.0f shadow rays (reference: %zu "
        "occluded)\n",
        mesh.c_str(), tris, primary_rays, w->reference_hits, shadow_rays, w->reference_occluded);
    const double ref_primary = find("primary/reference/" + mesh + kRays),
                 ref_shadow = find("shadow/reference/" + mesh + kRays),
                 ref_build = find("build/reference/" + mesh);
    auto mrays = [](double rays, double ms) { return ms > 0 ? rays / (ms / 1000.0) / 1e6 : 0.0; };
    auto per_m = [&](double ms) { return ms > 0 ? ms / (tris / 1e6) : 0.0; };
    std::printf("    %-12s primary %7.3f Mrays/s  shadow %7.3f Mrays/s  build %8.1f ms per 1M triangles\n",
                "reference", mrays(primary_rays, ref_primary), mrays(shadow_rays, ref_shadow),
                per_m(ref_build));
    for (const EmbreeVariant* v : kVariants) {
      const std::string name = v->name;
      const double primary = find("primary/" + name + "/" + mesh + kRays),
                   shadow = find("shadow/" + name + "/" + mesh + kRays),
                   build = find("build/" + name + "/" + mesh);
      std::printf("    %-12s primary %7.3f Mrays/s  shadow %7.3f Mrays/s  build %8.1f ms per 1M triangles\n",
                  name.c_str(), mrays(primary_rays, primary), mrays(shadow_rays, shadow), per_m(build));
      auto ratio = [](double ref_ms, double embree_ms, bool rate) {
        if (ref_ms <= 0 || embree_ms <= 0) return 0.0;
        return rate ? embree_ms / ref_ms : ref_ms / embree_ms;
      };
      std::printf("    %-12s ref/%s: primary rays/s %.3f  shadow rays/s %.3f  build time %.2f\n", "",
                  name.c_str(), ratio(ref_primary, primary, true), ratio(ref_shadow, shadow, true),
                  ratio(ref_build, build, false));
      const auto it = w->agreement.find(name);
      if (it == w->agreement.end()) continue;
      const Agreement& a = it->second;
      std::printf(
          "    %-12s vs reference: primary hit/miss disagree on %zu of %.0f rays (Embree hit %zu); both hit "
          "but another "
          "triangle on %zu, of which another surface (t differs by > 0.1%%) on %zu; otherwise t within %.2g "
          "relative\n",
          "", a.primary_disagree, primary_rays, a.primary_hits, a.primitive_differs, a.other_surface,
          static_cast<double>(a.max_t_difference));
      std::printf(
          "    %-12s vs reference: shadow occluded/unoccluded disagree on %zu of %.0f rays (Embree occluded "
          "%zu)\n",
          "", a.shadow_disagree, shadow_rays, a.shadow_occluded);
    }
  }
}

}  // namespace
}  // namespace gfxlab

int main(int argc, char** argv) {
  gfxlab::register_all();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  gfxlab::bench::Recorder recorder;
  benchmark::RunSpecifiedBenchmarks(&recorder);
  gfxlab::print_summary(recorder.times);
  benchmark::Shutdown();
  return 0;
}
