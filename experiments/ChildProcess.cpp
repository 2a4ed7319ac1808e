// fork + exec of one run into its own process group (see ChildProcess.hpp).
#include "experiments/ChildProcess.hpp"

#include <fcntl.h>
#include <signal.h>  // NOLINT(modernize-deprecated-headers): POSIX sigprocmask, kill; not in <csignal>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "engine/model/InputError.hpp"

namespace mrcr::runner {
namespace {

// glibc 2.36's <sys/pidfd.h> declares pidfd_open without extern "C", so C++ cannot link it:
// call the system call directly (Linux >= 5.3).
int openPidfd(pid_t pid) { return static_cast<int>(::syscall(SYS_pidfd_open, pid, 0)); }

[[noreturn]] void throwErrno(const std::string& what) { throw std::system_error(errno, std::generic_category(), what); }

}  // namespace

bool kernelMemoryLimitsWork() {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  return false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
  return false;
#else
  return true;
#endif
#else
  return true;
#endif
}

SpawnedChild spawnInOwnGroup(const std::vector<std::string>& argv, const std::filesystem::path& log,
                             std::optional<std::int64_t> data_limit_bytes) {
  struct rlimit data {};
  const bool limit_data = data_limit_bytes && *data_limit_bytes > 0 && kernelMemoryLimitsWork();
  if (limit_data) data.rlim_cur = data.rlim_max = static_cast<rlim_t>(*data_limit_bytes);
  // Everything the child needs is prepared before fork(): between fork and exec only
  // async-signal-safe calls are allowed.
  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const int log_fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log_fd < 0) throwErrno("cannot create " + log.string());
  const int null_fd = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  int exec_pipe[2];  // the child reports a failed exec through it; EOF means exec succeeded
  if (null_fd < 0 || ::pipe2(exec_pipe, O_CLOEXEC) != 0) throwErrno("cannot start " + argv[0]);
  const pid_t parent = ::getpid();

  const pid_t pid = ::fork();
  if (pid < 0) throwErrno("fork");
  if (pid == 0) {
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);  // the runner died before prctl took effect
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    ::dup2(null_fd, STDIN_FILENO);
    ::dup2(log_fd, STDOUT_FILENO);
    ::dup2(log_fd, STDERR_FILENO);
    if (limit_data && ::setrlimit(RLIMIT_DATA, &data) != 0) {
      const int err = errno;
      [[maybe_unused]] auto written = ::write(exec_pipe[1], &err, sizeof err);
      ::_exit(127);
    }
    ::execv(args[0], args.data());
    const int err = errno;
    [[maybe_unused]] auto written = ::write(exec_pipe[1], &err, sizeof err);
    ::_exit(127);
  }
  // Also set here: the runner may signal the group before the child has run its own setpgid.
  ::setpgid(pid, pid);
  ::close(exec_pipe[1]);
  ::close(log_fd);
  ::close(null_fd);
  int exec_errno = 0;
  ssize_t got;
  do got = ::read(exec_pipe[0], &exec_errno, sizeof exec_errno);
  while (got < 0 && errno == EINTR);
  ::close(exec_pipe[0]);
  if (got == static_cast<ssize_t>(sizeof exec_errno)) {
    ::waitpid(pid, nullptr, 0);
    throw InputError("cannot execute " + argv[0] + ": " + std::strerror(exec_errno));
  }
  const int pidfd = openPidfd(pid);
  if (pidfd < 0) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
    throwErrno("pidfd_open");
  }
  return {pid, pidfd};
}

void signalGroup(pid_t pgid, int signal) {
  if (pgid > 0) ::killpg(pgid, signal);  // ESRCH: the group has already gone
}

std::string currentExecutable() {
  std::error_code ec;
  auto path = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::system_error(ec, "/proc/self/exe");
  return path.string();
}

}  // namespace mrcr::runner
