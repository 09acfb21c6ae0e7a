#pragma once
// Images and framebuffers, shared by the CPU and GL versions of every module.
//
// Conventions (the same in both versions, every module):
//  - The origin is the bottom-left pixel, as in GL: pixel (0, 0) is the bottom row's first pixel.
//    Pixel (x, y) covers [x, x+1) x [y, y+1); its centre is (x + 0.5, y + 0.5).
//  - Colours are linear RGBA floats in the pipeline. They are quantised to 8 bits only when they
//    leave it (a PNG, a GL RGBA8 target): clamp to [0, 1], then round to nearest, q = floor(255 c + 0.5).
//  - PNG files are written top row first (the usual image order), so a PNG looks like the screen.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec4.hpp>

namespace gfxlab {

/// A linear RGBA colour; components are nominally in [0, 1].
using Color = glm::vec4;

/// Quantises one linear channel to 8 bits: clamp to [0, 1], round to nearest. NaN maps to 0.
std::uint8_t quantize_channel(float c);

/// An RGBA float image with a bottom-left origin.
class Image {
 public:
  Image() = default;
  /// A width x height image filled with `fill`. Throws InputError for sizes <= 0 or over 16384.
  Image(int width, int height, Color fill = Color(0, 0, 0, 1));

  int width() const { return width_; }
  int height() const { return height_; }
  bool empty() const { return pixels_.empty(); }
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }

  /// Pixel (x, y); (0, 0) is bottom-left. Checked: a pixel outside the image throws
  /// std::out_of_range naming it, so a stray write fails a check with its coordinates instead of
  /// corrupting memory.
  Color& at(int x, int y) { return pixels_[index(x, y)]; }
  const Color& at(int x, int y) const { return pixels_[index(x, y)]; }

  /// Sets every pixel to `c`.
  void fill(Color c);

  /// All pixels, row by row from the bottom row.
  const std::vector<Color>& pixels() const { return pixels_; }

  /// The image as 8-bit RGBA rows, top row first (PNG order), using quantize_channel.
  std::vector<std::uint8_t> to_rgba8_top_down() const;
  /// Builds an image from 8-bit RGBA rows given top row first.
  static Image from_rgba8_top_down(int width, int height, const std::uint8_t* rgba);
  /// Builds an image from 8-bit RGBA rows given bottom row first (GL read-back order).
  static Image from_rgba8_bottom_up(int width, int height, const std::uint8_t* rgba);

 private:
  std::size_t index(int x, int y) const {
    if (!contains(x, y)) throw_outside(x, y);
    return static_cast<std::size_t>(y) * width_ + x;
  }
  [[noreturn]] void throw_outside(int x, int y) const;

  int width_ = 0;
  int height_ = 0;
  std::vector<Color> pixels_;
};

/// How a depth buffer stores depth (module 04's quality knob; GL: the depth attachment's format).
enum class DepthFormat {
  Unorm16,          ///< 16-bit fixed point (GL_DEPTH_COMPONENT16)
  Unorm24,          ///< 24-bit fixed point (GL_DEPTH_COMPONENT24), GL's usual default
  Float32,          ///< 32-bit float (GL_DEPTH_COMPONENT32F)
  ReversedFloat32,  ///< 32-bit float with reversed Z: near at 1, far at 0 (GL_DEPTH_COMPONENT32F)
};

/// "unorm16", "unorm24", "float32" or "reversed_float32".
const char* depth_format_name(DepthFormat format);

/// A depth buffer: one float per pixel, bottom-left origin, cleared to `clear_depth` (1 = far).
class DepthBuffer {
 public:
  DepthBuffer(int width, int height, float clear_depth = 1.0f);
  int width() const { return width_; }
  int height() const { return height_; }
  float& at(int x, int y) { return depth_[static_cast<std::size_t>(y) * width_ + x]; }
  float at(int x, int y) const { return depth_[static_cast<std::size_t>(y) * width_ + x]; }
  void clear(float depth);

 private:
  int width_;
  int height_;
  std::vector<float> depth_;
};

/// One pixel write of a CPU render, in the order the code made it (the viewer's step-through).
struct PixelWrite {
  int x = 0;
  int y = 0;
  Color color{0, 0, 0, 1};
};

/// What a CPU render writes into: a colour image and, only when the scene needs one, a depth buffer.
///
/// Student code writes pixels through set_pixel(), which ignores writes outside the image and
/// remembers the first one, so tests and the grader can name it.
class Framebuffer {
 public:
  /// A framebuffer of the given size; `with_depth` allocates a depth buffer (3D scenes only).
  Framebuffer(int width, int height, bool with_depth, Color clear_color = Color(0, 0, 0, 1));

  int width() const { return color.width(); }
  int height() const { return color.height(); }

  /// Writes pixel (x, y); a write outside the framebuffer is dropped and counted. Returns whether it landed.
  bool set_pixel(int x, int y, Color c);

  /// Number of writes that fell outside the framebuffer, and the first such pixel (if any).
  std::size_t out_of_bounds_writes() const { return out_of_bounds_writes_; }
  std::optional<std::pair<int, int>> first_out_of_bounds() const { return first_out_of_bounds_; }

  /// From now on, records every write that lands, in order (step-through). Off unless asked for, so
  /// the grader and the benchmarks pay one test per write.
  void record_writes() { writes_.emplace(); }
  /// The writes recorded since record_writes(); null when not recording.
  const std::vector<PixelWrite>* writes() const { return writes_ ? &*writes_ : nullptr; }
  /// Moves the recorded writes out (empty when not recording).
  std::vector<PixelWrite> take_writes() { return writes_ ? std::move(*writes_) : std::vector<PixelWrite>(); }

  Image color;
  std::optional<DepthBuffer> depth;

 private:
  std::size_t out_of_bounds_writes_ = 0;
  std::optional<std::pair<int, int>> first_out_of_bounds_;
  std::optional<std::vector<PixelWrite>> writes_;
};

/// `cleared` with the first `count` of `writes` made again, in order: a CPU render's image part way
/// through (the step-through). `count` past the end gives every write.
Image replay_writes(const Image& cleared, const std::vector<PixelWrite>& writes, std::size_t count);

/// Averages each scale x scale block of `image` into one pixel, every channel (the box resolve of
/// supersampling); scale 1 gives the image itself. The size is divided by scale, rounding down.
Image box_downsample(const Image& image, int scale);

/// Writes `image` as an 8-bit RGBA PNG (top row first). Throws InputError naming the file on failure.
void write_png(const std::filesystem::path& path, const Image& image);

/// Reads a PNG (any channel count) into a linear float image. Throws InputError naming the file.
Image read_png(const std::filesystem::path& path);

}  // namespace gfxlab
