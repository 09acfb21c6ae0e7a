#pragma once
// Module 08's graded checks (framework/modules/keyframing_checks.cpp).

#include <vector>

#include "module/check.h"

namespace gfxlab {

/// Module 08's graded checks, in task order.
std::vector<Check> keyframing_checks();

}  // namespace gfxlab
