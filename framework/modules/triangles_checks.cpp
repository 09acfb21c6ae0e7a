// Module 02's graded checks. PLACEHOLDER until the module is built.
#include "modules/registry.h"

namespace gfxlab {

std::vector<Check> triangles_checks() {
  return {};
}

}  // namespace gfxlab
