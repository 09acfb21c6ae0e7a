#include "support/build_paths.h"

namespace gfxlab::testing {

std::string test_tmp() {
  return GFXLAB_TEST_TMP;
}

std::string gfxlab_binary() {
  return GFXLAB_BINARY;
}

std::string grader_binary() {
  return GFXLAB_GRADER;
}

std::string runner_binary() {
  return GFXLAB_RUNNER;
}

std::string cmake_binary() {
  return GFXLAB_CMAKE;
}

std::string fixture_dir() {
#if defined(GFXLAB_FIXTURE_DIR)
  return GFXLAB_FIXTURE_DIR;
#else
  return "";
#endif
}

}  // namespace gfxlab::testing
