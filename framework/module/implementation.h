#pragma once
// Which student code this binary was linked with.

#include <cstring>

namespace gfxlab {

/// "solutions", "assignments", a submission directory, or "fixture:<name>" (grader tests).
const char* student_implementation();

/// True when the linked student code is the reference solutions.
inline bool is_reference_build() {
  return std::strcmp(student_implementation(), "solutions") == 0;
}

}  // namespace gfxlab
