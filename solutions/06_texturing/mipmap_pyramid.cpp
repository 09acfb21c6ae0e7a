// 06.4 — The mipmap pyramid by 2x2 box filtering, with a 3-tap box along odd sizes (reference solution).
#include <algorithm>

#include "contracts/texturing.h"

namespace gfxlab::texturing {

namespace {

/// The taps of output texel i along an axis whose level above is n texels: up to three (index, weight).
struct Taps {
  int count = 0;
  int index[3] = {0, 0, 0};
  float weight[3] = {0, 0, 0};
};

Taps taps(int i, int n) {
  Taps t;
  if (n == 1) {
    t.count = 1;
    t.weight[0] = 1;
  } else if (n % 2 == 0) {
    t.count = 2;
    t.index[0] = 2 * i, t.index[1] = 2 * i + 1;
    t.weight[0] = t.weight[1] = 0.5f;
  } else {
    const int m = n / 2;
    const auto total = static_cast<float>(n);
    t.count = 3;
    t.index[0] = 2 * i, t.index[1] = 2 * i + 1, t.index[2] = 2 * i + 2;
    t.weight[0] = static_cast<float>(m - i) / total;
    t.weight[1] = static_cast<float>(m) / total;
    t.weight[2] = static_cast<float>(i + 1) / total;
  }
  return t;
}

/// The next level down from `above`.
Image downsample(const Image& above) {
  const int w = std::max(1, above.width() / 2), h = std::max(1, above.height() / 2);
  Image out(w, h);
  for (int y = 0; y < h; ++y) {
    const Taps ty = taps(y, above.height());
    for (int x = 0; x < w; ++x) {
      const Taps tx = taps(x, above.width());
      Color sum(0);
      for (int b = 0; b < ty.count; ++b)
        for (int a = 0; a < tx.count; ++a)
          sum += tx.weight[a] * ty.weight[b] * above.at(tx.index[a], ty.index[b]);
      out.at(x, y) = sum;
    }
  }
  return out;
}

}  // namespace

std::vector<Image> build_pyramid(const Image& base) {
  std::vector<Image> pyramid;
  if (base.empty()) return pyramid;
  pyramid.push_back(base);
  while (pyramid.back().width() > 1 || pyramid.back().height() > 1)
    pyramid.push_back(downsample(pyramid.back()));
  return pyramid;
}

}  // namespace gfxlab::texturing
