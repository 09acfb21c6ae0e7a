#include "image/image.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/errors.h"
#include "support/build_paths.h"

namespace gfxlab {
namespace {

TEST(Image, QuantizeRoundsToNearestAndClamps) {
  EXPECT_EQ(quantize_channel(0.0f), 0);
  EXPECT_EQ(quantize_channel(1.0f), 255);
  EXPECT_EQ(quantize_channel(-3.0f), 0);
  EXPECT_EQ(quantize_channel(7.0f), 255);
  EXPECT_EQ(quantize_channel(std::numeric_limits<float>::quiet_NaN()), 0);
  EXPECT_EQ(quantize_channel(0.5f), 128);  // 127.5 rounds up
  EXPECT_EQ(quantize_channel(127.4f / 255.0f), 127);
}

TEST(Image, PngRoundTripKeepsBottomLeftOrigin) {
  Image image(3, 2, Color(0, 0, 0, 1));
  image.at(0, 0) = Color(1, 0, 0, 1);  // bottom-left red
  image.at(2, 1) = Color(0, 0, 1, 1);  // top-right blue
  const auto path = std::filesystem::path(testing::test_tmp()) / "roundtrip.png";
  write_png(path, image);
  const Image back = read_png(path);
  ASSERT_EQ(back.width(), 3);
  ASSERT_EQ(back.height(), 2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x)
      for (int k = 0; k < 4; ++k) EXPECT_FLOAT_EQ(back.at(x, y)[k], image.at(x, y)[k]) << x << "," << y;
  // PNG order is top row first: the first stored pixel is the top-left one (black here).
  const auto rows = image.to_rgba8_top_down();
  EXPECT_EQ(rows[0], 0);
  EXPECT_EQ(rows[(1 * 3 + 0) * 4 + 0], 255);  // second row (bottom) starts with red
}

TEST(Image, ReadingAMissingPngNamesTheFile) {
  try {
    read_png("/nonexistent/dir/missing.png");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.png"), std::string::npos) << e.what();
  }
}

TEST(Image, BadSizesAreRejected) {
  EXPECT_THROW(Image(0, 10), InputError);
  EXPECT_THROW(Image(10, -1), InputError);
  EXPECT_THROW(Image(100000, 1), InputError);
}

TEST(Framebuffer, DepthBufferOnlyWhenAskedFor) {
  Framebuffer flat(8, 8, false);
  EXPECT_FALSE(flat.depth.has_value());
  Framebuffer deep(8, 8, true);
  ASSERT_TRUE(deep.depth.has_value());
  EXPECT_FLOAT_EQ(deep.depth->at(3, 3), 1.0f);
}

TEST(Framebuffer, OutOfBoundsWritesAreDroppedAndTheFirstIsNamed) {
  Framebuffer fb(4, 4, false);
  EXPECT_TRUE(fb.set_pixel(1, 1, Color(1)));
  EXPECT_FALSE(fb.set_pixel(4, 0, Color(1)));
  EXPECT_FALSE(fb.set_pixel(-1, 2, Color(1)));
  EXPECT_EQ(fb.out_of_bounds_writes(), 2u);
  ASSERT_TRUE(fb.first_out_of_bounds().has_value());
  EXPECT_EQ(fb.first_out_of_bounds()->first, 4);
}

TEST(Framebuffer, DepthOnlyHasADepthBufferAndNoColourAndStoresNoWrites) {
  Framebuffer fb = Framebuffer::depth_only(6, 3);
  EXPECT_FALSE(fb.has_color());
  EXPECT_TRUE(fb.color.empty());
  EXPECT_EQ(fb.width(), 6);
  EXPECT_EQ(fb.height(), 3);
  ASSERT_TRUE(fb.depth.has_value());
  EXPECT_FLOAT_EQ(fb.depth->at(5, 2), 1.0f);
  EXPECT_FALSE(fb.set_pixel(1, 1, Color(1)));  // inside: masked, not out of bounds
  EXPECT_EQ(fb.out_of_bounds_writes(), 0u);
  EXPECT_FALSE(fb.set_pixel(6, 0, Color(1)));  // outside: counted as in any framebuffer
  EXPECT_EQ(fb.out_of_bounds_writes(), 1u);
  EXPECT_THROW(Framebuffer::depth_only(0, 4), InputError);
}

}  // namespace
}  // namespace gfxlab

namespace gfxlab {
namespace {

TEST(Image, AccessOutsideTheImageThrowsNamingThePixel) {
  Image image(4, 3);
  try {
    image.at(4, 1) = Color(1);
    FAIL() << "expected std::out_of_range";
  } catch (const std::out_of_range& e) {
    EXPECT_STREQ(e.what(), "pixel (4, 1) is outside the 4x3 image");
  }
  EXPECT_THROW(static_cast<const Image&>(image).at(0, -1), std::out_of_range);
  EXPECT_NO_THROW(image.at(3, 2));
}

}  // namespace
}  // namespace gfxlab
