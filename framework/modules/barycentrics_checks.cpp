// Module 03's graded checks. PLACEHOLDER until the module is built.
#include "modules/registry.h"

namespace gfxlab {

std::vector<Check> barycentrics_checks() {
  return {};
}

}  // namespace gfxlab
