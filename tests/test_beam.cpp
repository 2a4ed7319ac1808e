// The beam planner (engine/planners/Beam.cpp): valid plans, never shorter than astar's proved
// optimum (both search the same decision graph), equal to it when the beam holds every state of
// each layer, and a plan at width 1 (a dive along the least f).
#include <catch2/catch.hpp>

#include <vector>

#include "tests/support/GeneratedRooms.hpp"
#include "tests/support/RandomRooms.hpp"
#include "tests/support/SolveHelpers.hpp"

using namespace mrcr;

namespace {

struct Room {
  Instance instance;
  int robots;
  bool lookahead;
};

std::vector<Room> rooms() {
  return {
      {test::generatedRoom(LayoutKind::Pile, 8, 1), 2, true},
      {test::generatedRoom(LayoutKind::Cluttered, 9, 2), 2, false},
      {test::generatedRoom(LayoutKind::Scattered, 8, 3, ExitWidth::Wide), 3, true},
      {test::generatedRoomWith(LayoutKind::Scattered, 7, 4, 2), 2, true},  // two exits
      {test::randomRoom(6, 21), 2, true},
  };
}

}  // namespace

TEST_CASE("beam: valid plans, never below astar's optimum, equal to it with a beam of every state", "[beam]") {
  for (const auto& room : rooms()) {
    INFO(room.instance.name << " k " << room.robots << " lookahead " << room.lookahead);
    const test::SolveCall base{.planner = "astar", .robots = room.robots, .lookahead = room.lookahead};
    const Plan optimum = test::solveValidated(room.instance, base);
    REQUIRE(optimum.status == PlanStatus::Solved);
    for (const long long width : {1LL, 20LL, 1'000'000LL}) {
      INFO("width " << width);
      test::SolveCall call = base;
      call.planner = "beam";
      call.options = {{"width", width}};
      const Plan beam = test::solveValidated(room.instance, call);
      REQUIRE(beam.status == PlanStatus::Solved);
      CHECK(test::noWorse(optimum.makespan, beam.makespan));
      CHECK(beam.stats.at("layers").get<int>() >= 1);
      // A beam wider than any layer prunes only by f >= the best goal's makespan, which the
      // admissible f allows: it is an exhaustive search.
      if (width == 1'000'000) CHECK(test::noWorse(beam.makespan, optimum.makespan));
    }
  }
}

TEST_CASE("beam: a heuristic that ranks by the makespan so far still plans every object", "[beam]") {
  const Instance in = test::generatedRoom(LayoutKind::Cluttered, 8, 5);
  const Plan blind = test::solveValidated(in, {.planner = "beam", .options = {{"heuristic", "blind"}, {"width", 3}}});
  REQUIRE(blind.status == PlanStatus::Solved);
  CHECK(blind.trips.size() == in.objects.size());
}

TEST_CASE("beam: the same plan on one, two and three threads", "[beam][parallel]") {
  // The layer's children are made on every thread and pruned in the serial order after, so the
  // beam keeps the same states, and reaches the same goal, whatever the thread count.
  for (const auto& room : rooms()) {
    INFO(room.instance.name << " k " << room.robots << " lookahead " << room.lookahead);
    const test::SolveCall one{.planner = "beam",
                              .robots = room.robots,
                              .lookahead = room.lookahead,
                              .threads = 1,
                              .options = {{"width", 20}}};
    const Plan serial = test::solveValidated(room.instance, one);
    REQUIRE(serial.status == PlanStatus::Solved);
    for (const int threads : {2, 3}) {
      INFO("threads " << threads);
      test::SolveCall call = one;
      call.threads = threads;
      const Plan parallel = test::solveValidated(room.instance, call);
      REQUIRE(parallel.status == PlanStatus::Solved);
      CHECK(parallel.makespan == serial.makespan);
      CHECK(parallel.stats.at("generated") == serial.stats.at("generated"));
      CHECK(parallel.stats.at("kept") == serial.stats.at("kept"));
      REQUIRE(parallel.trips.size() == serial.trips.size());
      for (std::size_t i = 0; i < serial.trips.size(); ++i) CHECK(parallel.trips[i].object == serial.trips[i].object);
    }
  }
}
