// 06.4 — The mipmap pyramid by 2x2 box filtering, with a 3-tap box along odd sizes. Contract:
// framework/modules/texturing.h.
#include <algorithm>

#include "modules/texturing.h"

namespace gfxlab::texturing {

std::vector<Image> build_pyramid(const Image& base) {
  // TODO(06.4): level 0 is base; each next level max(1, floor(size / 2)) along each axis, filtered
  // separably from the one above (2 taps for an even size, the 3-tap box for an odd one, 1 for size 1),
  // down to 1 x 1. An empty base gives an empty pyramid.
  if (base.empty()) return {};
  return {base};
}

}  // namespace gfxlab::texturing
