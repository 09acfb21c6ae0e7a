#pragma once
// The autograder's build of a submission: the student's files are compiled, checked and linked into
// the check runner (gfxlab-check) inside the same bubblewrap sandbox the checks run in, as an
// unprivileged user, so that nothing a submission does at build time (`#include` of any path,
// `asm(".incbin")`, a compile that never ends) reaches anything of the grader's.
//
// The compiler sees read-only /usr, the build kit's headers (cmake/CheckKit.cmake: the framework
// headers the contracts reach, the generated GL loader's) and the student's directory, and writes only
// the build's object directory; the linker alone also sees the kit's objects (the runner's others). No
// golden, check source, reference source, solution or grader is in its view. Each compile runs with a time,
// memory, process and file-size limit and the whole build with a time limit (BuildOptions). A file with the
// same bytes as the kit's prebuilt copy (an unchanged stub) is not compiled again. The student's objects are
// then checked against the kit's list of framework names they may not use (cmake/StudentSymbols.cmake: a
// plain, weak or weakly defined use alike), and the runner is linked stripped.

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace gfxlab {

/// How to build one submission's runner.
struct BuildOptions {
  std::filesystem::path kit;          ///< the build kit (cmake/CheckKit.cmake)
  std::filesystem::path student_dir;  ///< laid out like assignments/: NN_x/name.cpp
  std::filesystem::path out_dir;      ///< gets gfxlab-check and obj/ (emptied first)
  double timeout_seconds = 300;       ///< the whole build
  double unit_timeout_seconds = 120;  ///< one compile, one symbol listing or the link
  int jobs = 2;                       ///< compiles at once
  bool sandboxed = true;              ///< false only where bubblewrap cannot start (tests say why)
};

/// What the build did.
struct BuildResult {
  bool ok = false;
  std::filesystem::path runner;  ///< out_dir/gfxlab-check when ok
  std::string headline;          ///< one line: "built (3 files compiled, 41 unchanged)", or what failed
  std::string log;               ///< the student's diagnostics (student_diagnostics), every failing step's
  double seconds = 0;
  int compiled = 0;  ///< files compiled
  int reused = 0;    ///< files equal to the kit's prebuilt ones
};

/// Builds the check runner from `options.student_dir` (see the file comment). Progress lines go to
/// `progress`. A submission that does not build gives ok = false with the reason, never an exception;
/// a kit that is missing or broken, or made for another student directory, throws InputError naming
/// the file.
BuildResult build_runner(const BuildOptions& options, std::ostream& progress);

/// The compiler's messages as a student may see them: only the diagnostics whose location is one of
/// the student's files, a contract header of the kit or a system header (each with the source lines
/// and notes under it), with the student directory's and the kit's paths made relative. A diagnostic
/// located in any other file (`#include "/etc/shadow"` quotes its first line) is left out.
std::string student_diagnostics(const std::string& compiler_output, const std::filesystem::path& student_dir,
                                const std::filesystem::path& kit);

/// The lines of `nm -A` output (`object: [value] type name`) that use a name in `forbidden` (plain,
/// weak or weakly defined: U, w, v, W, V), one message each: "01_dda_lines/dda.cpp: uses <name>".
std::vector<std::string> forbidden_uses(const std::string& nm_output,
                                        const std::vector<std::string>& forbidden,
                                        const std::filesystem::path& object_dir);

}  // namespace gfxlab
