// Module 04's framework side of the pipeline (see zbuffer_pipeline.h).
#include "modules/04_zbuffer/pipeline.h"

#include <cmath>
#include <optional>

#include <glm/gtc/matrix_transform.hpp>

#include "core/errors.h"
#include "geometry/polygon_clip.h"
#include "scene/objects.h"

namespace gfxlab::zbuffer {

namespace {

/// A window coordinate limit for the CPU's fixed-point setup: beyond about 2^21 pixels the 64-bit
/// edge functions of 02 could overflow, so triangles reaching further are cut by the guard band.
constexpr float kGuardBandPixels = 2097152.0f;

/// True when every corner is inside every plane (then clipping would return the triangle unchanged).
bool inside_all(const ClipPolygon& polygon, const std::vector<glm::vec4>& planes) {
  for (const ClipVertex& v : polygon)
    for (const glm::vec4& plane : planes)
      if (!(plane_distance(v, plane) >= 0)) return false;
  return true;
}

}  // namespace

DepthFormat depth_format_from_name(const std::string& name) {
  if (const std::optional<DepthFormat> format = parse_name(kDepthFormatNames, name)) return *format;
  throw UsageError("depth_format: \"" + name + "\" is not one of " + name_list(kDepthFormatNames, ", "));
}

DepthCompare depth_compare_from_name(const std::string& name, DepthFormat format) {
  const bool reversed = format == DepthFormat::ReversedFloat32;
  if (name == "nearer") return reversed ? DepthCompare::Greater : DepthCompare::Less;
  if (name == "nearer_or_equal") return reversed ? DepthCompare::GreaterEqual : DepthCompare::LessEqual;
  if (const std::optional<DepthCompare> compare = parse_name(kDepthCompareNames, name)) return *compare;
  throw UsageError("compare: \"" + name + "\" is not a depth comparison");
}

DepthSetup depth_setup(DepthFormat format, DepthCompare compare, bool write) {
  DepthSetup setup;
  setup.state = {format, compare, write};
  setup.reversed = format == DepthFormat::ReversedFloat32;
  if (setup.reversed) {
    setup.range = DepthRange::ZeroToOne;
    setup.near_plane = {0, 0, -1, 1};
    setup.far_plane = {0, 0, 1, 0};
  }
  return setup;
}

DepthSetup depth_setup(const ParameterValues& parameters) {
  const DepthFormat format = depth_format_from_name(parameters.text("depth_format"));
  DepthSetup setup = depth_setup(format, depth_compare_from_name(parameters.text("compare"), format),
                                 parameters.flag("depth_write"));
  setup.painter = parameters.text("method") == "painter";
  return setup;
}

PreparedScene prepare_scene(const Scene& scene, int width, int height, const DepthSetup& setup,
                            ClipFunction clip, StageLog& log,
                            const std::function<void(const WindowTriangle&)>& sink) {
  PreparedScene out;
  out.viewport = pipeline_viewport(width, height, setup.range);
  const Camera camera = scene_camera(scene);
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  const glm::mat4 view_projection =
      setup.reversed ? camera.reversed_view_projection(aspect) : camera.view_projection(aspect);
  out.view_projection = camera.exact_view_projection(static_cast<double>(aspect), setup.reversed);
  out.mesh = vertex_stage(*cached_scene_objects(scene), view_projection, out.viewport);

  // The guard band in pipeline clip space: |x| <= g w, |y| <= g w.
  const float gx = kGuardBandPixels / out.viewport.scale.x, gy = kGuardBandPixels / out.viewport.scale.y;
  const std::vector<glm::vec4> planes = {setup.near_plane, setup.far_plane, {1, 0, 0, gx},
                                         {-1, 0, 0, gx},   {0, 1, 0, gy},   {0, -1, 0, gy}};
  const std::size_t count = out.mesh.triangle_count();
  const bool streaming = static_cast<bool>(sink);
  if (!streaming) {
    out.drawable.reserve(out.mesh.indices.size());
    if (clip != nullptr) out.triangles.reserve(count);
  }
  const auto emit = [&](const WindowTriangle& window) {
    if (streaming)
      sink(window);
    else
      out.triangles.push_back(window);
  };
  ClipPolygon polygon(3);
  for (std::size_t t = 0; t < count; ++t) {
    bool finite = true;
    for (int k = 0; k < 3; ++k) {
      polygon[k] = out.mesh.vertices[out.mesh.indices[3 * t + k]];
      finite = finite && is_finite(polygon[k]);
    }
    if (!finite) {
      if (out.dropped < 5)
        log.warn(scene.file + ": triangle " + std::to_string(t) +
                 " skipped: a vertex is not a finite number after the vertex stage");
      ++out.dropped;
      continue;
    }
    if (!streaming)
      for (int k = 0; k < 3; ++k) out.drawable.push_back(out.mesh.indices[3 * t + k]);
    if (clip == nullptr) continue;
    WindowTriangle window;
    window.source = t;
    if (inside_all(polygon, planes)) {  // the common case: no clipping, no allocation
      for (int k = 0; k < 3; ++k) window.corners[k] = to_window(polygon[k], out.viewport);
      emit(window);
      continue;
    }
    ClipPolygon clipped = polygon;
    for (const glm::vec4& plane : planes) {
      if (clipped.size() < 3) break;
      clipped = clip(clipped, plane);
    }
    for (std::size_t k = 1; k + 1 < clipped.size(); ++k) {  // a fan around the first corner
      window.corners = {to_window(clipped[0], out.viewport), to_window(clipped[k], out.viewport),
                        to_window(clipped[k + 1], out.viewport)};
      emit(window);
    }
  }
  if (out.dropped > 5)
    log.warn(scene.file + ": " + std::to_string(out.dropped) + " triangles skipped in all");
  return out;
}

}  // namespace gfxlab::zbuffer
