// gfxlab sweep: the quality knob turned, error against ground truth beside run time, both versions.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/paths.h"
#include "module_api/sweep.h"
#include "modules/registry.h"
#include "support/build_paths.h"
#include "support/gfxlab_command.h"

namespace gfxlab {
namespace {

namespace fs = std::filesystem;
using testing::contains;
using testing::gfxlab;
using testing::show;

std::string read_file(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int count(const std::string& text, const std::string& part) {
  int n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

TEST(SweepKnob, ValuesForEveryParameterType) {
  Parameter choice{"m", Parameter::Type::Choice, "a", {"a", "b", "c"}, 0, 0, ""};
  EXPECT_EQ(knob_values(choice), (std::vector<std::string>{"a", "b", "c"}));
  Parameter integer{"n", Parameter::Type::Int, "1", {}, 1, 12, ""};
  EXPECT_EQ(knob_values(integer), (std::vector<std::string>{"1", "2", "4", "8", "12"}));
  Parameter zero{"n", Parameter::Type::Int, "0", {}, 0, 2, ""};
  EXPECT_EQ(knob_values(zero), (std::vector<std::string>{"0", "1", "2"}));
  Parameter flag{"b", Parameter::Type::Bool, "false", {}, 0, 0, ""};
  EXPECT_EQ(knob_values(flag), (std::vector<std::string>{"false", "true"}));
  Parameter real{"r", Parameter::Type::Float, "0", {}, 0, 1, ""};
  EXPECT_EQ(knob_values(real), (std::vector<std::string>{"0", "0.25", "0.5", "0.75", "1"}));
}

TEST(SweepCli, AValueTheKnobDoesNotAllowIsAUsageError) {
  const auto r = gfxlab({"sweep", "01", "--values", "dda,nope", "--out", testing::test_tmp() + "/sweep-bad"});
  EXPECT_EQ(r.exit_code, 2) << show(r);
  EXPECT_TRUE(contains(r.err, "nope")) << show(r);
}

TEST(SweepCli, WritesTableCsvJsonPlotAndImages) {
  const fs::path dir = testing::test_tmp() + "/sweep-01";
  fs::remove_all(dir);
  const auto r = gfxlab({"sweep", "01", "--runs", "1", "--out", dir.string()});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  for (const char* value : {"dda", "bresenham", "diamond"}) {
    EXPECT_TRUE(contains(r.out, value)) << show(r);
    EXPECT_TRUE(fs::exists(dir / (std::string("cpu-") + value + ".png"))) << value;
    EXPECT_TRUE(fs::exists(dir / (std::string("gl-") + value + ".png"))) << value;
  }
  const nlohmann::json j = nlohmann::json::parse(read_file(dir / "sweep.json"));
  EXPECT_EQ(j["knob"], "algorithm");
  ASSERT_EQ(j["points"].size(), 3u);
  EXPECT_GE(j["points"][0]["cpu_ms"].get<double>(), 0.0);
  EXPECT_EQ(count(read_file(dir / "sweep.csv"), "\n"), 4);  // header + three values
  EXPECT_TRUE(contains(read_file(dir / "sweep.svg"), "<svg"));
}

TEST(SweepCli, JsonIsOneObject) {
  const auto r = gfxlab(
      {"sweep", "01", "--runs", "1", "--cpu-only", "--json", "--out", testing::test_tmp() + "/sweep-json"});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["module"], "01");
  EXPECT_FALSE(j["points"][0].contains("gl_ms"));
}

/// A module's truth details (07: wrongly lit and wrongly shadowed pixels apart) reach every output:
/// a line under the table row for each version, CSV columns and a JSON object per point.
TEST(SweepCli, TruthDetailsReachTheTableCsvAndJson) {
  const fs::path dir = testing::test_tmp() + "/sweep-details";
  fs::remove_all(dir);
  const auto r = gfxlab({"sweep", "07", "--values", "256", "--series-values", "1", "--set", "view=visibility",
                         "--runs", "1", "--size", "48x48", "--out", dir.string()});
  ASSERT_EQ(r.exit_code, 0) << show(r);
  EXPECT_TRUE(contains(r.out, "cpu: wrongly_lit")) << show(r);
  EXPECT_TRUE(contains(r.out, "gl: wrongly_lit")) << show(r);
  const std::string csv = read_file(dir / "sweep.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  for (const char* column :
       {"cpu_wrongly_lit", "cpu_wrongly_shadowed", "gl_wrongly_lit", "gl_wrongly_shadowed"})
    EXPECT_TRUE(contains(header, column)) << header;
  EXPECT_EQ(count(header, ","), count(csv.substr(header.size() + 1), ",")) << csv;  // one row, all cells
  const nlohmann::json j = nlohmann::json::parse(read_file(dir / "sweep.json"));
  ASSERT_EQ(j["points"].size(), 1u);
  const nlohmann::json& point = j["points"][0];
  for (const char* version : {"cpu_details", "gl_details"}) {
    ASSERT_TRUE(point.contains(version)) << point.dump();
    EXPECT_TRUE(point[version]["wrongly_lit"].is_number()) << point.dump();
    EXPECT_GE(point[version]["counted"].get<double>(), point[version]["wrongly_lit"].get<double>());
  }
}

std::vector<std::string> series_values(const ModuleInfo& info) {
  for (const Parameter& p : info.parameters)
    if (p.name == info.sweep_series) return knob_values(p);
  return {};
}

/// A module with a second knob: the sweep runs knob x series, labels each point with its series, and
/// plots one line per version and series; fixing the series parameter with --set leaves one series.
TEST(SweepModules, ASecondKnobMakesOneSeriesPerValue) {
  int modules = 0;
  for (const auto& module : all_modules()) {
    const ModuleInfo& info = module->info();
    if (info.sweep_series.empty()) continue;
    ++modules;
    SCOPED_TRACE(info.number);
    const Scene scene = load_scene(resolve_path(info.scenes.front()));
    const std::vector<std::string> series = series_values(info);
    ASSERT_GE(series.size(), 2u);
    std::vector<std::string> knob;
    for (const Parameter& p : info.parameters)
      if (p.name == info.quality_knob) knob = knob_values(p);
    ASSERT_GE(knob.size(), 2u);
    SweepOptions options;
    options.runs = 1;
    options.gl = false;
    options.values = {knob[0], knob[1]};
    options.series_values = {series[0], series[1]};
    const SweepResult r =
        run_sweep(*module, find_truth(module->info().number).get(), scene, 48, 48, options, nullptr);
    EXPECT_EQ(r.series, info.sweep_series);
    ASSERT_EQ(r.points.size(), 4u);
    EXPECT_EQ(r.points[0].series, series[0]);
    EXPECT_EQ(r.points[1].value, knob[1]);
    EXPECT_EQ(r.points[2].series, series[1]);
    const std::string svg = sweep_svg(r);
    EXPECT_EQ(count(svg, "<polyline"), 2);
    EXPECT_TRUE(contains(svg, "cpu " + info.sweep_series + "=" + series[1]));

    options.sets = {info.sweep_series + "=" + series[1]};
    const SweepResult fixed =
        run_sweep(*module, find_truth(module->info().number).get(), scene, 48, 48, options, nullptr);
    EXPECT_TRUE(fixed.series.empty());
    EXPECT_EQ(fixed.points.size(), 2u);
  }
  EXPECT_GT(modules, 0) << "no module declares a sweep_series (05 shading and 06 texturing should)";
}

/// Every module with a ground truth: one point per knob value, finite non-negative errors for both
/// versions, and one plotted point per version and value.
TEST(SweepModules, EveryModuleWithAGroundTruthGivesFiniteErrorsForBothVersions) {
  GlSession gl;
  int swept = 0;
  for (const auto& module : all_modules()) {
    const ModuleInfo& info = module->info();
    if (info.scenes.empty() || info.quality_knob.empty()) continue;
    const Scene scene = load_scene(resolve_path(info.scenes.front()));
    const int w = std::min(scene.width, 96), h = std::min(scene.height, 96);
    SweepOptions options;
    options.runs = 1;
    if (!info.sweep_series.empty()) options.sets = {info.sweep_series + "=" + series_values(info).front()};
    const SweepResult r =
        run_sweep(*module, find_truth(module->info().number).get(), scene, w, h, options, &gl);
    if (!r.truth) continue;
    ++swept;
    ASSERT_FALSE(r.points.empty()) << info.number;
    for (const SweepPoint& p : r.points) {
      ASSERT_TRUE(p.cpu_error && p.gl_error) << info.number << " " << p.value;
      EXPECT_TRUE(std::isfinite(*p.cpu_error) && *p.cpu_error >= 0) << info.number << " " << p.value;
      EXPECT_TRUE(std::isfinite(*p.gl_error) && *p.gl_error >= 0) << info.number << " " << p.value;
    }
    const std::string svg = sweep_svg(r);
    EXPECT_EQ(count(svg, "class=\"point cpu\""), static_cast<int>(r.points.size())) << info.number;
    EXPECT_EQ(count(svg, "class=\"point gl\""), static_cast<int>(r.points.size())) << info.number;
  }
  std::cout << swept << " module(s) with a ground truth swept\n";
}

}  // namespace
}  // namespace gfxlab
