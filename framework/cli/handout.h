#pragma once
// The student handout: the tree a course gives its students.

#include <filesystem>
#include <vector>

namespace gfxlab {

/// Writes the student tree into `out` (which must not exist or be empty): the project's sources,
/// data, shaders, tests and scripts, without solutions/, without the hidden checks' goldens, without
/// the grader's own tests and fixture submissions, and without build directories. Its CMake default
/// is then GFXLAB_IMPL=assignments. Returns the files written (relative paths).
std::vector<std::filesystem::path> write_handout(const std::filesystem::path& out);

}  // namespace gfxlab
