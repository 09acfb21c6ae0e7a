#include "gl/debug.h"

#include <gtest/gtest.h>

#include <string>

#include "gl/context.h"

namespace gfxlab {
namespace {

TEST(GlDebug, ErrorStringsNameTheEnum) {
  EXPECT_EQ(gl_error_string(GL_NO_ERROR), "GL_NO_ERROR");
  EXPECT_EQ(gl_error_string(GL_INVALID_ENUM), "GL_INVALID_ENUM");
  EXPECT_EQ(gl_error_string(GL_INVALID_FRAMEBUFFER_OPERATION), "GL_INVALID_FRAMEBUFFER_OPERATION");
  EXPECT_EQ(gl_error_string(0x1234), "GL error 0x1234");
}

#ifdef GFXLAB_GL_DEBUG
TEST(GlDebug, DebugBuildsPrintGlErrorsToStderr) {
  const auto context = create_headless_context();
  if (!GLAD_GL_KHR_debug) GTEST_SKIP() << "this GL has no KHR_debug";
  ::testing::internal::CaptureStderr();
  glEnable(0xFFFF);  // not a capability: GL_INVALID_ENUM
  const std::string printed = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_ENUM));
  EXPECT_NE(printed.find("gl debug [api/error/"), std::string::npos) << printed;
}
#endif

}  // namespace
}  // namespace gfxlab
