#pragma once
// The student handout: the tree a course gives its students.

#include <filesystem>
#include <string>
#include <vector>

namespace gfxlab {

/// Writes the student tree into `out` (which must not exist or be empty), with the instructor's build
/// whose programs are in `programs` (its gfxlab-grade and references.txt): the framework, the stubs,
/// shaders, data, docs and scripts, and no solution in disguise. Left out: solutions/, the test suites
/// and benchmarks (they hold the framework to the references), the grader's own scripts and each
/// module's mutants (framework/modules/NN_x/mutants.json: edits of its solutions), the
/// references' sources (the files `programs`/references.txt lists: each module's truth.cpp and
/// ground_truth.cpp, ...), hidden checks' goldens, and the grader's side of each module's checks.cpp
/// (runner_side_source). Added: data/expected/, every visible check's expectation, written by the
/// instructor's grader (`programs`/gfxlab-grade expectations), which the handout's grader
/// judges with. Its CMake default is then GFXLAB_IMPL=assignments. Returns the files written
/// (relative paths).
std::vector<std::filesystem::path> write_handout(const std::filesystem::path& out,
                                                 const std::filesystem::path& programs);

/// A checks.cpp as the handout holds it: what the check runner compiles of it and nothing of what the
/// grader does. Each `#if defined(GFXLAB_CHECK_RUNNER)` block keeps its first branch and each
/// `#if !defined(GFXLAB_CHECK_RUNNER)` its `#else` branch, without the directives; each
/// `GFXLAB_EXPECTS(...)` loses its argument (the runner's compilation drops it anyway, module_api/check.h),
/// found outside comments and string literals. Throws InputError for unbalanced ones.
std::string runner_side_source(const std::string& source);

}  // namespace gfxlab
