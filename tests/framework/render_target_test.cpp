#include "gl/render_target.h"

#include <gtest/gtest.h>

#include <array>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "core/errors.h"
#include "gl/context.h"
#include "gl/shader.h"

namespace gfxlab {
namespace {

const char* const kVertex = R"(#version 330 core
layout(location = 0) in vec2 position;
void main() { gl_Position = vec4(position, 0.0, 1.0); }
)";

const char* const kFragment = R"(#version 330 core
out vec4 color;
void main() { color = vec4(1.0, 0.0, 0.0, 1.0); }
)";

/// The target's red channel as rows of '#' (255), '.' (0) and '+' (in between), top row first.
std::string red_as_ascii(const Image& image) {
  std::ostringstream out;
  for (int y = image.height() - 1; y >= 0; --y) {
    for (int x = 0; x < image.width(); ++x) {
      const int q = quantize_channel(image.at(x, y).r);
      out << (q == 255 ? '#' : q == 0 ? '.' : '+');
    }
    out << '\n';
  }
  return out.str();
}

class RenderTargetTest : public ::testing::Test {
 protected:
  /// Draws one red triangle (NDC xy corners) into whatever framebuffer is bound.
  void draw_triangle(const std::array<float, 6>& corners) {
    const ShaderProgram program = ShaderProgram::from_sources("solid.vert", kVertex, "solid.frag", kFragment);
    GLuint vao = 0;
    GLuint vbo = 0;
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(1, &vbo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, sizeof(corners), corners.data(), GL_STATIC_DRAW);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(0);
    program.use();
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDeleteBuffers(1, &vbo);
    glDeleteVertexArrays(1, &vao);
  }

  static void clear_black() {
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
  }

  std::unique_ptr<GlContext> context_ = create_headless_context();
};

TEST_F(RenderTargetTest, ClearReadsBackTheQuantisedColourExactly) {
  const RenderTarget target({.width = 7, .height = 5});
  target.bind();
  const Color c(0.2f, 0.4f, 0.6f, 0.8f);
  glClearColor(c.r, c.g, c.b, c.a);
  glClear(GL_COLOR_BUFFER_BIT);
  const Image image = target.read_color();
  ASSERT_EQ(image.width(), 7);
  ASSERT_EQ(image.height(), 5);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 7; ++x)
      for (int k = 0; k < 4; ++k)
        ASSERT_EQ(quantize_channel(image.at(x, y)[k]), quantize_channel(c[k]))
            << x << "," << y << " channel " << k;
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(RenderTargetTest, TheOriginIsBottomLeft) {
  const RenderTarget target({.width = 8, .height = 8});
  target.bind();
  clear_black();
  draw_triangle({-10, 0, 10, 0, 0, -10});  // top edge on y = 0: covers the bottom half
  const Image image = target.read_color();
  const std::string expected =
      "........\n"
      "........\n"
      "........\n"
      "........\n"
      "########\n"
      "########\n"
      "########\n"
      "########\n";
  EXPECT_EQ(red_as_ascii(image), expected);
  EXPECT_EQ(quantize_channel(image.at(0, 0).r), 255);
  EXPECT_EQ(quantize_channel(image.at(0, 7).r), 0);
}

TEST_F(RenderTargetTest, DepthIsAttachedOnlyWhenAskedFor) {
  const auto depth_type = [](const RenderTarget& target) {
    glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer());
    GLint type = -1;
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT,
                                          GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
    return type;
  };
  const RenderTarget flat({.width = 4, .height = 4});
  EXPECT_FALSE(flat.has_depth());
  EXPECT_EQ(depth_type(flat), GL_NONE);
  EXPECT_THROW(static_cast<void>(flat.read_depth()), std::logic_error);

  const RenderTarget deep({.width = 4, .height = 4, .depth = true});
  EXPECT_TRUE(deep.has_depth());
  EXPECT_EQ(depth_type(deep), GL_RENDERBUFFER);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(RenderTargetTest, ReadDepthReturnsTheClearedDepth) {
  for (const int samples : {1, 4}) {
    const RenderTarget target({.width = 3, .height = 2, .depth = true, .samples = samples});
    target.bind();
    glClearDepth(0.25);
    glClear(GL_DEPTH_BUFFER_BIT);
    const DepthBuffer depth = target.read_depth();
    ASSERT_EQ(depth.width(), 3);
    ASSERT_EQ(depth.height(), 2);
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 3; ++x)
        EXPECT_NEAR(depth.at(x, y), 0.25f, 1e-6f) << x << "," << y << " samples " << samples;
  }
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(RenderTargetTest, MultisamplingResolvesEdgesToIntermediateValues) {
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  std::cout << "GL_MAX_SAMPLES = " << max_samples << "\n";
  RecordProperty("gl_max_samples", max_samples);
  ASSERT_GE(max_samples, 4);

  const std::array<float, 6> lower_right = {-1, -1, 1, -1, 1, 1};  // diagonal edge through the pixel centres
  const RenderTarget aliased({.width = 8, .height = 8});
  aliased.bind();
  clear_black();
  draw_triangle(lower_right);
  const std::string hard = red_as_ascii(aliased.read_color());
  EXPECT_EQ(hard.find('+'), std::string::npos) << hard;

  const RenderTarget msaa({.width = 8, .height = 8, .samples = 4});
  msaa.bind();
  clear_black();
  draw_triangle(lower_right);
  const Image image = msaa.read_color();
  const std::string soft = red_as_ascii(image);
  for (int i = 0; i < 8; ++i) {
    const int q = quantize_channel(image.at(i, i).r);  // the diagonal pixels are cut in half by the edge
    EXPECT_GT(q, 0) << "pixel " << i << "," << i << "\n" << soft;
    EXPECT_LT(q, 255) << "pixel " << i << "," << i << "\n" << soft;
  }
  EXPECT_EQ(quantize_channel(image.at(7, 0).r), 255) << soft;  // inside
  EXPECT_EQ(quantize_channel(image.at(0, 7).r), 0) << soft;    // outside
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(RenderTargetTest, ReadBackLeavesTheCallersBindingsAlone) {
  const RenderTarget first({.width = 2, .height = 2, .samples = 4});
  const RenderTarget second({.width = 2, .height = 2});
  second.bind();
  static_cast<void>(first.read_color());
  GLint draw = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw);
  EXPECT_EQ(static_cast<GLuint>(draw), second.framebuffer());
}

TEST_F(RenderTargetTest, BadSpecsAreRejected) {
  EXPECT_THROW(RenderTarget({.width = 0, .height = 4}), InputError);
  EXPECT_THROW(RenderTarget({.width = 4, .height = -1}), InputError);
  EXPECT_THROW(RenderTarget({.width = 4, .height = 4, .samples = 0}), InputError);
  EXPECT_THROW(RenderTarget({.width = 4, .height = 4, .samples = 4096}), InputError);
}

}  // namespace
}  // namespace gfxlab
