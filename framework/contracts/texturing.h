#pragma once
// Module 06 — Texturing. The student's contract: the functions declared here are the ones you write,
// in assignments/06_texturing/ (C++ for the CPU version; texturing.vert and texturing.frag for the GL
// version). Do not change this file.
//
// Builds on modules 02-04 through the framework's software pipeline (coverage, depth, 03's
// barycentric weights) and on 03.3 perspective_correct and 03.2 interpolate for 06.2.
//
// Conventions (both versions):
//  - A texture is an Image: texel (i, j) is image.at(i, j), bottom-left origin; texture coordinate
//    (0, 0) is the bottom-left corner of texel (0, 0) and (1, 1) the top-right corner of the last
//    texel, as in GL. Texel (i, j)'s centre is at uv ((i + 1/2) / W, (j + 1/2) / H).
//  - Texel coordinates are computed in double: u' = u W (nearest) or u W - 1/2 (bilinear), so a uv
//    near 1e6 loses nothing beyond what the float uv itself holds (its step there is 1/16).
//  - A NaN or infinite uv component is read as 0 by every sampling function.
//  - Texels are linear data: PNGs are not sRGB-decoded (GL_RGBA8, not GL_SRGB8_ALPHA8); see the README.
//  - Every texel read goes through Image::at, which throws std::out_of_range outside the image: wrap
//    first, so that no read is ever outside.
//
// The GL version's shaders (student files texturing.vert / texturing.frag):
//   vertex inputs  layout(location = 0) vec4 a_clip      the framework's clip position: write it to
//                                                        gl_Position unchanged
//                  layout(location = 1) vec3 a_object    object-space position (for 06.1's projections)
//                  layout(location = 2) vec2 a_uv        the mesh's texture coordinate
//                  layout(location = 3) vec3 a_normal    world-space unit normal
//                  layout(location = 4) vec3 a_world     world-space position
//                  layout(location = 5) vec4 a_color     the vertex colour kd
//   uniforms       int u_projection (0 mesh, 1 planar, 2 cylindrical, 3 spherical), vec2 u_uv_scale,
//                  ivec2 u_atlas (columns, rows; 0 0: no atlas), bool u_has_texture, sampler2D u_texture,
//                  bool u_screen_space (06.2: noperspective uv and object position), bool u_has_environment,
//                  samplerCube u_environment, float u_reflectivity, vec3 u_eye (world)
//   output         layout(location = 0) vec4 o_color = mix(kd * texel, environment(R), reflectivity)
// The framework sets the filter and wrap modes on the textures and uploads your 06.4 pyramid, so
// texture() in GLSL filters as the CPU version does.

#include <array>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "contracts/barycentrics.h"
#include "image/image.h"

namespace gfxlab::texturing {

/// What happens to texel indices outside the texture (glTexParameter GL_TEXTURE_WRAP_S / _T).
enum class WrapMode { Repeat, ClampToEdge, MirroredRepeat };

/// 06.1 — Planar projection along the object's z axis onto its xy plane: u = x + 1/2, v = y + 1/2
/// (an object one unit across fills [0, 1]). Every point has a uv; points on a line parallel to z
/// share it.
glm::vec2 planar_uv(glm::vec3 object_position);

/// 06.1 — Cylindrical projection about the object's y axis: u = longitude / 2 pi in [0, 1), where
/// longitude is 0 on +x and grows towards -z (as the uv_sphere shape's u), v = y + 1/2. The seam is
/// the half-plane z = 0, x > 0, where u jumps from just below 1 to 0. Points on the axis (x = z = 0)
/// get u = 0.
glm::vec2 cylindrical_uv(glm::vec3 object_position);

/// 06.1 — Spherical projection about the origin: u as cylindrical_uv, v = latitude / pi + 1/2 with
/// latitude = asin(y / |p|) in [-pi/2, pi/2] (0 at the south pole, 1 at the north pole). At the poles
/// u = 0; the origin itself gets (0, 1/2).
glm::vec2 spherical_uv(glm::vec3 object_position);

/// 06.1 — The atlas case: the uv `face_uv` (each component clamped to [0, 1]) of face `cell` moved into
/// that face's region of a texture made of `columns` x `rows` equal cells, cell 0 at the bottom-left,
/// numbered along rows: cell c covers [c mod columns, c mod columns + 1] / columns horizontally and
/// [c / columns, c / columns + 1] / rows vertically. A cell past the last wraps modulo
/// columns * rows; columns or rows below 1 are read as 1.
glm::vec2 atlas_uv(glm::vec2 face_uv, int cell, int columns, int rows);

/// 06.2 — An attribute at a pixel from its value at the triangle's three corners, given the screen-space
/// barycentric weights `screen_weights` (03.1) and the corners' 1 / w: perspective-correct (03.3
/// perspective_correct, then 03.2 interpolate) or linear in the window (the weights as they are, GLSL
/// `noperspective`).
glm::vec4 interpolate_attribute(glm::dvec3 screen_weights, glm::dvec3 inv_w,
                                const std::array<glm::vec4, 3>& corner,
                                barycentrics::Interpolation interpolation);

/// 06.3 — The texel index a wrap mode makes of integer texel coordinate `texel` (an integer-valued
/// double of any size, as floor(u') gives it) for a texture `size` texels across, as the GL spec's
/// table 8.20: repeat: texel mod size (always in [0, size)); clamp_to_edge: clamp to [0, size - 1];
/// mirrored_repeat: (size - 1) - mirror((texel mod 2 size) - size), mirror(a) = a >= 0 ? a : -(1 + a).
/// NaN gives 0; +-infinity clamps for clamp_to_edge and gives 0 for the others. size >= 1.
int wrap_texel(double texel, int size, WrapMode mode);

/// 06.3 — Nearest sampling (GL_NEAREST): the texel containing uv, texel (wrap(floor(u W)),
/// wrap(floor(v H))).
Color sample_nearest(const Image& texture, glm::vec2 uv, WrapMode wrap);

/// 06.3 — Bilinear sampling (GL_LINEAR) with GL's texel-centre convention: u' = u W - 1/2,
/// i0 = floor(u'), alpha = u' - i0 (likewise v', j0, beta); the four texels (i0 or i0 + 1, j0 or
/// j0 + 1), each index wrapped, weighted (1 - alpha)(1 - beta), alpha (1 - beta), (1 - alpha) beta,
/// alpha beta.
Color sample_bilinear(const Image& texture, glm::vec2 uv, WrapMode wrap);

/// 06.4 — The mipmap pyramid of `base`: level 0 is `base`, level k is max(1, floor(W / 2^k)) x
/// max(1, floor(H / 2^k)) (GL's sizes), down to 1 x 1, so there are floor(log2(max(W, H))) + 1 levels.
/// Each level is filtered from the one above, separably along x and y: where the level above has an
/// even size n = 2m (or size 1), output texel i is the mean of texels 2i and 2i + 1 (or texel 0);
/// where it has an odd size n = 2m + 1 > 1, output i is the 3-tap box
/// ((m - i) t[2i] + m t[2i + 1] + (i + 1) t[2i + 2]) / (2m + 1), so that every texel counts equally and
/// none is dropped. An empty `base` gives an empty pyramid.
std::vector<Image> build_pyramid(const Image& base);

/// 06.5 — GL's level of detail for a texture of width x height texels with `levels` levels, from the
/// screen-space derivatives of uv (du/dx, dv/dx along a pixel row, du/dy, dv/dy along a column):
/// rho = max(sqrt((W du/dx)^2 + (H dv/dx)^2), sqrt((W du/dy)^2 + (H dv/dy)^2)), lambda = log2(rho),
/// clamped to [0, levels - 1]. So rho = 0 (lambda -> -infinity) gives 0, an infinite derivative gives
/// levels - 1, and NaN gives 0.
float level_of_detail(float dudx, float dvdx, float dudy, float dvdy, int width, int height, int levels);

/// 06.5 — Trilinear sampling (GL_LINEAR_MIPMAP_LINEAR): lambda clamped to [0, levels - 1] (NaN as 0),
/// d = floor(lambda), the bilinear samples of levels d and min(d + 1, levels - 1) mixed by
/// lambda - d. An empty pyramid gives opaque black.
Color sample_trilinear(const std::vector<Image>& pyramid, glm::vec2 uv, float lambda, WrapMode wrap);

/// 06.6 — The mirror direction of `incident` (pointing at the surface) about `normal`:
/// R = I - 2 (N . I) N with N = normal / |normal|. A zero or non-finite normal gives `incident` back.
glm::vec3 reflect_direction(glm::vec3 incident, glm::vec3 normal);

/// A cube map face and the coordinates on it.
struct CubeCoordinate {
  int face = 0;  ///< 0 +X, 1 -X, 2 +Y, 3 -Y, 4 +Z, 5 -Z (GL_TEXTURE_CUBE_MAP_POSITIVE_X + face)
  float s = 0.5f, t = 0.5f;
};

/// 06.6 — The cube map face and (s, t) a direction looks up, as the GL spec's table 8.19: the major
/// axis is the component of largest magnitude (ties: x before y before z), its sign picks the face,
/// and s = (sc / |ma| + 1) / 2, t = (tc / |ma| + 1) / 2 with (sc, tc) = (-rz, -ry) for +X, (rz, -ry)
/// for -X, (rx, rz) for +Y, (rx, -rz) for -Y, (rx, -ry) for +Z, (-rx, -ry) for -Z. The zero vector and
/// non-finite directions give face 0 at (1/2, 1/2).
CubeCoordinate cube_coordinate(glm::vec3 direction);

/// 06.6 — The environment's colour in `direction`: the face and (s, t) of cube_coordinate, sampled
/// bilinearly with clamp_to_edge on that face alone (GL without seamless cube maps). Face images are
/// stored as GL's glTexImage2D rows: t = 0 is row 0 (image.at(i, 0)).
Color sample_cube(const std::array<Image, 6>& faces, glm::vec3 direction);

}  // namespace gfxlab::texturing
