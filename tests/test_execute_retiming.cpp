// mrcr execute's last resort (SeparatedFallback.hpp; MODEL.md "Robot-robot separation"): when a
// stall outlives the stall resolver and the completion fallback, the plan is re-timed with the
// separated timing and followed, so every execution completes as a valid separated plan. The
// rooms are the two that failed on the paper's Fig. 8 and Fig. 9 grids and crowded narrow-exit
// rooms with k = 10 and 20 robots.
#include <catch2/catch.hpp>

#include <string>

#include "engine/plan/PlanJson.hpp"
#include "instances/generator/InstanceGenerator.hpp"
#include "instances/io/InstanceIO.hpp"
#include "tests/support/ExecuteHelpers.hpp"
#include "tests/support/GeneratedRooms.hpp"
#include "tests/support/SampleSize.hpp"
#include "tests/support/SolveHelpers.hpp"

using namespace mrcr;
using namespace mrcr::test;

namespace {

Plan solved(const Instance& in, const char* planner, int robots) {
  SolveCall call;
  call.planner = planner;
  call.robots = robots;
  return solveValidated(in, call);
}

// A re-timed execution names the stall that triggered it: robots inside, a place, a time.
void checkRetimingRecord(const Plan& e) {
  const auto& x = e.stats.at("execution");
  const std::string resolution = x.at("resolution");
  CHECK((resolution == "reactive" || resolution == "separated re-timing"));
  if (resolution != "separated re-timing") return;
  const auto& r = x.at("separated_retiming");
  CHECK_FALSE(r.at("robots").empty());
  CHECK(r.at("place").size() == 2);
  CHECK(r.at("abandoned_at").get<double>() >= r.at("stall_time").get<double>());
  CHECK(r.at("reason").get<std::string>().find("robot") != std::string::npos);
  CHECK(x.at("executed_makespan").get<double>() == r.at("separation").at("separated_makespan").get<double>());
}

}  // namespace

// Fig. 8 grid, cluttered n = 11, seed 5, greedy, k = 2: both robots wait by the narrow exit, each
// for the other (one for its grasp point, the other for the object the first is to lift).
TEST_CASE("execute: the Fig. 8 room where two robots wait for each other by the exit completes", "[execute]") {
  const Instance in = test::generatedRoom(LayoutKind::Cluttered, 11, 5, ExitWidth::Narrow);
  const Plan e = executeValidated(in, solved(in, "greedy", 2));
  checkRetimingRecord(e);
}

// Fig. 9 grid, scattered n = 25, seed 3, wide exit, MCTS, k = 5: four robots cycled around the
// home until the simulated-time bound.
TEST_CASE("execute: the Fig. 9 room where four robots cycle around the home completes", "[execute]") {
  const Instance in = loadInstance(std::string(MRCR_SOURCE_DIR) + "/instances/paper/scattered-n25-s3-wide.json");
  const Plan e = executeValidated(in, solved(in, "mcts", 5));
  checkRetimingRecord(e);
}

TEST_CASE("execute: crowded narrow-exit rooms with k = 10 and 20 complete, >= 2r apart", "[execute]") {
  // Seeds 1 and 2 (under sanitizers seed 1: tests/support/SampleSize.hpp).
  const auto seeds = static_cast<std::uint64_t>(mrcr::test::sampleSize(2, 1));
  for (const LayoutKind kind : {LayoutKind::Scattered, LayoutKind::Cluttered})
    for (std::uint64_t seed = 1; seed <= seeds; ++seed)
      for (const int k : {10, 20}) {
        const Instance in = test::generatedRoom(kind, 25, seed, ExitWidth::Narrow);
        INFO("seed " << seed << " k " << k);
        const Plan e = executeValidated(in, solved(in, "greedy", k));
        checkRetimingRecord(e);
      }
}

TEST_CASE("execute: the last resort follows the separated timing and records its trigger", "[execute]") {
  // A time bound of 1 s abandons the reactive run early, on any plan.
  const Instance in = test::generatedRoom(LayoutKind::Scattered, 10, 1, ExitWidth::Narrow);
  const Plan plan = solved(in, "greedy", 3);
  ExecutionOptions options = quietExecution();
  options.max_time_factor = 0;
  options.max_time_extra = 1;
  const Plan e = executeValidated(in, plan, options);
  const auto& x = e.stats.at("execution");
  REQUIRE(x.at("resolution") == "separated re-timing");
  checkRetimingRecord(e);
  CHECK(x.at("separated_retiming").at("reason").get<std::string>().find("execution did not complete by t = 1.") == 0);
  CHECK_FALSE(x.at("separated_retiming").at("separation").contains("retime_wall_s"));  // --no-wall-time
  // Same input and seed, same bytes, through the last resort too.
  CHECK(planToJson(e).dump() == planToJson(executeValidated(in, plan, options)).dump());
}
