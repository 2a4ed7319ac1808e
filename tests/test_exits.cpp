// Several exits through the engine (MODEL.md "Instance": robot i starts at exit i mod E; "A trip":
// a trip departs from the home of the exit its robot is at and returns to the home of any exit;
// "Reachable": d(o, S) from the nearest home and the several-exit T1). Every plan is checked by
// the independent validator.
#include <catch2/catch.hpp>

#include <set>

#include "engine/model/InputError.hpp"
#include "engine/motion/MotionCostCache.hpp"
#include "engine/planner/Solve.hpp"
#include "engine/timing/TimingModel.hpp"
#include "heuristics/SingleRobotOptimum.hpp"
#include "instances/generator/InstanceGenerator.hpp"
#include "instances/io/InstanceIO.hpp"
#include "tests/support/BruteForce.hpp"
#include "tests/support/GeneratedRooms.hpp"
#include "tests/support/Rooms.hpp"
#include "tests/support/SolveHelpers.hpp"

using namespace mrcr;

namespace {

// A 10 x 10 room with a south and a north exit (both width 1, capacity 1).
Instance twoExitRoom() {
  Instance in = test::emptyRoom();
  in.name = "two-exits";
  in.exits.push_back(Exit{Side::North, 5.0, 1.0, 1});
  return in;
}

std::set<int> exitsUsed(const Plan& p) {
  std::set<int> used;
  for (const Trip& t : p.trips) used.insert(t.exit);
  return used;
}

// solveInstance with T1 (the several-exit DP) computed, the plan validated.
SolveOutcome solveWithT1(const Instance& in, const std::string& planner, int k) {
  SolveSettings st;
  st.planner = planner;
  st.request.robots = k;
  st.request.limits.time_s = 120;
  st.t1_time_share = 0.5;
  SolveOutcome out = solveInstance(in, st);
  const ValidationReport report = validatePlan(in, out.plan);
  INFO(planner << " on " << in.name << ": " << out.summary);
  if (!report.valid()) FAIL_CHECK("invalid plan: " << describe(report.violations.front()));
  return out;
}

}  // namespace

TEST_CASE("oracle: d(o, S) from each home, and from the nearer of two", "[exits]") {
  Instance in = twoExitRoom();
  const int north = test::addBox(in, 5.0, 8.5, 0.4, 0.2);
  const int south = test::addBox(in, 3.0, 1.5, 0.4, 0.2);
  const MotionOracle oracle(in);
  MotionCostCache cache(oracle);
  const ObjectSet all = ObjectSet::firstN(in.size());
  const MotionResult fromSouth = oracle.compute(north, all, 0), fromNorth = oracle.compute(north, all, 1);
  REQUIRE(fromSouth.reachable);
  REQUIRE(fromNorth.reachable);
  CHECK(fromNorth.length < fromSouth.length);
  CHECK(fromNorth.path.front() == in.home(1));
  CHECK(fromSouth.path.front() == in.home(0));
  // The cache answers per exit, equal to the oracle bit for bit.
  CHECK(cache.query(north, all, 1).length == fromNorth.length);
  CHECK(cache.query(north, all, 0).length == fromSouth.length);
  const auto nearNorth = cache.queryNearest(north, all);
  CHECK(nearNorth.exit == 1);
  CHECK(nearNorth.answer->length == fromNorth.length);
  const auto nearSouth = cache.queryNearest(south, all);
  CHECK(nearSouth.exit == 0);
  CHECK(nearSouth.answer->length == oracle.compute(south, all, 0).length);
  CHECK(oracle.minimalLength(north, 1) < oracle.minimalLength(north, 0));
}

TEST_CASE("oracle: a return runs from the grasp point to the chosen home, in the space after the lift", "[exits]") {
  Instance in = twoExitRoom();
  const int box = test::addBox(in, 5.0, 8.5, 0.4, 0.2);
  const MotionOracle oracle(in);
  MotionCostCache cache(oracle);
  const ObjectSet all = ObjectSet::firstN(in.size());
  const MotionResult& out = cache.query(box, all, 0);
  REQUIRE(out.reachable);
  for (int e : {0, 1}) {
    const MotionResult& back = cache.queryReturn(out, box, all, e);
    REQUIRE(back.reachable);
    CHECK(back.path.front() == out.grasp);
    CHECK(back.path.back() == in.home(e));
    // The same answer as the oracle's, and the same reference on a second query.
    CHECK(back.length == oracle.computeReturn(box, out.grasp, all, e).length);
    CHECK(&cache.queryReturn(out, box, all, e) == &back);
  }
  // Home 1 is nearer the box than home 0, and both returns are straight (nothing else stands).
  CHECK(cache.queryReturn(out, box, all, 1).length < cache.queryReturn(out, box, all, 0).length);
  CHECK(cache.queryReturn(out, box, all, 0).length == Approx((out.grasp - in.home(0)).norm()));
}

TEST_CASE("timing: each robot starts at exit i mod E, and a trip returns to the exit that ends it first", "[exits]") {
  Instance in = twoExitRoom();
  const int box = test::addBox(in, 5.0, 7.5, 0.4, 0.2);
  const MotionOracle oracle(in);
  MotionCostCache cache(oracle);
  const TimingModel model(cache, true);
  const DecisionState root = model.initialState(3);
  CHECK(root.exitOf(0) == 0);
  CHECK(root.exitOf(1) == 1);
  CHECK(root.exitOf(2) == 0);
  const auto chosen = model.plan(root, 0, box);
  const auto southAgain = model.plan(root, 0, box, 0);
  REQUIRE(chosen);
  REQUIRE(southAgain);
  CHECK(chosen->from_exit == 0);
  CHECK(chosen->exit == 1);  // the box is nearer the north home: the robot comes back there
  CHECK(chosen->drop_end < southAgain->drop_end);
  DecisionState s = root;
  model.apply(s, *chosen);
  CHECK(s.exitOf(0) == 1);
  // A single-robot plan of that trip is valid: it leaves from exit 0 and comes home at exit 1.
  Plan plan;
  plan.instance = in.name;
  plan.robots = 1;
  plan.planner = "test";
  plan.trips.push_back(model.materialize(*chosen));
  plan.makespan = chosen->drop_end;
  const ValidationReport report = validatePlan(in, plan);
  for (const Violation& v : report.violations) UNSCOPED_INFO(describe(v));
  CHECK(report.valid());
  CHECK(plan.trips.front().exit == 1);
  CHECK(plan.trips.front().ret.back().p == in.home(1));
}

TEST_CASE("timing: drops are booked per exit with that exit's capacity", "[exits]") {
  Instance in = twoExitRoom();
  const int a = test::addBox(in, 3.0, 2.0, 0.4, 0.2);
  const int b = test::addBox(in, 7.0, 8.0, 0.4, 0.2);
  const MotionOracle oracle(in);
  MotionCostCache cache(oracle);
  const TimingModel model(cache, true);
  DecisionState s = model.initialState(2);
  const auto first = model.plan(s, 0, a, 0);
  REQUIRE(first);
  model.apply(s, *first);
  // A drop at exit 1 meanwhile is not delayed by exit 0's booking; one at exit 0 is.
  CHECK(model.earliestDropStart(s, first->drop_start, 1) == first->drop_start);
  CHECK(model.earliestDropStart(s, first->drop_start, 0) > first->drop_start);
  const auto second = model.plan(s, 1, b);
  REQUIRE(second);
  CHECK(second->from_exit == 1);
}

TEST_CASE("greedy and mcts plan 2-exit rooms: valid, both exits used, lower bound below", "[exits]") {
  for (std::uint64_t seed : {1u, 2u}) {
    const Instance in = test::generatedRoomWithExits(LayoutKind::Scattered, 9, seed, 2);
    for (const std::string planner : {"greedy", "mcts"})
      for (int k : {2, 3})
        for (bool lookahead : {true, false}) {
          INFO(planner << " seed " << seed << " k " << k << " lookahead " << lookahead);
          test::SolveCall call;
          call.planner = planner;
          call.robots = k;
          call.lookahead = lookahead;
          const Plan p = test::solveValidated(in, call);
          REQUIRE(p.status == PlanStatus::Solved);
          CHECK(p.trips.size() == 9);
          CHECK(exitsUsed(p).size() == 2);
          CHECK(p.lower_bound <= p.makespan);
          CHECK(p.lower_bound > 0);
        }
  }
}

TEST_CASE("greedy with separation on a 2-exit room: a separated, valid plan", "[exits]") {
  const Instance in = test::generatedRoomWithExits(LayoutKind::Scattered, 8, 3, 2);
  test::SolveCall call;
  call.robots = 3;
  call.separation = true;
  const Plan p = test::solveValidated(in, call);
  CHECK(p.separated);
  CHECK(exitsUsed(p).size() == 2);
}

TEST_CASE("crp-dp is exact for k = 1 with several exits; T1 bounds every single-robot plan", "[exits]") {
  const Instance in = test::generatedRoomWithExits(LayoutKind::Scattered, 6, 4, 2);
  const SolveOutcome crp = solveWithT1(in, "crp-dp", 1);
  REQUIRE(crp.plan.status == PlanStatus::Solved);
  REQUIRE(crp.plan.single_robot_optimum);
  const double t1 = *crp.plan.single_robot_optimum;
  // The plan follows T1's order and exits: its makespan is T1 but for travel-time rounding.
  CHECK(crp.plan.makespan == Approx(t1).epsilon(1e-6));
  CHECK(crp.plan.lower_bound <= t1);  // the bound holds below the exact k = 1 optimum
  for (const std::string planner : {"greedy", "mcts"}) {
    const SolveOutcome other = solveWithT1(in, planner, 1);
    REQUIRE(other.plan.status == PlanStatus::Solved);
    CHECK(other.plan.makespan >= t1 * (1 - 1e-9));
    CHECK(other.plan.lower_bound <= t1);
  }
  // T1 / k is not claimed as a bound with several exits: the bound is the trip-time one.
  const SolveOutcome two = solveWithT1(in, "crp-dp", 2);
  CHECK(two.plan.lower_bound <= two.plan.makespan);
  CHECK(two.plan.lower_bound <= crp.plan.makespan);
}

TEST_CASE("dp and dp-pareto plan 2-exit rooms: valid, both exits used, never below astar's optimum", "[exits]") {
  for (const LayoutKind kind : {LayoutKind::Scattered, LayoutKind::Cluttered})
    for (std::uint64_t seed : {1u, 2u}) {
      const Instance in = test::generatedRoomWithExits(kind, 7, seed, 2);
      for (bool lookahead : {true, false}) {
        test::SolveCall exactCall;
        exactCall.planner = "astar";
        exactCall.lookahead = lookahead;
        const Plan exact = test::solveValidated(in, exactCall);
        REQUIRE(exact.status == PlanStatus::Solved);
        for (const std::string planner : {"dp", "dp-pareto"}) {
          INFO(planner << " on " << in.name << " lookahead " << lookahead << ", astar " << exact.makespan);
          test::SolveCall call;
          call.planner = planner;
          call.lookahead = lookahead;
          const Plan p = test::solveValidated(in, call);
          REQUIRE(p.status == PlanStatus::Solved);
          CHECK(p.trips.size() == 7);
          CHECK(exitsUsed(p).size() == 2);
          CHECK(p.makespan >= exact.makespan * (1 - 1e-9));
          CHECK(p.lower_bound <= exact.makespan * (1 + 1e-9));
        }
      }
    }
}

TEST_CASE("crp-dp refuses several exits beyond its dense table, naming the limit", "[exits]") {
  // The several-exit DP holds 2^n E states: 26 objects with 2 exits at most.
  const Instance wide = test::generatedRoomWithExits(LayoutKind::Scattered, maxObjectsSeveralExits(2) + 1, 1, 2);
  SolveSettings st;
  st.planner = "crp-dp";
  st.request.robots = 2;
  st.t1_time_share = 0;
  CHECK_THROWS_WITH(solveInstance(wide, st), Catch::Contains("planner crp-dp handles at most 26 objects with 2 exits"));
}

TEST_CASE("solve reports T1 with several exits, or why it did not", "[exits]") {
  const SolveOutcome small = solveWithT1(test::generatedRoomWithExits(LayoutKind::Scattered, 5, 2, 2), "greedy", 2);
  CHECK(small.plan.single_robot_optimum);
  const SolveOutcome large = solveWithT1(
      test::generatedRoomWithExits(LayoutKind::Scattered, maxObjectsSeveralExits(2) + 2, 2, 2), "greedy", 2);
  CHECK_FALSE(large.plan.single_robot_optimum);
  CHECK(large.plan.stats.at("t1_status") == "too_many_objects");
}

TEST_CASE("generator: --exits places the gaps by its rule, keeps them clear, and is deterministic", "[exits]") {
  for (int exits : {2, 4}) {
    const Instance a = test::generatedRoomWithExits(LayoutKind::Cluttered, 12, 5, exits);
    const Instance b = test::generatedRoomWithExits(LayoutKind::Cluttered, 12, 5, exits);
    REQUIRE(a.exitCount() == exits);
    CHECK(a.name == "cluttered-n12-s5-e" + std::to_string(exits));
    CHECK(formatInstance(a) == formatInstance(b));
    for (int e = 0; e < exits; ++e) {
      const Exit expected = exitPlacement(e, a.width, a.height, ExitWidth::Narrow);
      CHECK(a.exits[e].side == expected.side);
      CHECK(a.exits[e].offset == expected.offset);
      for (const Object& o : a.objects)
        if (e > 0) CHECK(o.distanceTo(a.home(e)) >= kExtraHomeClearance);
    }
  }
  const Instance four = test::generatedRoomWithExits(LayoutKind::Scattered, 12, 5, 4);
  CHECK(four.exits[0].side == Side::South);
  CHECK(four.exits[1].side == Side::North);
  CHECK(four.exits[2].side == Side::West);
  CHECK(four.exits[3].side == Side::East);
  CHECK_THROWS_WITH(test::generatedRoomWithExits(LayoutKind::Scattered, 12, 5, 9),
                    Catch::Contains("--exits: must be in [1, 8]"));
}

TEST_CASE("astar is exact with several exits: k = 1 meets T1, k = 2 and 3 never above greedy or mcts", "[exits]") {
  const Instance in = test::generatedRoomWithExits(LayoutKind::Scattered, 6, 4, 2);
  const double t1 = *solveWithT1(in, "crp-dp", 1).plan.single_robot_optimum;
  const SolveOutcome one = solveWithT1(in, "astar", 1);
  REQUIRE(one.plan.status == PlanStatus::Solved);
  CHECK(one.plan.makespan == Approx(t1).epsilon(1e-6));
  for (int k : {2, 3}) {
    const SolveOutcome exact = solveWithT1(in, "astar", k);
    REQUIRE(exact.plan.status == PlanStatus::Solved);
    CHECK(exact.plan.lower_bound <= exact.plan.makespan);
    for (const std::string planner : {"greedy", "mcts", "crp-dp"})
      CHECK(exact.plan.makespan <= solveWithT1(in, planner, k).plan.makespan * (1 + 1e-9));
    // The parallel search finds the same makespan.
    test::SolveCall call;
    call.planner = "astar";
    call.robots = k;
    call.threads = 2;
    CHECK(test::solveValidated(in, call).makespan == Approx(exact.plan.makespan).epsilon(1e-12));
  }
}

TEST_CASE("astar with 2 exits is never beaten by brute force over orders, robots and return exits", "[exits][astar]") {
  for (const LayoutKind kind : {LayoutKind::Scattered, LayoutKind::Cluttered})
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const Instance in = test::generatedRoomWithExits(kind, 4, seed, 2);
      MotionOracle oracle(in);
      MotionCostCache cache(oracle);
      for (bool lookahead : {true, false}) {
        const TimingModel model(cache, lookahead);
        const double brute = test::assignmentOptimum(model, 2);
        REQUIRE(std::isfinite(brute));
        test::SolveCall call;
        call.planner = "astar";
        call.lookahead = lookahead;
        call.options = {{"incumbent", "none"}};
        const Plan p = test::solveValidated(in, call);
        INFO(in.name << " lookahead " << lookahead << ": astar " << p.makespan << ", brute force " << brute);
        REQUIRE(p.status == PlanStatus::Solved);
        CHECK(p.makespan <= brute * (1 + 1e-9));
      }
    }
}
