// mrcr execute (paper Sec. V, MODEL.md "Robot-robot separation"): hand-made rooms where robots
// meet head-on in a corridor, cross in the middle and crowd an exit, and random rooms planned by
// greedy; every executed plan must complete and pass the independent validator with centres
// >= 2 r apart. Also determinism and the pieces (ORCA's linear program, the exact checks).
#include <catch2/catch.hpp>

#include <cmath>

#include "engine/execution/LinearProgram.hpp"
#include "engine/execution/PairSeparation.hpp"
#include "engine/execution/WaypointMerge.hpp"
#include "engine/plan/PlanJson.hpp"
#include "instances/io/InstanceIO.hpp"
#include "tests/support/ExecuteHelpers.hpp"
#include "tests/support/PlanBuilders.hpp"
#include "tests/support/RandomRooms.hpp"
#include "tests/support/Rooms.hpp"
#include "tests/support/SolveHelpers.hpp"

using namespace mrcr;
using namespace mrcr::test;

namespace {

// Two exits facing each other; robot 0 (south, x = 5.2) and robot 1 (north, x = 4.7) head for
// objects beyond a corridor between two static obstacles that is too narrow for them to pass
// side by side: they meet head-on in it, going and coming back.
struct HeadOn {
  Instance in;
  Plan plan;
};

HeadOn headOnCorridor() {
  HeadOn h;
  Instance& in = h.in;
  in = emptyRoom();
  in.name = "head-on";
  in.exits = {Exit{Side::South, 5.2, 1.0, 1}, Exit{Side::North, 4.7, 1.0, 1}};
  const double half_pi = M_PI / 2;
  addBox(in, 5.2, 8.0, 0.4, 0.2, half_pi);  // 0: robot 0's object
  addBox(in, 4.7, 2.0, 0.4, 0.2, half_pi);  // 1: robot 1's object
  // x in [4.39, 5.51]: centres fit in [4.69, 5.21], less than 2 r side by side.
  in.obstacles = {makeObject(0, {3.89, 5.0}, 1.0, 2.0), makeObject(1, {6.01, 5.0}, 1.0, 2.0)};
  Trip a = makeTrip(in, 0, 0, {in.home(0), Vec2(5.2, 7.8 - 0.35)}, 0);
  Trip b = makeTrip(in, 1, 1, {in.home(1), Vec2(4.7, 2.2 + 0.35)}, 0);
  b.exit = 1;
  h.plan = makePlan(in, 2, {a, b});
  return h;
}

// An object near a corner, and the grasp point diagonally off the corner facing (sx, sy).
Vec2 cornerGrasp(Instance& in, const Vec2& c, double sx, double sy) {
  addBox(in, c.x(), c.y(), 0.4, 0.2);
  return c + Vec2(sx * 0.2, sy * 0.1) + 0.35 / std::sqrt(2.0) * Vec2(sx, sy);
}

}  // namespace

TEST_CASE("execute: head-on in a corridor too narrow to pass completes, >= 2r apart", "[execute]") {
  const HeadOn h = headOnCorridor();
  for (const Violation& v : executedViolations(h.in, h.plan)) FAIL(describe(v));  // the plan is valid (not separated)
  const Plan e = executeValidated(h.in, h.plan);
  CHECK(e.makespan >= h.plan.makespan);
  CHECK(e.stats["execution"]["stalls"].size() >= 1);  // the corridor forces one robot to yield
}

TEST_CASE("execute: four robots crossing in the middle complete, >= 2r apart", "[execute]") {
  Instance in = emptyRoom();
  in.name = "crossing";
  in.exits = {Exit{Side::South, 2, 1, 1}, Exit{Side::North, 8, 1, 1}, Exit{Side::West, 8, 1, 1},
              Exit{Side::East, 2, 1, 1}};
  const Vec2 g0 = cornerGrasp(in, {8.5, 8.5}, -1, -1), g1 = cornerGrasp(in, {1.5, 1.5}, 1, 1);
  const Vec2 g2 = cornerGrasp(in, {8.5, 1.5}, -1, 1), g3 = cornerGrasp(in, {1.5, 8.5}, 1, -1);
  std::vector<Trip> trips;
  const Vec2 grasps[4] = {g0, g1, g2, g3};
  for (int i = 0; i < 4; ++i) {
    trips.push_back(makeTrip(in, i, i, {in.home(i), grasps[i]}, 0));
    trips.back().exit = i;
  }
  const Plan plan = makePlan(in, 4, trips);
  for (const Violation& v : executedViolations(in, plan)) FAIL(describe(v));
  const ValidationReport planned = validatePlan(in, plan);
  REQUIRE(planned.closest_robots);
  CHECK(planned.closest_robots->distance < 1.0);  // they meet in the middle, ORCA has to act
  executeValidated(in, plan);
}

TEST_CASE("execute: six robots crowding one narrow exit complete, >= 2r apart", "[execute]") {
  Instance in = emptyRoom();
  in.name = "crowded-exit";
  const Vec2 home = in.home(0);
  std::vector<Trip> trips;
  const double angles[6] = {20, 45, 70, 110, 135, 160};
  for (int i = 0; i < 6; ++i) {
    const double a = angles[i] * M_PI / 180;
    const Vec2 u(std::cos(a), std::sin(a));
    const Vec2 c = home + 2.5 * u;
    addBox(in, c.x(), c.y(), 0.4, 0.2, a);
    trips.push_back(makeTrip(in, i, i, {home, c - 0.55 * u}, 0));
  }
  queueDrops(trips, in.robot.drop_time);
  const Plan plan = makePlan(in, 6, trips);
  for (const Violation& v : executedViolations(in, plan)) FAIL(describe(v));
  const Plan e = executeValidated(in, plan);
  CHECK(e.makespan > plan.makespan);  // departures and arrivals take turns at the home
}

TEST_CASE("execute: greedy plans of random rooms pass the validator once executed", "[execute]") {
  for (int k : {2, 3, 5})
    for (std::uint64_t seed : {1, 2, 3, 4}) {
      const Instance in = randomRoom(10, seed);
      SolveCall call;
      call.robots = k;
      const Plan plan = solveValidated(in, call);
      INFO("k " << k << " seed " << seed);
      executeValidated(in, plan);
    }
}

// Rooms of the paper's Fig. 9 grid (instances/paper) where ORCA with yielding alone livelocked
// by an exit home: a returning robot and a departing one head-on (n10-s4, n20-s8, n20-s9), three
// robots crowding the home (n10-s6). Without the home zone's order (HomeZoneOrder.hpp) they still
// stall there, and the completion fallback (SimulationFallback.cpp) must settle them; with the
// order they take turns and complete reactively. The plans come from the real planners.
TEST_CASE("execute: livelocks by an exit home of the Fig. 9 rooms complete by the fallback, >= 2r apart", "[execute]") {
  struct Case {
    const char* room;
    int robots;
    const char* planner;
  };
  const Case cases[] = {{"scattered-n10-s4-wide", 2, "mcts"},
                        {"scattered-n10-s6-wide", 5, "greedy"},
                        {"scattered-n10-s6-wide", 5, "mcts"},
                        {"scattered-n20-s9-wide", 2, "mcts"},
                        {"scattered-n20-s8-wide", 2, "mcts"}};
  for (const Case& c : cases) {
    const Instance in = loadInstance(std::string(MRCR_SOURCE_DIR) + "/instances/paper/" + c.room + ".json");
    SolveCall call;
    call.planner = c.planner;
    call.robots = c.robots;
    const Plan plan = solveValidated(in, call);
    INFO(c.room << " k = " << c.robots << " " << c.planner);
    ExecutionOptions unordered = quietExecution();
    unordered.home_zone_order = false;
    const Plan e = executeValidated(in, plan, unordered);
    CHECK_FALSE(e.stats.at("execution").at("stalls").empty());
    CHECK(executeValidated(in, plan).stats.at("execution").at("resolution") == "reactive");
  }
}

TEST_CASE("execute: the same input and seed give the same executed plan", "[execute]") {
  const Instance in = randomRoom(12, 7);
  SolveCall call;
  call.robots = 4;
  const Plan plan = solveValidated(in, call);
  const std::string first = planToJson(executeValidated(in, plan, quietExecution(3))).dump();
  const std::string second = planToJson(executeValidated(in, plan, quietExecution(3))).dump();
  CHECK(first == second);
  executeValidated(in, plan, quietExecution(4));  // another seed: another execution, still valid
}

TEST_CASE("execute: ORCA's linear program keeps the preferred velocity when admissible", "[execute]") {
  // Admissible half-plane v.x <= 0.5 (line through (0.5, 0) pointing +y, left side is x < 0.5).
  const std::vector<OrcaLine> lines = {{Vec2(0.5, 0), Vec2(0, 1)}};
  CHECK(solveOrca(lines, 0, 1.0, Vec2(0.2, 0.3)).isApprox(Vec2(0.2, 0.3)));
  // The closest admissible velocity: the projection onto the line.
  CHECK(solveOrca(lines, 0, 1.0, Vec2(0.9, 0.1)).isApprox(Vec2(0.5, 0.1)));
  // Infeasible robot lines (v.x <= -2 and v.x >= 2 outside the speed disc): least penetration,
  // within the speed limit.
  const std::vector<OrcaLine> clash = {{Vec2(-2, 0), Vec2(0, 1)}, {Vec2(2, 0), Vec2(0, -1)}};
  const Vec2 v = solveOrca(clash, 0, 1.0, Vec2(0.3, 0));
  CHECK(v.norm() <= 1.0 + 1e-12);
}

TEST_CASE("execute: closest approach and the allowed fraction of a step", "[execute]") {
  // Two robots passing 0.5 apart at their closest.
  CHECK(closestApproach(Vec2(-1, 0.5), Vec2(1, 0.5)) == Approx(0.5));
  // Robot a heads straight at b standing 1 m away: it may cover 0.4 of its 1 m step.
  CHECK(allowedFraction(Vec2(0, 0), Vec2(1, 0), Vec2(1, 0), Vec2(1, 0), 0.6) == Approx(0.4).margin(1e-6));
  CHECK(allowedFraction(Vec2(0, 0), Vec2(0, 1), Vec2(1, 0), Vec2(1, 0), 0.6) == 1.0);
}

TEST_CASE("execute: collinear equal-speed steps merge, turns and waits stay", "[execute]") {
  std::vector<Waypoint> steps;
  for (int i = 0; i <= 10; ++i) steps.push_back({Vec2(0.1 * i, 0), 0.1 * i});       // straight at 1 m/s
  for (int i = 1; i <= 5; ++i) steps.push_back({Vec2(1, 0), 1 + 0.1 * i});          // a wait
  for (int i = 1; i <= 5; ++i) steps.push_back({Vec2(1, 0.1 * i), 1.5 + 0.1 * i});  // a turn north
  const std::vector<Waypoint> merged = mergeCollinear(steps);
  REQUIRE(merged.size() == 4);
  CHECK(merged[1].p == Vec2(1, 0));
  CHECK(merged[2].t == Approx(1.5));
  CHECK(merged[3].p.isApprox(Vec2(1, 0.5)));
}
