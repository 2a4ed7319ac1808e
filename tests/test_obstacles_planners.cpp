// Every planner on rooms with static obstacles (MODEL.md "Static obstacles"): each of the six
// plans a small room (n = 6-8, k = 2) into a plan the independent validator accepts, A* is never
// beaten and proves its makespan, the exact single-robot planners agree on T1, separated
// re-timing and `mrcr execute` (ORCA against the obstacles) stay valid.
#include <catch2/catch.hpp>

#include "engine/motion/MotionCostCache.hpp"
#include "heuristics/SingleRobotOptimum.hpp"
#include "instances/generator/InstanceGenerator.hpp"
#include "tests/support/ExecuteHelpers.hpp"
#include "tests/support/GeneratedRooms.hpp"
#include "tests/support/Rooms.hpp"
#include "tests/support/SolveHelpers.hpp"

using namespace mrcr;

namespace {

const char* const kPlanners[] = {"greedy", "mcts", "astar", "crp-dp", "dp", "dp-pareto"};

// Hand-made: a wall segment from the west wall and a pillar split the room; two objects hide
// behind the segment, one behind the pillar, a pile of three next to the east wall.
Instance obstacleCorridorRoom() {
  Instance in = test::emptyRoom();
  in.name = "corridor";
  in.obstacles = {test::makeObject(0, {3.0, 4.0}, 6.0, 0.15), test::makeObject(1, {7.0, 3.0}, 0.5, 0.5, 0.4)};
  test::addBox(in, 1.5, 5.0, 0.5, 0.3);
  test::addBox(in, 3.5, 6.5, 0.6, 0.2, 0.5);
  test::addBox(in, 7.0, 4.2, 0.4, 0.3);
  test::addBox(in, 9.0, 7.0, 0.3, 0.8);
  test::addBox(in, 8.6, 7.0, 0.3, 0.8);
  test::addBox(in, 9.0, 8.2, 0.6, 0.3);
  return in;
}

std::vector<Instance> obstacleRooms() {
  return {obstacleCorridorRoom(), test::generatedRoomWith(LayoutKind::Cluttered, 7, 1, 1, 3),
          test::generatedRoomWith(LayoutKind::Scattered, 6, 2, 1, 4)};
}

// Several exits and obstacles at once (MODEL.md "Instance": robot i starts at exit i mod E).
std::vector<Instance> obstacleRoomsWithExits() {
  return {test::generatedRoomWith(LayoutKind::Cluttered, 6, 2, 2, 3),
          test::generatedRoomWith(LayoutKind::Scattered, 6, 3, 2, 3)};
}

}  // namespace

TEST_CASE("every planner plans rooms with 2 exits and obstacles into valid plans; astar is never beaten",
          "[obstacles][exits]") {
  for (const Instance& in : obstacleRoomsWithExits()) {
    INFO(in.name);
    REQUIRE_FALSE(in.obstacles.empty());
    REQUIRE(in.exitCount() == 2);
    const Plan astar = test::solveValidated(in, {.planner = "astar"});
    REQUIRE(astar.status == PlanStatus::Solved);
    CHECK(astar.lower_bound == astar.makespan);
    for (const char* planner : {"greedy", "mcts", "astar", "crp-dp", "dp", "dp-pareto", "lns"}) {
      INFO(planner);
      const Plan p = test::solveValidated(in, {.planner = planner});
      REQUIRE(p.status == PlanStatus::Solved);
      CHECK(p.trips.size() == static_cast<std::size_t>(in.size()));
      CHECK(p.lower_bound <= astar.makespan * (1 + 1e-9));
      CHECK(test::noWorse(astar.makespan, p.makespan));
    }
  }
}

TEST_CASE("every planner plans rooms with obstacles into valid plans; astar is never beaten", "[obstacles]") {
  for (const Instance& in : obstacleRooms()) {
    INFO(in.name);
    REQUIRE_FALSE(in.obstacles.empty());
    const Plan astar = test::solveValidated(in, {.planner = "astar"});
    REQUIRE(astar.status == PlanStatus::Solved);
    CHECK(astar.lower_bound == astar.makespan);
    for (const char* planner : kPlanners) {
      INFO(planner);
      const Plan p = test::solveValidated(in, {.planner = planner});
      REQUIRE(p.status == PlanStatus::Solved);
      CHECK(p.trips.size() == static_cast<std::size_t>(in.size()));
      CHECK(p.lower_bound <= astar.makespan * (1 + 1e-9));  // every bound stays below the optimum
      CHECK(test::noWorse(astar.makespan, p.makespan));
    }
  }
}

TEST_CASE("with one robot astar, crp-dp and the exact dp agree on T1 around obstacles", "[obstacles]") {
  for (const Instance& in : obstacleRooms()) {
    INFO(in.name);
    const MotionOracle oracle(in);
    MotionCostCache cache(oracle);
    const T1Outcome t1 = solveSingleRobot(cache, Termination(Limits{}));
    REQUIRE(t1.solution);
    const Plan astar = test::solveValidated(in, {.planner = "astar", .robots = 1});
    const Plan crp = test::solveValidated(in, {.planner = "crp-dp", .robots = 1});
    const Plan dp = test::solveValidated(in, {.planner = "dp", .robots = 1, .options = {{"motion", "exact"}}});
    // The timing model rounds each leg's travel time up by a relative 1e-9; the DP sums in float.
    CHECK(astar.makespan == Approx(t1.solution->t1).epsilon(1e-8));
    CHECK(crp.makespan == Approx(t1.solution->t1).epsilon(1e-8));
    CHECK(dp.makespan == Approx(t1.solution->t1).epsilon(1e-5));
    CHECK(dp.makespan >= t1.solution->t1 * (1 - 1e-12));
  }
}

TEST_CASE("separated re-timing and execution stay valid around obstacles", "[obstacles]") {
  const Instance in = obstacleCorridorRoom();
  const Plan separated = test::solveValidated(in, {.planner = "greedy", .separation = true});
  CHECK(separated.separated);
  const Plan plan = test::solveValidated(in, {.planner = "greedy"});
  test::executeValidated(in, plan);
}
