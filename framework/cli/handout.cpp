#include "cli/handout.h"

#include <algorithm>
#include <set>

#include "core/errors.h"
#include "core/paths.h"
#include "modules/registry.h"

namespace gfxlab {

namespace {

namespace fs = std::filesystem;

/// What the handout takes from the project root; everything else (solutions/, gradescope/, .ci/,
/// build directories, outputs) stays behind.
const char* const kTopLevel[] = {"CMakeLists.txt", "README.md",   ".clang-format", ".gitignore", "cmake",
                                 "framework",      "assignments", "shaders",       "data",       "tests",
                                 "bench",          "scripts",     "docs"};

/// Paths under the kept folders that are the instructor's alone.
const char* const kInstructorOnly[] = {"tests/grade", "tests/fixtures", "scripts/test.sh",
                                       "scripts/mutation-score.py"};

bool starts_with(const fs::path& path, const std::string& prefix) {
  const std::string p = path.generic_string();
  return p == prefix || p.rfind(prefix + "/", 0) == 0;
}

/// The goldens of hidden checks: their expected images are the secret.
std::set<std::string> hidden_goldens() {
  std::set<std::string> hidden;
  for (const ModuleEntry& module : module_registry())
    for (const Check& check : module.checks())
      if (check.visibility == Visibility::Hidden)
        for (const std::string& golden : check.goldens) hidden.insert(golden_path(module.folder, golden));
  return hidden;
}

}  // namespace

std::vector<fs::path> write_handout(const fs::path& out) {
  if (fs::exists(out) && !fs::is_empty(out))
    throw UsageError(out.string() + ": already exists and is not empty");
  const fs::path root = project_root();
  const std::set<std::string> hidden = hidden_goldens();
  std::vector<fs::path> written;
  for (const char* top : kTopLevel) {
    const fs::path source = root / top;
    if (!fs::exists(source)) continue;
    std::vector<fs::path> files;
    if (fs::is_regular_file(source)) {
      files.push_back(top);
    } else {
      for (const auto& entry : fs::recursive_directory_iterator(source))
        if (entry.is_regular_file()) files.push_back(fs::relative(entry.path(), root));
    }
    for (const fs::path& relative : files) {
      const bool instructor_only =
          std::any_of(std::begin(kInstructorOnly), std::end(kInstructorOnly),
                      [&](const char* prefix) { return starts_with(relative, prefix); });
      if (instructor_only || hidden.count(relative.generic_string())) continue;
      fs::create_directories((out / relative).parent_path());
      fs::copy_file(root / relative, out / relative, fs::copy_options::overwrite_existing);
      written.push_back(relative);
    }
  }
  std::sort(written.begin(), written.end());
  return written;
}

}  // namespace gfxlab
