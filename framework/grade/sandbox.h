#pragma once
// Running one check's child process: a wall-clock limit, resource limits and, where bubblewrap can
// start, a sandbox that shows the child only what its check needs.
//
// Inside the sandbox the child sees, read-only: /usr (libraries, Mesa), the dynamic linker's cache,
// and the paths the grader names (the check runner, the framework's shaders, its own scene, the
// student's directory); a private /dev, /proc and a sized tmpfs /tmp, its only writable place. It has
// its own user, PID, network, IPC, UTS and cgroup namespaces (no network, no host socket), cannot make
// further user namespaces, runs with a cleared environment and, when the grader runs as root, as an
// unprivileged user. When it ends, or at its time limit, everything it started is killed with it.
//
// The child hands its result back on file descriptor 3 (a pipe the grader reads, capped in size),
// never through a file; its stdout and stderr are pipes too, drained and capped.
//
// Nothing of the host reaches the sandbox through bubblewrap itself: bwrap is started with an empty
// environment and reads its command line from a pipe (--args), so the sandbox's PID 1 (bubblewrap's
// own process) shows neither the grader's environment nor the host paths it binds; the check runner
// is shown at /gfxlab/gfxlab-check (SandboxView::placed), so its command line names no host path either.

#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace gfxlab {

/// Limits for one child.
struct ChildLimits {
  double timeout_seconds = 10;
  std::size_t address_space_bytes = std::size_t{2} << 30;  ///< 2 GiB; not applied in sanitizer builds
  std::size_t max_processes = 128;                         ///< RLIMIT_NPROC, threads included (see run_child)
  std::size_t max_file_bytes = std::size_t{64} << 20;      ///< RLIMIT_FSIZE: the largest file it may write
  std::size_t tmp_bytes = std::size_t{64} << 20;           ///< the size of its /tmp (sandbox only)
  std::size_t result_bytes = std::size_t{96} << 20;        ///< the most it may send on file descriptor 3
  std::size_t kept_output_bytes = std::size_t{16} << 10;   ///< stdout / stderr kept (the rest is drained)
};

/// What a sandboxed child may see besides the system's libraries: paths shown read-only at the same
/// place, paths it may write (the sandboxed build's output directory), and environment variables
/// passed in (everything else is cleared).
struct SandboxView {
  std::vector<std::filesystem::path> read_only;
  std::vector<std::filesystem::path> writable;
  std::map<std::string, std::string> environment;
  /// Files shown read-only at another path: the path inside (which names no host directory, e.g.
  /// the check runner at /gfxlab/gfxlab-check) and the host file shown there.
  std::map<std::string, std::filesystem::path> placed;
};

/// How a child ended, and what it sent.
struct ChildOutcome {
  enum class Status {
    Exited,
    Signaled,
    TimedOut,
    FailedToStart,
    ResultTooLarge
  } status = Status::FailedToStart;
  int exit_code = 0;  ///< Exited
  int signal = 0;     ///< Signaled
  double seconds = 0;
  std::string result;       ///< the bytes it wrote to file descriptor 3
  std::string stdout_text;  ///< the first ChildLimits::kept_output_bytes of its stdout
  std::string stderr_text;  ///< and of its stderr
  /// One line: "exited with status 3", "crashed: SIGSEGV (Segmentation fault)", "timed out after 10 s".
  std::string describe() const;
};

/// Runs `argv` as a child with `limits`, inside a bubblewrap sandbox showing `view` when `view` is
/// not null, or as a plain child process (limits, its own process group, nothing else) when it is.
/// When this process runs as root, the child runs as an unprivileged uid and gid of its own,
/// 61000 + 64 (this process's pid mod 4096) + `slot` (0..63), so that children running at once (one
/// slot each, in one grader or several) do not share a process limit; otherwise the
/// process limit counts on top of what the user already runs. The child is killed at its time limit,
/// and with it everything it started (in the sandbox, its whole PID namespace). A plain child starts in
/// `working_directory` when it is given (a sandboxed one in its /tmp).
ChildOutcome run_child(const std::vector<std::string>& argv, const SandboxView* view,
                       const ChildLimits& limits, int slot = 0, const std::string& working_directory = "");

/// Whether a sandbox showing `view` starts here and runs `probe_argv` to a clean exit (a check runner's
/// `--probe`). On failure `why` says what went wrong (bubblewrap missing, no user namespaces, a path
/// the unprivileged user cannot read ...).
bool sandbox_works(const SandboxView& view, const std::vector<std::string>& probe_argv, std::string& why);

}  // namespace gfxlab
