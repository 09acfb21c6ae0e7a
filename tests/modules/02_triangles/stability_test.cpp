// Module 02 stability suite: non-finite corners, billion-pixel, zero-area and coincident triangles,
// and watertightness (a mesh covering the screen touches every pixel exactly once, CPU and GL).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "contracts/triangles.h"
#include "image/compare.h"
#include "module_api/gl_session.h"
#include "module_api/render.h"
#include "modules/02_triangles/scene.h"
#include "modules/registry.h"
#include "support/raster_ascii.h"

namespace gfxlab {
namespace {

Triangle2D flat(glm::vec2 a, glm::vec2 b, glm::vec2 c, Color color = Color(1, 1, 1, 1)) {
  return {{Vertex2D{a, color}, Vertex2D{b, color}, Vertex2D{c, color}}};
}

Scene scene_of(std::vector<Triangle2D> list, int width = 64, int height = 48) {
  Scene scene;
  scene.name = "stability";
  scene.file = "stability.json";
  scene.width = width;
  scene.height = height;
  scene.triangles = std::move(list);
  return scene;
}

struct Both {
  RenderOutput cpu, gl;
};

Both render_both(const Scene& scene, const char* samples, GlSession& gl) {
  auto module = find_module("02");
  ParameterValues params(module->info().parameters);
  params.set("samples", samples);
  return {render_cpu(*module, scene, scene.width, scene.height, params),
          render_gl(*module, scene, scene.width, scene.height, params, gl)};
}

int drawn_count(const Image& image) {
  int n = 0;
  for (const std::string& row : testing::drawn_rows(image))
    for (char c : row) n += c == '#';
  return n;
}

TEST(TrianglesStability, NonFiniteCornersAreDroppedAndNamed) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  const Scene scene = scene_of({flat({2, 2}, {20, 2}, {2, 20}), flat({nan, 3}, {30, 3}, {30, 30}),
                                flat({40, 3}, {inf, 3}, {50, 30}), flat({1, 1}, {2, 1}, {1, -inf})});
  GlSession gl;
  for (const char* samples : {"1", "4", "16"}) {
    const Both out = render_both(scene, samples, gl);
    EXPECT_FALSE(has_non_finite(out.cpu.image));
    EXPECT_FALSE(has_non_finite(out.gl.image));
    for (const char* name : {"stability.json: triangles[1]", "triangles[2]", "triangles[3]"}) {
      EXPECT_TRUE(out.cpu.log.mentions(name)) << name;
      EXPECT_TRUE(out.gl.log.mentions(name)) << name;
    }
    EXPECT_FALSE(out.cpu.log.mentions("triangles[0]"));
    EXPECT_EQ(compare_images(out.cpu.image, out.gl.image, 1).differing_pixels, 0u) << samples;
  }
}

TEST(TrianglesStability, BillionPixelTrianglesAreClippedNotWalked) {
  // Half planes a billion pixels wide: their clipped pieces must fill exactly the right pixels.
  const Scene scene = scene_of({flat({-1e9f, -1e9f}, {1e9f, -1e9f}, {0.5f, 1e9f}, Color(0.2f, 0.2f, 0.4f, 1)),
                                flat({-1e9f, 20.5f}, {1e9f, 20.5f}, {-1e9f, 1e9f}, Color(1, 0, 0, 1)),
                                flat({32.5f, -3e9f}, {32.5f, 3e9f}, {33.5f, -3e9f}, Color(0, 1, 0, 1))});
  GlSession gl;
  const Both out = render_both(scene, "1", gl);
  EXPECT_LT(out.cpu.milliseconds, 1000.0);
  EXPECT_EQ(testing::drawn_rows(out.cpu.image), testing::drawn_rows(out.gl.image));
  EXPECT_EQ(compare_images(out.cpu.image, out.gl.image, 1).differing_pixels, 0u);
  EXPECT_EQ(drawn_count(out.cpu.image), 64 * 48);  // the first one covers the whole framebuffer
  // The red half plane: rows 20 and up (its bottom edge owns the centres on y = 20.5), except where the
  // green sliver (columns 32, 33 below... ) is drawn later; check a column far from it.
  for (int y = 0; y < 48; ++y) EXPECT_EQ(out.cpu.image.at(5, y) == Color(1, 0, 0, 1), y >= 20) << "row " << y;
  EXPECT_EQ(out.cpu.image.at(32, 40), Color(0, 1, 0, 1));  // the green sliver's left edge owns x = 32.5
}

TEST(TrianglesStability, ZeroAreaAndCoincidentCornersDrawNothing) {
  const Scene scene = scene_of(
      {flat({10, 10}, {10, 10}, {10, 10}), flat({10.5f, 10.5f}, {10.5f, 10.5f}, {10.5f, 10.5f}),
       flat({1, 1}, {40, 30}, {79, 59}), flat({5.5f, 5.5f}, {30.5f, 5.5f}, {17.5f, 5.5f}),
       flat({7.5f, 2.5f}, {7.5f, 40.5f}, {7.5f, 2.5f}), flat({1e9f, 1e9f}, {1e9f, 1e9f}, {1e9f, 1e9f})});
  GlSession gl;
  for (const char* samples : {"1", "4", "16"}) {
    const Both out = render_both(scene, samples, gl);
    EXPECT_FALSE(has_non_finite(out.cpu.image));
    EXPECT_EQ(drawn_count(out.cpu.image), 0) << samples;
    EXPECT_EQ(drawn_count(out.gl.image), 0) << samples;
  }
}

/// A mesh of shared vertices covering more than the screen: jittered sub-pixel vertices (some on
/// pixel centres), cells split along either diagonal, corner orders mixed.
std::vector<Triangle2D> screen_mesh(int width, int height, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> jitter(-2.4f, 2.4f);
  std::uniform_int_distribution<int> coin(0, 1);
  const int nx = 13, ny = 10;
  const float cw = (static_cast<float>(width) + 12.0f) / nx, ch = (static_cast<float>(height) + 12.0f) / ny;
  std::vector<glm::vec2> v;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      glm::vec2 p(-6.0f + static_cast<float>(i) * cw, -6.0f + static_cast<float>(j) * ch);
      if (i > 0 && j > 0 && i < nx && j < ny) p += glm::vec2(jitter(rng), jitter(rng));
      if ((i + j) % 5 == 0) p = glm::floor(p) + 0.5f;
      v.push_back(glm::round(p * 256.0f) / 256.0f);
    }
  auto at = [&](int i, int j) { return v[j * (nx + 1) + i]; };
  std::vector<Triangle2D> out;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const glm::vec2 a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      if (coin(rng)) {
        out.push_back(flat(a, b, c));
        out.push_back(coin(rng) ? flat(a, c, d) : flat(d, c, a));
      } else {
        out.push_back(flat(a, b, d));
        out.push_back(coin(rng) ? flat(b, c, d) : flat(d, c, b));
      }
    }
  return out;
}

TEST(TrianglesStability, WatertightMeshCoversEveryPixelExactlyOnceOnTheCpu) {
  const int w = 128, h = 96;
  const std::size_t total = static_cast<std::size_t>(w) * h;
  for (unsigned seed : {1u, 2u, 3u}) {
    StageLog log;
    const auto prepared = triangles::prepare_triangles(screen_mesh(w, h, seed), "mesh", w, h, log);
    for (int samples : {1, 4, 16}) {
      const SamplePattern pattern = sample_pattern(samples);
      SampleBuffer marks(w, h, samples, Color(0, 0, 0, 1));
      std::vector<int> counts(total * samples, 0);
      for (std::size_t t = 0; t < prepared.mesh.triangle_count(); ++t) {
        const auto setup =
            triangles::setup_triangle(triangles::fixed_triangle(prepared.mesh, t, prepared.viewport), w, h);
        triangles::draw_triangle(setup, pattern, Color(1, 1, 1, 1), marks);
        for (int y = setup.box.y0; y <= setup.box.y1; ++y)
          for (int x = setup.box.x0; x <= setup.box.x1; ++x)
            for (int s = 0; s < samples; ++s)
              if (marks.at(x, y, s) == Color(1, 1, 1, 1)) {
                ++counts[(static_cast<std::size_t>(y) * w + x) * samples + s];
                marks.at(x, y, s) = Color(0, 0, 0, 1);
              }
      }
      std::size_t once = 0;
      for (int c : counts) once += c == 1;
      std::printf("cpu watertight, seed %u, %d spp: %zu of %zu samples covered exactly once\n", seed, samples,
                  once, counts.size());
      EXPECT_EQ(once, counts.size()) << "seed " << seed << ", " << samples << " spp";
    }
  }
}

TEST(TrianglesStability, WatertightMeshCoversEveryPixelExactlyOnceInGl) {
  // Additive blending of 1/255 per triangle: every pixel must read back as exactly one step.
  const int w = 128, h = 96;
  GlSession gl;
  auto module = find_module("02");
  for (unsigned seed : {1u, 2u, 3u}) {
    Scene scene = scene_of({}, w, h);
    scene.background = Color(0, 0, 0, 0);
    for (Triangle2D t : screen_mesh(w, h, seed)) {
      for (Vertex2D& v : t.corners) v.color = Color(1.0f / 255.0f);
      scene.triangles.push_back(t);
    }
    for (const char* samples : {"1", "4"}) {
      ParameterValues params(module->info().parameters);
      params.set("samples", samples);
      // render_gl clears; blending is set by the test around the module's draw.
      class Blended final : public Module {
       public:
        explicit Blended(Module& inner) : inner_(inner) {}
        const ModuleInfo& info() const override { return inner_.info(); }
        void render_cpu(const RenderRequest& r, Framebuffer& f) override { inner_.render_cpu(r, f); }
        void render_gl(const RenderRequest& r, GlSession& g, RenderTarget& t) override {
          glEnable(GL_BLEND);
          glBlendFunc(GL_ONE, GL_ONE);
          inner_.render_gl(r, g, t);
          glDisable(GL_BLEND);
        }
        TargetLayout gl_target(const RenderRequest& r) const override { return inner_.gl_target(r); }

       private:
        Module& inner_;
      } blended(*module);
      const RenderOutput out = render_gl(blended, scene, w, h, params, gl);
      std::size_t once = 0;
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) once += quantize_channel(out.image.at(x, y).r) == 1;
      std::printf("gl watertight, seed %u, %s spp: %zu of %d pixels exactly one step\n", seed, samples, once,
                  w * h);
      EXPECT_EQ(once, static_cast<std::size_t>(w) * h) << "seed " << seed << ", " << samples << " spp";
    }
  }
}

}  // namespace
}  // namespace gfxlab
