// Module 06's ground truth (see texturing_truth.h).
#include "modules/06_texturing/truth.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include "core/stage_log.h"
#include "geometry/ray.h"
#include "modules/06_texturing/pipeline.h"

namespace gfxlab::texturing {

namespace {

constexpr double kTwoPi = 6.283185307179586;

int reference_wrap(double texel, int size, WrapMode wrap) {
  if (!std::isfinite(texel)) return 0;
  const double n = size;
  if (wrap == WrapMode::ClampToEdge) return static_cast<int>(std::clamp(texel, 0.0, n - 1));
  // fmod is exact, so the remainder is in [0, period) however large the texel (no overflowing cast).
  const auto remainder = [](double a, double period) {
    const double r = std::fmod(a, period);
    return r < 0 ? r + period : r;
  };
  if (wrap == WrapMode::Repeat) return static_cast<int>(std::clamp(remainder(texel, n), 0.0, n - 1));
  const double a = remainder(texel, 2 * n) - n;
  return static_cast<int>(std::clamp(n - 1 - (a >= 0 ? a : -(1 + a)), 0.0, n - 1));
}

double longitude_u(const glm::dvec3& p) {
  if (p.x == 0 && p.z == 0) return 0;
  double u = std::atan2(-p.z, p.x) / kTwoPi;
  return u < 0 ? u + 1 : u;
}

glm::dvec2 projected_uv(const Material& m, const glm::dvec3& p, const glm::dvec2& mesh_uv) {
  switch (m.uv_projection) {
    case UvProjection::Planar:
      return {p.x + 0.5, p.y + 0.5};
    case UvProjection::Cylindrical:
      return {longitude_u(p), p.y + 0.5};
    case UvProjection::Spherical: {
      const double length = glm::length(p);
      if (!(length > 0)) return {0, 0.5};
      return {longitude_u(p), std::asin(std::clamp(p.y / length, -1.0, 1.0)) / 3.141592653589793 + 0.5};
    }
    case UvProjection::Mesh:
      break;
  }
  return mesh_uv;
}

struct TruthTriangle {
  glm::dvec3 world[3];
  glm::dvec3 object[3];
  glm::dvec2 uv[3];
  glm::dvec4 color[3];
  const PreparedObject* object_of = nullptr;
  int cell = 0;
};

}  // namespace

Color reference_nearest(const Image& texture, double u, double v, WrapMode wrap) {
  const int i = reference_wrap(std::floor(u * texture.width()), texture.width(), wrap);
  const int j = reference_wrap(std::floor(v * texture.height()), texture.height(), wrap);
  return texture.at(i, j);
}

std::optional<Image> true_texture_image(const Scene& scene, int width, int height,
                                        const TexturingSetup& setup) {
  StageLog log;
  const PreparedScene prepared = prepare_texturing(scene, width, height, log);
  std::vector<TruthTriangle> triangles;
  for (const PreparedObject& object : prepared.objects) {
    if (object.environment) return std::nullopt;
    const SceneObject& so = *object.object;
    const glm::dmat4 model(so.model);
    for (std::size_t t = 0; t + 2 < so.mesh.indices.size(); t += 3) {
      TruthTriangle tri;
      tri.object_of = &object;
      tri.cell = static_cast<int>(t / 6);
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t i = so.mesh.indices[t + static_cast<std::size_t>(k)];
        tri.object[k] = glm::dvec3(so.mesh.positions[i]);
        tri.world[k] = glm::dvec3(model * glm::dvec4(tri.object[k], 1.0));
        tri.uv[k] = so.mesh.has_uvs() ? glm::dvec2(so.mesh.uvs[i]) : glm::dvec2(0);
        tri.color[k] = glm::dvec4(so.colors[i]);
      }
      triangles.push_back(tri);
      if (triangles.size() > kTruthMaxTriangles) return std::nullopt;
    }
  }
  const glm::dmat4 inverse = glm::inverse(prepared.view_projection);
  const auto unproject = [&](double x, double y, double z) {
    const glm::dvec4 p = inverse * glm::dvec4(x, y, z, 1.0);
    return glm::dvec3(p) / p.w;
  };
  Image out(width, height, scene.background);
  constexpr int kGrid = 8;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      glm::dvec4 sum(0);
      for (int sj = 0; sj < kGrid; ++sj)
        for (int si = 0; si < kGrid; ++si) {
          const double nx = 2.0 * (x + (si + 0.5) / kGrid) / width - 1.0;
          const double ny = 2.0 * (y + (sj + 0.5) / kGrid) / height - 1.0;
          const glm::dvec3 a = unproject(nx, ny, -1.0), b = unproject(nx, ny, 1.0);
          const glm::dvec3 d = b - a;
          double best = 2.0;  // beyond the far plane (t = 1)
          const TruthTriangle* hit = nullptr;
          double hb1 = 0, hb2 = 0;
          for (const TruthTriangle& t : triangles) {
            const std::optional<RayHit> h = intersect_triangle(a, d, t.world[0], t.world[1], t.world[2]);
            if (h && h->t > 0 && h->t < best && h->t <= 1.0) best = h->t, hit = &t, hb1 = h->b1, hb2 = h->b2;
          }
          if (!hit) {
            sum += glm::dvec4(scene.background);
            continue;
          }
          const double b0 = 1 - hb1 - hb2;
          const glm::dvec3 object = b0 * hit->object[0] + hb1 * hit->object[1] + hb2 * hit->object[2];
          const glm::dvec2 mesh_uv = b0 * hit->uv[0] + hb1 * hit->uv[1] + hb2 * hit->uv[2];
          glm::dvec4 color = b0 * hit->color[0] + hb1 * hit->color[1] + hb2 * hit->color[2];
          const PreparedObject& po = *hit->object_of;
          if (po.texture) {
            const Material& m = po.object->material;
            glm::dvec2 uv = projected_uv(m, object, mesh_uv);
            if (po.texture->atlas_columns > 0) {
              const int columns = po.texture->atlas_columns, rows = po.texture->atlas_rows;
              const int cell = hit->cell % (columns * rows);
              uv = {(cell % columns + std::clamp(uv.x, 0.0, 1.0)) / columns,
                    (cell / columns + std::clamp(uv.y, 0.0, 1.0)) / rows};
            }
            uv *= glm::dvec2(m.uv_scale);
            color *= glm::dvec4(reference_nearest(po.texture->image, uv.x, uv.y, setup.wrap));
          }
          color.a = 1;
          sum += color;
        }
      out.at(x, y) = Color(sum / static_cast<double>(kGrid * kGrid));
    }
  return out;
}

}  // namespace gfxlab::texturing
