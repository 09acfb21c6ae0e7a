// Step-through (the viewer's replay of the CPU version's pixel writes): every pixel modules 01-04
// draw comes through Framebuffer::set_pixel, so replaying all writes gives the CPU image exactly,
// replaying k gives exactly the first k, and the DDA is seen walking its line one pixel at a time.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <utility>

#include "image/compare.h"
#include "modules/registry.h"
#include "support/build_paths.h"
#include "viewer/viewer_session.h"

namespace gfxlab {
namespace {

namespace fs = std::filesystem;

std::size_t module_index(const viewer::ViewerSession& session, const std::string& slug) {
  for (std::size_t i = 0; i < session.module_count(); ++i)
    if (session.info(i).slug == slug) return i;
  ADD_FAILURE() << "no module " << slug;
  return 0;
}

std::size_t pixels_off_background(const Image& image, const Color& background) {
  std::size_t count = 0;
  for (const Color& c : image.pixels()) count += c != background;
  return count;
}

TEST(ViewerStepThrough, ReplayingEveryWriteGivesTheCpuImageOfModules01To04) {
  viewer::ViewerSession session(all_modules());
  GlSession gl;
  for (const char* slug : {"dda_lines", "triangles", "barycentrics", "zbuffer"}) {
    session.select_module(module_index(session, slug));
    session.set_render_size(96, 64);
    session.set_record_writes(true);
    session.render(gl);
    ASSERT_TRUE(session.cpu().error.empty()) << slug << ": " << session.cpu().error;
    const std::vector<PixelWrite>& writes = session.cpu().writes;
    EXPECT_GT(writes.size(), 20u) << slug;
    EXPECT_EQ(compare_images(session.replay(writes.size()), session.cpu().image).max_abs_any(), 0) << slug;
    EXPECT_EQ(pixels_off_background(session.replay(0), session.scene().background), 0u) << slug;
    session.set_record_writes(false);
    session.render(gl);
    EXPECT_TRUE(session.cpu().writes.empty()) << slug << ": nothing is recorded unless asked";
  }
}

TEST(ViewerStepThrough, TheWriteLogTellsPassedFromRejectedFragmentsAndTheirDepthWrites) {
  WriteLog log;
  float depth[6] = {1, 0.5f, 0.3f, 0.2f, 0.1f, 1};  // one row of a depth buffer
  log.depth_access(1, 1, depth[1]);                 // passes: its colour follows
  log.pixel(1, 1, Color(1, 0, 0, 1));
  depth[1] = 0.4f;                   // its depth write, through the same reference
  log.depth_access(2, 1, depth[2]);  // rejected: no colour follows, the depth stays
  log.depth_access(3, 1, depth[3]);  // passes
  log.pixel(3, 1, Color(0, 1, 0, 1));
  log.depth_access(5, 1, depth[5]);  // a depth-only write: no colour, but the depth changes
  depth[5] = 0.7f;
  log.depth_access(4, 1, depth[4]);  // rejected, the last event
  const std::vector<PixelWrite> writes = log.take();
  ASSERT_EQ(writes.size(), 4u);
  EXPECT_EQ(writes[0].kind, WriteKind::Pixel);
  EXPECT_EQ(writes[1].kind, WriteKind::DepthRejected);
  EXPECT_EQ(writes[1].x, 2);
  EXPECT_FLOAT_EQ(writes[1].depth, 0.3f);
  EXPECT_EQ(writes[2].kind, WriteKind::Pixel);
  EXPECT_EQ(writes[2].x, 3);
  EXPECT_EQ(writes[3].kind, WriteKind::DepthRejected);
  EXPECT_EQ(writes[3].x, 4);
  const Image replayed = replay_writes(Image(6, 3, Color(0, 0, 0, 1)), writes, writes.size());
  EXPECT_EQ(replayed.at(2, 1), Color(0, 0, 0, 1)) << "a rejected fragment leaves its pixel alone";
  EXPECT_EQ(replayed.at(3, 1), Color(0, 1, 0, 1));
}

TEST(ViewerStepThrough, Module02RecordsEachSampleWriteThenTheResolve) {
  viewer::ViewerSession session(all_modules());
  GlSession gl;
  session.select_module(module_index(session, "triangles"));
  session.set_render_size(48, 32);
  session.set_parameter("samples", "4");
  session.set_record_writes(true);
  session.render(gl);
  ASSERT_TRUE(session.cpu().error.empty()) << session.cpu().error;
  const std::vector<PixelWrite>& writes = session.cpu().writes;
  std::size_t samples = 0, last_sample = 0, pixels_after = 0;
  for (std::size_t i = 0; i < writes.size(); ++i)
    if (writes[i].kind == WriteKind::Sample) {
      ++samples;
      last_sample = i + 1;
      EXPECT_GE(writes[i].sample, 0);
      EXPECT_LT(writes[i].sample, 4);
    }
  for (std::size_t i = last_sample; i < writes.size(); ++i)
    pixels_after += writes[i].kind == WriteKind::Pixel;
  EXPECT_GT(samples, 100u);
  EXPECT_EQ(pixels_after, 48u * 32u) << "the resolve writes every pixel once, after the samples";
  // The samples' means replayed before the resolve already give the image (within a rounding step).
  EXPECT_LE(compare_images(session.replay(last_sample), session.cpu().image).max_abs_any(), 1);
  EXPECT_EQ(compare_images(session.replay(writes.size()), session.cpu().image).max_abs_any(), 0);
}

TEST(ViewerStepThrough, TheDdaWalksItsLineOnePixelAtATimeAndStepKShowsExactlyTheFirstK) {
  const fs::path scene = fs::path(testing::test_tmp()) / "step_through" / "one_line.json";
  fs::create_directories(scene.parent_path());
  std::ofstream(scene) << R"({"size": [40, 30], "lines": [{"from": [2.5, 3.5], "to": [35.5, 21.5]}]})";
  viewer::ViewerSession session(all_modules());
  session.select_module(module_index(session, "dda_lines"));
  session.open_scene(scene.string());
  session.set_render_size(40, 30);
  session.set_record_writes(true);
  GlSession gl;
  session.render(gl);
  ASSERT_TRUE(session.cpu().error.empty()) << session.cpu().error;
  const std::vector<PixelWrite>& writes = session.cpu().writes;
  ASSERT_EQ(writes.size(), 34u) << "one pixel per column from x = 2 to 35";
  std::set<std::pair<int, int>> pixels;
  for (std::size_t i = 0; i < writes.size(); ++i) {
    pixels.insert({writes[i].x, writes[i].y});
    if (i == 0) continue;
    EXPECT_EQ(writes[i].x, writes[i - 1].x + 1) << "write " << i << ": one column on";
    EXPECT_LE(std::abs(writes[i].y - writes[i - 1].y), 1) << "write " << i;
  }
  EXPECT_EQ(pixels.size(), writes.size()) << "no pixel written twice";
  const Color background = session.scene().background;
  for (const std::size_t k : {std::size_t{0}, std::size_t{1}, std::size_t{17}, writes.size()}) {
    const Image partial = session.replay(k);
    EXPECT_EQ(pixels_off_background(partial, background), k) << "step " << k;
    for (std::size_t i = 0; i < k; ++i) EXPECT_EQ(partial.at(writes[i].x, writes[i].y), writes[i].color);
  }
}

}  // namespace
}  // namespace gfxlab
