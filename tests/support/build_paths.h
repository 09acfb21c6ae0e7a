#pragma once
// Where this build's programs and scratch space are. The paths are the build tree's own, so they are
// compiled into one unit (build_paths.cpp) alone: every test unit compiles the same in any clone of
// the project, and ccache reuses it there (tests/CMakeLists.txt).

#include <string>

namespace gfxlab::testing {

/// The tests' scratch directory (build/tests/tmp): everything a test writes goes under it.
std::string test_tmp();
/// The `gfxlab` binary of this build.
std::string gfxlab_binary();
/// The grader (`gfxlab-grade`) of this build.
std::string grader_binary();
/// The check runner (`gfxlab-check`) of this build.
std::string runner_binary();
/// The cmake that configured this build.
std::string cmake_binary();
/// The directory of the grader tests' fixture runners ("" where the tree has no fixtures).
std::string fixture_dir();

}  // namespace gfxlab::testing
