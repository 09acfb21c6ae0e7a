// Module 04's graded checks. PLACEHOLDER until the module is built.
#include "modules/registry.h"

namespace gfxlab {

std::vector<Check> zbuffer_checks() {
  return {};
}

}  // namespace gfxlab
