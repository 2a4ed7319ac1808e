// The statuses of sweep runs: a run past its wall time is `timeout`,
// past its memory budget `out_of_memory`, a crash `crash`, a plan the validator rejects
// `invalid`, an infeasible plan `infeasible`, a good plan `solved` -- each run in its own process
// group, which the runner stops as a whole. Misbehaving planners come from `sweep-test-solve`.
#include <signal.h>  // NOLINT(modernize-deprecated-headers): POSIX SIGKILL, not in <csignal>

#include <catch2/catch.hpp>

#include "tests/support/SweepHarness.hpp"

using nlohmann::json;

namespace {

// A process that is gone or a zombie waiting for init to reap it.
bool processGone(pid_t pid) {
  const std::string stat = mrcr::test::readWhole("/proc/" + std::to_string(pid) + "/stat");
  if (stat.empty()) return true;
  const auto close = stat.rfind(')');
  return close != std::string::npos && close + 2 < stat.size() && stat[close + 2] == 'Z';
}

}  // namespace

TEST_CASE("limits and checks give each run its status", "[sweep]") {
  mrcr::test::SweepHarness h("sweep-limits");
  h.useTestSolver();
  h.writeJson("limits.json", json::parse(R"({
    "families": [{"kind": "cluttered", "objects": [4], "seeds": [1]}],
    "robots": [2],
    "planners": ["greedy", "test-sleep", "test-crash", "test-infeasible", "test-invalid"],
    "time_limit_s": 2, "grace_s": 0.2, "memory_limit_mb": 256
  })"));
  const auto r = h.mrcr({"sweep", "limits.json", "-o", "out", "--jobs", "3"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const json summary = json::parse(r.out);
  CHECK(summary["complete"] == true);
  CHECK(summary["ran"] == 5);

  std::map<std::string, json> by_planner;
  for (const json& line : mrcr::test::resultLines(h.dir() / "out/results.jsonl")) by_planner[line["planner"]] = line;
  REQUIRE(by_planner.size() == 5);

  const json& solved = by_planner["greedy"];
  CHECK(solved["status"] == "solved");
  CHECK(solved["makespan"].get<double>() > 0);
  CHECK(solved["ratio"].get<double>() > 0);
  CHECK(solved["ratio"].get<double>() <= 1.0 + 1e-9);  // k = 2 is never slower than T1
  CHECK(solved["lower_bound"].get<double>() <= solved["makespan"].get<double>() + 1e-9);

  const json& slept = by_planner["test-sleep"];
  CHECK(slept["status"] == "timeout");
  CHECK(slept["signal"] == SIGKILL);  // it ignored SIGTERM
  CHECK(slept["makespan"].is_null());
  // The helper it forked into its group was stopped with it.
  const auto helper_file = h.dir() / "out/runs" / slept["run"].get<std::string>() / "plan.json.helper";
  const pid_t helper = std::stoi(mrcr::test::readWhole(helper_file));
  CHECK(processGone(helper));

  CHECK(by_planner["test-crash"]["status"] == "crash");
  CHECK(by_planner["test-crash"]["signal"] == SIGABRT);
  CHECK_THAT(by_planner["test-crash"]["error"].get<std::string>(), Catch::Contains("signal 6"));

  CHECK(by_planner["test-infeasible"]["status"] == "infeasible");

  const json& invalid = by_planner["test-invalid"];
  CHECK(invalid["status"] == "invalid");
  CHECK(invalid["planner_status"] == "solved");
  CHECK_THAT(invalid["error"].get<std::string>(), Catch::Contains("never"));  // an object never lifted
}

TEST_CASE("a process group over its memory budget is out_of_memory", "[sweep]") {
  mrcr::test::SweepHarness h("sweep-memory");
  h.useTestSolver();
  // A time limit far beyond what the hog needs (page faults are slow on a loaded machine), so
  // only the memory limit can end it.
  h.writeJson("memory.json", json::parse(R"({
    "families": [{"kind": "cluttered", "objects": [4], "seeds": [1]}],
    "robots": [2], "planners": ["test-hog"], "time_limit_s": 120, "memory_limit_mb": 64
  })"));
  const auto r = h.mrcr({"sweep", "memory.json", "-o", "out"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto lines = mrcr::test::resultLines(h.dir() / "out/results.jsonl");
  REQUIRE(lines.size() == 1);
  CHECK(lines[0]["status"] == "out_of_memory");
  CHECK(lines[0]["signal"] == SIGKILL);
  // The leader itself stays small: only its helper's memory, counted for the group, trips it.
  CHECK(lines[0]["peak_rss_mb"].get<double>() > 64);
}
