// A sweep over the separation axis (docs/experiments.md "Config"), end to end with the real
// solver: separated runs are validated as separated plans (MODEL.md "Robot-robot separation"),
// their result lines carry the planned makespan and the smallest separation, and the report
// gives them their own rows and the planned-beside-executed table. The `execute` stages are
// tested with stand-ins for `mrcr execute` (one that copies the plan, one that fails): the real
// ORCA execution was not in this build when these tests were written.
#include <catch2/catch.hpp>

#include "tests/support/SweepHarness.hpp"

using nlohmann::json;

TEST_CASE("a sweep with separation off and on validates separated plans and reports them", "[sweep]") {
  mrcr::test::SweepHarness h("sweep-separation");
  h.writeJson("sep.json", json::parse(R"({
    "families": [{"kind": "scattered", "objects": [6], "seeds": [1, 2]}],
    "robots": [3], "planners": ["greedy", "dp"], "separation": ["off", "on"], "time_limit_s": 60
  })"));
  const auto r = h.mrcr({"sweep", "sep.json", "-o", "out", "--jobs", "2"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto lines = mrcr::test::resultLines(h.dir() / "out" / "results.jsonl");
  REQUIRE(lines.size() == 8);
  int separated = 0;
  for (const json& line : lines) {
    INFO(line.dump());
    CHECK(line["status"] == "solved");
    CHECK(line["planned_makespan"] == line["makespan"]);
    CHECK(line["executed_makespan"].is_null());
    CHECK(line["stalls"].is_null());
    if (line.value("separation", "off") != "on") {
      CHECK(line["min_separation"].is_null());
      continue;
    }
    ++separated;
    const json plan =
        json::parse(mrcr::test::readWhole(h.dir() / "out" / "runs" / line["run"].get<std::string>() / "plan.json"));
    CHECK(plan["separated"] == true);
    CHECK(line["stats"]["separation"]["unseparated_makespan"].is_number());
    REQUIRE(line["min_separation"].is_number());
    CHECK(line["min_separation"].get<double>() >= 0.6);
    CHECK(mrcr::test::readWhole(h.dir() / "out" / "runs" / line["run"].get<std::string>() / "validate.log")
              .find("separated") != std::string::npos);
  }
  CHECK(separated == 4);
  const auto report = h.mrcr({"report", "out/results.jsonl"});
  REQUIRE(report.exit_code == 0);
  CHECK(report.out.find("| greedy +sep |") != std::string::npos);
  CHECK(report.out.find("| dp +sep |") != std::string::npos);
  CHECK(report.out.find("Planned and executed makespans") != std::string::npos);
}

TEST_CASE("an executed run records the executed plan beside the planned one; a failed execution is a crash",
          "[sweep]") {
  mrcr::test::SweepHarness h("sweep-execute");
  // `execute INSTANCE PLAN -o OUT --method M`: the identity execution copies the plan, unless the
  // plan is of robot count 3, whose execution fails.
  h.useSolverScript(
      "if [ \"$1\" = execute ]; then\n"
      "  if grep -q '\"robots\": *3' \"$3\"; then echo 'execute: simulated failure' >&2; exit 1; fi\n"
      "  cp \"$3\" \"$5\"; exit 0\n"
      "fi\n"
      "exec \"$MRCR\" \"$@\"\n");
  h.writeJson("exec.json", json::parse(R"({
    "families": [{"kind": "scattered", "objects": [5], "seeds": [1]}],
    "robots": [2, 3], "planners": ["greedy"], "separation": "on", "execute": ["none", "orca"],
    "time_limit_s": 60
  })"));
  const auto r = h.mrcr({"sweep", "exec.json", "-o", "out", "--jobs", "2"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto lines = mrcr::test::resultLines(h.dir() / "out" / "results.jsonl");
  REQUIRE(lines.size() == 4);
  for (const json& line : lines) {
    INFO(line.dump());
    const bool executed = line.value("execute", "none") == "orca";
    if (!executed) {
      CHECK(line["status"] == "solved");
      CHECK(line["executed_makespan"].is_null());
    } else if (line["robots"] == 2) {
      CHECK(line["status"] == "solved");
      CHECK(line["executed_makespan"] == line["planned_makespan"]);
      CHECK(std::filesystem::exists(h.dir() / "out" / "runs" / line["run"].get<std::string>() / "executed.json"));
    } else {
      CHECK(line["status"] == "crash");
      CHECK_THAT(line["error"].get<std::string>(), Catch::Contains("execute"));
      CHECK(line["executed_makespan"].is_null());
    }
  }
}
