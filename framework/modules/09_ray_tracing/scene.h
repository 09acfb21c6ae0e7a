#pragma once
// Module 09: the scene as the ray tracers see it, and the module's parameters.
//
// A scene's triangles are its `objects` (any shape or mesh file, in world space), and its
// `ray_tracing` section adds what only rays can draw exactly, and the sweep's generated meshes:
//
//   "ray_tracing": {
//     "spheres":   [ { "center": [x, y, z], "radius": r, "color": [r, g, b], "material": { ... } } ],
//     "planes":    [ { "point": [x, y, z], "normal": [x, y, z], "color": [r, g, b], "material": { ... } } ],
//     "generated": { "kind": "torus_knot" | "soup" | "icosphere", "center": [x, y, z], "size": s,
//                    "color": [r, g, b], "material": { ... } },
//     "epsilon": e }
//
// `material` is an object's (scene/lights.h: specular, shininess, reflectivity as the mirror's
// share). A generated mesh has the `triangles` parameter's count (an icosphere the nearest 20 4^k,
// a torus knot the nearest 2 m n). The epsilon of secondary rays
// defaults to 1e-4 times the scene's extent.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "contracts/ray_tracing.h"
#include "module_api/parameters.h"
#include "scene/camera.h"
#include "scene/scene.h"

namespace gfxlab::ray_tracing {

/// A surface's look.
struct RtMaterial {
  glm::vec3 kd{0.8f};
  glm::vec3 ks{0.0f};
  float shininess = 32.0f;
  float reflectivity = 0.0f;
};

struct RtSphere {
  glm::vec3 center{0.0f};
  float radius = 1.0f;
  int material = 0;
};

struct RtPlane {
  glm::vec3 point{0.0f};
  glm::vec3 normal{0.0f, 1.0f, 0.0f};  ///< unit
  int material = 0;
};

/// Everything the tracers need, in world space.
struct TracedScene {
  std::vector<Triangle> triangles;
  std::vector<std::array<glm::vec3, 3>> normals;  ///< per triangle corner, unit (the face's without)
  std::vector<int> triangle_material;             ///< per triangle, into materials
  std::vector<RtMaterial> materials;
  std::vector<RtSphere> spheres;
  std::vector<RtPlane> planes;
  std::vector<Light> lights;
  glm::vec3 background{0.0f};
  Camera camera;
  float epsilon = 1e-4f;  ///< secondary rays' offset or t_min
  Aabb bounds;            ///< of the triangles and spheres
  std::string generated;  ///< for --verbose: "torus knot, 10000 triangles", or empty
  std::string key;        ///< what it was made from (traced_scene's cache key), for the caches built on it
};

/// The scene's tracer view: its objects' triangles, the `ray_tracing` section and the lights, with
/// a generated mesh of about `generated_triangles` (clamped to [12, 4000000]). Remembered for the last few
/// scenes. Throws InputError naming the scene file and the JSON path (unknown keys, a radius <= 0, a
/// zero normal, an unknown generator, more spheres or planes than the GL version takes).
std::shared_ptr<const TracedScene> traced_scene(const Scene& scene, int generated_triangles);

/// The look-at camera as camera rays see it (validated; an orthographic camera's half height).
RayCamera ray_camera(const Camera& camera);

/// The acceleration structure the `accel` parameter picks.
enum class Accel { None = 0, BvhMedian = 1, BvhSah = 2, KdTreeSah = 3 };

/// "none", "bvh_median", "bvh_sah", "kdtree_sah".
const char* accel_name(Accel accel);

/// What the module's parameters ask for.
struct RayTracingSetup {
  Accel accel = Accel::BvhSah;
  bool watertight = true;
  int triangles = 1000;        ///< a generated mesh's triangle count
  bool checked_reads = false;  ///< GL: every buffer read bounds-checked (CHECKED_READS 1)
  TraceSettings trace;
  BvhSettings bvh;
  KdSettings kd;
};

/// The setup from the parameters accel, triangle_test, triangles, max_depth, guard, bins, max_leaf,
/// checked_reads.
RayTracingSetup ray_tracing_setup(const ParameterValues& parameters);

/// The most spheres and planes a scene may have (the GL version's uniform arrays).
inline constexpr int kMaxSpheres = 8;
inline constexpr int kMaxPlanes = 4;

}  // namespace gfxlab::ray_tracing
