#pragma once
// Module 04's framework side of the pipeline, shared by its CPU and GL versions, its ground truth and
// its tests: the depth configuration a request asks for, and the scene's objects taken through the
// vertex stage, near/far clipping and the viewport to window triangles.
//
//   objects --vertex_stage (standard or reversed projection)--> clip space
//     --drop triangles with a non-finite vertex (a warning names them)-->
//     --clip against near and far (and, for triangles reaching past about 2^21 pixels, the guard band)
//       with a ClipFunction (the student's 03.4 clip_polygon for renders)-->
//     --fan, to_window--> window triangles, each remembering its scene triangle (`source`)

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "contracts/zbuffer.h"
#include "core/enum_names.h"
#include "core/stage_log.h"
#include "geometry/pipeline.h"
#include "geometry/vertex_stage.h"
#include "module_api/parameters.h"
#include "scene/scene.h"

namespace gfxlab::zbuffer {

/// What the module's parameters ask for.
struct DepthSetup {
  DepthState state;       ///< format, comparison, write mask
  bool reversed = false;  ///< reversed Z: reversed projection, zero-to-one clip space
  DepthRange range = DepthRange::MinusOneToOne;
  glm::vec4 near_plane{0, 0, 1, 1};  ///< standard: z >= -w; reversed: z <= w, i.e. (0, 0, -1, 1)
  glm::vec4 far_plane{0, 0, -1, 1};  ///< standard: z <= w; reversed: z >= 0, i.e. (0, 0, 1, 0)
  bool painter = false;              ///< method=painter: sort back to front, no depth test
};

/// The depth format named `name` ("unorm16", "unorm24", "float32", "reversed_float32"); throws
/// UsageError otherwise.
DepthFormat depth_format_from_name(const std::string& name);

/// The comparisons' names (GL's without the GL_), the `compare` parameter's choices in order after
/// "nearer" and "nearer_or_equal".
inline constexpr EnumName<DepthCompare> kDepthCompareNames[] = {
    {DepthCompare::Less, "less"},       {DepthCompare::LessEqual, "less_equal"},
    {DepthCompare::Greater, "greater"}, {DepthCompare::GreaterEqual, "greater_equal"},
    {DepthCompare::Equal, "equal"},     {DepthCompare::NotEqual, "not_equal"},
    {DepthCompare::Always, "always"},   {DepthCompare::Never, "never"}};
static_assert(one_to_one(kDepthCompareNames));

/// The comparison named `name` (kDepthCompareNames); "nearer" is Less, or Greater for reversed Z, and
/// "nearer_or_equal" likewise. Throws UsageError for any other name.
DepthCompare depth_compare_from_name(const std::string& name, DepthFormat format);

/// The setup for a format and comparison (the clip planes and depth range follow from the format).
DepthSetup depth_setup(DepthFormat format, DepthCompare compare, bool write = true);

/// The setup the module's parameters (depth_format, compare, depth_write, method) ask for.
DepthSetup depth_setup(const ParameterValues& parameters);

/// A clipping function of the 03.4 contract (clip_polygon).
using ClipFunction = ClipPolygon (*)(const ClipPolygon&, glm::vec4);

/// The scene's geometry for one request.
struct PreparedScene {
  PipelineViewport viewport;
  glm::dmat4 view_projection{1.0};      ///< world -> clip space (framebuffer viewport), in double
  ClipMesh mesh;                        ///< every scene triangle in clip space (pipeline viewport), unclipped
  std::vector<std::uint32_t> drawable;  ///< the indices of the finite triangles (GL draws these)
  std::vector<WindowTriangle> triangles;  ///< clipped and fanned, in scene order; `source` = scene triangle
  std::size_t dropped = 0;                ///< triangles dropped for a non-finite vertex
};

/// Runs the pipeline above for a width x height image. The warnings for dropped triangles go to `log`
/// (at most a few named, then a count). With `clip` null only the vertex stage and the finite filter
/// run (`triangles` stays empty): what the GL version needs, since GL clips itself. With a `sink`
/// each window triangle goes to it as soon as it is made, instead of into `triangles` (and
/// `drawable` stays empty): the z-buffer draws a million-triangle mesh without storing it twice.
PreparedScene prepare_scene(const Scene& scene, int width, int height, const DepthSetup& setup,
                            ClipFunction clip, StageLog& log,
                            const std::function<void(const WindowTriangle&)>& sink = {});

}  // namespace gfxlab::zbuffer
