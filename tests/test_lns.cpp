// lns (engine/planners/Lns.cpp): every plan passes the independent validator, is never worse than
// its start plan, is the same for a seed on 1 and 2 threads, is a complete plan when the clock
// stops it, handles several exits and static obstacles, and reaches astar's optimum (and T1 for
// k = 1) when one window covers the whole room.
#include <catch2/catch.hpp>

#include "engine/model/InputError.hpp"
#include "engine/plan/PlanJson.hpp"
#include "instances/generator/InstanceGenerator.hpp"
#include "tests/support/GeneratedRooms.hpp"
#include "tests/support/SolveHelpers.hpp"
#include "tests/support/TempFiles.hpp"

using namespace mrcr;

namespace {

// A short search: a few rounds, with no clock that could decide anything (not even on a loaded
// machine).
nlohmann::json fewRounds(int rounds, int window = 6) {
  return {{"rounds", rounds}, {"window", window}, {"window_time", 600}};
}

void requireNoClock(const Plan& p) {
  INFO(p.stats.dump());
  REQUIRE(p.status == PlanStatus::Solved);
  REQUIRE(p.stats.at("stopped_by") != "time");
  REQUIRE(p.stats.at("windows_cut") == 0);
}

}  // namespace

TEST_CASE("lns plans validate and are never worse than their start plan", "[lns]") {
  for (const Instance& in :
       {test::generatedRoomWith(LayoutKind::Cluttered, 14, 1), test::generatedRoomWith(LayoutKind::Scattered, 16, 2)}) {
    for (const char* start : {"greedy", "mcts"}) {
      INFO(in.name << " start " << start);
      const int k = 3;
      const Plan first = test::solveValidated(in, {.planner = start, .robots = k});
      nlohmann::json options = fewRounds(12);
      options["start"] = start;
      const Plan lns = test::solveValidated(in, {.planner = "lns", .robots = k, .options = options});
      requireNoClock(lns);
      CHECK(lns.trips.size() == static_cast<std::size_t>(in.size()));
      CHECK(test::noWorse(lns.makespan, first.makespan));
      CHECK(lns.stats.at("start") == start);
      CHECK(lns.stats.at("start_makespan").get<double>() == Approx(first.makespan).epsilon(1e-12));
      CHECK(lns.lower_bound <= lns.makespan);
    }
  }
}

TEST_CASE("lns is the same for a seed on 1 and 2 threads", "[lns][parallel]") {
  const Instance in = test::generatedRoomWith(LayoutKind::Cluttered, 24, 3, 2, 0, 14);
  for (std::uint64_t seed : {1, 9}) {
    INFO("seed " << seed);
    nlohmann::json options = fewRounds(6);
    options["batch"] = 3;
    const auto run = [&](int threads) {
      SolveSettings s;
      s.planner = "lns";
      s.request.robots = 5;
      s.request.seed = seed;
      s.request.limits = {600, 0, threads};
      s.request.options = options;
      s.t1_time_share = 0;
      Plan p = solveInstance(in, s).plan;
      const ValidationReport report = validatePlan(in, p);
      if (!report.valid()) FAIL_CHECK("invalid plan: " << describe(report.violations.front()));
      return p;
    };
    const Plan one = run(1);
    const Plan two = run(2);
    requireNoClock(one);
    requireNoClock(two);
    CHECK(planToJson(one)["trips"] == planToJson(two)["trips"]);
    CHECK(one.makespan == two.makespan);
    CHECK(one.stats.at("moves") == two.stats.at("moves"));
    CHECK(one.stats.at("windows") == two.stats.at("windows"));
  }
}

TEST_CASE("lns stopped by its time limit returns a complete, valid plan", "[lns][termination]") {
  const Instance in = test::generatedRoomWith(LayoutKind::Cluttered, 80, 1, 4, 0, 18);
  const Plan greedy = test::solveValidated(in, {.planner = "greedy", .robots = 6});
  // The start from a file (re-timed in milliseconds, so that no start planner races the clock),
  // then a 16-object pair window with all the time it wants: no A* of that size ends within the
  // limit, so the clock stops the search whatever the machine's speed.
  const test::TempDir dir;
  const std::string file = (dir.path / "start.json").string();
  savePlan(greedy, file);
  const nlohmann::json options = {{"start_plan", file}, {"window", 16}, {"windows", "pair"}, {"window_time", 600}};
  const Plan p = test::solveValidated(in, {.planner = "lns", .robots = 6, .time_s = 5, .options = options});
  INFO(p.stats.dump());
  CHECK(p.status == PlanStatus::Timeout);
  CHECK(p.stats.at("stopped_by") == "time");
  CHECK(p.trips.size() == static_cast<std::size_t>(in.size()));
  CHECK(test::noWorse(p.makespan, greedy.makespan));
}

TEST_CASE("lns plans rooms with 2 to 4 exits and with static obstacles", "[lns][exits][obstacles]") {
  const std::vector<Instance> rooms = {test::generatedRoomWith(LayoutKind::Scattered, 16, 4, 2),
                                       test::generatedRoomWith(LayoutKind::Cluttered, 16, 5, 3, 0, 12),
                                       test::generatedRoomWith(LayoutKind::Cluttered, 18, 6, 4, 0, 14),
                                       test::generatedRoomWith(LayoutKind::Cluttered, 14, 2, 1, 4),
                                       test::generatedRoomWith(LayoutKind::Scattered, 14, 3, 2, 3)};
  for (const Instance& in : rooms) {
    INFO(in.name);
    const Plan greedy = test::solveValidated(in, {.planner = "greedy", .robots = 3});
    for (const char* exits : {"all", "best"}) {
      INFO("window_exits " << exits);
      nlohmann::json options = fewRounds(8);
      options["window_exits"] = exits;
      const Plan lns = test::solveValidated(in, {.planner = "lns", .robots = 3, .options = options});
      requireNoClock(lns);
      CHECK(test::noWorse(lns.makespan, greedy.makespan));
    }
  }
}

TEST_CASE("lns with a window covering the room reaches astar's optimum (k = 1: T1)", "[lns]") {
  const std::vector<Instance> rooms = {test::generatedRoomWith(LayoutKind::Cluttered, 7, 1),
                                       test::generatedRoomWith(LayoutKind::Pile, 7, 2),
                                       test::generatedRoomWith(LayoutKind::Scattered, 6, 3, 2)};
  for (const Instance& in : rooms) {
    for (int k : {1, 2}) {
      INFO(in.name << " k=" << k);
      const Plan astar = test::solveValidated(in, {.planner = "astar", .robots = k});
      REQUIRE(astar.status == PlanStatus::Solved);
      const Plan lns =
          test::solveValidated(in, {.planner = "lns", .robots = k, .options = {{"window", 8}, {"window_time", 600}}});
      REQUIRE(lns.status == PlanStatus::Solved);
      CHECK(lns.stats.at("exact") == true);
      CHECK(lns.makespan == Approx(astar.makespan).epsilon(1e-9));
      CHECK(lns.lower_bound <= lns.makespan);
      if (k == 1 && in.exitCount() == 1) {
        const Plan crp = test::solveValidated(in, {.planner = "crp-dp", .robots = 1});
        CHECK(lns.makespan == Approx(crp.makespan).epsilon(1e-8));
      }
    }
  }
}

TEST_CASE("lns starts from a plan file; a file that does not fit is an input error", "[lns]") {
  const Instance in = test::generatedRoomWith(LayoutKind::Cluttered, 12, 4, 2);
  const Plan greedy = test::solveValidated(in, {.planner = "greedy", .robots = 3});
  const test::TempDir dir;
  const std::string file = (dir.path / "start.json").string();
  savePlan(greedy, file);
  nlohmann::json options = fewRounds(6);
  options["start_plan"] = file;
  const Plan lns = test::solveValidated(in, {.planner = "lns", .robots = 3, .options = options});
  requireNoClock(lns);
  CHECK(lns.stats.at("start") == "file");
  CHECK(test::noWorse(lns.makespan, greedy.makespan));

  SolveSettings st;
  st.planner = "lns";
  st.t1_time_share = 0;
  st.request.options = options;
  st.request.robots = 2;  // the file is for 3
  CHECK_THROWS_WITH(solveInstance(in, st), Catch::Contains("robots: the plan is for 3"));
  Plan partial = greedy;
  partial.trips.pop_back();
  savePlan(partial, file);
  st.request.robots = 3;
  CHECK_THROWS_WITH(solveInstance(in, st), Catch::Contains("is never removed"));
}

TEST_CASE("lns options: unknown window kinds and start planners are input errors", "[lns]") {
  CHECK_THROWS_WITH(checkPlannerOptions("lns", {{"windows", "robot,ring"}}),
                    Catch::Contains("unknown window kind 'ring'"));
  CHECK_THROWS_WITH(checkPlannerOptions("lns", {{"windows", "pair,pair"}}), Catch::Contains("named twice"));
  CHECK_THROWS_WITH(checkPlannerOptions("lns", {{"start", "lns"}}), Catch::Contains("cannot start from itself"));
  CHECK_THROWS_WITH(checkPlannerOptions("lns", {{"start", "nope"}}), Catch::Contains("unknown planner 'nope'"));
  CHECK_THROWS_WITH(checkPlannerOptions("lns", {{"window", 17}}), Catch::Contains("--option window"));
  CHECK_NOTHROW(checkPlannerOptions("lns", {{"windows", "region"}, {"start", "mcts"}, {"window", 12}}));
}
