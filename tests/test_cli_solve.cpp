// The `mrcr solve` / `mrcr validate` / `mrcr render` contract: the plan
// file and the one summary line, "valid makespan X", exit 1 with one line per violation for a
// broken plan, exit 2 with one line and no file for bad input.
#include <catch2/catch.hpp>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "instances/generator/InstanceGenerator.hpp"
#include "instances/io/InstanceIO.hpp"
#include "tests/support/RunCli.hpp"

using namespace mrcr;
using test::runCli;

TEST_CASE("solve writes a valid plan, prints one summary line, validate and render accept it", "[cli]") {
  test::TempDir dir;
  const std::string inst = dir / "inst.json", plan = dir / "plan.json", svg = dir / "plan.svg";
  saveInstance(generateInstance({LayoutKind::Pile, 8, 2, ExitWidth::Narrow}).instance, inst);
  const auto solved = runCli({"solve", inst, "--robots", "2", "--planner", "greedy", "-o", plan});
  REQUIRE(solved.exit_code == 0);
  CHECK(test::lineCount(solved.out) == 1);
  CHECK_THAT(solved.out, Catch::StartsWith("greedy: solved, makespan "));
  CHECK_THAT(solved.out, Catch::Contains("ratio") && Catch::Contains("lower bound"));
  const nlohmann::json j = nlohmann::json::parse(test::readWhole(plan));
  CHECK(j["format"] == "mrcr-plan/1");
  CHECK(j["single_robot_optimum"].is_number());
  const auto valid = runCli({"validate", inst, plan});
  CHECK(valid.exit_code == 0);
  CHECK_THAT(valid.out, Catch::StartsWith("valid makespan "));
  const auto drawn = runCli({"render", inst, plan, "-o", svg});
  CHECK(drawn.exit_code == 0);
  CHECK_THAT(test::readWhole(svg), Catch::Contains("robot 1"));
}

TEST_CASE("validate exits 1 and names each violation of a tampered plan", "[cli]") {
  test::TempDir dir;
  const std::string inst = dir / "inst.json", plan = dir / "plan.json";
  saveInstance(generateInstance({LayoutKind::Scattered, 5, 1, ExitWidth::Narrow}).instance, inst);
  REQUIRE(runCli({"solve", inst, "--robots", "2", "-o", plan}).exit_code == 0);
  nlohmann::json j = nlohmann::json::parse(test::readWhole(plan));
  // Teleport: the first trip's lift happens before the robot could have picked.
  j["trips"][0]["lift"] = j["trips"][0]["path"].back()[2].get<double>() + 0.5;
  std::ofstream(plan) << j.dump(1);
  const auto r = runCli({"validate", inst, plan});
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.out, Catch::Contains("trip 0"));
  CHECK_THAT(r.out, Catch::Contains("invalid"));
}

TEST_CASE("bad solve input exits 2 with one line and writes nothing", "[cli]") {
  test::TempDir dir;
  const std::string inst = dir / "inst.json", plan = dir / "plan.json";
  saveInstance(generateInstance({LayoutKind::Scattered, 5, 1, ExitWidth::Narrow}).instance, inst);
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"solve", inst, "--planner", "nope", "-o", plan}, "nope"},
      {{"solve", inst, "--robots", "0", "-o", plan}, "--robots"},
      {{"solve", inst, "--option", "iterations=3", "-o", plan}, "iterations"},
      {{"solve", inst, "--planner", "mcts", "--option", "iterationz=3", "-o", plan}, "iterationz"},
      {{"solve", dir / "missing.json", "-o", plan}, "missing.json"},
      {{"validate", inst, dir / "missing-plan.json"}, "missing-plan.json"},
  };
  for (const auto& [args, named] : cases) {
    INFO(args[0] << " ... expecting " << named);
    const auto r = runCli(args);
    CHECK(r.exit_code == 2);
    CHECK(test::lineCount(r.err) == 1);
    CHECK_THAT(r.err, Catch::Contains(named));
    CHECK_FALSE(std::filesystem::exists(plan));
  }
}
