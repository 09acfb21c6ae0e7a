#include "image/image.h"

#include "image/sample_buffer.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "core/errors.h"

namespace gfxlab {

namespace {
constexpr int kMaxImageSide = 16384;

float channel_from_8bit(std::uint8_t q) {
  return static_cast<float>(q) / 255.0f;
}

/// Throws InputError for a buffer side <= 0 or over kMaxImageSide; `what` names the buffer.
void check_size(int width, int height, const char* what) {
  if (width <= 0 || height <= 0 || width > kMaxImageSide || height > kMaxImageSide) {
    throw InputError(std::string(what) + " size " + std::to_string(width) + "x" + std::to_string(height) +
                     " is out of range (1.." + std::to_string(kMaxImageSide) + " per side)");
  }
}
}  // namespace

std::uint8_t quantize_channel(float c) {
  if (!(c > 0.0f)) return 0;  // also catches NaN
  if (c >= 1.0f) return 255;
  return static_cast<std::uint8_t>(c * 255.0f + 0.5f);  // positive: truncation is floor
}

Image::Image(int width, int height, Color fill) : width_(width), height_(height) {
  check_size(width, height, "image");
  pixels_.assign(static_cast<std::size_t>(width) * height, fill);
}

void Image::throw_outside(int x, int y) const {
  throw std::out_of_range("pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") is outside the " +
                          std::to_string(width_) + "x" + std::to_string(height_) + " image");
}

void Image::fill(Color c) {
  std::fill(pixels_.begin(), pixels_.end(), c);
}

std::vector<std::uint8_t> Image::to_rgba8_top_down() const {
  std::vector<std::uint8_t> out(static_cast<std::size_t>(width_) * height_ * 4);
  std::uint8_t* dst = out.data();
  for (int y = height_ - 1; y >= 0; --y) {
    const Color* row = pixels_.data() + static_cast<std::size_t>(y) * width_;
    for (int x = 0; x < width_; ++x)
      for (int k = 0; k < 4; ++k) *dst++ = quantize_channel(row[x][k]);
  }
  return out;
}

Image Image::from_rgba8_top_down(int width, int height, const std::uint8_t* rgba) {
  Image image(width, height);
  for (int row = 0; row < height; ++row) {
    const std::uint8_t* src = rgba + static_cast<std::size_t>(row) * width * 4;
    for (int x = 0; x < width; ++x, src += 4) {
      image.at(x, height - 1 - row) = Color(channel_from_8bit(src[0]), channel_from_8bit(src[1]),
                                            channel_from_8bit(src[2]), channel_from_8bit(src[3]));
    }
  }
  return image;
}

Image Image::from_rgba8_bottom_up(int width, int height, const std::uint8_t* rgba) {
  Image image(width, height);
  const std::uint8_t* src = rgba;
  for (Color& c : image.pixels_) {
    c = Color(channel_from_8bit(src[0]), channel_from_8bit(src[1]), channel_from_8bit(src[2]),
              channel_from_8bit(src[3]));
    src += 4;
  }
  return image;
}

DepthBuffer::DepthBuffer(int width, int height, float clear_depth)
    : width_(width), height_(height), depth_(static_cast<std::size_t>(width) * height, clear_depth) {}

void DepthBuffer::clear(float depth) {
  std::fill(depth_.begin(), depth_.end(), depth);
}

Framebuffer::Framebuffer(int width, int height, bool with_depth, Color clear_color)
    : color(width, height, clear_color) {
  if (with_depth) depth.emplace(width, height);
}

Framebuffer Framebuffer::depth_only(int width, int height) {
  check_size(width, height, "depth buffer");
  Framebuffer framebuffer;
  framebuffer.depth.emplace(width, height);
  framebuffer.has_color_ = false;
  return framebuffer;
}

bool Framebuffer::drop_write(int x, int y) {
  const bool inside = x >= 0 && y >= 0 && x < width() && y < height();
  if (!inside && out_of_bounds_writes_++ == 0) first_out_of_bounds_ = std::make_pair(x, y);
  return false;
}

void WriteLog::settle_sample() {
  if (!pending_buffer_) return;
  const SampleBuffer& buffer = *pending_buffer_;
  Color sum(0);
  for (int s = 0; s < buffer.samples(); ++s) sum += buffer.at(pending_sample_.x, pending_sample_.y, s);
  pending_sample_.color = sum / static_cast<float>(buffer.samples());
  writes_.push_back(pending_sample_);
  pending_buffer_ = nullptr;
}

void WriteLog::settle_depth() {
  if (pending_depth_ && *pending_stored_ == pending_depth_->depth) writes_.push_back(*pending_depth_);
  pending_depth_.reset();
  pending_stored_ = nullptr;
}

void WriteLog::pixel(int x, int y, Color c) {
  settle_sample();
  if (pending_depth_ && pending_depth_->x == x && pending_depth_->y == y) pending_depth_.reset();  // passed
  settle_depth();
  writes_.push_back({x, y, c});
}

void WriteLog::depth_access(int x, int y, const float& stored) {
  settle_sample();
  settle_depth();
  PixelWrite access;
  access.x = x;
  access.y = y;
  access.kind = WriteKind::DepthRejected;
  access.depth = stored;
  pending_depth_ = access;
  pending_stored_ = &stored;
}

void WriteLog::sample_access(const SampleBuffer& buffer, int x, int y, int s) {
  settle_sample();
  pending_buffer_ = &buffer;
  pending_sample_ = PixelWrite{};
  pending_sample_.x = x;
  pending_sample_.y = y;
  pending_sample_.kind = WriteKind::Sample;
  pending_sample_.sample = s;
}

void WriteLog::flush() {
  settle_sample();
  settle_depth();
}

std::vector<PixelWrite> WriteLog::take() {
  flush();
  return std::move(writes_);
}

void Framebuffer::record_writes() {
  log_ = std::make_shared<WriteLog>();
  if (depth) depth->record_into(log_);
}

std::vector<PixelWrite> Framebuffer::take_writes() {
  if (!log_) return {};
  if (depth) depth->record_into(nullptr);
  std::vector<PixelWrite> writes = log_->take();
  log_.reset();
  return writes;
}

Image replay_writes(const Image& cleared, const std::vector<PixelWrite>& writes, std::size_t count) {
  Image image = cleared;
  const std::size_t n = std::min(count, writes.size());
  for (std::size_t i = 0; i < n; ++i)
    if (writes[i].kind != WriteKind::DepthRejected) image.at(writes[i].x, writes[i].y) = writes[i].color;
  return image;
}

Image box_downsample(const Image& image, int scale) {
  if (scale <= 1) return image;
  Image out(image.width() / scale, image.height() / scale);
  const float weight = 1.0f / static_cast<float>(scale * scale);
  for (int y = 0; y < out.height(); ++y)
    for (int x = 0; x < out.width(); ++x) {
      Color sum(0);
      for (int j = 0; j < scale; ++j)
        for (int i = 0; i < scale; ++i) sum += image.at(x * scale + i, y * scale + j);
      out.at(x, y) = sum * weight;
    }
  return out;
}

void write_png(const std::filesystem::path& path, const Image& image) {
  if (image.empty()) throw InputError(path.string() + ": cannot write an empty image");
  if (path.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);
  }
  const std::vector<std::uint8_t> rgba = image.to_rgba8_top_down();
  if (stbi_write_png(path.string().c_str(), image.width(), image.height(), 4, rgba.data(),
                     image.width() * 4) == 0) {
    throw InputError(path.string() + ": cannot write PNG");
  }
}

Image decode_image(const std::vector<unsigned char>& bytes, const std::string& name) {
  int width = 0, height = 0, channels = 0;
  stbi_uc* data =
      stbi_load_from_memory(bytes.data(), static_cast<int>(bytes.size()), &width, &height, &channels, 4);
  if (data == nullptr)
    throw InputError(name + ": cannot decode the embedded image (" + std::string(stbi_failure_reason()) +
                     ")");
  Image image = Image::from_rgba8_top_down(width, height, data);
  stbi_image_free(data);
  return image;
}

Image read_png(const std::filesystem::path& path) {
  int width = 0, height = 0, channels = 0;
  stbi_uc* data = stbi_load(path.string().c_str(), &width, &height, &channels, 4);
  if (data == nullptr) {
    throw InputError(path.string() + ": cannot read image (" + std::string(stbi_failure_reason()) + ")");
  }
  Image image = Image::from_rgba8_top_down(width, height, data);
  stbi_image_free(data);
  return image;
}

}  // namespace gfxlab
