// 02.4 — The box resolve. Your code goes here; see framework/contracts/triangles.h for the contract.
#include "contracts/triangles.h"

namespace gfxlab::triangles {

void resolve(const SampleBuffer& samples, Framebuffer& framebuffer) {
  // TODO(02.4): the box resolve of contracts/triangles.h; the placeholder copies sample 0 only.
  for (int y = 0; y < samples.height(); ++y)
    for (int x = 0; x < samples.width(); ++x) framebuffer.set_pixel(x, y, samples.at(x, y, 0));
}

}  // namespace gfxlab::triangles
