#include "cli/handout.h"

#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstring>
#include <regex>
#include <set>
#include <sstream>

#include "core/errors.h"
#include "core/paths.h"
#include "grade/expectations.h"
#include "modules/registry.h"

extern char** environ;

namespace gfxlab {

namespace {

namespace fs = std::filesystem;

/// What the handout takes from the project root; everything else (solutions/, tests/, bench/,
/// gradescope/, .ci/, build directories, outputs) stays behind.
const char* const kTopLevel[] = {"CMakeLists.txt", "README.md", ".clang-format", ".gitignore",
                                 "cmake",          "framework", "assignments",   "shaders",
                                 "data",           "scripts",   "docs"};

/// Paths under the kept folders that are the instructor's alone.
const char* const kInstructorOnly[] = {"scripts/test.sh", "scripts/mutation-score.py", kExpectationsFolder};

/// Files of the kept folders that are the instructor's alone: each module's mutants (edits of its
/// solutions, scripts/mutation-score.py).
const std::regex kInstructorOnlyFiles("framework/modules/[^/]+/mutants\\.json");

/// The files whose grader's side the handout leaves out (runner_side_source).
const std::regex kChecksSource("framework/modules/[^/]+/checks\\.cpp");

bool starts_with(const fs::path& path, const std::string& prefix) {
  const std::string p = path.generic_string();
  return p == prefix || p.rfind(prefix + "/", 0) == 0;
}

/// The goldens of hidden checks: their expected images are the secret.
std::set<std::string> hidden_goldens() {
  std::set<std::string> hidden;
  for (const ModuleEntry& module : module_registry())
    for (const Check& check : module.checks())
      if (check.visibility != Visibility::Visible)
        for (const std::string& golden : check.goldens) hidden.insert(golden_path(module.folder, golden));
  return hidden;
}

/// The references' sources, as the build that made this program listed them (framework/CMakeLists.txt).
std::set<std::string> reference_sources(const fs::path& programs) {
  const fs::path list = programs / "references.txt";
  if (!fs::is_regular_file(list))
    throw InputError(list.string() +
                     ": missing (the build writes it at configure time); without it the "
                     "handout cannot leave the references out");
  std::set<std::string> files;
  std::istringstream in(read_text_file(list));
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) files.insert(line);
  if (files.empty())
    throw InputError(list.string() +
                     ": this build has no references (a handout's?): write the handout from "
                     "the instructor's tree");
  return files;
}

/// Runs `argv` and waits; throws InputError naming it unless it exits 0.
void run_program(const std::vector<std::string>& argv) {
  std::vector<char*> c_args;
  for (const std::string& a : argv) c_args.push_back(const_cast<char*>(a.c_str()));
  c_args.push_back(nullptr);
  pid_t pid = 0;
  if (const int e = posix_spawn(&pid, argv[0].c_str(), nullptr, nullptr, c_args.data(), environ); e != 0)
    throw InputError("cannot start " + argv[0] + ": " + std::strerror(e));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw InputError("lost " + argv[0] + ": " + std::strerror(errno));
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw InputError(argv[0] + " failed (status " + std::to_string(status) + ")");
}

/// The files of `top` (a file or a folder of the project), relative to the project root.
std::vector<fs::path> files_under(const fs::path& root, const char* top) {
  const fs::path source = root / top;
  std::vector<fs::path> files;
  if (fs::is_regular_file(source)) {
    files.push_back(top);
  } else if (fs::is_directory(source)) {
    for (const auto& entry : fs::recursive_directory_iterator(source))
      if (entry.is_regular_file()) files.push_back(fs::relative(entry.path(), root));
  }
  return files;
}

// ---- runner_side_source -------------------------------------------------------------------------

/// One open #if: whether its current branch is kept, and whether it is one of ours (its directives go).
struct Branch {
  bool ours = false;
  bool keep = true;
};

std::string trimmed(const std::string& line) {
  const auto first = line.find_first_not_of(" \t");
  return first == std::string::npos ? "" : line.substr(first);
}

/// The lines the runner's compilation keeps of `source`'s GFXLAB_CHECK_RUNNER conditionals.
std::string runner_branches(const std::string& source) {
  std::vector<Branch> open;
  std::ostringstream out;
  std::istringstream in(source);
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    const std::string t = trimmed(line);
    const auto kept = [&] {
      return std::all_of(open.begin(), open.end(), [](const Branch& b) { return b.keep; });
    };
    if (t.rfind("#if", 0) == 0) {
      const bool runner = t == "#if defined(GFXLAB_CHECK_RUNNER)",
                 judges = t == "#if !defined(GFXLAB_CHECK_RUNNER)";
      if (!runner && judges == false && t.find("GFXLAB_CHECK_RUNNER") != std::string::npos)
        throw InputError("line " + std::to_string(number) +
                         ": a GFXLAB_CHECK_RUNNER condition of another form");
      open.push_back({runner || judges, !judges});
      if (runner || judges) continue;
    } else if (t.rfind("#el", 0) == 0 && !open.empty() && open.back().ours) {
      if (t != "#else")
        throw InputError("line " + std::to_string(number) + ": #elif in a GFXLAB_CHECK_RUNNER block");
      open.back().keep = !open.back().keep;
      continue;
    } else if (t.rfind("#endif", 0) == 0) {
      if (open.empty()) throw InputError("line " + std::to_string(number) + ": #endif without #if");
      const bool ours = open.back().ours;
      open.pop_back();
      if (ours) continue;
    }
    if (kept()) out << line << "\n";
  }
  if (!open.empty()) throw InputError("an #if is never closed");
  return out.str();
}

/// Where the literal or comment starting at `i` ends (one past it), or `i` when none starts there.
std::size_t skip_literal(const std::string& s, std::size_t i) {
  if (s.compare(i, 2, "//") == 0) return std::min(s.find('\n', i), s.size());
  if (s.compare(i, 2, "/*") == 0) {
    const std::size_t end = s.find("*/", i + 2);
    if (end == std::string::npos) throw InputError("a comment is never closed");
    return end + 2;
  }
  if (s.compare(i, 2, "R\"") == 0 &&
      (i == 0 || !(std::isalnum(static_cast<unsigned char>(s[i - 1])) || s[i - 1] == '_'))) {
    const std::size_t open = s.find('(', i + 2);
    if (open == std::string::npos) throw InputError("a raw string has no '('");
    const std::string close = ")" + s.substr(i + 2, open - i - 2) + "\"";
    const std::size_t end = s.find(close, open);
    if (end == std::string::npos) throw InputError("a raw string is never closed");
    return end + close.size();
  }
  if (s[i] == '"' || (s[i] == '\'' && !(i > 0 && std::isxdigit(static_cast<unsigned char>(s[i - 1]))))) {
    for (std::size_t j = i + 1; j < s.size(); ++j) {
      if (s[j] == '\\')
        ++j;
      else if (s[j] == s[i])
        return j + 1;
      else if (s[j] == '\n')
        break;
    }
    throw InputError("a literal is never closed");
  }
  return i;
}

/// `text` with every GFXLAB_EXPECTS(...)'s argument left out.
std::string without_expectations(const std::string& text) {
  static const std::string kMacro = "GFXLAB_EXPECTS";
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    if (const std::size_t end = skip_literal(text, i); end != i) {
      out.append(text, i, end - i);
      i = end;
      continue;
    }
    const bool word_start =
        i == 0 || !(std::isalnum(static_cast<unsigned char>(text[i - 1])) || text[i - 1] == '_');
    if (!word_start || text.compare(i, kMacro.size(), kMacro) != 0) {
      out += text[i++];
      continue;
    }
    std::size_t j = i + kMacro.size();
    while (j < text.size() && std::isspace(static_cast<unsigned char>(text[j]))) ++j;
    if (j >= text.size() || text[j] != '(') {  // the name alone (in a #define, say)
      out += text[i++];
      continue;
    }
    int depth = 0;
    std::size_t k = j;
    for (; k < text.size(); ++k) {
      if (const std::size_t end = skip_literal(text, k); end != k) {
        k = end - 1;
        continue;
      }
      if (text[k] == '(') ++depth;
      if (text[k] == ')' && --depth == 0) break;
    }
    if (k >= text.size()) throw InputError("a GFXLAB_EXPECTS( is never closed");
    out += kMacro + "(/* the grader's: data/expected/ */)";
    i = k + 1;
  }
  return out;
}

}  // namespace

std::string runner_side_source(const std::string& source) {
  return without_expectations(runner_branches(source));
}

std::vector<fs::path> write_handout(const fs::path& out, const fs::path& programs) {
  if (fs::exists(out) && !fs::is_empty(out))
    throw UsageError(out.string() + ": already exists and is not empty");
  const fs::path root = project_root();
  const std::set<std::string> hidden = hidden_goldens(), references = reference_sources(programs);
  std::vector<fs::path> written;
  for (const char* top : kTopLevel)
    for (const fs::path& relative : files_under(root, top)) {
      const std::string name = relative.generic_string();
      const bool instructor_only =
          std::any_of(std::begin(kInstructorOnly), std::end(kInstructorOnly),
                      [&](const char* prefix) { return starts_with(relative, prefix); });
      if (instructor_only || std::regex_match(name, kInstructorOnlyFiles) || hidden.count(name) ||
          references.count(name))
        continue;
      fs::create_directories((out / relative).parent_path());
      if (std::regex_match(name, kChecksSource)) {
        try {
          write_text_file(out / relative, runner_side_source(read_text_file(root / relative)));
        } catch (const InputError& e) {
          throw InputError(name + ": " + e.what());
        }
      } else {
        fs::copy_file(root / relative, out / relative, fs::copy_options::overwrite_existing);
      }
      written.push_back(relative);
    }
  // The expectations, from the instructor's grader (it holds the references).
  run_program(
      {(programs / "gfxlab-grade").string(), "expectations", "--out", (out / kExpectationsFolder).string()});
  for (const fs::path& file : files_under(out, kExpectationsFolder)) written.push_back(file);
  std::sort(written.begin(), written.end());
  return written;
}

}  // namespace gfxlab
