#include "geometry/pipeline.h"

#include <cmath>

namespace gfxlab {

namespace {

int power_of_two_at_least(int n, int cap) {
  int p = 1;
  while (p < n && p < cap) p *= 2;
  return p;
}

bool finite(glm::vec4 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}

}  // namespace

PipelineViewport pipeline_viewport(int width, int height, DepthRange range, int max_size) {
  PipelineViewport vp;
  vp.width = power_of_two_at_least(4 * width, max_size);
  vp.height = power_of_two_at_least(4 * height, max_size);
  vp.x = -vp.width / 4;
  vp.y = -vp.height / 4;
  const float half_w = static_cast<float>(vp.width) / 2, half_h = static_cast<float>(vp.height) / 2;
  const bool zero_to_one = range == DepthRange::ZeroToOne;
  vp.scale = {half_w, half_h, zero_to_one ? 1.0f : 0.5f};
  vp.translate = {static_cast<float>(vp.x) + half_w, static_cast<float>(vp.y) + half_h,
                  zero_to_one ? 0.0f : 0.5f};
  // x_window = (x/w + 1) width / 2 must equal (x'/w) half_w + translate.x, so
  // x' = x (width / vp.width) + w (width / vp.width - translate.x / half_w).
  vp.clip_scale = {static_cast<float>(width) / static_cast<float>(vp.width),
                   static_cast<float>(height) / static_cast<float>(vp.height)};
  vp.clip_offset = {vp.clip_scale.x - vp.translate.x / half_w, vp.clip_scale.y - vp.translate.y / half_h};
  return vp;
}

glm::vec4 to_pipeline_clip(glm::vec4 clip, const PipelineViewport& viewport) {
  return {clip.x * viewport.clip_scale.x + clip.w * viewport.clip_offset.x,
          clip.y * viewport.clip_scale.y + clip.w * viewport.clip_offset.y, clip.z, clip.w};
}

glm::vec4 window_to_pipeline_clip(glm::vec2 window, float z_ndc, const PipelineViewport& viewport) {
  return {(window.x - viewport.translate.x) / viewport.scale.x,
          (window.y - viewport.translate.y) / viewport.scale.y, z_ndc, 1.0f};
}

WindowVertex to_window(const ClipVertex& v, const PipelineViewport& viewport) {
  WindowVertex out;
  out.inv_w = 1.0f / v.position.w;
  for (int i = 0; i < 3; ++i)
    out.position[i] = (v.position[i] * out.inv_w) * viewport.scale[i] + viewport.translate[i];
  out.color = v.color;
  out.uv = v.uv;
  return out;
}

bool is_finite(const ClipVertex& v) {
  return finite(v.position) && finite(v.color) && std::isfinite(v.uv.x) && std::isfinite(v.uv.y);
}

}  // namespace gfxlab
