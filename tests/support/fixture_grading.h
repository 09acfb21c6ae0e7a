#pragma once
// A shortcut submission graded as the instructor would (tests/fixtures/submissions/<name>: its own
// check runner, gfxlab_fixture_<name>, and its folder as the student directory), and its results
// held to the checks that must fail and nothing else: the one loop every module's shortcut test
// runs.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "core/paths.h"
#include "support/build_paths.h"
#include "support/run_command.h"

namespace gfxlab::testing {

/// Grades fixture `name` on module `module`'s CPU checks, `jobs` at once; its results.json, or
/// null after a test failure naming what went wrong.
inline nlohmann::json grade_fixture(const std::string& name, const std::string& module, int jobs) {
  const std::filesystem::path out = std::filesystem::path(test_tmp()) / ("grade-" + name);
  std::filesystem::remove_all(out);
  const CommandResult graded =
      run_command({grader_binary(), "--runner", fixture_dir() + "/gfxlab_fixture_" + name, "--student-dir",
                   (project_root() / "tests/fixtures/submissions" / name).string(), "--modules", module,
                   "--jobs", std::to_string(jobs), "--backend", "cpu", "--out", out.string()});
  if (graded.exit_code != 0) {
    ADD_FAILURE() << "grading " << name << " exited " << graded.exit_code << ": " << graded.all();
    return nullptr;
  }
  std::ifstream in(out / "results.json");
  if (!in) {
    ADD_FAILURE() << "grading " << name << " wrote no results.json: " << graded.all();
    return nullptr;
  }
  return nlohmann::json::parse(in);
}

/// Each check named in `must_fail` scores 0 and its output holds the text given beside it; every
/// other check scores full marks; and every named check was graded.
inline void expect_only_these_fail(const nlohmann::json& results,
                                   const std::map<std::string, std::string>& must_fail) {
  if (results.is_null()) return;  // grade_fixture failed already
  int failed = 0;
  for (const nlohmann::json& t : results["tests"]) {
    const std::string name = t["name"], output = t["output"];
    const auto expected = must_fail.find(name);
    if (expected == must_fail.end()) {
      EXPECT_EQ(t["score"], t["max_score"]) << name << ": " << output;
      continue;
    }
    ++failed;
    EXPECT_EQ(t["score"].get<double>(), 0.0) << name << ": " << output;
    EXPECT_NE(output.find(expected->second), std::string::npos) << name << ": " << output;
  }
  EXPECT_EQ(failed, static_cast<int>(must_fail.size())) << results.dump(2);
}

}  // namespace gfxlab::testing
