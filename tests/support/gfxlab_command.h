#pragma once
// Running the gfxlab binary from tests (CLI and viewer), and showing what it printed on failure.

#include <string>
#include <utility>
#include <vector>

#include "support/build_paths.h"
#include "support/run_command.h"

namespace gfxlab::testing {

/// Runs `gfxlab args...` (the binary under test, testing::gfxlab_binary()).
inline CommandResult gfxlab(std::vector<std::string> args, const CommandOptions& options = {}) {
  // A new vector rather than args.insert(args.begin(), ...): GCC 12 at -O3 reports a false
  // -Warray-bounds inside std::string's copy for that insert, depending on the binary path's length.
  std::vector<std::string> command;
  command.reserve(args.size() + 1);
  command.emplace_back(testing::gfxlab_binary());
  for (std::string& arg : args) command.push_back(std::move(arg));
  return run_command(command, options);
}

/// Exit status, stdout and stderr of a run, for failure messages.
inline std::string show(const CommandResult& r) {
  return "exit " + std::to_string(r.exit_code) + "\n--- stdout\n" + r.out + "--- stderr\n" + r.err;
}

/// True when `part` occurs in `text`.
inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace gfxlab::testing
