// 08.1 — Finding the key interval of time t by binary search. Your code goes here; see
// framework/contracts/keyframing.h for the contract.
#include <cmath>

#include "contracts/keyframing.h"

namespace gfxlab::keyframing {

KeyInterval find_key_interval(const std::vector<float>& times, float t) {
  // TODO(08.1): the key interval by binary search, as contracts/keyframing.h says; placeholder: {0, 0}.
  (void)times, (void)t;
  return {0, 0.0f};
}

}  // namespace gfxlab::keyframing
