#include "grade/sandbox.h"

#include <dirent.h>
#include <fcntl.h>
#include <grp.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <thread>

namespace gfxlab {

namespace {

namespace fs = std::filesystem;

#if defined(GFXLAB_SANITIZER_BUILD)
constexpr bool kSanitizerBuild = true;  // ASan reserves terabytes of shadow memory: no RLIMIT_AS
#else
constexpr bool kSanitizerBuild = false;
#endif

/// The first of the unprivileged uids (and gids) children run as when the grader is root.
constexpr uid_t kFirstChildUid = 61000;

/// The uid of job slot `slot` (0..63) of this grader: a range of 64 per grader process, so that
/// graders running at once (a test suite, several courses on one host) never share a process limit.
uid_t child_uid(int slot) {
  return kFirstChildUid + static_cast<uid_t>(getpid() % 4096) * 64 +
         static_cast<uid_t>(std::clamp(slot, 0, 63));
}

/// The result channel's file descriptor in the child.
constexpr int kResultFd = 3;
/// The file descriptor bubblewrap reads its arguments from (--args), a pipe drained before the child runs.
constexpr int kArgsFd = 4;

/// `program` found on PATH, as execvp would find it ("" when it is not there).
std::string find_on_path(const std::string& program) {
  if (program.find('/') != std::string::npos) return program;
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  for (std::size_t start = 0; start <= dirs.size();) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const fs::path candidate = fs::path(dirs.substr(start, end - start)) / program;
    if (access(candidate.c_str(), X_OK) == 0) return candidate.string();
    start = end + 1;
  }
  return "";
}

std::string signal_name(int sig) {
  static const std::pair<int, const char*> names[] = {
      {SIGSEGV, "SIGSEGV"}, {SIGABRT, "SIGABRT"}, {SIGFPE, "SIGFPE"},   {SIGILL, "SIGILL"},
      {SIGBUS, "SIGBUS"},   {SIGKILL, "SIGKILL"}, {SIGTERM, "SIGTERM"}, {SIGTRAP, "SIGTRAP"},
      {SIGXCPU, "SIGXCPU"}, {SIGXFSZ, "SIGXFSZ"}};
  for (const auto& [number, name] : names)
    if (number == sig) return name;
  return "signal " + std::to_string(sig);
}

/// The bubblewrap options (read from `--args 4`) that show the child `view` and nothing else of
/// the host.
std::vector<std::string> sandbox_arguments(const SandboxView& view, const ChildLimits& limits) {
  std::vector<std::string> args = {"--unshare-all",     "--unshare-user", "--disable-userns",
                                   "--die-with-parent", "--new-session",  "--clearenv",
                                   "--ro-bind",         "/usr",           "/usr"};
  // The merged-/usr links (/lib -> usr/lib ...), or the directories themselves on older systems.
  for (const char* top : {"/bin", "/sbin", "/lib", "/lib32", "/lib64", "/libx32"}) {
    std::error_code ec;
    if (fs::is_symlink(top, ec))
      args.insert(args.end(), {"--symlink", fs::read_symlink(top, ec).string(), top});
    else if (fs::is_directory(top, ec))
      args.insert(args.end(), {"--ro-bind", top, top});
  }
  args.insert(args.end(), {"--ro-bind-try", "/etc/ld.so.cache", "/etc/ld.so.cache", "--dev", "/dev", "--proc",
                           "/proc", "--size", std::to_string(limits.tmp_bytes), "--tmpfs", "/tmp"});
  std::vector<std::string> shown;
  for (const fs::path& p : view.read_only) {
    std::error_code ec;
    const fs::path canonical = fs::canonical(p, ec);
    shown.push_back(ec ? p.string() : canonical.string());  // a missing path makes bwrap say so
  }
  std::sort(shown.begin(), shown.end());  // a folder before what is inside it
  shown.erase(std::unique(shown.begin(), shown.end()), shown.end());
  for (const std::string& p : shown) args.insert(args.end(), {"--ro-bind", p, p});
  for (const fs::path& p : view.writable) args.insert(args.end(), {"--bind", p.string(), p.string()});
  for (const auto& [inside, host] : view.placed) {
    std::error_code ec;
    const fs::path canonical = fs::canonical(host, ec);
    args.insert(args.end(), {"--ro-bind", ec ? host.string() : canonical.string(), inside});
  }
  args.insert(args.end(), {"--setenv", "PATH", "/usr/bin:/bin", "--setenv", "HOME", "/tmp", "--setenv",
                           "TMPDIR", "/tmp"});
  for (const auto& [name, value] : view.environment) args.insert(args.end(), {"--setenv", name, value});
  args.insert(args.end(), {"--chdir", "/tmp"});
  return args;
}

/// True when process `pid` (a /proc entry's name) has exited and waits to be reaped.
bool is_zombie(const char* pid) {
  std::ifstream stat_file(std::string("/proc/") + pid + "/stat");
  std::string line;
  std::getline(stat_file, line);
  const std::size_t comm_end = line.rfind(')');  // the command's name may hold spaces and parentheses
  return comm_end != std::string::npos && comm_end + 2 < line.size() &&
         (line[comm_end + 2] == 'Z' || line[comm_end + 2] == 'X');
}

/// How many tasks (processes and threads) `uid` has now: RLIMIT_NPROC counts them all, zombies too;
/// `live_only` leaves out the processes that have exited but are not reaped yet.
std::size_t tasks_of(uid_t uid, bool live_only = false) {
  std::size_t count = 0;
  DIR* proc = opendir("/proc");
  if (!proc) return 0;
  while (const dirent* entry = readdir(proc)) {
    if (entry->d_name[0] < '0' || entry->d_name[0] > '9') continue;
    const std::string task_dir = std::string("/proc/") + entry->d_name + "/task";
    struct stat st {};
    if (stat(task_dir.c_str(), &st) != 0 || st.st_uid != uid) continue;
    if (live_only && is_zombie(entry->d_name)) continue;
    if (DIR* tasks = opendir(task_dir.c_str())) {
      while (const dirent* t = readdir(tasks)) count += t->d_name[0] != '.';
      closedir(tasks);
    }
  }
  closedir(proc);
  return count;
}

/// Waits, up to `limit`, until `uid` runs no live task. A killed child's processes (a fork bomb's) are
/// still exiting for a moment after its PID namespace ends; the next child run as the same uid would
/// find them counted against its RLIMIT_NPROC, and bubblewrap could not even start it (EAGAIN).
/// Zombies are not waited for: the sandbox's own monitor process is one after every check, until the
/// host's init reaps it (in a container, a second or two later), and one zombie is harmless.
void wait_until_idle(uid_t uid, std::chrono::milliseconds limit) {
  const auto until = std::chrono::steady_clock::now() + limit;
  while (tasks_of(uid, /*live_only=*/true) > 0 && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
}

/// In the forked child: limits, user, pipes, then exec. Only async-signal-safe calls after fork.
/// A sandboxed child (`args_fd` >= 0, which becomes file descriptor kArgsFd) is bubblewrap, run with an
/// empty environment; a plain one keeps this process's.
[[noreturn]] void exec_child(char* const* argv, const ChildLimits& limits, rlim_t max_processes, uid_t run_as,
                             const char* working_directory, const int out_fd, const int err_fd,
                             const int result_fd, const int args_fd) {
  setpgid(0, 0);
  if (*working_directory != '\0' && chdir(working_directory) != 0) _exit(126);
  if (!kSanitizerBuild) {
    const rlimit as{limits.address_space_bytes, limits.address_space_bytes};
    setrlimit(RLIMIT_AS, &as);
  }
  const rlimit no_core{0, 0}, nproc{max_processes, max_processes},
      fsize{limits.max_file_bytes, limits.max_file_bytes};
  setrlimit(RLIMIT_CORE, &no_core);
  setrlimit(RLIMIT_NPROC, &nproc);
  setrlimit(RLIMIT_FSIZE, &fsize);
  // Each descriptor is first moved above the ones it goes to, so no dup2 below copies a descriptor onto
  // itself (which would keep its close-on-exec flag) or over one not yet moved.
  const auto moved = [](int fd) { return fd < 0 ? fd : fcntl(fd, F_DUPFD, 16); };
  const int null_in = moved(open("/dev/null", O_RDONLY)), out = moved(out_fd), err = moved(err_fd),
            result = moved(result_fd), args = moved(args_fd);
  if (null_in < 0 || out < 0 || err < 0 || result < 0 || (args_fd >= 0 && args < 0) || dup2(null_in, 0) < 0 ||
      dup2(out, 1) < 0 || dup2(err, 2) < 0 || dup2(result, kResultFd) < 0 ||
      (args >= 0 && dup2(args, kArgsFd) < 0))
    _exit(126);
  close_range(args_fd >= 0 ? kArgsFd + 1 : kResultFd + 1, ~0U, 0);
  if (run_as != 0 && (setgroups(0, nullptr) != 0 || setgid(run_as) != 0 || setuid(run_as) != 0)) _exit(126);
  if (args_fd >= 0) {
    char* const no_environment[] = {nullptr};
    execve(argv[0], argv, no_environment);
  } else {
    execvp(argv[0], argv);
  }
  _exit(127);
}

/// Reads what is there on `fd` into `into` (up to `keep` bytes; the rest is read and dropped).
/// Returns false at end of file or on an error other than "try again".
bool drain(int fd, std::string& into, std::size_t keep, bool& over) {
  char buffer[65536];
  for (;;) {
    const ssize_t n = read(fd, buffer, sizeof buffer);
    if (n > 0) {
      const std::size_t room = keep > into.size() ? keep - into.size() : 0;
      into.append(buffer, std::min<std::size_t>(room, static_cast<std::size_t>(n)));
      if (static_cast<std::size_t>(n) > room) over = true;
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) return true;
    return false;
  }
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
    case Status::ResultTooLarge:
      return "sent a result larger than the limit (killed)";
    case Status::FailedToStart:
      return "could not be started";
  }
  return "?";
}

ChildOutcome run_child(const std::vector<std::string>& command, const SandboxView* view,
                       const ChildLimits& limits, int slot, const std::string& working_directory) {
  // A sandboxed child: `bwrap --args 4 -- COMMAND`, its options (the binds) written to a pipe before
  // it starts (NUL-separated, as --args reads them).
  std::vector<std::string> argv = command;
  std::string bwrap_arguments;
  if (view) {
    for (const std::string& a : sandbox_arguments(*view, limits)) bwrap_arguments += a + '\0';
    argv = {find_on_path("bwrap"), "--args", std::to_string(kArgsFd), "--"};
    if (argv[0].empty()) return ChildOutcome{};  // FailedToStart: no bubblewrap
    argv.insert(argv.end(), command.begin(), command.end());
  }
  std::vector<char*> c_argv;
  for (std::string& a : argv) c_argv.push_back(a.data());
  c_argv.push_back(nullptr);

  const bool root = geteuid() == 0;
  const uid_t run_as = root ? child_uid(slot) : 0;
  const rlim_t max_processes = root ? limits.max_processes : tasks_of(getuid()) + limits.max_processes;

  if (root) wait_until_idle(run_as, std::chrono::seconds(5));
  if (root && !working_directory.empty() && chown(working_directory.c_str(), run_as, run_as) != 0) {
    // Not fatal: the child then works in a folder it cannot write.
  }

  ChildOutcome outcome;
  int pipes[3][2];  // stdout, stderr, result
  for (auto& p : pipes)
    if (pipe2(p, O_CLOEXEC) != 0) return outcome;
  int args_pipe[2] = {-1, -1};
  if (view) {
    // The whole command line must fit the pipe's buffer: bubblewrap reads it only once it runs.
    const int room = static_cast<int>(std::max<std::size_t>(bwrap_arguments.size(), 65536));
    const bool written = pipe2(args_pipe, O_CLOEXEC) == 0 && fcntl(args_pipe[1], F_SETPIPE_SZ, room) >= 0 &&
                         write(args_pipe[1], bwrap_arguments.data(), bwrap_arguments.size()) ==
                             static_cast<ssize_t>(bwrap_arguments.size());
    if (args_pipe[1] >= 0) close(args_pipe[1]);
    if (!written) {
      for (int fd :
           {args_pipe[0], pipes[0][0], pipes[0][1], pipes[1][0], pipes[1][1], pipes[2][0], pipes[2][1]})
        if (fd >= 0) close(fd);
      return outcome;
    }
  }
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    // dup2 clears O_CLOEXEC on the copies the child keeps.
    exec_child(c_argv.data(), limits, max_processes, run_as, working_directory.c_str(), pipes[0][1],
               pipes[1][1], pipes[2][1], args_pipe[0]);
  }
  for (auto& p : pipes) close(p[1]);
  if (args_pipe[0] >= 0) close(args_pipe[0]);
  if (pid < 0) {
    for (auto& p : pipes) close(p[0]);
    return outcome;
  }
  setpgid(pid, pid);  // also in the parent, so killpg works however the race goes
  for (auto& p : pipes) fcntl(p[0], F_SETFL, O_NONBLOCK);

  const auto deadline = start + std::chrono::duration<double>(limits.timeout_seconds);
  std::string* targets[3] = {&outcome.stdout_text, &outcome.stderr_text, &outcome.result};
  const std::size_t keeps[3] = {limits.kept_output_bytes, limits.kept_output_bytes, limits.result_bytes};
  bool open[3] = {true, true, true}, over[3] = {false, false, false};
  int status = 0;
  bool exited = false, timed_out = false;
  while (!exited) {
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline || over[2]) {
      timed_out = !over[2];
      killpg(pid, SIGKILL);
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      break;
    }
    pollfd fds[3];
    int count = 0;
    int index[3];
    for (int i = 0; i < 3; ++i)
      if (open[i]) {
        fds[count] = {pipes[i][0], POLLIN, 0};
        index[count++] = i;
      }
    const auto wait_ms = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now).count();
    poll(fds, static_cast<nfds_t>(count), static_cast<int>(std::clamp<long long>(wait_ms, 1, 20)));
    for (int k = 0; k < count; ++k)
      if (fds[k].revents)
        open[index[k]] = drain(fds[k].fd, *targets[index[k]], keeps[index[k]], over[index[k]]);
    exited = waitpid(pid, &status, WNOHANG) == pid;
  }
  if (exited) killpg(pid, SIGKILL);  // anything it left behind in its group
  for (int i = 0; i < 3; ++i) {
    if (open[i]) drain(pipes[i][0], *targets[i], keeps[i], over[i]);  // what it wrote before it ended
    close(pipes[i][0]);
  }
  outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (over[2]) {
    outcome.status = ChildOutcome::Status::ResultTooLarge;
    outcome.result.clear();
  } else if (timed_out) {
    outcome.status = ChildOutcome::Status::TimedOut;
    outcome.seconds = limits.timeout_seconds;
  } else if (WIFSIGNALED(status)) {
    outcome.status = ChildOutcome::Status::Signaled;
    outcome.signal = WTERMSIG(status);
  } else {
    outcome.status = ChildOutcome::Status::Exited;
    outcome.exit_code = WEXITSTATUS(status);
    if (view && outcome.exit_code > 128) {  // bwrap reports its child's signal as 128 + n
      outcome.status = ChildOutcome::Status::Signaled;
      outcome.signal = outcome.exit_code - 128;
    }
    if (outcome.exit_code == 127 || outcome.exit_code == 126)
      outcome.status = ChildOutcome::Status::FailedToStart;
  }
  return outcome;
}

bool sandbox_works(const SandboxView& view, const std::vector<std::string>& probe_argv, std::string& why) {
  const ChildOutcome probe = run_child(probe_argv, &view, ChildLimits{10, std::size_t{2} << 30});
  if (probe.status == ChildOutcome::Status::Exited && probe.exit_code == 0) return true;
  std::string said = probe.stderr_text.substr(0, 400);
  while (!said.empty() && (said.back() == '\n' || said.back() == '\r')) said.pop_back();
  if (probe.status == ChildOutcome::Status::FailedToStart && said.empty())
    why = "bubblewrap (bwrap) could not be started: is it installed? (Debian: apt-get install bubblewrap)";
  else
    why = "bubblewrap could not run the check runner (" + probe.describe() + ")" +
          (said.empty() ? "" : ": " + said);
  return false;
}

}  // namespace gfxlab
