// The `gfxlab` command, run as a separate process: output, exit status, files written.
#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/paths.h"
#include "image/compare.h"
#include "image/image.h"
#include "modules/registry.h"
#include "scene/scene.h"
#include "support/build_paths.h"
#include "support/gfxlab_command.h"

namespace gfxlab {
namespace {

namespace fs = std::filesystem;
using testing::CommandOptions;
using testing::CommandResult;
using testing::contains;
using testing::gfxlab;
using testing::show;

const std::string kStar = "data/scenes/01_dda_lines/star.json";

/// A fresh, empty directory for one test.
fs::path test_dir(const std::string& name) {
  const fs::path dir = fs::path(testing::test_tmp()) / "cli" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// The default scene of module 01 (its first bundled scene), loaded in the test.
Scene default_scene() {
  return load_scene(resolve_path(find_module("01")->info().scenes.front()));
}

int drawn_pixels(const Image& image) {
  int count = 0;
  for (const Color& c : image.pixels())
    count += (quantize_channel(c.r) | quantize_channel(c.g) | quantize_channel(c.b)) != 0;
  return count;
}

// ---- list ---------------------------------------------------------------------------------------

TEST(CliList, ListsModuleTasksParametersAndScenes) {
  const CommandResult r = gfxlab({"list"});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  EXPECT_TRUE(r.err.empty()) << show(r);
  EXPECT_TRUE(contains(r.out, "01  dda_lines  DDA lines  (100 points)")) << show(r);
  EXPECT_TRUE(contains(r.out, "01.1   25 pts")) << show(r);
  EXPECT_TRUE(contains(r.out, "01.2   25 pts")) << show(r);
  EXPECT_TRUE(contains(r.out, "01.3   30 pts")) << show(r);
  EXPECT_TRUE(contains(r.out, "01.4   20 pts")) << show(r);
  EXPECT_TRUE(contains(r.out, "algorithm (choice: dda bresenham diamond; default dda) [quality knob]"))
      << show(r);
  for (const char* scene : {"octants", "solid", "interpolated", "star", "clipped", "subpixel"})
    EXPECT_TRUE(contains(r.out, "    data/scenes/01_dda_lines/" + std::string(scene) + ".json\n")) << scene;
  // And everything the module declares.
  const auto module = find_module("01");
  const ModuleInfo& info = module->info();
  for (const Task& t : info.tasks) EXPECT_TRUE(contains(r.out, t.id + "  ")) << t.id;
  for (const std::string& s : info.scenes) EXPECT_TRUE(contains(r.out, s)) << s;
}

// ---- render -------------------------------------------------------------------------------------

void expect_render(const std::string& backend) {
  const fs::path png = test_dir("render_" + backend) / "out.png";
  const CommandResult r = gfxlab({"render", "01", "--backend", backend, "--out", png.string()});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  EXPECT_TRUE(contains(r.out, " ms")) << show(r);
  EXPECT_TRUE(contains(r.out, "with " + backend)) << show(r);
  EXPECT_TRUE(contains(r.out, png.string())) << show(r);
  ASSERT_TRUE(fs::exists(png)) << show(r);
  const Image image = read_png(png);
  const Scene scene = default_scene();
  EXPECT_EQ(image.width(), scene.width);
  EXPECT_EQ(image.height(), scene.height);
  EXPECT_GT(drawn_pixels(image), 100);
}

TEST(CliRender, CpuWritesThePngAtTheSceneSize) {
  expect_render("cpu");
}
TEST(CliRender, GlWritesThePngAtTheSceneSize) {
  expect_render("gl");
}

TEST(CliRender, SizeIsHonoured) {
  for (const char* backend : {"cpu", "gl"}) {
    const fs::path png = test_dir(std::string("size_") + backend) / "small.png";
    const CommandResult r =
        gfxlab({"render", "01", kStar, "--backend", backend, "--size", "64x32", "--out", png.string()});
    ASSERT_EQ(r.exit_code, 0) << show(r);
    EXPECT_TRUE(contains(r.out, "(64x32,")) << show(r);
    const Image image = read_png(png);
    EXPECT_EQ(image.width(), 64) << backend;
    EXPECT_EQ(image.height(), 32) << backend;
  }
}

TEST(CliRender, SetSelectsTheAlgorithm) {
  const fs::path png = test_dir("set") / "b.png";
  const CommandResult r =
      gfxlab({"render", "dda_lines", kStar, "--set", "algorithm=bresenham", "--out", png.string()});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  EXPECT_TRUE(contains(r.out, "algorithm=bresenham")) << show(r);
  EXPECT_TRUE(contains(r.out, "with cpu")) << show(r);  // cpu is the default backend
}

TEST(CliRender, VerboseCpuListsStagesAndNoDepthBuffer) {
  const fs::path png = test_dir("verbose_cpu") / "v.png";
  const CommandResult r =
      gfxlab({"render", "01", kStar, "--backend", "cpu", "--out", png.string(), "--verbose"});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  EXPECT_TRUE(contains(r.out, "cpu set-up and stages:")) << show(r);
  EXPECT_TRUE(contains(r.out, "scene needs: lines")) << show(r);
  EXPECT_TRUE(contains(r.out, "cpu colour buffer RGBA32F 320x240")) << show(r);
  EXPECT_TRUE(contains(r.out, "skip    cpu depth buffer: not allocated")) << show(r);
  EXPECT_TRUE(contains(r.out, "stage   cpu line rasterization: dda (64 lines)")) << show(r);
  EXPECT_FALSE(contains(r.out, "depth buffer F32")) << show(r);
}

/// How many pixels of `image` differ from black.
int lit_pixels(const Image& image) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) n += quantize_channel(image.at(x, y).r) > 0 ? 1 : 0;
  return n;
}

TEST(CliRender, ACameraThatMissesWarnsWithTheBoundsAndViewFitFramesTheObjects) {
  // Issue 31's framing: the camera looks away from a sphere far from the origin.
  const fs::path dir = test_dir("framing");
  std::ofstream(dir / "scene.json") << R"({"size": [48, 32], "background": [0, 0, 0],
      "lights": [{"type": "ambient", "intensity": 1}],
      "objects": [{"name": "far", "shape": "uv_sphere", "radius": 2, "translate": [40, 10, -30]}],
      "camera": {"eye": [0, 0, 5], "target": [0, 0, 0], "fov_y_degrees": 30, "near": 0.1, "far": 20}})";
  for (const char* backend : {"cpu", "gl"}) {
    const fs::path png = dir / (std::string(backend) + ".png");
    const std::string scene = (dir / "scene.json").string();
    const CommandResult missed =
        gfxlab({"render", "05", scene, "--backend", backend, "--out", png.string(), "--verbose"});
    ASSERT_EQ(missed.exit_code, 0) << show(missed);
    EXPECT_EQ(lit_pixels(read_png(png)), 0) << backend;
    EXPECT_TRUE(contains(missed.err,
                         "warning: nothing in view: every pixel is the background; the objects lie "
                         "within (38, 8, -32) .. (42, 12, -28) (world space): --view fit"))
        << show(missed);
    EXPECT_TRUE(contains(missed.out, "scene far: ")) << show(missed);
    EXPECT_TRUE(contains(missed.out, "triangles within (38, 8, -32) .. (42, 12, -28) (world space)"))
        << show(missed);
    const CommandResult fitted =
        gfxlab({"render", "05", scene, "--backend", backend, "--out", png.string(), "--view", "fit"});
    ASSERT_EQ(fitted.exit_code, 0) << show(fitted);
    const int lit = lit_pixels(read_png(png));
    EXPECT_GT(lit, 48 * 32 / 4) << backend << ": the sphere fills the view";
    EXPECT_LT(lit, 48 * 32) << backend << ": and all of it is in view";
    EXPECT_FALSE(contains(fitted.err, "nothing in view")) << show(fitted);
  }
}

TEST(CliRender, VerboseGlListsStagesAndNoDepthAttachment) {
  const fs::path png = test_dir("verbose_gl") / "v.png";
  const CommandResult r = gfxlab({"render", "01", kStar, "--backend", "gl", "--out", png.string(), "-v"});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  EXPECT_TRUE(contains(r.out, "gl set-up and stages:")) << show(r);
  EXPECT_TRUE(contains(r.out, "gl depth attachment: not allocated")) << show(r);
  EXPECT_TRUE(contains(r.out, "gl depth test: off")) << show(r);
  EXPECT_TRUE(contains(r.out, "gl GL_LINES: 64 lines")) << show(r);
  EXPECT_FALSE(contains(r.out, "depth attachment unorm")) << show(r);
}

TEST(CliRender, WithoutVerboseNoStageList) {
  const fs::path png = test_dir("quiet") / "q.png";
  const CommandResult r = gfxlab({"render", "01", kStar, "--out", png.string()});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  EXPECT_FALSE(contains(r.out, "set-up and stages")) << show(r);
}

// ---- compare ------------------------------------------------------------------------------------

TEST(CliCompare, DiamondMatchesGlAsJson) {
  const fs::path dir = test_dir("compare_json");
  const CommandResult r = gfxlab({"compare", "01", kStar, "--set", "algorithm=diamond", "--tolerance", "1",
                                  "--json", "--out", dir.string()});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  nlohmann::json j;
  ASSERT_NO_THROW(j = nlohmann::json::parse(r.out)) << show(r);
  EXPECT_EQ(j.at("module"), "01");
  EXPECT_EQ(j.at("slug"), "dda_lines");
  EXPECT_EQ(j.at("width"), 320);
  EXPECT_EQ(j.at("height"), 240);
  EXPECT_EQ(j.at("tolerance"), 1);
  EXPECT_EQ(j.at("runs"), 5);
  EXPECT_TRUE(contains(j.at("parameters").get<std::string>(), "algorithm=diamond")) << j.dump(2);
  EXPECT_TRUE(contains(j.at("scene").get<std::string>(), "star.json")) << j.dump(2);
  ASSERT_TRUE(j.at("cpu_ms").is_number());
  ASSERT_TRUE(j.at("gl_ms").is_number());
  EXPECT_GT(j["cpu_ms"].get<double>(), 0.0);
  EXPECT_GT(j["gl_ms"].get<double>(), 0.0);
  ASSERT_TRUE(j.at("max_abs").is_number_integer());
  EXPECT_LE(j["max_abs"].get<int>(), 1) << j.dump(2);
  ASSERT_TRUE(j.at("mean_abs").is_number());
  EXPECT_GE(j["mean_abs"].get<double>(), 0.0);
  EXPECT_LT(j["mean_abs"].get<double>(), 0.05);
  EXPECT_EQ(j.at("max_abs_rgba").size(), 4u);
  EXPECT_EQ(j.at("mean_abs_rgba").size(), 4u);
  EXPECT_EQ(j.at("differing_pixels"), 0) << j.dump(2);
  // PSNR is a number, or null when the images are identical.
  ASSERT_TRUE(j.contains("psnr"));
  EXPECT_TRUE(j["psnr"].is_number() || (j["psnr"].is_null() && j.at("identical") == true)) << j.dump(2);
  if (j["psnr"].is_number()) {
    EXPECT_GT(j["psnr"].get<double>(), 40.0);
  }
  const nlohmann::json& metrics = j.at("metrics");
  for (const char* name : {"cpu_max_distance", "cpu_mean_distance", "gl_max_distance", "gl_mean_distance",
                           "coverage_mismatch_vs_gl"})
    ASSERT_TRUE(metrics.contains(name) && metrics[name].is_number()) << name << "\n" << j.dump(2);
  EXPECT_GT(metrics["cpu_max_distance"].get<double>(), 0.0);
  EXPECT_LT(metrics["cpu_max_distance"].get<double>(), 1.0);  // every drawn pixel within a pixel of its line
  EXPECT_EQ(metrics["coverage_mismatch_vs_gl"].get<double>(), 0.0);
  for (const char* file : {"cpu.png", "gl.png", "diff.png"}) {
    ASSERT_TRUE(fs::exists(dir / file)) << file;
    const Image image = read_png(dir / file);
    EXPECT_EQ(image.width(), 320) << file;
    EXPECT_EQ(image.height(), 240) << file;
  }
  EXPECT_EQ(j.at("images").at("cpu"), (dir / "cpu.png").string());
}

TEST(CliCompare, DdaTextReport) {
  const fs::path dir = test_dir("compare_text");
  const CommandResult r =
      gfxlab({"compare", "01", kStar, "--set", "algorithm=dda", "--runs", "2", "--out", dir.string()});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  EXPECT_TRUE(contains(r.out, "median of 2 runs")) << show(r);
  EXPECT_TRUE(contains(r.out, "differing pixels")) << show(r);
  EXPECT_TRUE(contains(r.out, "PSNR")) << show(r);
  EXPECT_TRUE(contains(r.out, "  cpu ")) << show(r);
  EXPECT_TRUE(contains(r.out, "  gl ")) << show(r);
  EXPECT_TRUE(contains(r.out, " ms\n")) << show(r);
  EXPECT_TRUE(contains(r.out, "cpu_max_distance")) << show(r);
  EXPECT_TRUE(fs::exists(dir / "diff.png"));
}

// ---- bad input ----------------------------------------------------------------------------------

/// Expects exit status `code` and a message on stderr containing each of `parts`, nothing on stdout.
void expect_failure(const std::vector<std::string>& args, int code, const std::vector<std::string>& parts,
                    const CommandOptions& options = {}) {
  const CommandResult r = gfxlab(args, options);
  EXPECT_EQ(r.exit_code, code) << show(r);
  for (const std::string& part : parts)
    EXPECT_TRUE(contains(r.err, part)) << "missing '" << part << "'\n" << show(r);
  EXPECT_TRUE(r.out.empty()) << show(r);
}

std::string scratch_png(const std::string& name) {
  return (test_dir(name) / "never.png").string();
}

// ---- the camera: --view, --eye, --target ----------------------------------------------------------

const std::string kSpherePoint = "data/scenes/05_shading/sphere_point.json";

/// Renders module 05's sphere_point with `extra` options; returns the image (empty on failure).
Image render_sphere(const fs::path& dir, const std::string& name, const std::string& backend,
                    std::vector<std::string> extra, CommandResult* result = nullptr) {
  std::vector<std::string> args = {"render",    "05",    kSpherePoint,
                                   "--backend", backend, "--size",
                                   "64x64",     "--out", (dir / (name + ".png")).string()};
  args.insert(args.end(), extra.begin(), extra.end());
  const CommandResult r = gfxlab(args);
  if (result) *result = r;
  EXPECT_EQ(r.exit_code, 0) << show(r);
  return r.exit_code == 0 ? read_png(dir / (name + ".png")) : Image();
}

TEST(CliCamera, EyeAndTargetAndNamedViewsMoveTheCameraOfBothVersions) {
  const fs::path dir = test_dir("camera");
  for (const std::string backend : {"cpu", "gl"}) {
    const Image still = render_sphere(dir, backend + "-still", backend, {});
    // The file's own eye and target, given on the command line: the same image, pixel for pixel.
    const Image same =
        render_sphere(dir, backend + "-same", backend, {"--eye", "0,0.4,3.2", "--target", "0,0,0"});
    EXPECT_EQ(compare_images(still, same).max_abs_any(), 0) << backend;
    const Image side = render_sphere(dir, backend + "-side", backend, {"--view", "side"});
    EXPECT_GT(compare_images(still, side).differing_pixels, 300u) << backend;
    const Image side_by_eye = render_sphere(dir, backend + "-side-eye", backend, {"--eye", "3.2,0.4,0"});
    EXPECT_EQ(compare_images(side, side_by_eye).max_abs_any(), 0) << backend << ": --view side is its eye";
  }
  CommandResult verbose;
  render_sphere(dir, "verbose", "cpu", {"--view", "side", "--verbose"}, &verbose);
  EXPECT_TRUE(contains(verbose.out, "camera and lights moved: view \"side\"")) << show(verbose);
}

TEST(CliCamera, BadCameraOptionsAreUsageErrorsNamingTheOption) {
  const fs::path dir = test_dir("camera_errors");
  const std::string out = (dir / "x.png").string();
  const CommandResult short_eye = gfxlab({"render", "05", "--eye", "1,2", "--out", out});
  EXPECT_EQ(short_eye.exit_code, 2) << show(short_eye);
  EXPECT_TRUE(contains(short_eye.err, "--eye: expected X,Y,Z")) << show(short_eye);
  const CommandResult nan_target = gfxlab({"render", "05", "--target", "nan,0,0", "--out", out});
  EXPECT_EQ(nan_target.exit_code, 2) << show(nan_target);
  const CommandResult unknown = gfxlab({"render", "05", kSpherePoint, "--view", "nope", "--out", out});
  EXPECT_EQ(unknown.exit_code, 2) << show(unknown);
  EXPECT_TRUE(contains(unknown.err, "from_the_light, side")) << show(unknown);
  const CommandResult flat = gfxlab({"render", "01", "--eye", "0,0,1", "--out", out});
  EXPECT_EQ(flat.exit_code, 2) << show(flat);
  EXPECT_TRUE(contains(flat.err, "no 3D objects")) << show(flat);
  const CommandResult on_target = gfxlab({"render", "05", kSpherePoint, "--eye", "0,0,0", "--out", out});
  EXPECT_EQ(on_target.exit_code, 1) << show(on_target);
  EXPECT_TRUE(contains(on_target.err, "sphere_point.json")) << show(on_target);
  EXPECT_FALSE(fs::exists(out));
}

TEST(CliBuffer, RenderWritesTheBuffersPictureInsteadOfTheImage) {
  const fs::path dir = test_dir("buffer");
  const fs::path depth = dir / "depth.png", map = dir / "map.png";
  const CommandResult r = gfxlab({"render", "05", kSpherePoint, "--size", "64x64", "--buffer", "depth",
                                  "--verbose", "--out", depth.string()});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  EXPECT_TRUE(contains(r.out, "(buffer depth)")) << show(r);
  EXPECT_TRUE(contains(r.out, "the CPU version: buffer view depth")) << show(r);
  const Image picture = read_png(depth);
  EXPECT_EQ(picture.width(), 64);
  // The sphere covers about a third of the image; the background stays black.
  EXPECT_GT(drawn_pixels(picture), 64 * 64 / 5);
  EXPECT_LT(drawn_pixels(picture), 64 * 64 * 2 / 3);
  const CommandResult m = gfxlab({"render", "07", "--backend", "gl", "--set", "map_size=256", "--buffer",
                                  "shadow_map", "--out", map.string()});
  ASSERT_EQ(m.exit_code, 0) << show(m);
  EXPECT_EQ(read_png(map).width(), 256) << "the shadow map at its own size";

  // 02's coverage at 16 samples: edge pixels partly covered, so the ramp shows many shares.
  const fs::path coverage = dir / "coverage.png";
  const CommandResult c =
      gfxlab({"render", "02", "--set", "samples=16", "--buffer", "coverage", "--out", coverage.string()});
  ASSERT_EQ(c.exit_code, 0) << show(c);
  std::set<std::array<int, 3>> shares;
  const Image coverage_picture = read_png(coverage);
  for (const Color& px : coverage_picture.pixels())
    shares.insert({quantize_channel(px.r), quantize_channel(px.g), quantize_channel(px.b)});
  EXPECT_GE(shares.size(), 8u) << "none, all, and partial shares at the edges";
  const CommandResult gl_coverage =
      gfxlab({"render", "02", "--backend", "gl", "--buffer", "coverage", "--out", (dir / "x.png").string()});
  EXPECT_EQ(gl_coverage.exit_code, 1) << show(gl_coverage);
  EXPECT_TRUE(contains(gl_coverage.err, "does not provide buffer coverage")) << show(gl_coverage);

  const CommandResult none = gfxlab({"render", "01", "--buffer", "depth", "--out", (dir / "x.png").string()});
  EXPECT_EQ(none.exit_code, 2) << show(none);
  EXPECT_TRUE(contains(none.err, "it has none")) << show(none);
  const CommandResult unknown =
      gfxlab({"render", "07", "--buffer", "mip", "--out", (dir / "x.png").string()});
  EXPECT_EQ(unknown.exit_code, 2) << show(unknown);
  EXPECT_TRUE(contains(unknown.err, "depth, shadow_map")) << show(unknown);
  EXPECT_FALSE(fs::exists(dir / "x.png"));
}

TEST(CliErrors, UnknownModule) {
  expect_failure({"render", "99", "--out", scratch_png("unknown_module")}, 2,
                 {"unknown module '99'", "dda_lines"});
  expect_failure({"compare", "bogus_module"}, 2, {"unknown module 'bogus_module'"});
}

TEST(CliErrors, UnknownParameter) {
  expect_failure({"render", "01", "--set", "colour=red", "--out", scratch_png("unknown_param")}, 2,
                 {"colour"});
}

TEST(CliErrors, BadChoiceValue) {
  expect_failure({"render", "01", "--set", "algorithm=wu", "--out", scratch_png("bad_choice")}, 2,
                 {"algorithm", "wu"});
}

TEST(CliErrors, AssignmentWithoutEquals) {
  expect_failure({"render", "01", "--set", "algorithm", "--out", scratch_png("no_equals")}, 2, {"algorithm"});
}

TEST(CliErrors, BadSize) {
  expect_failure({"render", "01", "--size", "0x5", "--out", scratch_png("size0")}, 2, {"--size", "0x5"});
  expect_failure({"render", "01", "--size", "64", "--out", scratch_png("size1")}, 2, {"--size", "'64'"});
  expect_failure({"render", "01", "--size", "64x32x2", "--out", scratch_png("size2")}, 2, {"--size"});
  expect_failure({"render", "01", "--size", "20000x5", "--out", scratch_png("size3")}, 2, {"--size"});
}

TEST(CliErrors, MissingSceneFileIsNamed) {
  const std::string png = scratch_png("missing_scene");
  expect_failure({"render", "01", "no/such/scene.json", "--out", png}, 1,
                 {"no/such/scene.json", "not found"});
  EXPECT_FALSE(fs::exists(png));
}

TEST(CliErrors, MalformedSceneNamesTheJsonPath) {
  const fs::path scene = test_dir("malformed") / "broken.json";
  std::ofstream(scene) << R"({"size": [20, 10], "lines": [{"from": [1, 1], "to": [5, 5]},
                              {"from": [2, "abc"], "to": [3, 3]}]})";
  expect_failure({"render", "01", scene.string(), "--out", (scene.parent_path() / "x.png").string()}, 1,
                 {scene.string() + ": lines[1].from[1]: expected a number, got \"abc\""});
  expect_failure({"compare", "01", scene.string(), "--out", scene.parent_path().string()}, 1,
                 {"lines[1].from[1]"});
}

TEST(CliErrors, InvalidJsonSyntaxNamesFileAndLine) {
  const fs::path scene = test_dir("syntax") / "syntax.json";
  std::ofstream(scene) << "{\n  \"size\": [20, 10],\n  \"lines\": [,]\n}\n";
  expect_failure({"render", "01", scene.string(), "--out", (scene.parent_path() / "x.png").string()}, 1,
                 {scene.string(), "line 3"});
}

TEST(CliErrors, NoSubcommand) {
  const CommandResult r = gfxlab({});
  EXPECT_EQ(r.exit_code, 2) << show(r);
  EXPECT_FALSE(r.err.empty()) << show(r);
}

TEST(CliErrors, UnknownSubcommand) {
  const CommandResult r = gfxlab({"paint", "01"});
  EXPECT_EQ(r.exit_code, 2) << show(r);
}

TEST(CliErrors, UnknownBackend) {
  expect_failure({"render", "01", "--backend", "vulkan", "--out", scratch_png("vulkan")}, 2, {"vulkan"});
}

TEST(CliErrors, RenderWithoutOut) {
  expect_failure({"render", "01"}, 2, {"--out"});
}

TEST(CliErrors, ToleranceOutOfRange) {
  expect_failure({"compare", "01", "--tolerance", "300", "--out", test_dir("tol").string()}, 2,
                 {"--tolerance"});
}

// ---- paths resolve from the project root, not the working directory ------------------------------

TEST(CliPaths, BundledSceneAndShadersFoundFromAnotherDirectory) {
  const fs::path cwd = test_dir("elsewhere");
  ASSERT_FALSE(fs::exists(cwd / "data"));
  ASSERT_FALSE(fs::exists(cwd / "shaders"));
  CommandOptions options;
  options.cwd = cwd.string();
  const CommandResult gl = gfxlab({"render", "01", kStar, "--backend", "gl", "--out", "gl.png"}, options);
  ASSERT_EQ(gl.exit_code, 0) << show(gl);
  ASSERT_TRUE(fs::exists(cwd / "gl.png")) << show(gl);  // --out is relative to the working directory
  const Image image = read_png(cwd / "gl.png");
  EXPECT_EQ(image.width(), 320);
  EXPECT_EQ(image.height(), 240);
  EXPECT_GT(drawn_pixels(image), 100);

  const CommandResult cmp = gfxlab({"compare", "01", "--runs", "1", "--out", "cmp"}, options);
  ASSERT_EQ(cmp.exit_code, 0) << show(cmp);
  EXPECT_TRUE(fs::exists(cwd / "cmp" / "diff.png")) << show(cmp);
}

TEST(CliPaths, ASceneInTheWorkingDirectoryWins) {
  const fs::path cwd = test_dir("local_scene");
  fs::create_directories(cwd / "data/scenes/01_dda_lines");
  std::ofstream(cwd / "data/scenes/01_dda_lines/star.json")
      << R"({"size": [30, 20], "lines": [{"from": [1, 1], "to": [20, 10]}]})";
  CommandOptions options;
  options.cwd = cwd.string();
  const CommandResult r = gfxlab({"render", "01", kStar, "--out", "local.png"}, options);
  ASSERT_EQ(r.exit_code, 0) << show(r);
  EXPECT_EQ(read_png(cwd / "local.png").width(), 30);
}

TEST(CliPaths, MissingRootNamesTheFileAndWhereItLooked) {
  const fs::path cwd = test_dir("no_root");
  CommandOptions options;
  options.cwd = cwd.string();
  options.env = {{"GFXLAB_ROOT", "/nonexistent"}};
  // The default scene, a project path: not in the working directory, not under the root.
  const std::string scene = find_module("01")->info().scenes.front();
  const CommandResult r = gfxlab({"render", "01", "--backend", "cpu", "--out", "x.png"}, options);
  EXPECT_EQ(r.exit_code, 1) << show(r);
  EXPECT_TRUE(contains(r.err, scene)) << show(r);
  EXPECT_TRUE(contains(r.err, "not found")) << show(r);
  EXPECT_TRUE(contains(r.err, "/nonexistent/" + scene)) << show(r);
  EXPECT_FALSE(fs::exists(cwd / "x.png"));
}

TEST(CliPaths, MissingRootNamesTheMissingShader) {
  // The scene given by absolute path is found; the GL version's shaders are not.
  const fs::path cwd = test_dir("no_root_gl");
  CommandOptions options;
  options.cwd = cwd.string();
  options.env = {{"GFXLAB_ROOT", "/nonexistent"}};
  const std::string scene = (fs::absolute(project_root()) / kStar).string();
  const CommandResult r = gfxlab({"render", "01", scene, "--backend", "gl", "--out", "x.png"}, options);
  EXPECT_EQ(r.exit_code, 1) << show(r);
  EXPECT_TRUE(contains(r.err, "shaders/01_dda_lines/lines.vert")) << show(r);
  EXPECT_TRUE(contains(r.err, "/nonexistent/shaders/01_dda_lines/lines.vert")) << show(r);
  EXPECT_FALSE(fs::exists(cwd / "x.png"));
}

}  // namespace
}  // namespace gfxlab
