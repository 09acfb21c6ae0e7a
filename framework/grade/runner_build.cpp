#include "grade/runner_build.h"

#include <cxxabi.h>
#include <sys/stat.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <mutex>
#include <regex>
#include <sstream>
#include <thread>
#include <unordered_set>

#include "core/errors.h"
#include "core/paths.h"
#include "grade/sandbox.h"

namespace gfxlab {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

/// `text` with every `from` replaced by `to`.
std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

/// One kit file's lines (a command line, a name list), @KIT@ replaced by where the kit is; a missing
/// kit file is the instructor's error.
std::vector<std::string> kit_lines(const fs::path& kit, const std::string& name) {
  std::ifstream in(kit / name);
  if (!in)
    throw InputError(
        (kit / name).string() +
        ": missing from the build kit (gradescope/setup.sh makes the kit: the gfxlab-check-kit target)");
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(replace_all(line, "@KIT@", kit.string()));
  return lines;
}

/// `args` with each `placeholder` replaced by `values` (all of them, in place).
std::vector<std::string> substitute(const std::vector<std::string>& args, const std::string& placeholder,
                                    const std::vector<std::string>& values) {
  std::vector<std::string> out;
  for (const std::string& a : args) {
    if (a == placeholder)
      out.insert(out.end(), values.begin(), values.end());
    else
      out.push_back(a);
  }
  return out;
}

/// Limits of one step of the build: a compiler needs more memory and /tmp than a check.
ChildLimits step_limits(double seconds) {
  ChildLimits limits;
  limits.timeout_seconds = std::max(seconds, 0.1);
  limits.address_space_bytes = std::size_t{3} << 30;
  limits.max_processes = 64;
  limits.max_file_bytes = std::size_t{256} << 20;
  limits.tmp_bytes = std::size_t{256} << 20;
  limits.kept_output_bytes = std::size_t{256} << 10;
  return limits;
}

struct Unit {
  std::string relative;  ///< NN_x/name.cpp
  fs::path source;
  fs::path object;
  bool failed = false;
  std::string why;          ///< when failed
  std::string diagnostics;  ///< the compiler's stderr
};

/// The student's files, NN_x/name.cpp, sorted (what CMake's */*.cpp glob finds).
std::vector<Unit> student_units(const fs::path& student_dir, const fs::path& object_dir) {
  std::vector<Unit> units;
  std::error_code ec;
  for (const auto& module : fs::directory_iterator(student_dir, ec)) {
    if (!module.is_directory() || module.is_symlink()) continue;
    for (const auto& file : fs::directory_iterator(module.path(), ec)) {
      if (file.path().extension() != ".cpp" || !file.is_regular_file() || file.is_symlink()) continue;
      Unit unit;
      unit.relative = module.path().filename().string() + "/" + file.path().filename().string();
      unit.source = file.path();
      unit.object = object_dir / (unit.relative + ".o");
      units.push_back(std::move(unit));
    }
  }
  std::sort(units.begin(), units.end(), [](const Unit& a, const Unit& b) { return a.relative < b.relative; });
  return units;
}

/// A directory every build user may write (each compile runs as its own unprivileged uid).
void make_shared_directory(const fs::path& dir) {
  fs::create_directories(dir);
  chmod(dir.c_str(), 0777);
}

bool allowed_location(const std::string& path, const fs::path& student_dir, const fs::path& kit) {
  const auto under = [&](const fs::path& dir) { return path.rfind(dir.string() + "/", 0) == 0; };
  return under(student_dir) || under(kit / "include") || under(kit / "glad" / "include") ||
         path.rfind("/usr/include/", 0) == 0 || path.rfind("/usr/lib/gcc/", 0) == 0;
}

}  // namespace

std::string student_diagnostics(const std::string& compiler_output, const fs::path& student_dir,
                                const fs::path& kit) {
  // A location line starts a diagnostic (or an include chain): "/path:12:3: error: ...",
  // "/path: In function ...", "In file included from /path:3,", "                 from /path:1:".
  static const std::regex location(R"(^(?:In file included from |\s+from )?(/[^:]*):.*$)");
  std::istringstream in(compiler_output);
  std::string shown;
  bool keep = true;  // lines before any location (the driver's own "cc1plus: ..." lines) are kept
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (std::regex_match(line, m, location)) keep = allowed_location(m[1].str(), student_dir, kit);
    if (keep) shown += line + "\n";
  }
  shown = replace_all(shown, student_dir.string() + "/", "");
  shown = replace_all(shown, (kit / "include").string() + "/", "framework/");
  shown = replace_all(shown, (kit / "glad" / "include").string() + "/", "glad/");
  return replace_all(shown, kit.string(), "<kit>");
}

std::vector<std::string> forbidden_uses(const std::string& nm_output,
                                        const std::vector<std::string>& forbidden,
                                        const fs::path& object_dir) {
  const std::unordered_set<std::string> names(forbidden.begin(), forbidden.end());
  static const std::regex line_pattern(R"(^(.*\.o):\s*[0-9a-f]*\s+([UwvWV])\s+(\S+)$)");
  std::vector<std::string> uses;
  std::istringstream in(nm_output);
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (!std::regex_match(line, m, line_pattern) || !names.count(m[3].str())) continue;
    std::string object = replace_all(m[1].str(), object_dir.string() + "/", "");
    if (object.size() > 2 && object.substr(object.size() - 2) == ".o") object.resize(object.size() - 2);
    // Only names from the framework's own list are demangled: never a string the submission chose.
    int status = 0;
    char* demangled = abi::__cxa_demangle(m[3].str().c_str(), nullptr, nullptr, &status);
    const std::string shown = status == 0 && demangled ? demangled : m[3].str();
    std::free(demangled);
    uses.push_back(object + ": uses " + shown + (m[2].str() == "U" ? "" : " (through a weak symbol)"));
  }
  std::sort(uses.begin(), uses.end());
  uses.erase(std::unique(uses.begin(), uses.end()), uses.end());
  return uses;
}

BuildResult build_runner(const BuildOptions& options, std::ostream& progress) {
  const auto start = Clock::now();
  const auto deadline = start + std::chrono::duration<double>(options.timeout_seconds);
  const auto seconds_left = [&] { return std::chrono::duration<double>(deadline - Clock::now()).count(); };
  // One step (a compile, the symbol listing, the link) gets its own limit, or what is left of the build's.
  const auto step_seconds = [&] { return std::min(options.unit_timeout_seconds, seconds_left()); };
  const fs::path kit = fs::canonical(options.kit);
  const fs::path student_dir = fs::canonical(options.student_dir);
  const std::vector<std::string> compile_args = kit_lines(kit, "compile.args");
  const std::vector<std::string> link_args = kit_lines(kit, "link.args");
  const std::vector<std::string> forbidden = kit_lines(kit, "forbidden.txt");
  const std::vector<std::string> nm = kit_lines(kit, "nm");
  // The runner reads the student's GLSL from the directory compiled into the kit.
  if (const std::vector<std::string> laid = kit_lines(kit, "student_dir");
      fs::path(laid.front()) != student_dir)
    throw InputError("the build kit " + kit.string() + " was made for submissions in " + laid.front() +
                     ", not " + student_dir.string() + " (remake it with -DGFXLAB_KIT_STUDENT_DIR)");

  fs::remove_all(options.out_dir);
  const fs::path object_dir = fs::absolute(options.out_dir) / "obj";
  make_shared_directory(object_dir);
  BuildResult result;
  std::vector<Unit> units = student_units(student_dir, object_dir);
  std::vector<std::string> objects;
  std::vector<Unit*> to_compile;
  for (Unit& unit : units) {
    const fs::path prebuilt = kit / "prebuilt" / unit.relative;
    if (fs::exists(prebuilt) && read_text_file(prebuilt) == read_text_file(unit.source)) {
      objects.push_back((kit / "prebuilt" / (unit.relative + ".o")).string());
      ++result.reused;
    } else {
      make_shared_directory(unit.object.parent_path());
      objects.push_back(unit.object.string());
      to_compile.push_back(&unit);
    }
  }

  // The compiler sees the kit's headers and the student's files, not the framework's objects (so no
  // .incbin can copy their code into a submission); the symbol listing sees only the objects made;
  // the linker sees the kit too.
  SandboxView compile_view;
  compile_view.read_only = {kit / "include", kit / "glad", student_dir};
  compile_view.writable = {object_dir};
  SandboxView list_view;
  list_view.read_only = {object_dir};
  SandboxView link_view;
  link_view.read_only = {kit};
  link_view.writable = {object_dir};
  // The compiler runs in the sandbox at all (bubblewrap, user namespaces, the kit's paths): else the
  // autograder is broken, which is not the submission's fault.
  if (std::string why; !sandbox_works(compile_view, {compile_args.front(), "--version"}, why))
    throw InputError("cannot build in a sandbox here: " + why);
  const auto finish = [&](bool ok, std::string headline) {
    result.ok = ok;
    result.headline = std::move(headline);
    result.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return result;
  };

  // ---- compile, `jobs` at once -------------------------------------------------------------------
  std::atomic<std::size_t> next{0};
  std::mutex print;
  auto worker = [&](int slot) {
    for (std::size_t i = next++; i < to_compile.size(); i = next++) {
      Unit& unit = *to_compile[i];
      const double left = step_seconds();
      if (left <= 0) {
        unit.failed = true;
        unit.why = "not compiled: the build's time limit was reached";
        continue;
      }
      std::vector<std::string> argv = substitute(compile_args, "@SOURCE@", {unit.source.string()});
      argv = substitute(argv, "@OUTPUT@", {unit.object.string()});
      const ChildOutcome outcome = run_child(argv, &compile_view, step_limits(left), slot);
      unit.diagnostics = outcome.stderr_text;
      if (outcome.status != ChildOutcome::Status::Exited || outcome.exit_code != 0) {
        unit.failed = true;
        unit.why = outcome.status == ChildOutcome::Status::Exited ? "did not compile" : outcome.describe();
      }
      std::lock_guard<std::mutex> lock(print);
      progress << "  compiled " << unit.relative << (unit.failed ? ": " + unit.why : "") << " (" << std::fixed
               << std::setprecision(1) << outcome.seconds << " s)" << std::defaultfloat << std::endl;
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < std::max(1, options.jobs); ++j) threads.emplace_back(worker, j);
  for (std::thread& t : threads) t.join();
  result.compiled = static_cast<int>(to_compile.size());

  bool any_failed = false, out_of_time = false;
  for (const Unit* unit : to_compile) {
    if (!unit->failed) continue;
    any_failed = true;
    out_of_time = out_of_time || unit->why.find("timed out") != std::string::npos ||
                  unit->why.find("time limit") != std::string::npos;
    result.log += "== " + unit->relative + ": " + unit->why + "\n" +
                  student_diagnostics(unit->diagnostics, student_dir, kit);
  }
  if (any_failed && !out_of_time) return finish(false, "did not compile");
  if (any_failed) {
    std::ostringstream headline;
    headline << "did not compile within its time limit (" << options.unit_timeout_seconds << " s a file, "
             << options.timeout_seconds << " s in all)";
    return finish(false, headline.str());
  }

  // ---- what the student's objects use of the framework --------------------------------------------
  if (!to_compile.empty()) {
    std::vector<std::string> argv = {nm.front(), "-A"};
    for (const Unit* unit : to_compile) argv.push_back(unit->object.string());
    ChildLimits limits = step_limits(step_seconds());
    limits.kept_output_bytes = std::size_t{16} << 20;
    const ChildOutcome listed = run_child(argv, &list_view, limits);
    if (listed.status != ChildOutcome::Status::Exited || listed.exit_code != 0)
      return finish(false, "could not list the symbols of the compiled files (nm " + listed.describe() + ")");
    const std::vector<std::string> uses = forbidden_uses(listed.stdout_text, forbidden, object_dir);
    if (!uses.empty()) {
      for (const std::string& use : uses) result.log += "  " + use + "\n";
      result.log +=
          "Student code may call what its contract declares (framework/contracts/) and the framework's lower "
          "layers (core, image, scene, geometry, gl), not the modules' own code: write the task yourself.\n";
      return finish(false, "uses framework code it may not use");
    }
  }

  // ---- link, stripped -----------------------------------------------------------------------------
  const fs::path linked = object_dir / "gfxlab-check";
  std::vector<std::string> argv = substitute(link_args, "@STUDENT_OBJECTS@", objects);
  argv = substitute(argv, "@OUTPUT@", {linked.string()});
  const ChildOutcome link = run_child(argv, &link_view, step_limits(step_seconds()));
  if (link.status != ChildOutcome::Status::Exited || link.exit_code != 0) {
    result.log =
        replace_all(replace_all(link.stderr_text, object_dir.string() + "/", ""), kit.string(), "<kit>");
    return finish(false, "did not link (" + link.describe() + ")");
  }
  // The runner the grader starts is a fresh file of the grader's, not the build user's.
  result.runner = fs::absolute(options.out_dir) / "gfxlab-check";
  fs::copy_file(linked, result.runner, fs::copy_options::overwrite_existing);
  fs::permissions(result.runner, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                                     fs::perms::others_read | fs::perms::others_exec);
  std::ostringstream headline;
  headline << "built in the sandbox in " << std::fixed << std::setprecision(1)
           << std::chrono::duration<double>(Clock::now() - start).count() << " s: " << result.compiled
           << " file" << (result.compiled == 1 ? "" : "s") << " compiled, " << result.reused
           << " unchanged (prebuilt)";
  return finish(true, headline.str());
}

}  // namespace gfxlab
