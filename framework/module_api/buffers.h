#pragma once
// Buffer views: the pictures a lecture about these algorithms is built on, besides the final image:
// the depth buffer, the shadow map from the light, ... Each module declares the buffers it has
// (ModuleInfo::buffers). A render asked for one (RenderRequest::buffer) keeps its picture, in both
// versions where they can; the viewer shows it (`--mode buffer --buffer NAME`) and
// `gfxlab render ... --buffer NAME` writes it instead of the image.

#include <optional>
#include <string>
#include <vector>

#include "image/image.h"
#include "scene/camera.h"

namespace gfxlab {

/// One buffer a module can show.
struct BufferView {
  std::string name;         ///< "depth", "shadow_map", ...: the name --buffer takes
  std::string description;  ///< one line: what the picture shows and how it is coloured
  bool cpu = true;          ///< the CPU version provides it
  bool gl = true;           ///< the GL version provides it
};

/// The buffer every module with 3D scenes has: the depth buffer, linearised (see depth_picture).
BufferView depth_buffer_view();

/// A render's request for one buffer's picture: the module (or, for "depth", the framework) that
/// has it keeps its picture here.
class BufferRequest {
 public:
  explicit BufferRequest(std::string name) : name_(std::move(name)) {}
  /// The buffer asked for.
  const std::string& name() const { return name_; }
  /// True when `buffer` is the one asked for.
  bool wants(const std::string& buffer) const { return buffer == name_; }
  /// Keeps the buffer's picture (the last one kept wins).
  void keep(Image picture) { picture_ = std::move(picture); }
  /// The picture, once a render kept one.
  const std::optional<Image>& picture() const { return picture_; }

 private:
  std::string name_;
  std::optional<Image> picture_;
};

/// Whether a depth buffer stores the standard window depth (near 0, far 1) or reversed Z (near 1, far 0).
enum class DepthDirection { Standard, Reversed };

/// The depth buffer as a picture: each pixel's stored depth turned back into eye-space distance
/// through `camera`'s near and far planes (perspective or orthographic, standard or reversed), then
/// spread over the distances the picture holds, nearest bright and farthest dark, through a colour
/// ramp. So the steps a depth format stores at (unorm16 far away) show as bands. Pixels still at the
/// clear depth (1, or 0 reversed) are black.
Image depth_picture(const DepthBuffer& depth, const Camera& camera, DepthDirection direction);

/// A shadow map (size * size depths in [0, 1], bottom row first; 1 where nothing was drawn) as a
/// picture: drawn texels spread from nearest (bright) to farthest (dark) through the same ramp, the
/// empty ones black.
Image shadow_map_picture(int size, const std::vector<float>& depth);

/// `t` in [0, 1] through the buffer views' colour ramp (dark blue through teal and green to yellow).
Color ramp_colour(float t);

}  // namespace gfxlab
