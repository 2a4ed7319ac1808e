// The A* planner (engine/planners/AStar.cpp): its plans validate, no
// other planner beats it on small instances, it equals brute force over the decision graph on
// tiny ones, and it is anytime under a stopped clock and a small memory budget.
#include <catch2/catch.hpp>

#include <cmath>
#include <numeric>

#include "engine/model/InputError.hpp"
#include "instances/generator/InstanceGenerator.hpp"
#include "parallel/DecisionSuccessors.hpp"
#include "tests/support/BruteForce.hpp"
#include "tests/support/GeneratedRooms.hpp"
#include "tests/support/RandomRooms.hpp"
#include "tests/support/SolveHelpers.hpp"

using namespace mrcr;

namespace {

// Every path of the decision graph, depth first: no duplicate detection, no bound.
double graphOptimum(const DecisionSuccessors& successors, const DecisionState& s) {
  if (s.done()) return s.makespan;
  std::vector<DecisionState> children;
  DecisionState scratch;
  successors.expand(s, scratch, [&](int, const DecisionState& c) { children.push_back(c); });
  double best = INFINITY;
  for (const auto& c : children) best = std::min(best, graphOptimum(successors, c));
  return best;
}

}  // namespace

TEST_CASE("astar: valid plans that greedy, mcts and crp-dp never beat on small instances", "[astar]") {
  for (const LayoutKind kind : {LayoutKind::Pile, LayoutKind::Scattered}) {
    for (const int n : {5, 7}) {
      const Instance in = test::generatedRoom(kind, n, 1);
      for (const bool lookahead : {true, false}) {
        INFO(in.name << " lookahead " << lookahead);
        const Plan astar = test::solveValidated(in, {.planner = "astar", .lookahead = lookahead});
        REQUIRE(astar.status == PlanStatus::Solved);
        CHECK(astar.lower_bound == astar.makespan);
        for (const char* other : {"greedy", "mcts", "crp-dp"}) {
          const Plan p = test::solveValidated(in, {.planner = other, .lookahead = lookahead});
          REQUIRE(p.status == PlanStatus::Solved);
          INFO(other << " " << p.makespan << " astar " << astar.makespan);
          CHECK(test::noWorse(astar.makespan, p.makespan));
        }
      }
    }
  }
}

TEST_CASE("astar equals brute force over the decision graph on tiny instances", "[astar]") {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const Instance in = test::randomRoom(4 + static_cast<int>(seed % 2), seed, 0.05, 3.5, 2.0, 6.5, 6.0);
    MotionOracle oracle(in);
    MotionCostCache cache(oracle);
    for (const bool lookahead : {true, false}) {
      INFO(in.name << " lookahead " << lookahead);
      const TimingModel model(cache, lookahead);
      const DecisionSuccessors successors(model);
      const double graph = graphOptimum(successors, DecisionState::initial(2, in.size()));
      REQUIRE(std::isfinite(graph));
      // Every heuristic, and no incumbent, so that the search itself must find the optimum.
      for (const char* h : {"bounds", "machines", "paper", "blind"}) {
        const Plan p = test::solveValidated(
            in, {.planner = "astar", .lookahead = lookahead, .options = {{"heuristic", h}, {"incumbent", "none"}}});
        REQUIRE(p.status == PlanStatus::Solved);
        INFO("heuristic " << h);
        CHECK(p.makespan == Approx(graph).epsilon(1e-12));
      }
      // Dispatching in any decision order (not only the robot released first deciding) finds
      // nothing better: the canonical order loses no plan of these instances.
      CHECK(test::noWorse(graph, test::assignmentOptimum(model, 2)));
    }
  }
}

TEST_CASE("a stop of astar reaches its incumbent seeding", "[astar][termination]") {
  const Instance in = test::generatedRoom(LayoutKind::Pile, 10, 3);
  MotionOracle oracle(in);
  MotionCostCache cache(oracle);
  const Problem problem{in, cache};
  SolveRequest request;
  request.robots = 2;
  const Termination stopped(request.limits);
  stopped.requestStop();
  const SolveResult r = runPlanner("astar", problem, request, stopped);
  // The seeds run under a child of the stopped termination: none of them plans anything (a
  // greedy that ignored the stop would have planned all ten objects, and dp would have returned
  // its greedy fallback). dp runs as the fallback of the cut search, under the same stop.
  for (const char* seed : {"greedy", "beam", "dp"}) {
    REQUIRE(r.stats["seeds"].contains(seed));
    CHECK(r.stats["seeds"][seed].is_null());
  }
  CHECK(r.stats["incumbent_source"] == "none");
  REQUIRE(r.status == PlanStatus::Timeout);
  CHECK(r.trips.empty());
  CHECK(r.lower_bound > 0);  // the root's bound still holds
}

TEST_CASE("astar under a small memory budget says out_of_memory, with or without an incumbent", "[astar]") {
  const Instance in = test::generatedRoom(LayoutKind::Pile, 10, 4);
  const Plan seeded = test::solveValidated(in, {.planner = "astar", .memory_mb = 0.01});
  CHECK(seeded.status == PlanStatus::OutOfMemory);
  CHECK(seeded.stats.at("stopped_by") == "memory");
  CHECK(seeded.stats.at("best_makespan").get<double>() > 0);
  CHECK(seeded.trips.empty());
  const Plan bare =
      test::solveValidated(in, {.planner = "astar", .memory_mb = 0.01, .options = {{"incumbent", "none"}}});
  CHECK(bare.status == PlanStatus::OutOfMemory);
  CHECK(bare.trips.empty());
}

TEST_CASE("astar seeded with dp: under a time limit its plan is never worse than dp's", "[astar]") {
  // Whether or not the search finishes in its time (cluttered, 12 objects: it may not on a
  // loaded machine), it returns dp's plan or a better one, with a lower bound and the gap between
  // them. dp on 12 objects takes milliseconds of its share (a fifth of the 3 s).
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    const Instance in = test::generatedRoom(LayoutKind::Cluttered, 12, seed);
    INFO(in.name);
    const Plan dp = test::solveValidated(in, {.planner = "dp"});
    REQUIRE(dp.status == PlanStatus::Solved);
    const Plan astar = test::solveValidated(in, {.planner = "astar", .time_s = 3});
    REQUIRE(!astar.trips.empty());
    CHECK(test::noWorse(astar.makespan, dp.makespan));
    // Proved (then dp, its fallback, never ran), or cut by its limit and dp ran after it.
    if (astar.status == PlanStatus::Solved) {
      CHECK(astar.stats.at("fallback").at("skipped") == nlohmann::json::array({"dp"}));
    } else {
      CHECK(astar.stats.at("fallback").at("ran") == nlohmann::json::array({"dp"}));
      CHECK(astar.stats.at("seeds").at("dp").get<double>() == Approx(dp.makespan).epsilon(1e-12));
    }
    CHECK(astar.lower_bound <= astar.makespan * (1 + 1e-9));
    const double gap = astar.stats.at("gap").get<double>();
    CHECK(gap == Approx((astar.makespan - astar.lower_bound) / astar.makespan).margin(1e-12));
    if (astar.status == PlanStatus::Solved) CHECK(gap == 0);
  }
}

TEST_CASE("astar options: unknown names are input errors", "[astar]") {
  const Instance in = test::randomRoom(3, 7);
  CHECK_THROWS_AS(test::solveValidated(in, {.planner = "astar", .options = {{"heuristic", "magic"}}}), InputError);
  CHECK_THROWS_AS(test::solveValidated(in, {.planner = "astar", .options = {{"incumbent", "astar"}}}), InputError);
  CHECK_THROWS_AS(test::solveValidated(in, {.planner = "astar", .options = {{"depth", 3}}}), InputError);
}

TEST_CASE("astar with one robot finds the single-robot optimum T1", "[astar]") {
  for (const LayoutKind kind : {LayoutKind::Pile, LayoutKind::Scattered}) {
    const Instance in = test::generatedRoom(kind, 8, 5);
    SolveSettings st;
    st.planner = "astar";
    st.request.robots = 1;
    st.t1_time_share = 1;  // T1 by the subset DP (heuristics/SingleRobotOptimum)
    const SolveOutcome out = solveInstance(in, st);
    INFO(out.summary);
    REQUIRE(out.plan.status == PlanStatus::Solved);
    REQUIRE(out.plan.single_robot_optimum);
    CHECK(validatePlan(in, out.plan).valid());
    // The timing model rounds each leg's travel time up by a relative 1e-9.
    CHECK(out.plan.makespan == Approx(*out.plan.single_robot_optimum).epsilon(1e-8));
  }
}

TEST_CASE("astar's probe: the same optimum whether it proves it, gives up, or is off", "[astar]") {
  const Instance in = test::generatedRoom(LayoutKind::Cluttered, 11, 2);
  const Plan off = test::solveValidated(in, {.planner = "astar", .options = {{"probe", 0}}});
  REQUIRE(off.status == PlanStatus::Solved);
  CHECK(!off.stats.contains("probe"));
  CHECK(off.stats.at("seeds").contains("beam"));
  // Proved: the fallback (dp) never ran.
  CHECK(off.stats.at("fallback").at("skipped") == nlohmann::json::array({"dp"}));
  CHECK(!off.stats.at("seeds").contains("dp"));
  // A budget of one expansion stops the probe at its first check (16 steps, 8 expansions here),
  // before the proof, which takes 88 expansions; then beam seeds the search as without a probe.
  const Plan givesUp = test::solveValidated(in, {.planner = "astar", .options = {{"probe", 1}}});
  REQUIRE(givesUp.status == PlanStatus::Solved);
  CHECK(givesUp.makespan == off.makespan);
  CHECK(givesUp.stats.at("probe").at("proved") == false);
  CHECK(givesUp.stats.at("seeds").contains("beam"));
  // The time before the search holds the probe's; both lie within the solve's.
  CHECK(givesUp.stats.at("seeded_s").get<double>() >= givesUp.stats.at("probe").at("seconds").get<double>());
  CHECK(givesUp.stats.at("seeded_s").get<double>() + givesUp.stats.at("search_s").get<double>() <=
        givesUp.stats.at("wall_s").get<double>());
  // The default budget: the probe proves the optimum and the later seeds never run.
  const Plan probed = test::solveValidated(in, {.planner = "astar"});
  REQUIRE(probed.status == PlanStatus::Solved);
  CHECK(probed.makespan == off.makespan);
  const auto& probe = probed.stats.at("probe");
  CHECK(probe.at("proved") == true);
  CHECK(probe.at("skipped_seeds") == nlohmann::json::array({"beam"}));
  CHECK(!probed.stats.at("seeds").contains("beam"));
  CHECK(probed.stats.at("expanded") == probe.at("expanded"));
}

TEST_CASE("astar's refined bound, eager or lazy: the same optimum", "[astar]") {
  for (const auto& in :
       {test::generatedRoom(LayoutKind::Scattered, 10, 3), test::generatedRoom(LayoutKind::Pile, 9, 2)}) {
    INFO(in.name);
    const Plan lazy = test::solveValidated(in, {.planner = "astar", .options = {{"refine", "lazy"}}});
    REQUIRE(lazy.status == PlanStatus::Solved);
    for (const char* refine : {"eager", "auto"}) {
      INFO(refine);
      const Plan other = test::solveValidated(in, {.planner = "astar", .options = {{"refine", refine}}});
      REQUIRE(other.status == PlanStatus::Solved);
      CHECK(other.makespan == lazy.makespan);
      // Eagerly every stored state but the root (refined before the search) was refined before
      // it was stored, and the states it pruned were not stored.
      const auto refined = other.stats.at("refined").get<std::uint64_t>();
      const auto stored = other.stats.at("stored").get<std::uint64_t>();
      if (std::string(refine) == "eager") CHECK(stored <= refined + 1);
      CHECK(other.stats.at("expanded").get<std::uint64_t>() <= stored);
    }
    CHECK(lazy.stats.at("refined").get<std::uint64_t>() < lazy.stats.at("stored").get<std::uint64_t>());
  }
}

TEST_CASE("astar's fallback runs after a search its time limit cut, and only then", "[astar]") {
  // The search needs about a second here (Release, this project's machine), far more than the
  // four fifths of 0.4 s it gets; dp then runs in the time left (it may not finish: its entry in
  // the seeds is then null).
  const Instance in = test::generatedRoom(LayoutKind::Scattered, 22, 2);
  const Plan cut = test::solveValidated(in, {.planner = "astar", .time_s = 0.4});
  REQUIRE(cut.status == PlanStatus::Timeout);
  CHECK(cut.stats.at("fallback").at("ran") == nlohmann::json::array({"dp"}));
  CHECK(cut.stats.at("seeds").contains("dp"));
  CHECK(cut.lower_bound <= cut.makespan * (1 + 1e-9));
  const Plan none = test::solveValidated(in, {.planner = "astar", .time_s = 0.4, .options = {{"fallback", "none"}}});
  CHECK(!none.stats.contains("fallback"));
  CHECK(!none.stats.at("seeds").contains("dp"));
}
