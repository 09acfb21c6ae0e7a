// 08.1 — Finding the key interval of time t by binary search. Your code goes here; see
// framework/modules/keyframing.h for the contract.
#include <cmath>

#include "modules/keyframing.h"

namespace gfxlab::keyframing {

KeyInterval find_key_interval(const std::vector<float>& times, float t) {
  // TODO(08.1): clamp (t <= times[0], NaN or a single key: {0, 0}; t >= times.back(): {n - 2, 1}),
  // then a binary search for the largest index with times[index] <= t, and u in [0, 1]. The
  // placeholder always answers the first interval at u = 0.
  (void)times, (void)t;
  return {0, 0.0f};
}

}  // namespace gfxlab::keyframing
