// SweepHarness: running the real `mrcr` binary from tests of the sweep runner:
// a scratch folder per test, config files written into it, `mrcr sweep/merge/report` run with
// their exit code and output captured, and results files read back. MRCR_CLI is the binary
// under test (CMakeLists.txt); `useTestSolver` routes `solve` to the hidden `sweep-test-solve`.
#pragma once
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/RunCli.hpp"
#include "tests/support/TempFiles.hpp"

namespace mrcr::test {

struct CommandOutput {
  int exit_code = -1;
  std::string out, err;
  std::vector<std::string> errLines() const {
    std::vector<std::string> lines;
    std::istringstream in(err);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
  }
};

// Files: TempFiles.hpp (readWhole); running mrcr: RunCli.hpp (runCli).
inline std::string shellQuoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

class SweepHarness {
 public:
  explicit SweepHarness(const std::string& name)
      : dir_(std::filesystem::temp_directory_path() / ("mrcr-" + name + "-" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  ~SweepHarness() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  const std::filesystem::path& dir() const { return dir_; }

  std::filesystem::path write(const std::string& file, const std::string& text) const {
    auto path = dir_ / file;  // not const: returned by move
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  std::filesystem::path writeJson(const std::string& file, const nlohmann::json& j) const {
    return write(file, j.dump(2));
  }

  // Makes later runs drive `sweep-test-solve` instead of `solve` (docs/experiments.md).
  void useTestSolver() {
    const auto wrapper = write("test-solver.sh",
                               "#!/bin/sh\n"
                               "if [ \"$1\" = solve ]; then shift; exec " +
                                   shellQuoted(MRCR_CLI) +
                                   " sweep-test-solve \"$@\"; fi\n"
                                   "exec " +
                                   shellQuoted(MRCR_CLI) + " \"$@\"\n");
    std::filesystem::permissions(wrapper, std::filesystem::perms::owner_all);
    env_["MRCR_SWEEP_SOLVER"] = wrapper.string();
  }
  // Makes later runs drive the shell script `body` (given the runner's argv as "$@") instead of
  // mrcr, e.g. to stand in for a subcommand; "$MRCR" in it is the binary under test.
  void useSolverScript(const std::string& body) {
    const auto wrapper = write("solver.sh", "#!/bin/sh\nMRCR=" + shellQuoted(MRCR_CLI) + "\n" + body);
    std::filesystem::permissions(wrapper, std::filesystem::perms::owner_all);
    env_["MRCR_SWEEP_SOLVER"] = wrapper.string();
  }
  const std::map<std::string, std::string>& env() const { return env_; }

  // `mrcr ARGS...` run to completion in the scratch folder.
  CommandOutput mrcr(const std::vector<std::string>& args) const {
    const CliResult r = runCli(args, {env_, dir_});
    return CommandOutput{r.exit_code, r.out, r.err};
  }

 private:
  std::filesystem::path dir_;
  std::map<std::string, std::string> env_;
};

// The lines of a results file (each one parsed; a torn last line would throw here on purpose).
inline std::vector<nlohmann::json> resultLines(const std::filesystem::path& path) {
  std::vector<nlohmann::json> lines;
  std::istringstream in(readWhole(path));
  for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
  return lines;
}

// run id -> the line, requiring that no run appears twice.
inline std::map<std::string, nlohmann::json> byRun(const std::vector<nlohmann::json>& lines,
                                                   std::size_t* duplicates = nullptr) {
  std::map<std::string, nlohmann::json> runs;
  std::size_t dup = 0;
  for (const auto& line : lines)
    if (!runs.emplace(line.at("run").get<std::string>(), line).second) ++dup;
  if (duplicates) *duplicates = dup;
  return runs;
}

}  // namespace mrcr::test
