// What every module must hold, tested once over the registry: its ModuleInfo matches its registry
// line, its tasks and checks both sum to 100 and agree task by task, its checks are well formed and
// their files exist, its scenes load, its student folder has a TODO for every task and no other, and
// its README's task table and function count say what the module and its stubs do.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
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

/// `text` with its comments and its string and character literals blanked (newlines kept, so offsets
/// stay those of `text`): what is left is code, whose braces can be counted.
std::string code_only(const std::string& text) {
  std::string code = text;
  std::size_t i = 0;
  const auto blank = [&](std::size_t from, std::size_t to) {
    for (std::size_t k = from; k < to && k < code.size(); ++k)
      if (code[k] != '\n') code[k] = ' ';
  };
  while (i < text.size()) {
    if (text.compare(i, 2, "//") == 0) {
      const std::size_t end = std::min(text.find('\n', i), text.size());
      blank(i, end);
      i = end;
    } else if (text.compare(i, 2, "/*") == 0) {
      const std::size_t end = std::min(text.find("*/", i + 2), text.size() - 2) + 2;
      blank(i, end);
      i = end;
    } else if (text[i] == '"' || text[i] == '\'') {
      std::size_t end = i + 1;
      while (end < text.size() && text[end] != text[i]) end += text[end] == '\\' ? 2 : 1;
      blank(i + 1, end);
      i = end + 1;
    } else {
      ++i;
    }
  }
  return code;
}

/// The student functions a stub file defines: the functions at namespace scope, outside the anonymous
/// namespace (where helpers go), whose body holds a TODO(NN.k) marker. Each by its name.
std::vector<std::string> student_functions(const std::string& text) {
  static const std::regex todo(R"(TODO\(\d\d\.\d+\))");
  static const std::regex named_namespace(R"(\bnamespace\s+[A-Za-z_:]+\s*$)");
  static const std::regex anonymous_namespace(R"(^\s*namespace\s*$)");
  static const std::regex function_head(R"(\)\s*(const\s*|noexcept\s*|override\s*)*$)");
  static const std::regex function_name(R"(([A-Za-z_][A-Za-z0-9_]*)\s*\()");
  std::vector<std::size_t> todos;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), todo); it != std::sregex_iterator(); ++it)
    todos.push_back(static_cast<std::size_t>(it->position()));
  const std::string code = code_only(text);
  enum class Block { Namespace, Anonymous, Function, Other };
  struct Open {
    Block block;
    std::size_t at;
    std::string head;
  };
  std::vector<Open> open;
  std::vector<std::string> functions;
  std::size_t statement = 0;  // where the text before the next brace begins
  for (std::size_t i = 0; i < code.size(); ++i) {
    if (code[i] == ';') statement = i + 1;
    if (code[i] != '{' && code[i] != '}') continue;
    if (code[i] == '{') {
      const std::string head = code.substr(statement, i - statement);
      const bool at_namespace_scope = std::all_of(open.begin(), open.end(), [](const Open& o) {
        return o.block == Block::Namespace || o.block == Block::Anonymous;
      });
      Block block = Block::Other;
      if (std::regex_search(head, anonymous_namespace))
        block = Block::Anonymous;
      else if (std::regex_search(head, named_namespace))
        block = Block::Namespace;
      else if (at_namespace_scope && std::regex_search(head, function_head))
        block = Block::Function;
      open.push_back({block, i, head});
    } else if (!open.empty()) {
      const Open o = open.back();
      open.pop_back();
      const bool in_named_namespaces = std::all_of(
          open.begin(), open.end(), [](const Open& outer) { return outer.block == Block::Namespace; });
      const bool has_todo =
          std::any_of(todos.begin(), todos.end(), [&](std::size_t t) { return t > o.at && t < i; });
      std::smatch name;
      if (o.block == Block::Function && in_named_namespaces && has_todo &&
          std::regex_search(o.head, name, function_name))
        functions.push_back(name[1].str());
    }
    statement = i + 1;
  }
  return functions;
}

/// The number an English word or numeral names ("seven", "12"), or nothing.
std::optional<int> number_named(const std::string& word) {
  static const std::vector<std::string> words = {
      "zero",     "one",     "two",     "three",     "four",     "five",     "six",
      "seven",    "eight",   "nine",    "ten",       "eleven",   "twelve",   "thirteen",
      "fourteen", "fifteen", "sixteen", "seventeen", "eighteen", "nineteen", "twenty"};
  std::string lower = word;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const auto it = std::find(words.begin(), words.end(), lower);
  if (it != words.end()) return static_cast<int>(it - words.begin());
  if (!word.empty() && std::all_of(word.begin(), word.end(), [](unsigned char c) { return std::isdigit(c); }))
    return std::stoi(word);
  return std::nullopt;
}

// The README's opening (before its task table) says how many functions the student writes ("You write
// seven functions", "fourteen C++ functions"): it must be the number of student functions the stubs
// define (C++; the GLSL files are counted apart, by name), stated once.
TEST_P(EveryModule, ReadmeStatesHowManyFunctionsTheStubsDefine) {
  const fs::path folder = project_root() / "assignments" / entry().folder;
  std::vector<std::string> functions;
  for (const auto& file : fs::directory_iterator(folder)) {
    if (file.path().extension() != ".cpp") continue;
    std::ifstream in(file.path());
    std::stringstream text;
    text << in.rdbuf();
    for (const std::string& f : student_functions(text.str()))
      functions.push_back(file.path().filename().string() + " " + f);
  }
  std::ifstream in(folder / "README.md");
  ASSERT_TRUE(in) << folder / "README.md";
  std::string opening;
  for (std::string line; std::getline(in, line) && line.rfind("| task |", 0) != 0;) opening += line + "\n";
  const std::regex stated(R"(\b([A-Za-z]+|\d+) (C\+\+ )?functions\b)");
  std::vector<int> counts;
  for (auto it = std::sregex_iterator(opening.begin(), opening.end(), stated); it != std::sregex_iterator();
       ++it)
    if (const std::optional<int> n = number_named((*it)[1].str())) counts.push_back(*n);
  std::string list;
  for (const std::string& f : functions) list += "\n  " + f;
  ASSERT_EQ(counts.size(), 1u) << "assignments/" << entry().folder
                               << "/README.md states how many functions the student writes, once, before "
                                  "its task table (\"You write N functions\"); the stubs define "
                               << functions.size() << ":" << list;
  EXPECT_EQ(counts.front(), static_cast<int>(functions.size()))
      << "assignments/" << entry().folder << "/README.md says " << counts.front()
      << " functions; the stubs' TODOs are in " << functions.size() << ":" << list;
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

// A submission's loose files (gradescope/run_autograder: a file taken by its name alone) are found
// only when no two modules' stubs share a name: a new module must name its files apart.
TEST(EveryModuleTogether, NoTwoModulesStubsShareAFileName) {
  std::map<std::string, std::string> module_of;
  for (const ModuleEntry& entry : module_registry())
    for (const auto& file : fs::directory_iterator(project_root() / "assignments" / entry.folder)) {
      const std::string name = file.path().filename().string();
      if (name == "README.md") continue;
      const auto [it, added] = module_of.emplace(name, entry.folder);
      EXPECT_TRUE(added) << name << " is a stub of both " << it->second << " and " << entry.folder;
    }
}

}  // namespace
}  // namespace gfxlab
