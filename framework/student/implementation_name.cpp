// Compiled into each student object library (see gfxlab_add_student), so a binary knows which
// student code it carries ("solutions", "assignments", a submission's path, or a test fixture) and
// the directory its GLSL files are read from.
#include "module_api/implementation.h"

namespace gfxlab {

const char* student_implementation() {
  return GFXLAB_STUDENT_IMPL;
}

std::filesystem::path student_directory() {
  return GFXLAB_STUDENT_DIR;
}

}  // namespace gfxlab
