#pragma once
// Module 12's pipeline, the same for both versions up to the draw.
//  - Curves (a 2D scene): each curve flattened by the student's 12.2 (adaptive to `tolerance`
//    pixels, or uniform with edge_rate's count for it) into a polyline; beside it what the lecture
//    shows: the control polygon, de Casteljau's construction at `construction_t` (12.1's subdivide:
//    each round's points), the adaptive subdivision's tree (its leaves' control polygons, by 12.1's
//    subdivide and 12.2's flatness) and a point cloud (uniform in parameter, or by 12.6's arc
//    length). The CPU version draws every segment with module 01's DDA (the student's), the GL
//    version as GL lines; points are 3 x 3 pixel squares in both.
//  - Patches (a 3D scene): each patch tessellated by the student's 12.4 (uniform at `rate`, or
//    adaptive to `tolerance` scene units) with 12.3's normals, lit by module 05's lighting (the
//    student's shade_point on the CPU, lighting.glsl on the GL version). The GL version evaluates
//    the positions and normals itself: the student's bezier_patch.vert (12.5) over the (u, v) of the
//    same grid, one vertex a (u, v, patch).
// Nothing is remembered between renders: a sweep times every stage.

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "contracts/bezier.h"
#include "core/stage_log.h"
#include "image/image.h"
#include "module_api/parameters.h"
#include "modules/12_bezier/scene.h"
#include "scene/scene.h"

namespace gfxlab {
class GlSession;
}

namespace gfxlab::bezier {

/// How a curve is flattened and a patch tessellated.
enum class Method { Adaptive, Uniform };
/// Which point cloud is drawn on each curve.
enum class PointCloud { None, Parameter, ArcLength };

/// The module's parameters, read once.
struct BezierSettings {
  Method method = Method::Adaptive;
  double tolerance = 0.01;  ///< pixels (curves), scene units (patches)
  int segments = 0;         ///< uniform flattening's segments, 0: edge_rate(curve, tolerance)
  int rate = 0;             ///< uniform tessellation's rate, 0: each patch's largest edge_rate for tolerance
  bool control_polygon = true;
  double construction_t = -1;    ///< de Casteljau's construction drawn at this t (< 0: not drawn)
  int construction_rounds = -1;  ///< its first this many rounds (-1: every round, and C(t))
  bool tree = false;             ///< the adaptive subdivision's leaves drawn
  PointCloud points = PointCloud::None;
  int point_count = 24;
  int move_point = -1;  ///< the control point moved (the curves' in order, then the patches'), -1: none
  Vec3 move_by{0.0};    ///< by how much (pixels for a curve's, scene units for a patch's)
};

/// The settings of `parameters` (ModuleInfo's declarations).
BezierSettings bezier_settings(const ParameterValues& parameters);

/// A coloured segment in window coordinates (a 2D scene's drawing).
struct Segment {
  glm::vec2 a, b;
  glm::vec3 color;
};

/// What a 2D scene draws: segments, then point squares.
struct CurveDrawing {
  std::vector<Segment> segments;
  std::vector<glm::vec2> points;  ///< centres of 3 x 3 pixel squares
  std::vector<glm::vec3> point_colors;
  std::vector<std::vector<Vec3>> polylines;  ///< each curve's flattening (the sweep's error is theirs)
};

/// The uniform segment count of `control` for `settings` (settings.segments, or edge_rate's).
int uniform_segments(const ControlPolygon& control, const BezierSettings& settings);

/// The student's flattening of `control` by the settings' method (12.2).
std::vector<Vec3> flatten(const ControlPolygon& control, const BezierSettings& settings);

/// `scene` with settings.move_point moved by settings.move_by (the lecture's "drag a control
/// point", from the panel's sliders); `scene` itself when none is, or the number is past the last.
BezierScene with_point_moved(const BezierScene& scene, const BezierSettings& settings);

/// Where a 2D scene's window coordinates (its file's `size`) land in a framebuffer of another size:
/// scaled by the smaller of the two ratios and centred, so that a curve keeps its shape.
struct CurvePlacement {
  double scale = 1;
  Vec3 offset{0.0};
};

/// The placement of `scene`'s curves in a width x height framebuffer.
CurvePlacement curve_placement(const Scene& scene, int width, int height);

/// Every curve of `scene` as drawn (above), its control points placed first (the tolerance is in
/// the framebuffer's pixels); logs each stage.
CurveDrawing draw_curves(const BezierScene& scene, const BezierSettings& settings,
                         const CurvePlacement& placement, StageLog& log);

/// The uniform rate of `patch` for `settings` (settings.rate, or the largest edge_rate of its rows
/// and columns for the tolerance: the rate the adaptive tessellation gives its inner grid).
int uniform_rate(const Patch& patch, const BezierSettings& settings);

/// The student's tessellation of each patch (12.4 by the settings' method); a patch whose
/// tessellation is malformed (indices, sizes, non-finite values) is a warning in `log` and left out.
std::vector<PatchMesh> tessellate_patches(const BezierScene& scene, const BezierSettings& settings,
                                          StageLog& log);

/// The CPU version: `drawing`'s segments by the student's DDA (module 01), its points as squares.
void draw_curves_cpu(const CurveDrawing& drawing, Framebuffer& framebuffer);
/// The CPU version: the meshes through the software pipeline, lit by the student's 05 shade_point.
void draw_patches_cpu(const Scene& scene, const BezierScene& patches, const std::vector<PatchMesh>& meshes,
                      Framebuffer& framebuffer, StageLog& log);

/// The GL version of draw_curves_cpu: GL lines and two triangles a point square.
void draw_curves_gl(const CurveDrawing& drawing, int width, int height, GlSession& gl,
                    const std::string& module_folder, StageLog& log);
/// The GL version of draw_patches_cpu: the student's bezier_patch.vert (12.5) over each patch's
/// (u, v) (uniform: the framework's grid at uniform_rate; adaptive: the student's 12.4 mesh's), lit
/// by module 05's lighting.glsl (of `shading_folder`).
void draw_patches_gl(const Scene& scene, const BezierScene& patches, const BezierSettings& settings,
                     const std::vector<PatchMesh>& meshes, int width, int height, GlSession& gl,
                     const std::string& module_folder, const std::string& shading_folder, StageLog& log);

}  // namespace gfxlab::bezier
