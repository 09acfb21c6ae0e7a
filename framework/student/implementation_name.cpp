// Compiled into each student object library (see gfxlab_add_student), so a binary knows which
// student code it carries: "solutions", "assignments", a submission's path, or a test fixture.
#include "module/implementation.h"

namespace gfxlab {

const char* student_implementation() {
  return GFXLAB_STUDENT_IMPL;
}

}  // namespace gfxlab
