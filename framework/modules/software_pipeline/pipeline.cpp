#include "modules/software_pipeline/pipeline.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "geometry/fixed_point.h"
#include "modules/03_barycentrics/pipeline.h"

namespace gfxlab::software {

namespace {

bool is_finite(const Vertex& v, int varying_count) {
  for (int k = 0; k < 4; ++k)
    if (!std::isfinite(v.clip[k])) return false;
  for (int i = 0; i < varying_count; ++i)
    for (int k = 0; k < 4; ++k)
      if (!std::isfinite(v.varyings[i][k])) return false;
  return true;
}

/// The varyings at a point with weights `b` (x, y, z) in the original triangle a, b, c.
Varyings blend(const glm::vec4& b, const Vertex& v0, const Vertex& v1, const Vertex& v2, int count) {
  Varyings out{};
  for (int i = 0; i < count; ++i) out[i] = b.x * v0.varyings[i] + b.y * v1.varyings[i] + b.z * v2.varyings[i];
  return out;
}

/// The window triangle's corners in the order setup_triangle put them (counter-clockwise).
RasterTriangle raster_triangle(const WindowTriangle& window, const std::array<Varyings, 3>& varyings,
                               const DrawSettings& settings, int width, int height) {
  triangles::FixedTriangle fixed;
  for (int i = 0; i < 3; ++i) {
    const glm::vec3& p = window.corners[i].position;
    fixed.corners[i] = to_fixed({p.x, p.y});
  }
  RasterTriangle r;
  r.setup = triangles::setup_triangle(fixed, width, height);  // 02.2
  r.front_facing = !r.setup.was_clockwise;
  r.source = window.source;
  r.interpolation = settings.interpolation;
  r.varying_count = settings.varying_count;
  const int order[3] = {0, r.setup.was_clockwise ? 2 : 1, r.setup.was_clockwise ? 1 : 2};
  for (int i = 0; i < 3; ++i) {
    const WindowVertex& corner = window.corners[order[i]];
    r.corners[i] = varyings[order[i]];
    r.depth[i] = corner.position.z;
    r.inv_w[i] = corner.inv_w;
  }
  return r;
}

bool culled(const RasterTriangle& r, Culling culling) {
  return (culling == Culling::Back && !r.front_facing) || (culling == Culling::Front && r.front_facing);
}

/// The interpolation weights for screen-space weights `lambda` (03.3 or as they are).
glm::dvec3 weights_for(const RasterTriangle& r, const glm::dvec3& lambda) {
  return r.interpolation == barycentrics::Interpolation::Perspective
             ? barycentrics::perspective_correct(lambda, r.inv_w)  // 03.3
             : lambda;
}

Varyings interpolate_all(const RasterTriangle& r, const glm::dvec3& weights) {
  Varyings out{};
  for (int i = 0; i < r.varying_count; ++i)
    out[i] = barycentrics::interpolate(weights, r.corners[0][i], r.corners[1][i], r.corners[2][i]);  // 03.2
  return out;
}

/// floor(a / b) and ceil(a / b) for b > 0, also for negative a (C++ division truncates towards zero).
std::int64_t floor_div(std::int64_t a, std::int64_t b) {
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}
std::int64_t ceil_div(std::int64_t a, std::int64_t b) {
  return -floor_div(-a, b);
}

/// The pixels of one row inside all three edges: k in [first, end] counted from the box's left
/// pixel, where `row` holds the edge values at that pixel and E_i + k per_pixel_i >= inside_from_i.
/// Computed rather than searched, so the box's pixels outside the triangle cost nothing; the
/// covered pixels (02.2's tie rule included) are exactly those the per-pixel edge test finds.
std::pair<std::int64_t, std::int64_t> covered_span(const triangles::TriangleSetup& s,
                                                   const std::array<std::int64_t, 3>& row,
                                                   const std::array<std::int64_t, 3>& per_pixel) {
  std::int64_t first = 0, end = s.box.x1 - s.box.x0;
  for (int i = 0; i < 3; ++i) {
    const std::int64_t need = s.inside_from[i] - row[i];
    if (per_pixel[i] > 0)
      first = std::max(first, ceil_div(need, per_pixel[i]));
    else if (per_pixel[i] < 0)
      end = std::min(end, floor_div(-need, -per_pixel[i]));
    else if (need > 0)
      end = -1;  // parallel to the row and outside it
  }
  return {first, end};
}

void rasterize(const RasterTriangle& r, const DrawSettings& settings, const FragmentShader& shade,
               Framebuffer& framebuffer, DrawStats& stats) {
  const triangles::TriangleSetup& s = r.setup;
  std::array<std::int64_t, 3> row = s.edge_at_box_origin, per_pixel{};
  for (int i = 0; i < 3; ++i) per_pixel[i] = kFixedOne * s.step_x[i];
  const bool shaded = framebuffer.has_color();  // a depth-only framebuffer: a depth pass
  Fragment fragment;
  fragment.front_facing = r.front_facing;
  fragment.triangle = r.source;
  fragment.raster = &r;
  for (int y = s.box.y0; y <= s.box.y1; ++y) {
    const auto [first, end] = covered_span(s, row, per_pixel);
    std::array<std::int64_t, 3> e{};
    for (int i = 0; i < 3; ++i) e[i] = row[i] + first * per_pixel[i];
    for (std::int64_t k = first; k <= end; ++k) {
      const int x = s.box.x0 + static_cast<int>(k);
      const glm::dvec3 lambda = barycentrics::barycentric_from_edges(e, s.twice_area);  // 03.1
      float incoming = 0;
      float* stored = nullptr;  // one access a fragment (the step-through's WriteLog counts them)
      bool passed = true;
      if (settings.depth_test) {
        const double z = lambda.x * r.depth.x + lambda.y * r.depth.y + lambda.z * r.depth.z;
        incoming = zbuffer::quantize_depth(static_cast<float>(z), settings.depth.format);  // 04.4
        stored = &framebuffer.depth->at(x, y);
        passed = zbuffer::depth_test(incoming, *stored, settings.depth.compare);  // 04.1
      }
      if (passed) {
        if (shaded) {
          fragment.x = x;
          fragment.y = y;
          fragment.depth = incoming;
          fragment.weights = weights_for(r, lambda);
          fragment.varyings = interpolate_all(r, fragment.weights);
          framebuffer.set_pixel(x, y, shade(fragment));
        }
        if (stored && settings.depth.write) *stored = incoming;
        ++stats.fragments;
      } else {
        ++stats.depth_failed;
      }
      for (int i = 0; i < 3; ++i) e[i] += per_pixel[i];
    }
    for (int i = 0; i < 3; ++i) row[i] += kFixedOne * s.step_y[i];
  }
}

std::string with_commas(std::size_t n) {
  std::string digits = std::to_string(n), out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

}  // namespace

std::array<std::int64_t, 3> RasterTriangle::edges_at(int x, int y) const {
  std::array<std::int64_t, 3> e{};
  const std::int64_t dx = x - setup.box.x0, dy = y - setup.box.y0;
  for (int i = 0; i < 3; ++i)
    e[i] = setup.edge_at_box_origin[i] + dx * kFixedOne * setup.step_x[i] + dy * kFixedOne * setup.step_y[i];
  return e;
}

Varyings RasterTriangle::varyings_at(int x, int y) const {
  const glm::dvec3 lambda = barycentrics::barycentric_from_edges(edges_at(x, y), setup.twice_area);
  return interpolate_all(*this, weights_for(*this, lambda));
}

std::string DrawStats::describe() const {
  std::string text =
      with_commas(triangles_in) + " triangles -> " + with_commas(window_triangles) + " window triangles";
  if (dropped_non_finite > 0) text += ", " + with_commas(dropped_non_finite) + " dropped (non-finite corner)";
  if (culled > 0) text += ", " + with_commas(culled) + " culled";
  text += ", " + with_commas(fragments) + " fragments shaded";
  if (depth_failed > 0) text += ", " + with_commas(depth_failed) + " failed the depth test";
  return text;
}

void draw(const std::vector<Vertex>& vertices, const std::vector<std::uint32_t>& indices,
          const PipelineViewport& viewport, const DrawSettings& settings, const FragmentShader& shade,
          Framebuffer& framebuffer, DrawStats* stats) {
  DrawStats local;
  DrawSettings s = settings;
  s.depth_test = settings.depth_test && framebuffer.depth.has_value();
  const int count = std::clamp(settings.varying_count, 0, kMaxVaryings);
  s.varying_count = count;
  std::vector<WindowTriangle> windows;
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    ++local.triangles_in;
    const Vertex& v0 = vertices.at(indices[t]);
    const Vertex& v1 = vertices.at(indices[t + 1]);
    const Vertex& v2 = vertices.at(indices[t + 2]);
    if (!is_finite(v0, count) || !is_finite(v1, count) || !is_finite(v2, count)) {
      ++local.dropped_non_finite;
      continue;
    }
    // Each corner carries its weights in the original triangle as its "colour": the clipper
    // interpolates them as it would any attribute, and the varyings follow from them.
    std::array<ClipVertex, 3> clip;
    const Vertex* corner[3] = {&v0, &v1, &v2};
    for (int i = 0; i < 3; ++i) {
      clip[i].position = corner[i]->clip;
      clip[i].color = Color(i == 0, i == 1, i == 2, 0);
      clip[i].uv = {0, 0};
    }
    windows.clear();
    barycentrics::window_triangles(clip, t / 3, viewport, s.interpolation, &barycentrics::clip_polygon,
                                   windows);  // 03.4
    for (const WindowTriangle& window : windows) {
      ++local.window_triangles;
      std::array<Varyings, 3> varyings;
      for (int i = 0; i < 3; ++i) varyings[i] = blend(window.corners[i].color, v0, v1, v2, count);
      const RasterTriangle r =
          raster_triangle(window, varyings, s, framebuffer.width(), framebuffer.height());
      if (r.setup.twice_area == 0 || r.setup.box.empty()) continue;
      if (culled(r, s.culling)) {
        ++local.culled;
        continue;
      }
      rasterize(r, s, shade, framebuffer, local);
    }
  }
  if (stats) {
    stats->triangles_in += local.triangles_in;
    stats->dropped_non_finite += local.dropped_non_finite;
    stats->window_triangles += local.window_triangles;
    stats->culled += local.culled;
    stats->fragments += local.fragments;
    stats->depth_failed += local.depth_failed;
  }
}

}  // namespace gfxlab::software
