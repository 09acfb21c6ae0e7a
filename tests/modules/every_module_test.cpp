// What every module must hold, tested once over the registry: its ModuleInfo matches its registry
// line, its tasks and checks both sum to 100 and agree task by task, its checks are well formed and
// their files exist, its scenes load, and its student folder has a TODO for every task and no other.
#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "core/paths.h"
#include "image/compare.h"
#include "module_api/render.h"
#include "modules/registry.h"
#include "scene/scene.h"

namespace gfxlab {
namespace {

namespace fs = std::filesystem;

}  // namespace

/// How GoogleTest names a module's parameter in its messages.
void PrintTo(const ModuleEntry& entry, std::ostream* out) {
  *out << entry.folder;
}

namespace {

class EveryModule : public ::testing::TestWithParam<ModuleEntry> {
 protected:
  const ModuleEntry& entry() const { return GetParam(); }
};

// The module's README (assignments/NN_x/README.md) states its tasks and points a second time, for the
// student: its table must say what ModuleInfo says, task by task, and name files that are there.
TEST_P(EveryModule, ReadmeTaskTableMatchesModuleInfo) {
  const fs::path folder = project_root() / "assignments" / entry().folder;
  std::ifstream in(folder / "README.md");
  ASSERT_TRUE(in) << folder / "README.md";
  const std::regex row(R"(^\| (\d\d\.\d+) \| (\d+) \| ([^|]*) \|)");
  std::vector<std::pair<std::string, int>> table;
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (!std::regex_search(line, m, row)) continue;
    table.emplace_back(m[1].str(), std::stoi(m[2].str()));
    const std::string files = m[3].str();
    const std::regex file_name("`([A-Za-z0-9_]+\\.(cpp|glsl|vert|frag))`");
    for (auto it = std::sregex_iterator(files.begin(), files.end(), file_name); it != std::sregex_iterator();
         ++it)
      EXPECT_TRUE(fs::exists(folder / (*it)[1].str()))
          << m[1] << " names " << (*it)[1] << ", not in " << folder;
  }
  const ModuleInfo info = entry().make()->info();
  ASSERT_EQ(table.size(), info.tasks.size()) << "tasks in the README's table";
  for (std::size_t i = 0; i < table.size(); ++i) {
    EXPECT_EQ(table[i].first, info.tasks[i].id);
    EXPECT_EQ(table[i].second, info.tasks[i].points) << table[i].first;
  }
}

TEST_P(EveryModule, InfoMatchesItsRegistryLine) {
  const std::unique_ptr<Module> module = entry().make();
  const ModuleInfo& info = module->info();
  EXPECT_EQ(info.number, entry().number);
  EXPECT_EQ(info.folder(), entry().folder);
  EXPECT_EQ(info.title, entry().title);
  EXPECT_EQ(info.slug, entry().slug());
}

TEST_P(EveryModule, TasksAndChecksBothSumTo100AndAgreeTaskByTask) {
  const ModuleInfo info = entry().make()->info();
  double task_total = 0, check_total = 0;
  std::map<std::string, double> per_task;
  for (const Task& task : info.tasks) task_total += task.points;
  for (const Check& check : entry().checks()) {
    per_task[check.task] += check.points;
    check_total += check.points;
  }
  EXPECT_DOUBLE_EQ(task_total, 100.0);
  EXPECT_DOUBLE_EQ(check_total, 100.0);
  for (const Task& task : info.tasks) EXPECT_DOUBLE_EQ(per_task[task.id], task.points) << task.id;
  EXPECT_EQ(per_task.size(), info.tasks.size()) << "a check tests a task the module does not declare";
}

TEST_P(EveryModule, ChecksAreWellFormedAndTheirFilesExist) {
  std::set<std::string> names;
  for (const Check& check : entry().checks()) {
    EXPECT_TRUE(names.insert(check.name).second) << "duplicate check name " << check.name;
    EXPECT_EQ(check.name.rfind(check.task + " ", 0), 0u) << check.name << ": a name starts with its task";
    EXPECT_EQ(check.module, entry().number) << check.name;
    EXPECT_EQ(check.folder, entry().folder) << check.name;
    EXPECT_TRUE(check.backend == "cpu" || check.backend == "gl") << check.name;
    EXPECT_GT(check.points, 0) << check.name;
    EXPECT_TRUE(check.produce) << check.name << ": the runner's side must produce";
    EXPECT_FALSE(check.judge) << check.name << ": the runner's side must hold no judge";
    for (const std::string& golden : check.goldens)
      EXPECT_TRUE(fs::exists(project_root() / golden_path(check.folder, golden)))
          << check.name << ": " << golden;
    for (const std::string& file : check.files)
      EXPECT_TRUE(fs::exists(project_root() / file)) << check.name << ": " << file;
  }
}

TEST_P(EveryModule, ScenesLoadAndTheQualityKnobIsAParameter) {
  const ModuleInfo info = entry().make()->info();
  EXPECT_FALSE(info.scenes.empty());
  for (const std::string& scene : info.scenes) EXPECT_NO_THROW(load_scene(resolve_path(scene))) << scene;
  if (!info.quality_knob.empty()) {
    bool declared = false;
    for (const Parameter& p : info.parameters) declared = declared || p.name == info.quality_knob;
    EXPECT_TRUE(declared) << "quality knob " << info.quality_knob;
  }
}

/// The ids of the TODO(NN.k) markers in the module's student stubs.
std::set<std::string> todo_ids(const fs::path& folder) {
  static const std::regex todo(R"(TODO\((\d\d\.\d+)\))");
  std::set<std::string> ids;
  for (const auto& file : fs::directory_iterator(folder)) {
    if (file.path().extension() == ".md") continue;
    std::ifstream in(file.path());
    std::stringstream text;
    text << in.rdbuf();
    const std::string s = text.str();
    for (auto it = std::sregex_iterator(s.begin(), s.end(), todo); it != std::sregex_iterator(); ++it)
      ids.insert((*it)[1].str());
  }
  return ids;
}

TEST_P(EveryModule, EveryTaskHasATodoAndEveryTodoNamesATaskAndTheReadmeLinksTheContract) {
  const fs::path stubs = project_root() / "assignments" / entry().folder;
  ASSERT_TRUE(fs::is_directory(stubs)) << stubs;
  const ModuleInfo info = entry().make()->info();
  std::set<std::string> tasks;
  for (const Task& task : info.tasks) tasks.insert(task.id);
  EXPECT_EQ(todo_ids(stubs), tasks);
  std::ifstream readme(stubs / "README.md");
  std::stringstream text;
  text << readme.rdbuf();
  EXPECT_NE(text.str().find("](../../framework/contracts/"), std::string::npos)
      << "assignments/" << entry().folder << "/README.md links its contract";
}

/// The share of a picture's pixels that are not black.
double drawn_share(const Image& picture) {
  std::size_t drawn = 0;
  for (const Color& c : picture.pixels())
    drawn += quantize_channel(c.r) + quantize_channel(c.g) + quantize_channel(c.b) > 0;
  return picture.empty() ? 0.0 : static_cast<double>(drawn) / static_cast<double>(picture.pixels().size());
}

// Buffer views: each buffer a module declares has a picture in both versions on one of its scenes, the
// two pictures are the same size, and they agree (the same buffer, made twice).
TEST_P(EveryModule, EveryBufferViewHasANonBlankPictureInBothVersionsAndTheyAgree) {
  const std::unique_ptr<Module> module = entry().make();
  const ModuleInfo& info = module->info();
  if (info.buffers.empty()) GTEST_SKIP() << "module " << info.number << " declares no buffers";
  const ParameterValues params(info.parameters);
  GlSession gl;
  for (const BufferView& view : info.buffers) {
    // The depth buffer on the module's first 3D scene (03 starts with a 2D triangle), the others on its
    // first.
    Scene scene = load_scene(resolve_path(info.scenes.front()));
    for (const std::string& path : info.scenes)
      if (view.name == "depth" && !scene.needs().depth) scene = load_scene(resolve_path(path));
    BufferRequest cpu(view.name), on_gl(view.name);
    ASSERT_TRUE(view.cpu) << view.name << ": every buffer so far is the CPU version's too";
    render_cpu(*module, scene, 64, 48, params, &cpu);
    ASSERT_TRUE(cpu.picture()) << view.name;
    EXPECT_GT(drawn_share(*cpu.picture()), 0.05) << view.name << ": the CPU picture is blank";
    std::set<std::array<int, 3>> colours;
    for (const Color& c : cpu.picture()->pixels())
      colours.insert({quantize_channel(c.r), quantize_channel(c.g), quantize_channel(c.b)});
    EXPECT_GE(colours.size(), 2u) << view.name << ": a buffer's picture shows its values, not one colour";
    if (!view.gl) {  // a buffer only the CPU version has: the GL version says so
      try {
        render_gl(*module, scene, 64, 48, params, gl, &on_gl);
        ADD_FAILURE() << view.name << ": the GL version should say it does not provide it";
      } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("does not provide buffer " + view.name), std::string::npos)
            << e.what();
      }
      continue;
    }
    render_gl(*module, scene, 64, 48, params, gl, &on_gl);
    ASSERT_TRUE(on_gl.picture()) << view.name;
    EXPECT_GT(drawn_share(*on_gl.picture()), 0.05) << view.name << ": the GL picture is blank";
    ASSERT_EQ(cpu.picture()->width(), on_gl.picture()->width()) << view.name;
    ASSERT_EQ(cpu.picture()->height(), on_gl.picture()->height()) << view.name;
    // Measured: at most 0.03 steps on average (05's depth; 07's shadow map 0.0001).
    const ImageDiff diff = compare_images(*cpu.picture(), *on_gl.picture());
    EXPECT_LT(diff.mean_abs_rgb(), 6.0)
        << view.name << ": CPU and GL pictures differ by " << diff.mean_abs_rgb() << " steps on average";
    std::cout << "[ buffer   ] " << info.number << " " << view.name << ": CPU vs GL mean abs "
              << diff.mean_abs_rgb() << " steps, " << diff.differing_pixels << " pixels differ\n";
  }
}

std::string test_name(const ::testing::TestParamInfo<ModuleEntry>& info) {
  return "module_" + info.param.folder;
}

INSTANTIATE_TEST_SUITE_P(Registry, EveryModule, ::testing::ValuesIn(module_registry()), test_name);

}  // namespace
}  // namespace gfxlab
