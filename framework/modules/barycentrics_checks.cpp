// Module 03's graded checks. (Being written.)
#include "modules/registry.h"

namespace gfxlab {

std::vector<Check> barycentrics_checks() {
  return {};
}

}  // namespace gfxlab
