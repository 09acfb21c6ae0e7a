#pragma once
// The software pipeline the later modules (05 shading, 06 texturing, 07 shadow maps, 08 keyframing)
// draw with on the CPU: the student's rasterizer from modules 02-04 with a fragment shader, as a GL
// draw call runs a program.
//
//   clip-space vertices with up to kMaxVaryings vec4 varyings (the module's vertex stage)
//     --clip against the pipeline viewport's sides, near and far with the student's 03.4 clip_polygon;
//       a new corner's varyings follow from its barycentric weights in the original triangle-->
//     --fan, to_window (llvmpipe's float order)--> window triangles
//     --cull back or front faces (GL's rule: the sign of the window-space area, CCW is front)-->
//     --02.2 setup_triangle (coverage with the 02.3 tie rule), per covered pixel centre:
//       03.1 barycentric weights, depth linear in the window (04.4 quantize_depth, 04.1 depth_test),
//       03.3 perspective_correct weights, 03.2 interpolate for each varying-->
//     --the module's fragment shader: a colour, written through Framebuffer::set_pixel
//
// So the CPU version of a later module has the same coverage and depth as llvmpipe when modules
// 02-04 are right, and a bug there shows up in the later module's images too (the module READMEs say so).

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "contracts/barycentrics.h"
#include "contracts/triangles.h"
#include "contracts/zbuffer.h"
#include "geometry/pipeline.h"
#include "image/image.h"

namespace gfxlab::software {

/// The most varyings a vertex carries (GL guarantees at least 16 vec4 outputs; four serve our modules).
inline constexpr int kMaxVaryings = 4;

/// A vertex's varyings (world position, normal, colour, uv, ...: the module decides what each means).
using Varyings = std::array<glm::vec4, kMaxVaryings>;

/// A vertex after the module's vertex stage: its clip position for the pipeline viewport and its varyings.
struct Vertex {
  glm::vec4 clip{0, 0, 0, 1};
  Varyings varyings{};
};

/// Which faces are dropped before rasterization (glCullFace). Front faces are CCW in the window.
enum class Culling { None, Back, Front };

/// How a draw is set up.
struct DrawSettings {
  bool depth_test = true;     ///< needs framebuffer.depth; off: draw in order, depth untouched
  zbuffer::DepthState depth;  ///< format, comparison, write mask (GL's default clip space: near at z = -w)
  barycentrics::Interpolation interpolation = barycentrics::Interpolation::Perspective;
  Culling culling = Culling::None;
  int varying_count = kMaxVaryings;  ///< only the first varying_count are interpolated
};

/// A window-space triangle ready for fragments: its setup (02.2) and its corners' varyings, in the
/// setup's counter-clockwise order.
struct RasterTriangle {
  triangles::TriangleSetup setup;
  std::array<Varyings, 3> corners{};
  glm::dvec3 depth{0};     ///< window z of the corners
  glm::dvec3 inv_w{1};     ///< 1 / clip w of the corners
  std::size_t source = 0;  ///< the input triangle (indices / 3)
  bool front_facing = true;
  barycentrics::Interpolation interpolation = barycentrics::Interpolation::Perspective;
  int varying_count = kMaxVaryings;

  /// The edge values E_i at pixel (x, y)'s centre (any pixel, also outside the triangle).
  std::array<std::int64_t, 3> edges_at(int x, int y) const;
  /// The varyings at pixel (x, y)'s centre as the triangle's interpolation gives them (extrapolated
  /// outside the triangle, as GL's helper pixels): for screen-space derivatives (module 06).
  Varyings varyings_at(int x, int y) const;
};

/// One fragment: a covered pixel centre that passed the depth test.
struct Fragment {
  int x = 0, y = 0;
  float depth = 0;  ///< window z (as stored, quantized)
  bool front_facing = true;
  std::size_t triangle = 0;                ///< the input triangle (indices / 3)
  glm::dvec3 weights{0};                   ///< the interpolation weights used (perspective-correct or screen)
  Varyings varyings{};                     ///< interpolated
  const RasterTriangle* raster = nullptr;  ///< for varyings at neighbouring pixels
};

/// The fragment shader: the colour of one fragment.
using FragmentShader = std::function<Color(const Fragment&)>;

/// What a draw did (for --verbose and the tests).
struct DrawStats {
  std::size_t triangles_in = 0;
  std::size_t dropped_non_finite = 0;  ///< a corner with a NaN or infinite coordinate or varying
  std::size_t window_triangles = 0;    ///< after clipping and fanning
  std::size_t culled = 0;
  std::size_t fragments = 0;  ///< covered samples that passed the depth test (shaded unless depth only)
  std::size_t depth_failed = 0;
  /// "12 triangles -> 14 window triangles, 2 culled, 3,400 fragments shaded, 120 failed the depth test"
  std::string describe() const;
};

/// Draws the indexed triangles (three indices each) into `framebuffer` with `shade`; into a
/// Framebuffer::depth_only one, depth only (no varyings, no fragment shader). `viewport` is
/// the pipeline viewport the clip positions were made for. Triangles with a non-finite corner are
/// dropped and counted. Adds to `stats` when given.
void draw(const std::vector<Vertex>& vertices, const std::vector<std::uint32_t>& indices,
          const PipelineViewport& viewport, const DrawSettings& settings, const FragmentShader& shade,
          Framebuffer& framebuffer, DrawStats* stats = nullptr);

}  // namespace gfxlab::software
