#include "scene/scene.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/paths.h"
#include "support/build_paths.h"

namespace gfxlab {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// The InputError message parse_scene gives for `document`; fails the test when there is none.
std::string parse_error(const json& document, const std::string& file = "bad.json") {
  try {
    parse_scene(document, file);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "parse_scene accepted " << document.dump();
  return "";
}

/// The InputError message load_scene gives for `file`; fails the test when there is none.
std::string load_error(const fs::path& file) {
  try {
    load_scene(file);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "load_scene accepted " << file;
  return "";
}

fs::path write_file(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(testing::test_tmp()) / "scene_test";
  fs::create_directories(dir);
  const fs::path path = dir / name;
  std::ofstream(path) << text;
  return path;
}

/// A valid scene with four lines, to be broken one value at a time.
json four_lines() {
  json lines = json::array();
  for (int i = 0; i < 4; ++i) lines.push_back({{"from", {i, 1.5}}, {"to", {10, 20}}, {"color", {1, 0, 0}}});
  return {{"size", {40, 30}}, {"lines", lines}};
}

void expect_color(const Color& actual, const Color& expected) {
  for (int k = 0; k < 4; ++k) EXPECT_FLOAT_EQ(actual[k], expected[k]) << "channel " << k;
}

// ---- good scenes --------------------------------------------------------------------------------

TEST(Scene, ParsesSizeBackgroundAndLines) {
  const json document = json::parse(R"({
    "description": "two lines",
    "size": [40, 30],
    "background": [0.25, 0.5, 0.75],
    "lines": [
      {"from": [1.5, 2], "to": [30, 4.25], "color": [1, 0, 0]},
      {"from": [5, 6], "to": [7, 8], "colors": [[0, 1, 0], [0, 0, 1, 0.5]]},
      {"from": [0, 0], "to": [1, 1]}
    ]
  })");
  const Scene scene = parse_scene(document, "dir/name.json");
  EXPECT_EQ(scene.name, "name");
  EXPECT_EQ(scene.file, "dir/name.json");
  EXPECT_EQ(scene.description, "two lines");
  EXPECT_EQ(scene.width, 40);
  EXPECT_EQ(scene.height, 30);
  expect_color(scene.background, Color(0.25f, 0.5f, 0.75f, 1.0f));
  ASSERT_EQ(scene.lines.size(), 3u);

  EXPECT_FLOAT_EQ(scene.lines[0].start.position.x, 1.5f);
  EXPECT_FLOAT_EQ(scene.lines[0].start.position.y, 2.0f);
  EXPECT_FLOAT_EQ(scene.lines[0].end.position.x, 30.0f);
  EXPECT_FLOAT_EQ(scene.lines[0].end.position.y, 4.25f);
  expect_color(scene.lines[0].start.color, Color(1, 0, 0, 1));
  expect_color(scene.lines[0].end.color, Color(1, 0, 0, 1));

  expect_color(scene.lines[1].start.color, Color(0, 1, 0, 1));
  expect_color(scene.lines[1].end.color, Color(0, 0, 1, 0.5f));
  EXPECT_FLOAT_EQ(scene.lines[1].end.position.x, 7.0f);
  EXPECT_FLOAT_EQ(scene.lines[1].end.position.y, 8.0f);

  // No colour given: white.
  expect_color(scene.lines[2].start.color, Color(1, 1, 1, 1));
  expect_color(scene.lines[2].end.color, Color(1, 1, 1, 1));
}

TEST(Scene, EmptySceneHasDefaults) {
  const Scene scene = parse_scene(json::object(), "empty.json");
  EXPECT_EQ(scene.width, 256);
  EXPECT_EQ(scene.height, 256);
  expect_color(scene.background, Color(0, 0, 0, 1));
  EXPECT_TRUE(scene.lines.empty());
  EXPECT_EQ(scene.needs().describe(), "nothing");
}

TEST(Scene, LoadsAFileAndNamesItAfterItsStem) {
  const fs::path path = write_file("small_star.json", R"({
    // comments are allowed
    "size": [12, 34],
    "lines": [{"from": [0, 0], "to": [11, 33], "color": [0, 0, 1, 1]}]
  })");
  const Scene scene = load_scene(path);
  EXPECT_EQ(scene.name, "small_star");
  EXPECT_EQ(scene.file, path.string());
  EXPECT_EQ(scene.width, 12);
  EXPECT_EQ(scene.height, 34);
  ASSERT_EQ(scene.lines.size(), 1u);
  expect_color(scene.lines[0].end.color, Color(0, 0, 1, 1));
}

TEST(Scene, EveryBundledSceneLoads) {
  const fs::path dir = project_root() / "data/scenes/01_dda_lines";
  int count = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".json") continue;
    SCOPED_TRACE(entry.path().string());
    const Scene scene = load_scene(entry.path());
    EXPECT_FALSE(scene.lines.empty());
    EXPECT_FALSE(scene.needs().depth);
    ++count;
  }
  EXPECT_GE(count, 6);
}

// ---- errors name the file and the JSON path -----------------------------------------------------

TEST(SceneErrors, NonNumberCoordinateNamesFileAndPath) {
  json document = four_lines();
  document["lines"][3]["from"][1] = "abc";
  EXPECT_EQ(parse_error(document, "data/scenes/star.json"),
            "data/scenes/star.json: lines[3].from[1]: expected a number, got \"abc\"");
}

TEST(SceneErrors, NullCoordinate) {
  json document = four_lines();
  document["lines"][2]["to"][0] = nullptr;
  EXPECT_EQ(parse_error(document), "bad.json: lines[2].to[0]: expected a number, got null");
}

TEST(SceneErrors, MissingTo) {
  json document = four_lines();
  document["lines"][1].erase("to");
  const std::string message = parse_error(document);
  EXPECT_EQ(message.rfind("bad.json: lines[1].to: ", 0), 0u) << message;
  EXPECT_NE(message.find("missing"), std::string::npos) << message;
}

TEST(SceneErrors, PointWithThreeCoordinates) {
  json document = four_lines();
  document["lines"][0]["from"] = {1, 2, 3};
  const std::string message = parse_error(document);
  EXPECT_EQ(message.rfind("bad.json: lines[0].from: expected [x, y]", 0), 0u) << message;
}

TEST(SceneErrors, ColourWithTwoComponents) {
  json document = four_lines();
  document["lines"][2]["color"] = {1, 0};
  const std::string message = parse_error(document);
  EXPECT_EQ(message.rfind("bad.json: lines[2].color: expected a colour [r, g, b] or [r, g, b, a]", 0), 0u)
      << message;
}

TEST(SceneErrors, ColourWithFiveComponents) {
  json document = four_lines();
  document["background"] = {1, 0, 0, 1, 1};
  const std::string message = parse_error(document);
  EXPECT_EQ(message.rfind("bad.json: background: expected a colour", 0), 0u) << message;
}

TEST(SceneErrors, ColourComponentNotANumber) {
  json document = four_lines();
  document["lines"][0]["color"] = {1, "red", 0};
  EXPECT_EQ(parse_error(document), "bad.json: lines[0].color[1]: expected a number, got \"red\"");
}

TEST(SceneErrors, ColorsNeedsExactlyTwo) {
  json document = four_lines();
  document["lines"][1].erase("color");
  document["lines"][1]["colors"] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const std::string message = parse_error(document);
  EXPECT_EQ(message.rfind("bad.json: lines[1].colors: expected two colours", 0), 0u) << message;
}

TEST(SceneErrors, ColorAndColorsTogether) {
  json document = four_lines();
  document["lines"][1]["colors"] = {{1, 0, 0}, {0, 1, 0}};
  const std::string message = parse_error(document);
  EXPECT_EQ(message.rfind("bad.json: lines[1]: ", 0), 0u) << message;
  EXPECT_NE(message.find("not both"), std::string::npos) << message;
}

TEST(SceneErrors, UnknownKeyInALineNamesTheTypo) {
  json document = four_lines();
  document["lines"][3].erase("color");
  document["lines"][3]["colour"] = {1, 1, 1};
  const std::string message = parse_error(document);
  EXPECT_EQ(message.rfind("bad.json: lines[3].colour: unknown key", 0), 0u) << message;
  EXPECT_NE(message.find("color"), std::string::npos) << message;  // the expected keys are listed
}

TEST(SceneErrors, UnknownTopLevelKey) {
  json document = four_lines();
  document["backgroud"] = {0, 0, 0};
  const std::string message = parse_error(document);
  EXPECT_EQ(message.rfind("bad.json: backgroud: unknown key", 0), 0u) << message;
}

TEST(SceneErrors, SizeNotAnInteger) {
  json document = four_lines();
  document["size"] = {40.5, 30};
  EXPECT_EQ(parse_error(document), "bad.json: size[0]: expected an integer, got 40.5");
}

TEST(SceneErrors, SizeAString) {
  json document = four_lines();
  document["size"] = {40, "30"};
  EXPECT_EQ(parse_error(document), "bad.json: size[1]: expected a number, got \"30\"");
}

TEST(SceneErrors, SizeOutOfRange) {
  json zero = four_lines();
  zero["size"] = {0, 30};
  EXPECT_EQ(parse_error(zero), "bad.json: size[0]: expected an integer in [1, 16384], got 0");
  json negative = four_lines();
  negative["size"] = {40, -3};
  EXPECT_EQ(parse_error(negative), "bad.json: size[1]: expected an integer in [1, 16384], got -3");
  json huge = four_lines();
  huge["size"] = {40, 16385};
  EXPECT_EQ(parse_error(huge), "bad.json: size[1]: expected an integer in [1, 16384], got 16385");
  json largest = four_lines();
  largest["size"] = {16384, 1};
  EXPECT_EQ(parse_scene(largest, "ok.json").width, 16384);
}

TEST(SceneErrors, SizeWithOneNumber) {
  json document = four_lines();
  document["size"] = json::array({40});
  const std::string message = parse_error(document);
  EXPECT_EQ(message.rfind("bad.json: size: expected [width, height]", 0), 0u) << message;
}

TEST(SceneErrors, LinesNotAnArray) {
  json document = four_lines();
  document["lines"] = {{"from", {0, 0}}};
  const std::string message = parse_error(document);
  EXPECT_EQ(message.rfind("bad.json: lines: expected an array", 0), 0u) << message;
}

TEST(SceneErrors, LineNotAnObject) {
  json document = four_lines();
  document["lines"][2] = 7;
  EXPECT_EQ(parse_error(document), "bad.json: lines[2]: expected an object, got 7");
}

TEST(SceneErrors, ObjectsNotAnArray) {
  json document = four_lines();
  document["objects"] = {{"mesh", "cube.obj"}};
  const std::string message = parse_error(document);
  EXPECT_EQ(message.rfind("bad.json: objects: expected an array", 0), 0u) << message;
}

TEST(SceneErrors, TopLevelNotAnObject) {
  const std::string message = parse_error(json::array({1, 2}));
  EXPECT_EQ(message.rfind("bad.json: (top level): expected an object", 0), 0u) << message;
}

TEST(SceneErrors, InvalidJsonNamesFileLineAndColumn) {
  const fs::path path = write_file("syntax.json", "{\n  \"size\": [10, 10],\n  \"lines\": [ , ]\n}\n");
  const std::string message = load_error(path);
  EXPECT_EQ(message.rfind(path.string() + ": ", 0), 0u) << message;
  EXPECT_NE(message.find("invalid JSON"), std::string::npos) << message;
  EXPECT_NE(message.find("line 3"), std::string::npos) << message;
  EXPECT_NE(message.find("column"), std::string::npos) << message;
}

TEST(SceneErrors, BadValueInAFileNamesTheFile) {
  const fs::path path = write_file("badvalue.json", R"({"lines": [{"from": [0, "abc"], "to": [1, 1]}]})");
  EXPECT_EQ(load_error(path), path.string() + ": lines[0].from[1]: expected a number, got \"abc\"");
}

TEST(SceneErrors, MissingFileNamesTheFile) {
  const fs::path path = fs::path(testing::test_tmp()) / "scene_test" / "does_not_exist.json";
  const std::string message = load_error(path);
  EXPECT_EQ(message.rfind(path.string() + ": ", 0), 0u) << message;
  EXPECT_NE(message.find("cannot open"), std::string::npos) << message;
}

// ---- what a scene needs -------------------------------------------------------------------------

TEST(SceneNeeds, LinesOnlyNeedsOnlyLines) {
  const Scene scene = parse_scene(four_lines(), "lines.json");
  const SceneNeeds needs = scene.needs();
  EXPECT_TRUE(needs.lines);
  EXPECT_FALSE(needs.depth);
  EXPECT_FALSE(needs.normals);
  EXPECT_FALSE(needs.uvs);
  EXPECT_FALSE(needs.textures);
  EXPECT_FALSE(needs.lights);
  EXPECT_FALSE(needs.animation);
  EXPECT_EQ(needs.describe(), "lines");
}

TEST(SceneNeeds, AnObjectNeedsDepth) {
  const Scene scene = parse_scene(json::parse(R"({"objects": [{}]})"), "object.json");
  const SceneNeeds needs = scene.needs();
  EXPECT_FALSE(needs.lines);
  EXPECT_TRUE(needs.depth);
  EXPECT_FALSE(needs.normals);  // unlit
  EXPECT_FALSE(needs.lights);
  EXPECT_FALSE(needs.uvs);
  EXPECT_EQ(needs.describe(), "depth");
}

TEST(SceneNeeds, AnEmptyObjectListNeedsNoDepth) {
  const Scene scene = parse_scene(json::parse(R"({"objects": []})"), "none.json");
  EXPECT_FALSE(scene.needs().depth);
}

TEST(SceneNeeds, LitObjectsNeedLightsAndNormals) {
  const Scene scene = parse_scene(json::parse(R"({"objects": [{}], "lights": [{}]})"), "lit.json");
  const SceneNeeds needs = scene.needs();
  EXPECT_TRUE(needs.depth);
  EXPECT_TRUE(needs.lights);
  EXPECT_TRUE(needs.normals);
  EXPECT_FALSE(needs.textures);
  EXPECT_EQ(needs.describe(), "depth, normals, lights");
}

TEST(SceneNeeds, LightsWithoutObjectsNeedNoNormals) {
  const SceneNeeds needs = parse_scene(json::parse(R"({"lights": [{}]})"), "l.json").needs();
  EXPECT_TRUE(needs.lights);
  EXPECT_FALSE(needs.normals);
  EXPECT_FALSE(needs.depth);
}

TEST(SceneNeeds, TexturedObjectsNeedTexturesAndUvs) {
  const SceneNeeds needs =
      parse_scene(json::parse(R"({"objects": [{}], "textures": [{}]})"), "textured.json").needs();
  EXPECT_TRUE(needs.depth);
  EXPECT_TRUE(needs.textures);
  EXPECT_TRUE(needs.uvs);
  EXPECT_FALSE(needs.lights);
  EXPECT_FALSE(needs.normals);
  EXPECT_EQ(needs.describe(), "depth, uvs, textures");
}

TEST(SceneNeeds, TexturesWithoutObjectsNeedNoUvs) {
  const SceneNeeds needs = parse_scene(json::parse(R"({"textures": [{}]})"), "t.json").needs();
  EXPECT_TRUE(needs.textures);
  EXPECT_FALSE(needs.uvs);
}

TEST(SceneNeeds, AnimationSection) {
  const SceneNeeds needs = parse_scene(json::parse(R"({"animation": {"length": 2}})"), "anim.json").needs();
  EXPECT_TRUE(needs.animation);
  EXPECT_FALSE(needs.depth);
  EXPECT_EQ(needs.describe(), "animation");
  EXPECT_FALSE(parse_scene(four_lines(), "x.json").needs().animation);
}

TEST(SceneNeeds, EverythingAtOnce) {
  json document = four_lines();
  document["objects"] = json::array({json::object()});
  document["lights"] = json::array({json::object()});
  document["textures"] = json::array({json::object()});
  document["animation"] = json::object();
  EXPECT_EQ(parse_scene(document, "all.json").needs().describe(),
            "lines, depth, normals, uvs, textures, lights, animation");
}

}  // namespace
}  // namespace gfxlab
