// Module 03's references (truth.h): the framework's own clipper with the 03.4 contract and the exact
// image. Linked into the student's tools and the grader, never into the check runner.
#include "modules/03_barycentrics/truth.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "geometry/polygon_clip.h"

namespace gfxlab::barycentrics {

ClipPolygon reference_clip_polygon(const ClipPolygon& polygon, glm::vec4 plane) {
  return clip_to_plane(polygon, plane, CrossingRule::FromNearerCorner);
}

Image exact_image(const ClipScene& scene, int width, int height, Color background) {
  Image image(width, height, background);
  const PipelineViewport& vp = scene.viewport;
  const glm::dvec2 scale(vp.scale.x, vp.scale.y), translate(vp.translate.x, vp.translate.y);
  for (std::size_t t = 0; t < scene.triangle_count(); ++t) {
    const glm::dvec4* p = &scene.exact[3 * t];
    // The pixels to visit: the projected box when every corner is in front, else every pixel.
    int x0 = 0, y0 = 0, x1 = width - 1, y1 = height - 1;
    if (p[0].w > 0 && p[1].w > 0 && p[2].w > 0) {
      glm::dvec2 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
      for (int k = 0; k < 3; ++k) {
        const glm::dvec2 window = glm::dvec2(p[k].x, p[k].y) / p[k].w * scale + translate;
        lo = glm::min(lo, window);
        hi = glm::max(hi, window);
      }
      x0 = static_cast<int>(std::clamp(std::floor(lo.x - 0.5), -1.0, static_cast<double>(width)));
      y0 = static_cast<int>(std::clamp(std::floor(lo.y - 0.5), -1.0, static_cast<double>(height)));
      x1 = static_cast<int>(std::clamp(std::ceil(hi.x - 0.5), -1.0, static_cast<double>(width)));
      y1 = static_cast<int>(std::clamp(std::ceil(hi.y - 0.5), -1.0, static_cast<double>(height)));
      x0 = std::max(x0, 0), y0 = std::max(y0, 0), x1 = std::min(x1, width - 1), y1 = std::min(y1, height - 1);
    }
    const ClipVertex* v = &scene.vertices[3 * t];
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        // The pixel centre in pipeline NDC; a clip-space point P = sum b_i p_i projects onto it when
        // P.x - u P.w = 0 and P.y - v P.w = 0, so b is the cross product of those two rows.
        const double u = (x + 0.5 - translate.x) / scale.x, w_ndc = (y + 0.5 - translate.y) / scale.y;
        const glm::dvec3 rx(p[0].x - u * p[0].w, p[1].x - u * p[1].w, p[2].x - u * p[2].w);
        const glm::dvec3 ry(p[0].y - w_ndc * p[0].w, p[1].y - w_ndc * p[1].w, p[2].y - w_ndc * p[2].w);
        glm::dvec3 b = glm::cross(rx, ry);
        const double pw = b.x * p[0].w + b.y * p[1].w + b.z * p[2].w;
        if (!(pw != 0)) continue;  // edge-on, or the ray misses the triangle's plane in front
        if (pw < 0) b = -b;        // the point in front of the eye (P.w > 0)
        if (b.x < 0 || b.y < 0 || b.z < 0) continue;
        const double pz = b.x * p[0].z + b.y * p[1].z + b.z * p[2].z, w_sum = std::fabs(pw);
        if (pz < -w_sum || pz > w_sum) continue;  // outside near or far
        const glm::dvec3 weights = b / (b.x + b.y + b.z);
        image.at(x, y) = glm::vec4(weights.x * glm::dvec4(v[0].color) + weights.y * glm::dvec4(v[1].color) +
                                   weights.z * glm::dvec4(v[2].color));
      }
    }
  }
  return image;
}

}  // namespace gfxlab::barycentrics
