// Module 04's ground truth and tie rule (see zbuffer_truth.h).
#include "modules/04_zbuffer/truth.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "geometry/fixed_point.h"
#include "geometry/polygon_clip.h"
#include "scene/objects.h"

namespace gfxlab::zbuffer {

ClipPolygon reference_clip_polygon(const ClipPolygon& polygon, glm::vec4 plane) {
  return clip_to_plane(polygon, plane, CrossingRule::FromFirstCorner);
}

namespace {

/// The vector N with N . v = det[a; b; c; v] for every v (so N . a = N . b = N . c = 0).
glm::dvec4 plane_through(const glm::dvec4& a, const glm::dvec4& b, const glm::dvec4& c) {
  glm::dvec4 n;
  for (int j = 0; j < 4; ++j) {
    glm::dmat3 minor;
    for (int col = 0, k = 0; col < 4; ++col) {
      if (col == j) continue;
      minor[k] = glm::dvec3(a[col], b[col], c[col]);  // column k of the minor
      ++k;
    }
    n[j] = ((3 + j) % 2 == 0 ? 1.0 : -1.0) * glm::determinant(minor);
  }
  return n;
}

/// The scene triangles' corners in clip space for the pipeline viewport, in double.
std::vector<glm::dvec4> double_clip_vertices(const Scene& scene, const PreparedScene& prepared) {
  std::vector<glm::dvec4> out;
  out.reserve(prepared.mesh.vertices.size());
  const PipelineViewport& vp = prepared.viewport;
  for (const SceneObject& object : *cached_scene_objects(scene)) {
    const glm::dmat4 mvp = prepared.view_projection * glm::dmat4(object.model);
    for (const glm::vec3& p : object.mesh.positions) {
      const glm::dvec4 c = mvp * glm::dvec4(glm::dvec3(p), 1.0);
      out.push_back({c.x * vp.clip_scale.x + c.w * vp.clip_offset.x,
                     c.y * vp.clip_scale.y + c.w * vp.clip_offset.y, c.z, c.w});
    }
  }
  return out;
}

/// What the truth remembers of the front two candidates at a pixel.
struct Candidates {
  double key[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  double depth[2] = {0, 0};        ///< the CPU's depth: screen-space, from the snapped corners
  double float_depth[2] = {0, 0};  ///< GL's: the plane through the unsnapped float corners
  double error[2] = {0, 0};        ///< its interpolation error bound
  std::int64_t source = -1;
  Color color{0};
};

bool owns_ties(FixedPoint a, FixedPoint b) {
  return b.y < a.y || (b.y == a.y && b.x > a.x);
}

std::int64_t edge(FixedPoint a, FixedPoint b, FixedPoint p) {
  return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

std::int64_t pixel_of(std::int64_t v) {
  const std::int64_t a = v + kFixedOne / 2;
  return a >= 0 ? a / kFixedOne : -((-a + kFixedOne - 1) / kFixedOne);
}

}  // namespace

double depth_step(DepthFormat format, double z) {
  switch (format) {
    case DepthFormat::Unorm16:
      return 1.0 / 65535.0;
    case DepthFormat::Unorm24:
      return 1.0 / 16777215.0;
    case DepthFormat::Float32:
    case DepthFormat::ReversedFloat32: {
      const float f = static_cast<float>(std::fabs(z));
      return static_cast<double>(std::nextafter(f, std::numeric_limits<float>::infinity()) - f);
    }
  }
  return 0;
}

TrueVisibility true_visibility(const Scene& scene, int width, int height, const DepthSetup& setup) {
  StageLog quiet;
  const PreparedScene prepared = prepare_scene(scene, width, height, setup, reference_clip_polygon, quiet);
  const std::vector<glm::dvec4> clip = double_clip_vertices(scene, prepared);
  const PipelineViewport& vp = prepared.viewport;

  std::vector<Candidates> pixels(static_cast<std::size_t>(width) * height);
  const double sign = setup.reversed ? -1.0 : 1.0;  // key = sign * z_ndc: smaller is nearer
  for (const WindowTriangle& t : prepared.triangles) {
    const std::size_t s = t.source;
    const glm::dvec4 n =
        plane_through(clip[prepared.mesh.indices[3 * s]], clip[prepared.mesh.indices[3 * s + 1]],
                      clip[prepared.mesh.indices[3 * s + 2]]);
    if (!(n.z != 0) || !std::isfinite(n.z)) continue;  // seen edge-on: covers nothing

    FixedPoint c[3];
    for (int k = 0; k < 3; ++k) c[k] = to_fixed({t.corners[k].position.x, t.corners[k].position.y});
    std::int64_t area = edge(c[0], c[1], c[2]);
    int order[3] = {0, 1, 2};
    if (area < 0) std::swap(order[1], order[2]), area = -area;
    if (area == 0) continue;
    const FixedPoint p0 = c[order[0]], p1 = c[order[1]], p2 = c[order[2]];
    const FixedPoint from[3] = {p1, p2, p0}, to[3] = {p2, p0, p1};  // edge i opposite corner i
    const std::int64_t min_x = std::min({p0.x, p1.x, p2.x}), max_x = std::max({p0.x, p1.x, p2.x});
    const std::int64_t min_y = std::min({p0.y, p1.y, p2.y}), max_y = std::max({p0.y, p1.y, p2.y});
    const int x0 = static_cast<int>(std::max<std::int64_t>(0, pixel_of(min_x)));
    const int x1 = static_cast<int>(std::min<std::int64_t>(width - 1, pixel_of(max_x)));
    const int y0 = static_cast<int>(std::max<std::int64_t>(0, pixel_of(min_y)));
    const int y1 = static_cast<int>(std::min<std::int64_t>(height - 1, pixel_of(max_y)));

    const WindowVertex* v[3] = {&t.corners[order[0]], &t.corners[order[1]], &t.corners[order[2]]};
    const glm::dvec3 z(v[0]->position.z, v[1]->position.z, v[2]->position.z);
    // dz/dx and dz/dy of the screen-space depth plane (per pixel).
    const glm::dvec2 q0 = to_window(p0), q1 = to_window(p1), q2 = to_window(p2);
    const double det = (q1.x - q0.x) * (q2.y - q0.y) - (q2.x - q0.x) * (q1.y - q0.y);
    const double dzdx = ((z[1] - z[0]) * (q2.y - q0.y) - (z[2] - z[0]) * (q1.y - q0.y)) / det;
    const double dzdy = ((z[2] - z[0]) * (q1.x - q0.x) - (z[1] - z[0]) * (q2.x - q0.x)) / det;
    // llvmpipe sets up its attribute planes from the float corners, not the snapped ones.
    const glm::dvec2 f0(v[0]->position.x, v[0]->position.y), f1(v[1]->position.x, v[1]->position.y),
        f2(v[2]->position.x, v[2]->position.y);
    const double det_f = (f1.x - f0.x) * (f2.y - f0.y) - (f2.x - f0.x) * (f1.y - f0.y);
    const double dzdx_f =
        det_f != 0 ? ((z[1] - z[0]) * (f2.y - f0.y) - (z[2] - z[0]) * (f1.y - f0.y)) / det_f : 0;
    const double dzdy_f =
        det_f != 0 ? ((z[2] - z[0]) * (f1.x - f0.x) - (z[1] - z[0]) * (f2.x - f0.x)) / det_f : 0;
    const double error = std::ldexp(std::max({std::fabs(z[0]), std::fabs(z[1]), std::fabs(z[2])}) +
                                        std::fabs(dzdx) * width + std::fabs(dzdy) * height,
                                    -23);

    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const FixedPoint p = pixel_centre(x, y);
        std::int64_t e[3];
        bool inside = true;
        for (int i = 0; i < 3 && inside; ++i) {
          e[i] = edge(from[i], to[i], p);
          inside = e[i] > 0 || (e[i] == 0 && owns_ties(from[i], to[i]));
        }
        if (!inside) continue;
        const double nx = (x + 0.5 - vp.translate.x) / vp.scale.x,
                     ny = (y + 0.5 - vp.translate.y) / vp.scale.y;
        const double key = sign * -(n.x * nx + n.y * ny + n.w) / n.z;
        const glm::dvec3 l =
            glm::dvec3(static_cast<double>(e[0]), static_cast<double>(e[1]), static_cast<double>(e[2])) /
            static_cast<double>(area);
        const double depth = glm::dot(l, z);
        const double float_depth = z[0] + dzdx_f * (x + 0.5 - f0.x) + dzdy_f * (y + 0.5 - f0.y);
        Candidates& px = pixels[static_cast<std::size_t>(y) * width + x];
        if (key < px.key[0]) {
          px.key[1] = px.key[0], px.depth[1] = px.depth[0], px.error[1] = px.error[0];
          px.float_depth[1] = px.float_depth[0];
          px.key[0] = key, px.depth[0] = depth, px.error[0] = error, px.float_depth[0] = float_depth;
          px.source = static_cast<std::int64_t>(s);
          glm::dvec3 w = l * glm::dvec3(v[0]->inv_w, v[1]->inv_w, v[2]->inv_w);
          w /= w.x + w.y + w.z;
          px.color = Color(w.x * glm::dvec4(v[0]->color) + w.y * glm::dvec4(v[1]->color) +
                           w.z * glm::dvec4(v[2]->color));
        } else if (key < px.key[1]) {
          px.key[1] = key, px.depth[1] = depth, px.error[1] = error, px.float_depth[1] = float_depth;
        }
      }
    }
  }

  TrueVisibility out;
  out.width = width, out.height = height;
  out.color = Image(width, height, scene.background);
  out.front.assign(pixels.size(), -1);
  out.tie.assign(pixels.size(), 0);
  out.deviation.assign(pixels.size(), 0.0);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * width + x;
      const Candidates& px = pixels[i];
      if (px.source < 0) continue;
      ++out.covered;
      out.front[i] = px.source;
      out.color.at(x, y) = px.color;
      out.deviation[i] = std::fabs(px.depth[0] - px.float_depth[0]) + px.error[0];
      if (std::isfinite(px.key[1])) {
        const double gap = px.depth[0] - px.depth[1], float_gap = px.float_depth[0] - px.float_depth[1];
        const double resolution =
            depth_step(setup.state.format, std::max(px.depth[0], px.depth[1])) + px.error[0] + px.error[1];
        if (std::fabs(gap) < resolution || std::fabs(float_gap) < resolution ||
            (gap > 0) != (float_gap > 0)) {
          out.tie[i] = 1;
          ++out.ties;
        }
      }
    }
  }
  return out;
}

std::size_t wrong_pixels(const TrueVisibility& truth, const Image& image) {
  std::size_t wrong = 0;
  for (int y = 0; y < truth.height; ++y)
    for (int x = 0; x < truth.width; ++x)
      for (int k = 0; k < 3; ++k)
        if (std::abs(int{quantize_channel(image.at(x, y)[k])} -
                     int{quantize_channel(truth.color.at(x, y)[k])}) > kWrongPixelSteps) {
          ++wrong;
          break;
        }
  return wrong;
}

Agreement cpu_gl_agreement(const TrueVisibility& truth, const Image& cpu, const Image& gl, int tolerance) {
  Agreement out;
  out.ties = truth.ties;
  for (int y = 0; y < truth.height; ++y)
    for (int x = 0; x < truth.width; ++x)
      for (int k = 0; k < 4; ++k)
        if (std::abs(int{quantize_channel(cpu.at(x, y)[k])} - int{quantize_channel(gl.at(x, y)[k])}) >
            tolerance) {
          ++out.differing;
          if (truth.tie[static_cast<std::size_t>(y) * truth.width + x])
            ++out.differing_at_ties;
          else
            ++out.differing_elsewhere;
          break;
        }
  return out;
}

}  // namespace gfxlab::zbuffer
