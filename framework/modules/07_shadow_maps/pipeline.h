#pragma once
// Module 07's framework side, shared by its CPU and GL versions, its ground truth, checks and tests:
// the parameters a request asks for, the shadow-casting lights with their frustums, and the CPU
// version's two passes.
//
//   scene --05's prepare_scene--> world positions, normals (05.5), kd; camera clip positions
//   per light with casts_shadows (at most kMaxShadowMaps):
//     bounds (every world vertex, +5%) --07.1 light_view_projection--> the light's frustum
//     CPU: --07.1 render_shadow_map (software::draw, 02-04)--> its shadow map
//     GL:  the framework's depth-only FBO pass (shadow_maps_gl.h) with the reference frustum
//   shaded pass, per fragment: --07.2-07.5 shadow_visibility--> each shadow-casting light's
//     intensity times its visibility --05.3 shade_point--> the colour (or the visibility as grey)

#include <string>
#include <vector>

#include "contracts/shadow_maps.h"
#include "core/enum_names.h"
#include "core/stage_log.h"
#include "image/image.h"
#include "module_api/parameters.h"
#include "modules/05_shading/pipeline.h"
#include "modules/07_shadow_maps/bounds.h"
#include "scene/scene.h"

namespace gfxlab::shadow_maps {

/// What the image shows: the shaded scene, or the first shadow-casting light's visibility as grey.
enum class View { Shaded, Visibility };

/// The views' names, the `view` parameter's choices in order.
inline constexpr EnumName<View> kViewNames[] = {{View::Shaded, "shaded"}, {View::Visibility, "visibility"}};
static_assert(one_to_one(kViewNames));

/// The bias modes' names, the `bias` parameter's choices in order.
inline constexpr EnumName<BiasMode> kBiasModeNames[] = {{BiasMode::None, "none"},
                                                        {BiasMode::Constant, "constant"},
                                                        {BiasMode::SlopeScaled, "slope_scaled"},
                                                        {BiasMode::NormalOffset, "normal_offset"}};
static_assert(one_to_one(kBiasModeNames));

/// What the module's parameters ask for.
struct ShadowSetup {
  ShadowSettings settings;
  int map_size = 1024;
  View view = View::Shaded;
};

/// "none", "constant", "slope_scaled", "normal_offset" (kBiasModeNames).
inline const char* bias_mode_name(BiasMode mode) {
  return name_of(kBiasModeNames, mode);
}

/// The setup from the parameters map_size, pcf_radius, bias, bias_amount, normal_offset_texels, view.
ShadowSetup shadow_setup(const ParameterValues& parameters);

/// The indices (into the scene's lights) of the lights with casts_shadows; throws InputError naming
/// the scene when there are more than kMaxShadowMaps.
std::vector<std::size_t> shadow_light_indices(const Scene& scene, const std::vector<Light>& lights);

/// The shadow casters of a prepared scene, each light's matrix the student's 07.1
/// light_view_projection (both versions: the check runner holds no reference), and with `cpu_map`
/// its map by the student's render_shadow_map (the CPU version; the GL version renders its own).
/// Logs the frustum and the map of each, or that no shadow pass was set up.
std::vector<ShadowCaster> shadow_casters(const shading::PreparedScene& prepared, int map_size, bool cpu_map,
                                         StageLog& log);

/// The CPU version: the shaded pass of `prepared` with `casters` into `framebuffer` (its depth
/// buffer is cleared here), calling the student's 07.2-07.5 and 05 and the 02-04 rasterizer.
void render_shadowed_cpu(const shading::PreparedScene& prepared, const std::vector<ShadowCaster>& casters,
                         const std::vector<std::size_t>& shadow_lights, const ShadowSetup& setup,
                         Framebuffer& framebuffer, StageLog& log);

/// The GL vertex data of one part: its vertices, 13 floats each (clip 4, world position 3, unit
/// world normal 3, kd 3), and its indices counted from the part's first vertex.
std::vector<float> gl_vertex_data(const shading::PreparedScene& prepared,
                                  const shading::PreparedObject& part);
std::vector<std::uint32_t> gl_indices(const shading::PreparedScene& prepared,
                                      const shading::PreparedObject& part);

}  // namespace gfxlab::shadow_maps
