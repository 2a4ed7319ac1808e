// Runs the built `mrcr` binary (MRCR_CLI) as a child process and captures its exit code, stdout
// and stderr, for tests of the command-line contract (exit codes, one-line errors, no output on
// failure). POSIX only: the suite runs on Debian.
#pragma once
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace mrcr::test {

struct CliResult {
  int exit_code = -1;
  std::string out, err;
};

inline std::string readWhole(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A fresh, empty directory under the system temp dir, removed by the destructor.
struct TempDir {
  std::filesystem::path path;
  TempDir() {
    std::string templ = (std::filesystem::temp_directory_path() / "mrcr-test-XXXXXX").string();
    path = ::mkdtemp(templ.data());
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
  std::string operator/(const std::string& name) const { return (path / name).string(); }
};

// `args` excludes the program name. stdout and stderr go to files (no pipes: no deadlock on
// large output), then are read back.
inline CliResult runCli(const std::vector<std::string>& args) {
  TempDir dir;
  const std::string outPath = dir / "stdout", errPath = dir / "stderr";
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::freopen(outPath.c_str(), "w", stdout);
    std::freopen(errPath.c_str(), "w", stderr);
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
