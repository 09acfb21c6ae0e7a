// 01.3 — GL's diamond-exit rule. Your code goes here; see framework/modules/dda_lines.h for the contract.
#include <cmath>

#include "geometry/clip.h"
#include "modules/dda_lines.h"

namespace gfxlab::dda_lines {

namespace {
// Put helper functions here, inside this anonymous namespace, so their names never clash
// with another file's ("duplicate symbol" errors).

/// Placeholder: marks the pixel that holds `v`, so the stub draws something visible.
void plot_endpoint(const LineVertex& v, Framebuffer& framebuffer) {
  const int x = static_cast<int>(std::floor(v.position.x)), y = static_cast<int>(std::floor(v.position.y));
  if (framebuffer.color.contains(x, y)) framebuffer.set_pixel(x, y, v.color);
}
}  // namespace

void draw_line_diamond_exit(const Line& line, Framebuffer& framebuffer) {
  // TODO(01.3): step 1, the diamond-exit decisions for the start's and the end's pixel; step 2, the
  // one-pixel-thick parallelogram with its ends moved to honour them; step 3, snap its corners to
  // 1/256 pixel and fill it with four edge functions and the fill rule. Clip first. Replace the two
  // placeholder calls below.
  plot_endpoint(line.start, framebuffer);
  plot_endpoint(line.end, framebuffer);
}

}  // namespace gfxlab::dda_lines
