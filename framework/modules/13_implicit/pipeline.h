#pragma once
// Module 13's pipeline, the same for both versions up to the draw.
//  - Sphere tracing (method sphere_trace): one camera ray a pixel centre (the rule of module 09's
//    camera_ray, in double, from the near plane to where the ray leaves the scene's bounds or
//    reaches the far plane), marched by the student's 13.3 over the student's 13.2 tree, every
//    evaluation counted by the framework; a hit is shaded by module 05's lighting (the student's
//    shade_point on the CPU, lighting.glsl on GL) with the normal by 13.1's central differences,
//    each light dimmed by 13.3's soft shadow when `shadows` is on. The GL version does the same in
//    the framework's fragment shader with the student's implicit.glsl (13.5).
//  - Marching cubes (method marching_cubes): the tree sampled on the bounds by 13.4's sample_grid
//    at `resolution` points an axis, meshed by 13.4's marching_cubes, normals by 13.1's central
//    differences, drawn by the software pipeline (the student's 02-04) on the CPU and by GL's own
//    rasteriser on the GL version (the same mesh: the GL version does not extract it).
// Buffer views: the march's steps a pixel (both versions) and a slice of the field (CPU).

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "contracts/implicit.h"
#include "core/stage_log.h"
#include "image/image.h"
#include "module_api/parameters.h"
#include "modules/13_implicit/scene.h"
#include "scene/camera.h"
#include "scene/scene.h"

namespace gfxlab::implicit {

/// How the surface is found.
enum class Method { SphereTrace, MarchingCubes };

/// The module's parameters, read once.
struct ImplicitSettings {
  Method method = Method::SphereTrace;
  MarchSettings march;    ///< safety resolved: the `safety` parameter, or 1 / L for 0
  bool shadows = true;    ///< soft shadows (13.3)
  double shadow_k = 8;    ///< the penumbra's hardness
  int shadow_steps = 64;  ///< the shadow march's steps
  double shadow_t_min = 0.02;
  double gradient_h = 1e-4;  ///< central differences' step (13.1)
  int resolution = 48;       ///< marching cubes' samples an axis
  double slice = 0.5;        ///< the slice view's plane: this fraction of the bounds along z
};

/// The settings of `parameters` for `scene` (whose Lipschitz bound a safety of 0 takes).
ImplicitSettings implicit_settings(const ParameterValues& parameters, const ImplicitScene& scene);

/// The `operation` parameter's choices: "scene" (as the file says), then operation_names()' four,
/// each at its Operation's index.
const std::vector<std::string>& operation_choices();

/// A request's scene with the panel's edits of its tree, and its settings: `operation` (not
/// "scene") replaces the root's operation when the root is one; `smoothness` (> 0) sets every
/// smooth union's k (and a root made smooth_union takes it, or 0.2). Both versions and the ground
/// truth render this one scene. `edit` says what was changed (empty: nothing).
struct StagedScene {
  std::shared_ptr<const ImplicitScene> scene;
  ImplicitSettings settings;
  std::string edit;
};
StagedScene staged_scene(const Scene& scene, const ParameterValues& parameters);

/// The camera as rays see it (module 09's RayCamera, in double).
struct CameraFrame {
  Vec3 eye{0.0}, forward{0, 0, -1}, right{1, 0, 0}, up{0, 1, 0};
  bool orthographic = false;
  double tan_half_fov_y = 0.41421356, half_height = 1, near_plane = 0.1, far_plane = 100;
};

/// The frame of `camera`.
CameraFrame camera_frame(const Camera& camera);

/// The camera ray through window position (x, y) (module 09's camera_ray rule), its t range cut to
/// the far plane and to the box lo..hi: a ray that misses the box gets t_max < t_min.
Ray camera_ray(const CameraFrame& camera, double x, double y, int width, int height, const Vec3& lo,
               const Vec3& hi);

/// The student's tree as an Sdf that counts its evaluations in `count`.
Sdf counted_tree(const CsgTree& tree, std::uint64_t& count);

/// One march a pixel.
struct PixelMarches {
  int width = 0, height = 0;
  std::vector<MarchResult> results;    ///< bottom row first
  std::vector<std::uint32_t> counted;  ///< the evaluations the framework counted, a pixel
  std::uint64_t evaluations = 0;
  double ms = 0;
};

/// The student's sphere_trace (13.3) for every pixel centre.
PixelMarches march_pixels(const ImplicitScene& scene, const ImplicitSettings& settings, const Camera& camera,
                          int width, int height);

/// The CPU picture of the marches: hits shaded, misses left as the background.
void shade_marches_cpu(const Scene& scene, const ImplicitScene& implicit, const ImplicitSettings& settings,
                       const PixelMarches& marches, Framebuffer& framebuffer, StageLog& log);

/// The steps a pixel as a picture (the buffer view "steps"): 0 black, max_steps bright; a pixel at
/// the step limit magenta.
Image steps_picture(const std::vector<std::uint32_t>& steps, int width, int height, int max_steps,
                    const std::vector<MarchResult>* results = nullptr);

/// The slice z = lo.z + slice (hi.z - lo.z) of the student's tree over the bounds' x and y, as a
/// heat map (outside blue, inside orange, darker further from the surface) with iso-lines every
/// 1/10 of the bounds' height and the surface white (the buffer view "slice").
Image slice_picture(const ImplicitScene& scene, const ImplicitSettings& settings, int width, int height);

/// The student's 13.4 mesh of the scene at settings.resolution, with 13.1's normals (unit).
struct ExtractedMesh {
  TriangleMesh mesh;
  std::vector<Vec3> normals;
  double sample_ms = 0, extract_ms = 0;
};
ExtractedMesh extract_mesh(const ImplicitScene& scene, const ImplicitSettings& settings, StageLog& log);

/// The mesh drawn by the software pipeline, lit by the student's 05 shade_point.
void draw_mesh_cpu(const Scene& scene, const ImplicitScene& implicit, const ExtractedMesh& mesh,
                   Framebuffer& framebuffer, StageLog& log);

/// The method's names, the `method` parameter's choices.
inline const std::vector<std::string>& method_names() {
  static const std::vector<std::string> names = {"sphere_trace", "marching_cubes"};
  return names;
}

}  // namespace gfxlab::implicit
