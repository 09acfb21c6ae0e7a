// 08.1 — Finding the key interval of time t by binary search. See framework/contracts/keyframing.h.
#include <cmath>

#include "contracts/keyframing.h"

namespace gfxlab::keyframing {

KeyInterval find_key_interval(const std::vector<float>& times, float t) {
  const std::size_t n = times.size();
  if (n < 2 || !(t > times.front())) return {0, 0.0f};  // one key, before the first, or NaN
  if (t >= times.back()) return {n - 2, 1.0f};
  // Invariant: times[lo] <= t < times[hi].
  std::size_t lo = 0, hi = n - 1;
  while (hi - lo > 1) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (times[mid] <= t)
      lo = mid;
    else
      hi = mid;
  }
  const float u = (t - times[lo]) / (times[lo + 1] - times[lo]);
  return {lo, std::fmin(std::fmax(u, 0.0f), 1.0f)};
}

}  // namespace gfxlab::keyframing
