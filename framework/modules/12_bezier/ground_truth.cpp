// Module 12's ground truth (module_api/ground_truth.h): the curves flattened and the patches
// tessellated by the references (truth.h) far past any tolerance a sweep asks for, and each
// version's geometric error against the exact curves and surfaces:
//  - curves: the largest distance from each exact curve to the version's polyline (pixels), and its
//    segments;
//  - patches: the tessellation's largest distance from the exact surface, at each triangle's centre
//    (its corners' mean, against the nearest point of the patch: truth.h distance_to_patch, so a
//    collapsed edge's parameters do not count), the largest angle between a vertex's
//    normal and the exact one, and its triangles; for the GL version also what its
//    bezier_patch.vert computed at each vertex against the exact point and normal there.
// The sweep's error is the geometric one ("geometric_error_max"), not a picture's.
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "module_api/ground_truth.h"
#include "module_api/module.h"
#include "modules/12_bezier/gl.h"
#include "modules/12_bezier/pipeline.h"
#include "modules/12_bezier/truth.h"

namespace gfxlab {

namespace {

using namespace bezier;

double angle_degrees(const Vec3& a, const Vec3& b) {
  const double la = glm::length(a), lb = glm::length(b);
  if (!(la > 0) || !(lb > 0)) return la == lb ? 0.0 : 180.0;
  return glm::degrees(std::acos(std::clamp(glm::dot(a, b) / (la * lb), -1.0, 1.0)));
}

struct PatchErrors {
  double position = 0, normal = 0;
};

PatchErrors mesh_errors(const Patch& patch, const PatchMesh& mesh) {
  PatchErrors e;
  for (const std::array<int, 3>& t : mesh.triangles) {
    const Vec3 centre = (mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3.0;
    const Vec2 uv = (mesh.uvs[t[0]] + mesh.uvs[t[1]] + mesh.uvs[t[2]]) / 3.0;
    e.position = std::max(e.position, distance_to_patch(patch, centre, uv));
  }
  for (std::size_t v = 0; v < mesh.uvs.size(); ++v)
    e.normal = std::max(
        e.normal,
        angle_degrees(mesh.normals[v], reference_patch_frame(patch, mesh.uvs[v].x, mesh.uvs[v].y).normal));
  return e;
}

class BezierTruth final : public GroundTruth {
 public:
  explicit BezierTruth(const ModuleName& name) : folder_(name.folder()) {}

  /// The CPU picture of the references' geometry: curves flattened to 1/1000 pixel, patches at rate 64.
  std::optional<Image> image(const RenderRequest& request) const override {
    const std::shared_ptr<const BezierScene> scene = std::make_shared<const BezierScene>(
        with_point_moved(*bezier_scene(request.scene), bezier_settings(request.parameters)));
    Framebuffer framebuffer(request.width, request.height, !scene->patches.empty(), request.scene.background);
    BezierSettings settings = bezier_settings(request.parameters);
    if (!scene->patches.empty()) {
      std::vector<PatchMesh> meshes;
      for (const Patch& p : scene->patches) meshes.push_back(reference_uniform(p, 64));
      StageLog log;
      draw_patches_cpu(request.scene, *scene, meshes, framebuffer, log);
    }
    if (!scene->curves.empty()) {
      CurveDrawing drawing;
      const CurvePlacement placement = curve_placement(request.scene, request.width, request.height);
      for (const SceneCurve& c : scene->curves) {
        ControlPolygon placed = c.control;
        for (Vec3& q : placed) q = placement.scale * q + placement.offset;
        const std::vector<Vec3> line = reference_flatten_adaptive(placed, 1e-3).points;
        for (std::size_t i = 0; i + 1 < line.size(); ++i)
          drawing.segments.push_back({glm::vec2(line[i]), glm::vec2(line[i + 1]), c.color});
      }
      draw_curves_cpu(drawing, framebuffer);
    }
    (void)settings;
    return framebuffer.color;
  }

  std::vector<Metric> details(const RenderRequest& request, const Image& image, const Image& truth,
                              GlSession* gl) const override {
    (void)image, (void)truth;
    const BezierSettings settings = bezier_settings(request.parameters);
    const std::shared_ptr<const BezierScene> scene = std::make_shared<const BezierScene>(
        with_point_moved(*bezier_scene(request.scene), bezier_settings(request.parameters)));
    std::vector<Metric> out;
    if (!scene->curves.empty()) {
      double worst = 0;
      std::size_t segments = 0;
      const CurvePlacement placement = curve_placement(request.scene, request.width, request.height);
      for (const SceneCurve& c : scene->curves) {
        ControlPolygon placed = c.control;
        for (Vec3& q : placed) q = placement.scale * q + placement.offset;
        const std::vector<Vec3> line = flatten(placed, settings);
        worst = std::max(worst, curve_to_polyline_distance(placed, line));
        segments += line.empty() ? 0 : line.size() - 1;
      }
      out.push_back({"geometric_error_max", worst, "px (curve to polyline)"});
      out.push_back({"segments", static_cast<double>(segments), "segments"});
      return out;
    }
    StageLog log;
    const std::vector<PatchMesh> meshes = tessellate_patches(*scene, settings, log);
    PatchErrors worst;
    std::size_t triangles = 0;
    for (std::size_t p = 0; p < meshes.size(); ++p) {
      const PatchErrors e = mesh_errors(scene->patches[p], meshes[p]);
      worst.position = std::max(worst.position, e.position);
      worst.normal = std::max(worst.normal, e.normal);
      triangles += meshes[p].triangles.size();
    }
    out.push_back({"geometric_error_max", worst.position, "scene units (surface to triangles)"});
    out.push_back({"normal_error_max", worst.normal, "degrees"});
    out.push_back({"triangles", static_cast<double>(triangles), "triangles"});
    if (gl) {
      const GpuPatches gpu = gpu_patches(scene->patches);
      const GpuGrid grid = grid_of_meshes(gpu, meshes);
      const GpuFrames frames = evaluate_patches_gl(gpu, grid, *gl, folder_);
      double position = 0, normal = 0;
      std::size_t k = 0;
      for (std::size_t p = 0; p < meshes.size(); ++p) {
        if (gpu.slot[p] < 0) continue;
        for (const Vec2& uv : meshes[p].uvs) {
          if (k >= frames.positions.size()) break;
          const PatchFrame exact = reference_patch_frame(scene->patches[p], uv.x, uv.y);
          position = std::max(position, glm::length(Vec3(frames.positions[k]) - exact.position));
          normal = std::max(normal, angle_degrees(Vec3(frames.normals[k]), exact.normal));
          ++k;
        }
      }
      out.push_back({"gl_vertex_position_error_max", position, "scene units"});
      out.push_back({"gl_vertex_normal_error_max", normal, "degrees"});
    }
    return out;
  }

  std::string sweep_error() const override { return "geometric_error_max"; }

 private:
  std::string folder_;
};

}  // namespace

std::unique_ptr<GroundTruth> make_bezier_truth(const ModuleName& name) {
  return std::make_unique<BezierTruth>(name);
}

}  // namespace gfxlab
