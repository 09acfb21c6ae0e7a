#include "gl/context.h"

#include <gtest/gtest.h>

#include <glad/gl.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "gl/render_target.h"
#include "image/image.h"

namespace gfxlab {
namespace {

bool env_set(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr && *value != '\0';
}

int gl_version_times_ten() {
  GLint major = 0;
  GLint minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  return major * 10 + minor;
}

/// Clears a small FBO to `c` and reads back its first pixel, proving the context draws.
Color clear_and_read(Color c) {
  const RenderTarget target({.width = 2, .height = 2});
  target.bind();
  glClearColor(c.r, c.g, c.b, c.a);
  glClear(GL_COLOR_BUFFER_BIT);
  return target.read_color().at(1, 1);
}

TEST(HeadlessContext, IsAMesaCoreProfileOfAtLeast33) {
  const auto context = create_headless_context();
  EXPECT_EQ(context->kind(), "OSMesa");
  const std::string description = context->description();
  EXPECT_NE(description.find("Core Profile"), std::string::npos) << description;
  EXPECT_NE(description.find("Mesa"), std::string::npos) << description;
  EXPECT_GE(gl_version_times_ten(), 33) << description;
  GLint profile = 0;
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  EXPECT_NE(profile & GL_CONTEXT_CORE_PROFILE_BIT, 0) << description;
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(HeadlessContext, SeveralContextsOneAfterAnotherEachWork) {
  for (int i = 0; i < 3; ++i) {
    const auto context = create_headless_context();
    const float level = 0.25f * static_cast<float>(i + 1);
    const Color pixel = clear_and_read(Color(level, 0, 0, 1));
    EXPECT_EQ(quantize_channel(pixel.r), quantize_channel(level)) << "context " << i;
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << "context " << i;
  }
}

TEST(HeadlessContext, TwoLiveContextsCanTakeTurns) {
  const auto first = create_headless_context();
  const auto second = create_headless_context();
  first->make_current();
  EXPECT_EQ(quantize_channel(clear_and_read(Color(0, 1, 0, 1)).g), 255);
  second->make_current();
  EXPECT_EQ(quantize_channel(clear_and_read(Color(0, 0, 1, 1)).b), 255);
  first->make_current();
  EXPECT_GE(gl_version_times_ten(), 33);
}

TEST(WindowContext, InvisibleWindowClearsAndAnswersGlGetString) {
  if (!env_set("DISPLAY"))
    GTEST_SKIP() << "DISPLAY is not set: window tests need a display (CI runs them under xvfb-run)";
  const auto context =
      create_window_context({.width = 64, .height = 48, .title = "gfxlab test", .visible = false});
  EXPECT_EQ(context->kind(), "GLFW");
  ASSERT_NE(context->window(), nullptr);
  ASSERT_NE(glGetString(GL_VERSION), nullptr);
  ASSERT_NE(glGetString(GL_RENDERER), nullptr);
  EXPECT_GE(gl_version_times_ten(), 33) << context->description();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glClearColor(1, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  // The window's own context can draw off-screen too.
  EXPECT_EQ(quantize_channel(clear_and_read(Color(1, 1, 0, 1)).g), 255);
}

TEST(WindowContext, WithoutADisplayTheErrorPointsToTheHeadlessCommands) {
  if (env_set("DISPLAY") || env_set("WAYLAND_DISPLAY"))
    GTEST_SKIP() << "a display is available, so a window opens";
  try {
    create_window_context({.visible = false});
    FAIL() << "expected std::runtime_error without a display";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("no display"), std::string::npos) << what;
    EXPECT_NE(what.find("gfxlab render"), std::string::npos) << what;
    EXPECT_NE(what.find("gfxlab compare"), std::string::npos) << what;
    EXPECT_NE(what.find("xvfb-run"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace gfxlab
