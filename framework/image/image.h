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
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "core/enum_names.h"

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

/// The depth formats' names, the `depth_format` parameter's choices in order.
inline constexpr EnumName<DepthFormat> kDepthFormatNames[] = {
    {DepthFormat::Unorm16, "unorm16"},
    {DepthFormat::Unorm24, "unorm24"},
    {DepthFormat::Float32, "float32"},
    {DepthFormat::ReversedFloat32, "reversed_float32"}};
static_assert(one_to_one(kDepthFormatNames));

/// "unorm16", "unorm24", "float32" or "reversed_float32" (kDepthFormatNames).
inline const char* depth_format_name(DepthFormat format) {
  return name_of(kDepthFormatNames, format);
}

/// What one recorded write of a CPU render did (the viewer's step-through).
enum class WriteKind {
  Pixel,         ///< set_pixel: the pixel took `color`
  Sample,        ///< sample `sample` of a sample buffer (02) was written; `color`: the pixel's samples
                 ///< averaged just after
  DepthRejected  ///< the depth buffer was read at the pixel and no colour followed there: the depth
                 ///< test failed (04); `depth` is what was stored. The image is left alone.
};

/// One write of a CPU render, in the order the code made it (the viewer's step-through).
struct PixelWrite {
  int x = 0;
  int y = 0;
  Color color{0, 0, 0, 1};
  WriteKind kind = WriteKind::Pixel;
  int sample = -1;  ///< Sample: which sample
  float depth = 0;  ///< DepthRejected: the stored depth that won
};

class SampleBuffer;

/// The ordered record of a render's writes, shared by a recording framebuffer, its depth buffer
/// and any sample buffer drawn for it (Framebuffer::record_writes). Reads through a non-const
/// at() count as accesses: a sample access becomes a Sample write once its value is known (at the
/// next event). A depth access is one fragment's depth test: passed when a set_pixel at the same
/// pixel follows (or the stored depth changed), else DepthRejected. So a second access for the
/// depth write, storing exactly the depth already there, reads as a rejection.
class WriteLog {
 public:
  /// set_pixel landed at (x, y).
  void pixel(int x, int y, Color c);
  /// The depth buffer was accessed at (x, y) (`stored` is the value there, read again at the next
  /// event: a fragment that changed it without colour was a depth-only write, not a rejection).
  void depth_access(int x, int y, const float& stored);
  /// Sample s of pixel (x, y) of `buffer` was accessed (its new value is read at the next event).
  void sample_access(const SampleBuffer& buffer, int x, int y, int s);
  /// Settles an access of `buffer` still pending (the buffer is going away).
  void release(const SampleBuffer& buffer) {
    if (pending_buffer_ == &buffer) settle_sample();
  }
  /// Turns what is still pending into writes (the sample's value now; a depth access: rejected).
  void flush();
  /// Flushes and moves the writes out.
  std::vector<PixelWrite> take();
  /// The writes so far (what is pending not included).
  const std::vector<PixelWrite>& writes() const { return writes_; }

 private:
  void settle_sample();
  void settle_depth();
  std::vector<PixelWrite> writes_;
  std::optional<PixelWrite> pending_depth_;
  const float* pending_stored_ = nullptr;
  const SampleBuffer* pending_buffer_ = nullptr;
  PixelWrite pending_sample_;
};

/// A depth buffer: one float per pixel, bottom-left origin, cleared to `clear_depth` (1 = far).
class DepthBuffer {
 public:
  DepthBuffer(int width, int height, float clear_depth = 1.0f);
  int width() const { return width_; }
  int height() const { return height_; }
  float& at(int x, int y) {
    float& stored = depth_[static_cast<std::size_t>(y) * width_ + x];
    if (log_) log_->depth_access(x, y, stored);
    return stored;
  }
  float at(int x, int y) const { return depth_[static_cast<std::size_t>(y) * width_ + x]; }
  void clear(float depth);
  /// Accesses through the non-const at() go into `log` from now on (null: no longer).
  void record_into(std::shared_ptr<WriteLog> log) { log_ = std::move(log); }

 private:
  int width_;
  int height_;
  std::vector<float> depth_;
  std::shared_ptr<WriteLog> log_;
};

/// What a CPU render writes into: a colour image and, only when the scene needs one, a depth buffer.
///
/// Student code writes pixels through set_pixel(), which ignores writes outside the image and
/// remembers the first one, so tests and the grader can name it.
class Framebuffer {
 public:
  /// A framebuffer of the given size; `with_depth` allocates a depth buffer (3D scenes only).
  Framebuffer(int width, int height, bool with_depth, Color clear_color = Color(0, 0, 0, 1));

  /// A depth pass's framebuffer: a width x height depth buffer (cleared to 1) and no colour image,
  /// as a GL framebuffer with only a depth attachment. set_pixel() stores nothing there.
  static Framebuffer depth_only(int width, int height);

  int width() const { return has_color_ ? color.width() : depth->width(); }
  int height() const { return has_color_ ? color.height() : depth->height(); }
  /// False for a depth_only() framebuffer.
  bool has_color() const { return has_color_; }

  /// Writes pixel (x, y); a write outside the framebuffer is dropped and counted. Returns whether it
  /// landed (never in a depth_only() framebuffer). Inline: it is called once per fragment.
  bool set_pixel(int x, int y, Color c) {
    if (!color.contains(x, y)) return drop_write(x, y);
    color.at(x, y) = c;
    if (log_) log_->pixel(x, y, c);
    return true;
  }

  /// Number of writes that fell outside the framebuffer, and the first such pixel (if any).
  std::size_t out_of_bounds_writes() const { return out_of_bounds_writes_; }
  std::optional<std::pair<int, int>> first_out_of_bounds() const { return first_out_of_bounds_; }

  /// From now on, records every write that lands, in order, with the depth buffer's accesses
  /// (step-through; WriteLog). Off unless asked for, so the grader and the benchmarks pay one test
  /// per write.
  void record_writes();
  /// The log while recording (a module hands it to a sample buffer it draws for this framebuffer:
  /// SampleBuffer::record_into); null otherwise.
  const std::shared_ptr<WriteLog>& write_log() const { return log_; }
  /// Stops recording and moves the recorded writes out (empty when not recording).
  std::vector<PixelWrite> take_writes();

  Image color;
  std::optional<DepthBuffer> depth;

 private:
  Framebuffer() = default;  // depth_only()
  /// set_pixel's rare case: a write outside the framebuffer (counted) or into one without colour.
  bool drop_write(int x, int y);

  bool has_color_ = true;
  std::size_t out_of_bounds_writes_ = 0;
  std::optional<std::pair<int, int>> first_out_of_bounds_;
  std::shared_ptr<WriteLog> log_;
};

/// `cleared` with the first `count` of `writes` made again, in order: a CPU render's image part way
/// through (the step-through). A Sample write sets its pixel to the samples' average it recorded; a
/// DepthRejected one changes nothing. `count` past the end gives every write.
Image replay_writes(const Image& cleared, const std::vector<PixelWrite>& writes, std::size_t count);

/// Averages each scale x scale block of `image` into one pixel, every channel (the box resolve of
/// supersampling); scale 1 gives the image itself. The size is divided by scale, rounding down.
Image box_downsample(const Image& image, int scale);

/// Writes `image` as an 8-bit RGBA PNG (top row first). Throws InputError naming the file on failure.
void write_png(const std::filesystem::path& path, const Image& image);

/// Decodes an image file's bytes held in memory (a .glb's embedded PNG or JPEG; any format
/// read_png reads). Throws InputError naming `name` when they are no image stb_image reads.
Image decode_image(const std::vector<unsigned char>& bytes, const std::string& name);

/// Reads an image file into a linear float image: a PNG (any channel count), or any other format
/// stb_image reads (TGA, JPEG, BMP: an OBJ's map_Kd). Throws InputError naming the file.
Image read_png(const std::filesystem::path& path);

}  // namespace gfxlab
