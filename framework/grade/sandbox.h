#pragma once
// Running one check's child process with a wall-clock limit, an address-space limit and, where
// bubblewrap works, a sandbox: the whole file system read-only except a private directory, a private
// /tmp, no network, its own process namespace.

#include <filesystem>
#include <string>
#include <vector>

namespace gfxlab {

/// Limits for one child.
struct ChildLimits {
  double timeout_seconds = 10;
  std::size_t address_space_bytes = std::size_t{2} << 30;  ///< 2 GiB; not applied in sanitizer builds
};

/// How a child ended.
struct ChildOutcome {
  enum class Status { Exited, Signaled, TimedOut, FailedToStart } status = Status::FailedToStart;
  int exit_code = 0;  ///< Exited
  int signal = 0;     ///< Signaled
  double seconds = 0;
  /// One line: "exited with status 3", "crashed: SIGSEGV (Segmentation fault)", "timed out after 10 s".
  std::string describe() const;
};

/// True when `bwrap` is installed and can start a sandbox here (probed once per process).
bool sandbox_available();

/// Runs `argv` as a child with `limits`. Its stdout and stderr go to files in `private_dir`, the only
/// place it may write when `sandboxed`. The child is killed (with its whole process group) at the
/// time limit.
ChildOutcome run_child(const std::vector<std::string>& argv, const std::filesystem::path& private_dir,
                       const ChildLimits& limits, bool sandboxed);

/// The path of the running executable (/proc/self/exe).
std::filesystem::path current_executable();

}  // namespace gfxlab
