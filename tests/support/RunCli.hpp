// Runs the built `mrcr` binary (MRCR_CLI) as a child process and captures its exit code, stdout
// and stderr, for tests of the command-line contract (exit codes, one-line errors, no output on
// failure). POSIX only: the suite runs on Debian.
#pragma once
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "tests/support/TempFiles.hpp"

namespace mrcr::test {

struct CliResult {
  int exit_code = -1;
  std::string out, err;
};

// Where and how the child runs: environment variables added to the test's own, the working
// directory (empty: the test's). stdin is always /dev/null.
struct CliEnvironment {
  std::map<std::string, std::string> env;
  std::filesystem::path cwd;
};

// `args` excludes the program name. stdout and stderr go to files (no pipes: no deadlock on
// large output), then are read back. The one way tests run the `mrcr` binary.
inline CliResult runCli(const std::vector<std::string>& args, const CliEnvironment& where = {}) {
  TempDir dir;
  const std::string outPath = dir / "stdout", errPath = dir / "stderr";
  std::fflush(nullptr);  // else the child's freopen writes the test's buffered output once more
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::freopen("/dev/null", "r", stdin);
    std::freopen(outPath.c_str(), "w", stdout);
    std::freopen(errPath.c_str(), "w", stderr);
    for (const auto& [key, value] : where.env) ::setenv(key.c_str(), value.c_str(), 1);
    if (!where.cwd.empty() && ::chdir(where.cwd.c_str()) != 0) std::_Exit(126);
    std::vector<char*> argv;
    std::string program = MRCR_CLI;
    argv.push_back(program.data());
    std::vector<std::string> copy = args;
    for (std::string& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(program.c_str(), argv.data());
    std::_Exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = readWhole(outPath);
  r.err = readWhole(errPath);
  return r;
}

inline int lineCount(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

}  // namespace mrcr::test
