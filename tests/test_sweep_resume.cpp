// Resume: a sweep killed with kill -9 in the middle of a run, with a
// torn line at the end of its results file, finishes on the next start with every run of the
// grid recorded exactly once; a finished sweep started again runs nothing.
#include <signal.h>  // NOLINT(modernize-deprecated-headers): POSIX kill(), SIGKILL; not in <csignal>
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <thread>

#include "experiments/ChildProcess.hpp"
#include "tests/support/SweepHarness.hpp"

using nlohmann::json;

namespace {

std::size_t completeLines(const std::filesystem::path& path) {
  const std::string text = mrcr::test::readWhole(path);
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

}  // namespace

TEST_CASE("a sweep killed with -9 resumes with no run lost or repeated", "[sweep]") {
  mrcr::test::SweepHarness h("sweep-resume");
  h.useTestSolver();
  h.writeJson("resume.json", json::parse(R"({
    "families": [{"kind": "scattered", "objects": [4], "seeds": [1, 2, 3, 4, 5, 6]}],
    "robots": [1, 2], "planners": ["test-slow"], "time_limit_s": 30
  })"));
  const auto results = h.dir() / "out/results.jsonl";
  const auto grid = h.mrcr({"sweep", "resume.json", "--list"});
  REQUIRE(grid.exit_code == 0);
  std::set<std::string> all_runs;
  std::istringstream listing(grid.out);
  for (std::string line; std::getline(listing, line);) all_runs.insert(json::parse(line)["run"].get<std::string>());
  REQUIRE(all_runs.size() == 12);

  // Start the sweep as its own process, wait until a few runs are recorded, and kill -9 it while
  // a run is in flight (test-slow runs take 0.3 s, so one always is).
  std::vector<std::string> argv = {"/usr/bin/env"};
  for (const auto& [key, value] : h.env()) argv.push_back(std::string(key).append("=").append(value));
  argv.insert(argv.end(),
              {MRCR_CLI, "sweep", (h.dir() / "resume.json").string(), "-o", (h.dir() / "out").string(), "--jobs", "1"});
  const auto child = mrcr::runner::spawnInOwnGroup(argv, h.dir() / "first.log");
  while (completeLines(results) < 3) {
    int status = 0;
    REQUIRE(::waitpid(child.pid, &status, WNOHANG) == 0);  // it must not finish before the kill
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ::kill(child.pid, SIGKILL);
  ::waitpid(child.pid, nullptr, 0);
  ::close(child.pidfd);
  const std::size_t before = completeLines(results);
  REQUIRE(before < all_runs.size());
  // What a kill in the middle of write(2) would leave: half a line.
  std::ofstream(results, std::ios::app) << R"({"sweep":"0123","run":"45)";

  const auto resumed = h.mrcr({"sweep", "resume.json", "-o", "out", "--jobs", "2"});
  INFO(resumed.err);
  REQUIRE(resumed.exit_code == 0);
  const json summary = json::parse(resumed.out);
  CHECK(summary["recorded_before"] == before);
  CHECK(summary["ran"] == all_runs.size() - before);
  CHECK(summary["torn_bytes_cut"].get<int>() > 0);
  CHECK(summary["complete"] == true);

  std::size_t duplicates = 0;
  const auto lines = mrcr::test::resultLines(results);  // every line parses: the torn one is gone
  const auto runs = mrcr::test::byRun(lines, &duplicates);
  CHECK(duplicates == 0);
  CHECK(lines.size() == all_runs.size());
  for (const auto& id : all_runs) {
    INFO(id);
    REQUIRE(runs.count(id) == 1);
    CHECK(runs.at(id)["status"] == "solved");
  }

  const auto again = h.mrcr({"sweep", "resume.json", "-o", "out"});
  REQUIRE(again.exit_code == 0);
  CHECK(json::parse(again.out)["ran"] == 0);
  CHECK(mrcr::test::resultLines(results).size() == all_runs.size());
}

TEST_CASE("a results folder of another sweep is refused, not mixed", "[sweep]") {
  mrcr::test::SweepHarness h("sweep-foreign");
  auto config = json::parse(R"({
    "families": [{"kind": "scattered", "objects": [3], "seeds": [1]}],
    "robots": [1], "planners": ["greedy"], "time_limit_s": 30
  })");
  h.writeJson("a.json", config);
  REQUIRE(h.mrcr({"sweep", "a.json", "-o", "out"}).exit_code == 0);
  config["robots"] = {2};
  h.writeJson("a.json", config);
  const auto r = h.mrcr({"sweep", "a.json", "-o", "out"});
  CHECK(r.exit_code == 2);
  REQUIRE(r.errLines().size() == 1);
  CHECK_THAT(r.errLines()[0], Catch::Contains("holds results of sweep"));
  CHECK(mrcr::test::resultLines(h.dir() / "out/results.jsonl").size() == 1);
}
