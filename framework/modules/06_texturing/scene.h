#pragma once
// Module 06's framework side of a scene: the `textures` section (format:
// data/scenes/06_texturing/README.md) and the module's parameters, shared by the CPU and GL versions,
// the ground truth and the tests.
//
// Every texel is stored as an 8-bit value (q / 255), as the GL version's GL_RGBA8 textures hold it,
// so both versions sample the very same numbers. PNGs are linear data: no sRGB decoding.

#include <array>
#include <string>
#include <vector>

#include "contracts/texturing.h"
#include "core/enum_names.h"
#include "image/image.h"
#include "module_api/parameters.h"
#include "scene/scene.h"

namespace gfxlab::texturing {

/// The three filter modes of the quality knob: GL_NEAREST, GL_LINEAR (base level only) and
/// GL_LINEAR_MIPMAP_LINEAR (the student's pyramid, 06.4 and 06.5).
enum class Filter { Nearest, Bilinear, Trilinear };

/// One entry of `textures`: a 2D texture (image, maybe an atlas) or a cube map (faces).
struct SceneTexture {
  std::string name;
  bool cube = false;
  Image image;                 ///< 2D: the base level
  std::array<Image, 6> faces;  ///< cube: +X, -X, +Y, -Y, +Z, -Z, rows as glTexImage2D takes them
  int atlas_columns = 0;       ///< > 0: an atlas of columns x rows cells, one per face (06.1)
  int atlas_rows = 0;
};

/// The scene's textures, by name.
struct SceneTextures {
  std::vector<SceneTexture> entries;
  /// The entry called `name`, or null.
  const SceneTexture* find(const std::string& name) const;
};

/// Parses and builds the scene's `textures` (files read with read_png, procedural ones generated).
/// Throws InputError naming the scene file and the JSON path of the first bad value.
SceneTextures scene_textures(const Scene& scene);

/// What the module's parameters ask for.
struct TexturingSetup {
  Filter filter = Filter::Trilinear;
  WrapMode wrap = WrapMode::Repeat;
  barycentrics::Interpolation interpolation = barycentrics::Interpolation::Perspective;
  int supersampling = 1;  ///< samples per pixel: 1, 4 or 16
  /// Render at this many times the size and box down (4 samples: 2, 16 samples: 4).
  int scale() const { return supersampling >= 16 ? 4 : supersampling >= 4 ? 2 : 1; }
};

/// The setup the parameters (filter, wrap, interpolation, supersampling) ask for.
TexturingSetup texturing_setup(const ParameterValues& parameters);

/// The filter modes' names, the `filter` parameter's choices in order.
inline constexpr EnumName<Filter> kFilterNames[] = {
    {Filter::Nearest, "nearest"}, {Filter::Bilinear, "bilinear"}, {Filter::Trilinear, "trilinear"}};
static_assert(one_to_one(kFilterNames));

/// The wrap modes' names, the `wrap` parameter's choices in order.
inline constexpr EnumName<WrapMode> kWrapNames[] = {{WrapMode::Repeat, "repeat"},
                                                    {WrapMode::ClampToEdge, "clamp_to_edge"},
                                                    {WrapMode::MirroredRepeat, "mirrored_repeat"}};
static_assert(one_to_one(kWrapNames));

/// "nearest", "bilinear", "trilinear" (kFilterNames).
inline const char* filter_name(Filter filter) {
  return name_of(kFilterNames, filter);
}
/// "repeat", "clamp_to_edge", "mirrored_repeat" (kWrapNames).
inline const char* wrap_name(WrapMode wrap) {
  return name_of(kWrapNames, wrap);
}

/// Each channel rounded to the nearest 8-bit value, q / 255 (as GL_RGBA8 stores it).
Image quantized(const Image& image);

/// A checkerboard of `size` texels with `squares` squares across, `first` in the bottom-left square.
Image checkerboard(glm::ivec2 size, glm::ivec2 squares, Color first, Color second);

/// How far two images are apart, in 8-bit steps.
struct ChannelAgreement {
  int max_steps = 0;     ///< the largest RGB channel difference
  double over_one = 0;   ///< the share of pixels with some channel more than 1 step apart
  double over_four = 0;  ///< ... more than 4 steps apart
  double mean = 0;       ///< the mean absolute difference over pixels and RGB channels
};

/// The agreement of two images of the same size (empty measures for different sizes).
ChannelAgreement channel_agreement(const Image& a, const Image& b);

}  // namespace gfxlab::texturing
