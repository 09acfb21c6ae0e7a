#pragma once
// Module 05's framework side, shared by its CPU and GL versions, its ground truth, checks and tests:
// the parameters a request asks for, the scene's objects in world space with their clip positions,
// and the lights.
//
//   objects (uv_spheres re-tessellated by `tessellation`) --vertex_stage--> clip space (pipeline viewport)
//     and, per vertex: world position (model), world normal (05.5 normal_matrix), kd;
//     per triangle: the face normal of its object-space corners (05.5 face_normal) through the normal matrix
//   CPU: --flat / Gouraud / Phong (05.5) with 05.1-05.4's shade_point--> software::draw, back faces culled
//   GL:  un-indexed triangles (the last corner is the provoking vertex) through the student's
//        shading.vert / shading.frag, back faces culled

#include <cstdint>
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "contracts/shading.h"
#include "core/enum_names.h"
#include "core/stage_log.h"
#include "geometry/pipeline.h"
#include "geometry/vertex_stage.h"
#include "image/image.h"
#include "module_api/implementation.h"
#include "module_api/parameters.h"
#include "scene/objects.h"
#include "scene/scene.h"

namespace gfxlab {
class ShaderProgram;
}  // namespace gfxlab

namespace gfxlab::shading {

/// What the module's parameters ask for.
struct ShadingSetup {
  ShadingMode mode = ShadingMode::Phong;
  SpecularModel specular = SpecularModel::Phong;
  int tessellation = 0;  ///< uv_sphere slices (stacks = slices / 2); 0: as the scene says
};

/// The student's lighting model, lighting.glsl in module 05's student folder `shading_folder` (05's
/// ModuleInfo::folder(); 07 is handed it by its registry line): the prelude of every shader stage
/// that lights, 05's and 07's.
inline std::string lighting_model_file(const std::string& shading_folder) {
  return student_file(shading_folder, "lighting.glsl").string();
}

/// The shading modes' names, the `shading` parameter's choices in order.
inline constexpr EnumName<ShadingMode> kShadingModeNames[] = {
    {ShadingMode::Flat, "flat"}, {ShadingMode::Gouraud, "gouraud"}, {ShadingMode::Phong, "phong"}};
static_assert(one_to_one(kShadingModeNames));

/// The specular models' names, the `specular` parameter's choices in order.
inline constexpr EnumName<SpecularModel> kSpecularModelNames[] = {{SpecularModel::Phong, "phong"},
                                                                  {SpecularModel::BlinnPhong, "blinn_phong"}};
static_assert(one_to_one(kSpecularModelNames));

/// "flat", "gouraud", "phong" (kShadingModeNames).
inline const char* shading_mode_name(ShadingMode mode) {
  return name_of(kShadingModeNames, mode);
}
/// "phong", "blinn_phong" (kSpecularModelNames).
inline const char* specular_model_name(SpecularModel model) {
  return name_of(kSpecularModelNames, model);
}

/// The setup from the parameters `shading`, `specular` and `tessellation`.
ShadingSetup shading_setup(const ParameterValues& parameters);

/// The scene with every uv_sphere at `tessellation` slices and max(2, tessellation / 2) stacks;
/// the scene itself when tessellation is 0.
Scene tessellated(const Scene& scene, int tessellation);

/// The scene's lights; throws InputError naming the scene when it has more than kMaxLights.
std::vector<Light> checked_lights(const Scene& scene);

/// One object's range of the prepared geometry.
struct PreparedObject {
  const SceneObject* object = nullptr;
  glm::mat3 normal_matrix{1.0f};  ///< the student's 05.5
  std::uint32_t first_vertex = 0;
  std::size_t first_triangle = 0, triangle_count = 0;
  glm::vec3 ka{0}, ks{0};
  float shininess = 32;
  bool has_ambient = false;
};

/// The scene's geometry for one request, in both clip space (for the pipeline viewport) and world space.
struct PreparedScene {
  Scene scene;  ///< tessellated
  std::shared_ptr<const std::vector<SceneObject>> objects;
  PipelineViewport viewport;
  ClipMesh mesh;  ///< clip positions and kd of every vertex, indices of every triangle
  std::vector<glm::vec3> world_position;  ///< per vertex
  std::vector<glm::vec3> world_normal;  ///< per vertex: normal matrix * object normal (zero without normals)
  std::vector<glm::vec3> object_position;  ///< per vertex, object space
  std::vector<glm::vec3> object_normal;    ///< per vertex, object space (zero without normals)
  std::vector<PreparedObject> parts;
  std::vector<std::uint32_t> triangle_object;  ///< per triangle: its index in `parts`
  std::vector<Light> lights;
  glm::vec3 eye{0};
};

/// Runs the vertex stage above for a width x height image, each object's normals through the
/// student's 05.5 normal_matrix (the GL version's data needs only object space, and its face normals
/// are the student's 05.5 face_normal: the check runner holds no reference, module_api/ground_truth.h).
PreparedScene prepare_scene(const Scene& scene, int width, int height, int tessellation);

/// The surface at vertex `v` of part `p` with normal `normal` (world).
SurfacePoint surface_at(const PreparedScene& prepared, const PreparedObject& part, std::uint32_t v,
                        glm::vec3 normal);

/// The CPU version: draws `prepared` in `setup.mode` into `framebuffer` (its depth buffer is cleared
/// here), calling the student's 05.1-05.5 and the 02-04 rasterizer. Logs what ran.
void render_shaded_cpu(const PreparedScene& prepared, const ShadingSetup& setup, Framebuffer& framebuffer,
                       StageLog& log);

/// The normals buffer view, CPU version: the Phong path's interpolated world normal at each pixel
/// (05.5's normal matrix per object, made unit) as the colour n / 2 + 1/2, back faces culled and
/// depth-tested as the image is; black where nothing was drawn.
Image normals_picture_cpu(const PreparedScene& prepared, int width, int height);

/// The GL vertex data of one part: un-indexed, 16 floats a vertex (clip 4, object position 3, object
/// normal 3, object face normal 3, kd 3), the attributes of shading.h.
std::vector<float> gl_vertex_data(const PreparedScene& prepared, const PreparedObject& part);

/// Sets the light uniforms of shading.h (u_light_count, u_light_type[] ... u_light_outer_degrees[])
/// on `program`, which is in use. Module 07's shaders take the same ones.
void set_light_uniforms(const ShaderProgram& program, const std::vector<Light>& lights);

/// The 8-bit RGB difference of two images over the pixels where either is not the background (or
/// where `covered` says, as well): its mean, its largest value and the pixels counted.
struct CoveredDifference {
  double mean = 0;
  int max = 0;
  std::size_t pixels = 0;
};

/// covered_difference of `a` against `b` on `background`; `covered` (or null) adds pixels by index
/// y * width + x.
CoveredDifference covered_difference(const Color& background, const Image& a, const Image& b,
                                     const std::vector<bool>* covered);

}  // namespace gfxlab::shading
