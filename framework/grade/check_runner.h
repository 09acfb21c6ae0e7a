#pragma once
// The check runner's side of grading (compiled only with GFXLAB_CHECK_RUNNER, into gfxlab-check and
// the student's tools): runs one check's produce() and hands its artifact to the grader; writes goldens.

#include <filesystem>
#include <string>
#include <vector>

#include "module_api/check.h"
#include "module_api/module_list.h"

namespace gfxlab {

/// Runs the check named `name` of `modules` with `inputs` and `given` (what the grader made for it,
/// Check::given) and writes its artifact, or the message of the exception the code under test threw,
/// to file descriptor `result_fd` (the grader's pipe). Returns the process exit status: 0 after an
/// artifact, 3 after an error message.
int produce_check(const ModuleList& modules, const std::string& name, const CheckInputs& inputs,
                  const Artifact& given, int result_fd);

/// The reason a binary built with `implementation` may not write goldens, or "" for the reference
/// solutions ("solutions").
std::string golden_writing_refusal(const std::string& implementation);

/// Renders every image check's expected image from the linked (reference) code and writes it as its
/// golden, for the modules of `all` numbered in `modules` (empty: all) and `backend` ("cpu", "gl", "both").
/// Throws UsageError unless this binary was built with GFXLAB_IMPL=solutions.
std::vector<std::filesystem::path> update_goldens(const ModuleList& all,
                                                  const std::vector<std::string>& modules,
                                                  const std::string& backend);

}  // namespace gfxlab
