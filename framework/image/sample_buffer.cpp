#include "image/sample_buffer.h"

#include <stdexcept>
#include <string>

#include "core/errors.h"

namespace gfxlab {

SampleBuffer::SampleBuffer(int width, int height, int samples, Color clear)
    : width_(width), height_(height), samples_(samples) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
    throw InputError("sample buffer: size " + std::to_string(width) + "x" + std::to_string(height) +
                     " is outside 1..16384");
  if (samples < 1)
    throw InputError("sample buffer: samples must be at least 1, got " + std::to_string(samples));
  samples_data_.assign(static_cast<std::size_t>(width) * height * samples, clear);
}

SampleBuffer::~SampleBuffer() {
  if (log_) log_->release(*this);
}

void SampleBuffer::record_into(std::shared_ptr<WriteLog> log) {
  log_ = std::move(log);
}

void SampleBuffer::throw_outside(int x, int y, int s) const {
  throw std::out_of_range("sample (" + std::to_string(x) + ", " + std::to_string(y) + ") #" +
                          std::to_string(s) + " is outside the " + std::to_string(width_) + "x" +
                          std::to_string(height_) + "x" + std::to_string(samples_) + " sample buffer");
}

}  // namespace gfxlab
