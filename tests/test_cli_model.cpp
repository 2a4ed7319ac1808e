// The extended model on the command line (MODEL.md "Instance": several exits, static obstacles):
// `mrcr solve` plans around static obstacles; `mrcr solve` and `mrcr inspect` refuse what the
// motion oracle cannot handle yet (several exits) with one line naming the instance and the field
// (exit 2, nothing written); `mrcr render` draws it; `mrcr
// validate` appends the smallest robot distance to its `valid makespan X` line.
#include <catch2/catch.hpp>

#include <filesystem>

#include "instances/generator/InstanceGenerator.hpp"
#include "instances/io/InstanceIO.hpp"
#include "tests/support/RunCli.hpp"

using namespace mrcr;
using test::runCli;

namespace {

Instance withObstacle() {
  Instance in = generateInstance({LayoutKind::Scattered, 5, 1, ExitWidth::Narrow}).instance;
  Object pillar;
  pillar.center = Vec2(9.7, 9.7);  // a corner no generated object reaches (the load checks it)
  pillar.length = pillar.width = 0.2;
  in.obstacles.push_back(pillar);
  return in;
}

}  // namespace

TEST_CASE("solve plans around static obstacles, inspect and render show them", "[cli][obstacles]") {
  test::TempDir dir;
  const std::string inst = dir / "inst.json", plan = dir / "plan.json", svg = dir / "inst.svg";
  saveInstance(withObstacle(), inst);
  REQUIRE_NOTHROW(loadInstance(inst));

  const auto solved = runCli({"solve", inst, "--robots", "2", "-o", plan});
  REQUIRE(solved.exit_code == 0);
  const auto validated = runCli({"validate", inst, plan});
  CHECK(validated.exit_code == 0);
  CHECK_THAT(validated.out, Catch::StartsWith("valid makespan"));

  const auto inspected = runCli({"inspect", inst});
  CHECK(inspected.exit_code == 0);

  const auto drawn = runCli({"render", inst, "-o", svg});
  REQUIRE(drawn.exit_code == 0);
  const std::string picture = test::readWhole(svg);
  CHECK_THAT(picture, Catch::Contains("<title>obstacle 0</title>"));
  CHECK_THAT(picture, !Catch::Contains("reachability not computed"));
}

TEST_CASE("solve and inspect refuse several exits; render draws every gap", "[cli]") {
  test::TempDir dir;
  const std::string inst = dir / "inst.json", svg = dir / "inst.svg";
  Instance in = generateInstance({LayoutKind::Scattered, 5, 1, ExitWidth::Narrow}).instance;
  in.exits.push_back(Exit{Side::North, 5.0, 1.0, 1});
  saveInstance(in, inst);
  REQUIRE(loadInstance(inst).exitCount() == 2);
  CHECK(runCli({"solve", inst, "--robots", "2", "-o", dir / "plan.json"}).exit_code == 2);
  const auto inspected = runCli({"inspect", inst});
  CHECK(inspected.exit_code == 2);
  CHECK_THAT(inspected.err, Catch::Contains("exits: inspect supports exactly one exit"));
  REQUIRE(runCli({"render", inst, "-o", svg}).exit_code == 0);
  CHECK_THAT(test::readWhole(svg), Catch::Contains("home (exit 1"));
}

TEST_CASE("validate appends the smallest robot distance to its valid line", "[cli]") {
  test::TempDir dir;
  const std::string inst = dir / "inst.json", plan = dir / "plan.json";
  saveInstance(generateInstance({LayoutKind::Scattered, 5, 1, ExitWidth::Narrow}).instance, inst);
  REQUIRE(runCli({"solve", inst, "--robots", "2", "-o", plan}).exit_code == 0);
  const auto valid = runCli({"validate", inst, plan});
  CHECK(valid.exit_code == 0);
  CHECK(test::lineCount(valid.out) == 1);
  // Two robots leave the one home at t = 0 in a plan of the paper's model: 0 m apart.
  CHECK_THAT(valid.out, Catch::StartsWith("valid makespan ") &&
                            Catch::Contains(", smallest robot distance 0 m (separation not claimed"));
  const auto sweep = runCli({"sweep-validate", inst, plan});
  CHECK(sweep.exit_code == 0);
  CHECK_THAT(sweep.out, Catch::StartsWith("valid makespan ") && Catch::Contains("smallest robot distance"));
}
