// mrcr execute's ordered use of each exit's home area (HomeZoneOrder.hpp; MODEL.md "Inside and
// outside"): ten robots departing, coming home and setting off again at one narrow exit crowd its
// home without the order, so that the reactive run stalls there until the separated re-timing
// takes over; with the order they take turns and the reactive run completes.
#include <catch2/catch.hpp>

#include <string>

#include "instances/generator/InstanceGenerator.hpp"
#include "tests/support/ExecuteHelpers.hpp"
#include "tests/support/SolveHelpers.hpp"

using namespace mrcr;
using namespace mrcr::test;

TEST_CASE("execute: ten robots at one narrow exit take turns at its home and complete reactively", "[execute]") {
  // Generated scattered rooms, n = 25, narrow exit, greedy with k = 10: seeds 4 and 6 are the two
  // of seeds 1-6 that needed the re-timing before the order.
  for (const std::uint64_t seed : {4, 6}) {
    INFO("seed " << seed);
    const Instance in = generateInstance({LayoutKind::Scattered, 25, seed, ExitWidth::Narrow}).instance;
    SolveCall call;
    call.planner = "greedy";
    call.robots = 10;
    const Plan plan = solveValidated(in, call);
    ExecutionOptions unordered = quietExecution();
    unordered.home_zone_order = false;
    const Plan crowded = executeValidated(in, plan, unordered);
    CHECK(crowded.stats.at("execution").at("resolution") == "separated re-timing");
    const Plan ordered = executeValidated(in, plan);
    CHECK(ordered.stats.at("execution").at("resolution") == "reactive");
    CHECK(ordered.stats.at("execution").at("home_zone_order") == true);
  }
}
