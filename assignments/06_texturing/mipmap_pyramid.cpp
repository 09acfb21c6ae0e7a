// 06.4 — The mipmap pyramid by 2x2 box filtering, with a 3-tap box along odd sizes. Contract:
// framework/contracts/texturing.h.
#include <algorithm>

#include "contracts/texturing.h"

namespace gfxlab::texturing {

std::vector<Image> build_pyramid(const Image& base) {
  // TODO(06.4): the mipmap pyramid, as contracts/texturing.h says for build_pyramid; placeholder: base.
  if (base.empty()) return {};
  return {base};
}

}  // namespace gfxlab::texturing
