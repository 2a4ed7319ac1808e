// One child process of a bench program, measured on its own: each solve, generate or inspect
// call of bench_exact and bench_large is its own `mrcr` process so that its peak memory and CPU
// time are its own (a planner in the bench's process would share the allocator's high-water mark).
// posix_spawn + wait4 because the standard library has no way to read a child's rusage.
#pragma once
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

extern char** environ;  // POSIX: the environment handed to the child

namespace mrcr::bench {

struct ProcessResult {
  int exitCode = -1;  // 128 + the signal for a child a signal ended
  double cpu = 0;     // user + system seconds
  double peakMb = 0;  // ru_maxrss
};

// Runs args[0] with args, stdout and stderr to `log`; nullopt if it could not be started.
inline std::optional<ProcessResult> runMeasured(const std::vector<std::string>& args,
                                                const std::filesystem::path& log) {
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return std::nullopt;
  int status = 0;
  rusage usage{};
  if (wait4(pid, &status, 0, &usage) != pid) return std::nullopt;
  ProcessResult r;
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  r.cpu = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
          1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  r.peakMb = static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux: kilobytes
  return r;
}

}  // namespace mrcr::bench
