// 01.1 and 01.2 (and 01.3 on hand-picked lines): exact pixel sets written as ASCII art.
// '#' is a drawn pixel, '.' an untouched one; the top row is printed first, as on screen.
#include <gtest/gtest.h>

#include "contracts/dda_lines.h"
#include "support/raster_ascii.h"

namespace gfxlab {
namespace {

using DrawLine = void (*)(const Line&, Framebuffer&);

Line white_line(float x0, float y0, float x1, float y1) {
  return {{{x0, y0}, Color(1, 1, 1, 1)}, {{x1, y1}, Color(1, 1, 1, 1)}};
}

/// Draws `line` into a framebuffer the size of `expected` and compares the pixel sets.
void expect_raster(DrawLine draw, const Line& line, const std::string& expected_art) {
  const std::vector<std::string> expected = testing::art(expected_art);
  ASSERT_FALSE(expected.empty());
  Framebuffer fb(static_cast<int>(expected[0].size()), static_cast<int>(expected.size()), false);
  draw(line, fb);
  const std::vector<std::string> actual = testing::drawn_rows(fb.color);
  EXPECT_EQ(fb.out_of_bounds_writes(), 0u);
  EXPECT_EQ(actual, expected) << "line (" << line.start.position.x << ", " << line.start.position.y
                              << ") -> (" << line.end.position.x << ", " << line.end.position.y << ")\n"
                              << testing::side_by_side(expected, actual);
}

// ---- 01.1 DDA ------------------------------------------------------------------------------------

TEST(DdaLines, DdaShallowLineOnePixelPerColumn) {
  // Pixel centres (1,1) to (6,3): slope 2/5, v = 1, 1.4, 1.8, 2.2, 2.6, 3.0 rounded.
  expect_raster(dda_lines::draw_line_dda, white_line(1.5f, 1.5f, 6.5f, 3.5f), R"(
    ........
    .....##.
    ...##...
    .##.....
    ........)");
}

TEST(DdaLines, DdaSteepRightToLeftLineOnePixelPerRow) {
  // (5,5) down to (2,0): steep, so x and y swap roles; slope 3/5 per row.
  expect_raster(dda_lines::draw_line_dda, white_line(5.5f, 5.5f, 2.5f, 0.5f), R"(
    .....#.
    ....#..
    ....#..
    ...#...
    ...#...
    ..#....)");
}

TEST(DdaLines, DdaRoundsHalfUpAtTies) {
  // Slope 1/2 from centre (0,0): at u = 1 the line is at v = 0.5, which rounds up.
  expect_raster(dda_lines::draw_line_dda, white_line(0.5f, 0.5f, 2.5f, 1.5f), R"(
    .##
    #..)");
}

TEST(DdaLines, DdaSubPixelEndpointsRoundToTheirPixels) {
  expect_raster(dda_lines::draw_line_dda, white_line(0.8f, 2.3f, 4.2f, 2.3f), R"(
    ......
    #####.
    ......
    ......)");
}

TEST(DdaLines, DdaZeroLengthLineIsOnePixel) {
  expect_raster(dda_lines::draw_line_dda, white_line(3.5f, 1.5f, 3.5f, 1.5f), R"(
    .....
    ...#.
    .....)");
}

TEST(DdaLines, DdaAllEightOctantsFromTheCentre) {
  // Eight lines from the centre pixel (4,4) of a 9x9 framebuffer, to the corners and edge midpoints.
  Framebuffer fb(9, 9, false);
  const float c = 4.5f;
  for (auto [dx, dy] : {std::pair{4, 0}, {4, 4}, {0, 4}, {-4, 4}, {-4, 0}, {-4, -4}, {0, -4}, {4, -4}})
    dda_lines::draw_line_dda(white_line(c, c, c + static_cast<float>(dx), c + static_cast<float>(dy)), fb);
  const auto expected = testing::art(R"(
    #...#...#
    .#..#..#.
    ..#.#.#..
    ...###...
    #########
    ...###...
    ..#.#.#..
    .#..#..#.
    #...#...#)");
  EXPECT_EQ(testing::drawn_rows(fb.color), expected)
      << testing::side_by_side(expected, testing::drawn_rows(fb.color));
}

TEST(DdaLines, DdaInterpolatesColoursAlongTheMajorAxis) {
  Framebuffer fb(5, 1, false);
  dda_lines::draw_line_dda({{{0.5f, 0.5f}, Color(1, 0, 0, 1)}, {{4.5f, 0.5f}, Color(0, 0, 1, 1)}}, fb);
  for (int x = 0; x < 5; ++x) {
    const float t = static_cast<float>(x) / 4.0f;
    EXPECT_NEAR(fb.color.at(x, 0).r, 1.0f - t, 1e-6f) << "pixel " << x;
    EXPECT_NEAR(fb.color.at(x, 0).b, t, 1e-6f) << "pixel " << x;
  }
  // Drawn right to left, the start's colour is still at the start.
  Framebuffer back(5, 1, false);
  dda_lines::draw_line_dda({{{4.5f, 0.5f}, Color(1, 0, 0, 1)}, {{0.5f, 0.5f}, Color(0, 0, 1, 1)}}, back);
  EXPECT_NEAR(back.color.at(4, 0).r, 1.0f, 1e-6f);
  EXPECT_NEAR(back.color.at(0, 0).b, 1.0f, 1e-6f);
  EXPECT_NEAR(back.color.at(2, 0).r, 0.5f, 1e-6f);
}

// ---- 01.2 Bresenham ------------------------------------------------------------------------------

TEST(DdaLines, BresenhamShallowLineMatchesDda) {
  expect_raster(dda_lines::draw_line_bresenham, white_line(1.5f, 1.5f, 6.5f, 3.5f), R"(
    ........
    .....##.
    ...##...
    .##.....
    ........)");
}

TEST(DdaLines, BresenhamSteepRightToLeftLine) {
  expect_raster(dda_lines::draw_line_bresenham, white_line(5.5f, 5.5f, 2.5f, 0.5f), R"(
    .....#.
    ....#..
    ....#..
    ...#...
    ...#...
    ..#....)");
}

TEST(DdaLines, BresenhamDoesNotAdvanceAtTies) {
  // D = 2 dy - dx = 0 at the first step: y stays (unlike DDA's round-half-up).
  expect_raster(dda_lines::draw_line_bresenham, white_line(0.5f, 0.5f, 2.5f, 1.5f), R"(
    ..#
    ##.)");
}

TEST(DdaLines, BresenhamRoundsEndpointsFirst) {
  // (0.8, 2.3) and (4.2, 2.3) are in pixels (0, 2) and (4, 2).
  expect_raster(dda_lines::draw_line_bresenham, white_line(0.8f, 2.3f, 4.2f, 2.3f), R"(
    ......
    #####.
    ......
    ......)");
}

TEST(DdaLines, BresenhamAllEightOctantsFromTheCentre) {
  Framebuffer fb(9, 9, false);
  const float c = 4.5f;
  // Slopes 1/2 and 2 in every octant, so each octant's symmetry case is exercised.
  for (auto [dx, dy] : {std::pair{4, 2}, {2, 4}, {-2, 4}, {-4, 2}, {-4, -2}, {-2, -4}, {2, -4}, {4, -2}})
    dda_lines::draw_line_bresenham(white_line(c, c, c + static_cast<float>(dx), c + static_cast<float>(dy)),
                                   fb);
  // Worked by hand: (4,2) gives (4,4) (5,4) (6,5) (7,5) (8,6), since D = 0 at the first step does not
  // advance. Lines drawn right to left are stepped from their far end after the swap, so (-4,2)
  // gives (0,6) (1,6) (2,5) (3,5) (4,4): not the mirror image of (4,2). The star is not symmetric.
  const auto expected = testing::art(R"(
    ..#...#..
    ...#.#...
    ##.#.#..#
    ..###.##.
    ....##...
    ..##.###.
    ##.#.#..#
    ..#...#..
    ..#...#..)");
  EXPECT_EQ(testing::drawn_rows(fb.color), expected)
      << testing::side_by_side(expected, testing::drawn_rows(fb.color));
}

// ---- 01.3 diamond exit, hand-picked ---------------------------------------------------------------

TEST(DdaLines, DiamondExitIsHalfOpenAtTheEnd) {
  // From centre (1,1) to centre (5,1): the start's pixel is drawn, the end's is not.
  expect_raster(dda_lines::draw_line_diamond_exit, white_line(1.5f, 1.5f, 5.5f, 1.5f), R"(
    .......
    .####..
    .......)");
}

TEST(DdaLines, DiamondExitZeroLengthDrawsNothing) {
  expect_raster(dda_lines::draw_line_diamond_exit, white_line(2.5f, 1.5f, 2.5f, 1.5f), R"(
    .....
    .....
    .....)");
}

TEST(DdaLines, DiamondExitHorizontalLineOnARowBoundaryTakesTheRowBelow) {
  // y = 2 lies between rows 1 and 2; llvmpipe's fill rule gives it to row 1.
  expect_raster(dda_lines::draw_line_diamond_exit, white_line(0.0f, 2.0f, 5.0f, 2.0f), R"(
    .....
    .....
    #####
    .....)");
}

TEST(DdaLines, DiamondExitVerticalLineDrawnDownwardsAsLlvmpipeDoes) {
  // Centre (1,5) down to centre (1,1): llvmpipe (Mesa 22.3) draws rows 2..4, leaving out the start's
  // pixel as well as the end's: one pixel fewer than the specification's diamond-exit rule gives.
  expect_raster(dda_lines::draw_line_diamond_exit, white_line(1.5f, 5.5f, 1.5f, 1.5f), R"(
    ...
    ...
    .#.
    .#.
    .#.
    ...
    ...)");
}

}  // namespace
}  // namespace gfxlab
