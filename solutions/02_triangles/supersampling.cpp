// 02.4 — The box resolve: a pixel is the average of its samples (reference solution).
#include "contracts/triangles.h"

namespace gfxlab::triangles {

void resolve(const SampleBuffer& samples, Framebuffer& framebuffer) {
  const float weight = 1.0f / static_cast<float>(samples.samples());
  for (int y = 0; y < samples.height(); ++y)
    for (int x = 0; x < samples.width(); ++x) {
      Color sum(0);
      for (int s = 0; s < samples.samples(); ++s) sum += samples.at(x, y, s);
      framebuffer.set_pixel(x, y, sum * weight);
    }
}

}  // namespace gfxlab::triangles
