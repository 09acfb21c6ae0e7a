#pragma once
// A multisample colour buffer for supersampling: several colour samples per pixel, resolved to one
// colour per pixel by a filter (module 02's box resolve).

#include <cstddef>
#include <memory>
#include <vector>

#include "image/image.h"

namespace gfxlab {

/// width x height pixels with `samples` colour samples each, bottom-left origin.
class SampleBuffer {
 public:
  /// Every sample set to `clear`. Throws InputError for sizes <= 0 or over 16384, or samples < 1.
  SampleBuffer(int width, int height, int samples, Color clear = Color(0, 0, 0, 1));

  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }

  /// Sample `s` of pixel (x, y). Checked: outside the buffer (or s outside [0, samples)) throws
  /// std::out_of_range naming the pixel and sample.
  Color& at(int x, int y, int s) {
    Color& sample = samples_data_[index(x, y, s)];
    if (log_) log_->sample_access(*this, x, y, s);
    return sample;
  }
  const Color& at(int x, int y, int s) const { return samples_data_[index(x, y, s)]; }

  /// Accesses through the non-const at() go into `log` from now on, as writes of the pixel's
  /// samples' average (step-through; Framebuffer::write_log). Null: no longer.
  void record_into(std::shared_ptr<WriteLog> log);
  SampleBuffer(const SampleBuffer&) = default;
  SampleBuffer(SampleBuffer&&) = default;
  SampleBuffer& operator=(const SampleBuffer&) = default;
  SampleBuffer& operator=(SampleBuffer&&) = default;
  /// Settles a recorded access still pending, while this buffer can still be read.
  ~SampleBuffer();

 private:
  std::size_t index(int x, int y, int s) const {
    if (!contains(x, y) || s < 0 || s >= samples_) throw_outside(x, y, s);
    return (static_cast<std::size_t>(y) * width_ + x) * samples_ + s;
  }
  [[noreturn]] void throw_outside(int x, int y, int s) const;

  int width_ = 0;
  int height_ = 0;
  int samples_ = 1;
  std::vector<Color> samples_data_;
  std::shared_ptr<WriteLog> log_;
};

}  // namespace gfxlab
