// 02.4 — The box resolve. Your code goes here; see framework/modules/triangles.h for the contract.
#include "modules/triangles.h"

namespace gfxlab::triangles {

void resolve(const SampleBuffer& samples, Framebuffer& framebuffer) {
  // TODO(02.4): each pixel becomes the average of its samples, every channel (alpha included).
  //
  // Placeholder so the stub shows something: sample 0 only (right for 1 sample per pixel, wrong
  // for 4 and 16).
  for (int y = 0; y < samples.height(); ++y)
    for (int x = 0; x < samples.width(); ++x) framebuffer.set_pixel(x, y, samples.at(x, y, 0));
}

}  // namespace gfxlab::triangles
