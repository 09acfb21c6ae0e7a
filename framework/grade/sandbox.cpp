#include "grade/sandbox.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <mutex>
#include <thread>

#include "core/paths.h"
#include "module/implementation.h"

namespace gfxlab {

namespace {

namespace fs = std::filesystem;

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitizerBuild = true;  // ASan reserves terabytes of shadow memory: no RLIMIT_AS
#else
constexpr bool kSanitizerBuild = false;
#endif

std::string signal_name(int sig) {
  static const std::pair<int, const char*> names[] = {
      {SIGSEGV, "SIGSEGV"}, {SIGABRT, "SIGABRT"}, {SIGFPE, "SIGFPE"},
      {SIGILL, "SIGILL"},   {SIGBUS, "SIGBUS"},   {SIGKILL, "SIGKILL"},
      {SIGTERM, "SIGTERM"}, {SIGTRAP, "SIGTRAP"}, {SIGXCPU, "SIGXCPU"}};
  for (const auto& [number, name] : names)
    if (number == sig) return name;
  return "signal " + std::to_string(sig);
}

std::vector<std::string> sandbox_prefix(const fs::path& private_dir) {
  std::vector<std::string> args = {"bwrap", "--ro-bind", "/",     "/",       "--dev",
                                   "/dev",  "--proc",    "/proc", "--tmpfs", "/tmp"};
  // The private /tmp hides anything under the real one: bring back, read-only, the executable's
  // folder, the project tree and the student's directory (its GLSL is read at run time), wherever
  // they are (a build, a checkout or a submission may live under /tmp).
  for (const fs::path& keep : {current_executable().parent_path(), project_root(), student_directory()}) {
    std::error_code ec;
    const fs::path dir = fs::canonical(keep, ec);
    if (!ec) args.insert(args.end(), {"--ro-bind-try", dir.string(), dir.string()});
  }
  args.insert(args.end(), {"--bind", private_dir.string(), private_dir.string(), "--unshare-net",
                           "--unshare-pid", "--die-with-parent", "--new-session", "--"});
  return args;
}

/// In the forked child: limits, output files, then exec. Only async-signal-safe calls after fork.
[[noreturn]] void exec_child(const std::vector<std::string>& argv, const fs::path& private_dir,
                             const ChildLimits& limits) {
  setpgid(0, 0);
  if (!kSanitizerBuild) {
    const rlimit as{limits.address_space_bytes, limits.address_space_bytes};
    setrlimit(RLIMIT_AS, &as);
  }
  const rlimit no_core{0, 0};
  setrlimit(RLIMIT_CORE, &no_core);
  const int out = open((private_dir / "stdout.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  const int err = open((private_dir / "stderr.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  const int null_in = open("/dev/null", O_RDONLY);
  if (out >= 0) dup2(out, 1);
  if (err >= 0) dup2(err, 2);
  if (null_in >= 0) dup2(null_in, 0);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  execvp(args[0], args.data());
  _exit(127);
}

}  // namespace

std::string ChildOutcome::describe() const {
  switch (status) {
    case Status::Exited:
      return "exited with status " + std::to_string(exit_code);
    case Status::Signaled:
      return "crashed: " + signal_name(signal) + " (" + strsignal(signal) + ")";
    case Status::TimedOut: {
      char text[64];
      std::snprintf(text, sizeof text, "timed out after %.3g s (killed)", seconds);
      return text;
    }
    case Status::FailedToStart:
      return "could not be started";
  }
  return "?";
}

fs::path current_executable() {
  return fs::read_symlink("/proc/self/exe");
}

bool sandbox_available() {
  static std::once_flag once;
  static bool available = false;
  std::call_once(once, [] {
    const fs::path dir = fs::temp_directory_path() / ("gfxlab-probe-" + std::to_string(getpid()));
    fs::create_directories(dir);
    std::vector<std::string> argv = sandbox_prefix(dir);
    argv.push_back("/bin/true");
    const ChildOutcome probe = run_child(argv, dir, ChildLimits{5, std::size_t{1} << 30}, false);
    available = probe.status == ChildOutcome::Status::Exited && probe.exit_code == 0;
    std::error_code ec;
    fs::remove_all(dir, ec);
  });
  return available;
}

ChildOutcome run_child(const std::vector<std::string>& command, const fs::path& private_dir,
                       const ChildLimits& limits, bool sandboxed) {
  std::vector<std::string> argv;
  if (sandboxed) argv = sandbox_prefix(private_dir);
  argv.insert(argv.end(), command.begin(), command.end());

  ChildOutcome outcome;
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid < 0) return outcome;
  if (pid == 0) exec_child(argv, private_dir, limits);
  setpgid(pid, pid);  // also in the parent, so killpg works however the race goes

  const auto deadline = start + std::chrono::duration<double>(limits.timeout_seconds);
  int status = 0;
  auto pause = std::chrono::microseconds(200);
  for (;;) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (std::chrono::steady_clock::now() >= deadline) {
      killpg(pid, SIGKILL);
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      outcome.status = ChildOutcome::Status::TimedOut;
      outcome.seconds = limits.timeout_seconds;
      return outcome;
    }
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, std::chrono::microseconds(5000));
  }
  killpg(pid, SIGKILL);  // anything it left behind in its group
  outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (WIFSIGNALED(status)) {
    outcome.status = ChildOutcome::Status::Signaled;
    outcome.signal = WTERMSIG(status);
  } else {
    outcome.status = ChildOutcome::Status::Exited;
    outcome.exit_code = WEXITSTATUS(status);
    if (sandboxed && outcome.exit_code > 128) {  // bwrap reports its child's signal as 128 + n
      outcome.status = ChildOutcome::Status::Signaled;
      outcome.signal = outcome.exit_code - 128;
    }
    if (outcome.exit_code == 127) outcome.status = ChildOutcome::Status::FailedToStart;
  }
  return outcome;
}

}  // namespace gfxlab
