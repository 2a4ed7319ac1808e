// Separated planning (MODEL.md "Robot-robot separation"; engine/timing/SeparationBooking.hpp):
// the closed-form closest approach against brute force, hand-made rooms where the unseparated
// trips collide, and every planner on random rooms: each separated plan passes the independent
// validator with robots inside at least 2 r apart, and keeps the planner's objects, robots and
// exits in the same order.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "engine/motion/MotionOracle.hpp"
#include "engine/timing/ClosestApproach.hpp"
#include "engine/timing/SeparatedReplay.hpp"
#include "tests/support/RandomRooms.hpp"
#include "tests/support/Rooms.hpp"
#include "tests/support/SampleSize.hpp"
#include "tests/support/SolveHelpers.hpp"
#include "tools/validate/Validator.hpp"

using namespace mrcr;

namespace {

// A corridor of two long boxes (x = 4.3 and 5.7, y 1..9) whose free width for centres is 0.6 m:
// two robots cannot pass each other in it. A near object at y = 4 and a far one at y = 8 stand
// in it; the far one is reached through the near one's place (lookahead) or around the walls.
// Indices: 0, 1 the walls, 2 near, 3 far.
Instance corridorRoom() {
  Instance in = test::emptyRoom();
  in.name = "corridor";
  test::addBox(in, 4.3, 5.0, 8.0, 0.2, M_PI / 2);
  test::addBox(in, 5.7, 5.0, 8.0, 0.2, M_PI / 2);
  test::addBox(in, 5.0, 4.0, 0.3, 0.2);
  test::addBox(in, 5.0, 8.0, 0.3, 0.2);
  return in;
}

Plan planOf(const Instance& in, std::vector<Trip> trips, int robots, bool separated) {
  Plan plan;
  plan.instance = in.name;
  plan.robots = robots;
  plan.planner = "test";
  plan.separated = separated;
  for (const Trip& t : trips) plan.makespan = std::max(plan.makespan, t.drop_end);
  plan.trips = std::move(trips);
  return plan;
}

// Brute force: the smallest distance of p started at s and q, sampled finely.
double sampledDistance(const TimedSegment& p, double s, const TimedSegment& q) {
  const double lo = std::max(p.t0 + s, q.t0), hi = std::min(p.t1 + s, q.t1);
  if (lo > hi) return INFINITY;
  double best = INFINITY;
  for (int i = 0; i <= 2000; ++i) {
    const double t = lo + (hi - lo) * i / 2000.0;
    best = std::min(best, (p.at(t - s) - q.at(t)).norm());
  }
  return best;
}

void requireSeparatedValid(const Instance& in, const Plan& plan) {
  REQUIRE(plan.separated);
  const ValidationReport report = validatePlan(in, plan);
  if (!report.valid()) FAIL("invalid separated plan: " << describe(report.violations.front()));
  if (report.closest_robots) CHECK(report.closest_robots->distance >= 2 * in.robot.radius);
}

}  // namespace

TEST_CASE("closest approach and conflicting starts agree with brute force", "[separation]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(0, 3), time(0, 4);
  const double d = 0.6;
  int conflicts = 0;
  // Under sanitizers the first 75 trials (tests/support/SampleSize.hpp).
  const int trials = mrcr::test::sampleSize(300, 75);
  for (int trial = 0; trial < trials; ++trial) {
    const double pt0 = time(rng), qt0 = time(rng);
    const TimedSegment p{{pos(rng), pos(rng)}, {pos(rng), pos(rng)}, pt0, pt0 + time(rng)};
    const TimedSegment q{{pos(rng), pos(rng)}, {pos(rng), pos(rng)}, qt0, qt0 + time(rng)};
    CHECK(closestApproach(p, q) <= sampledDistance(p, 0, q) + 1e-12);
    CHECK(closestApproach(p, q) >= sampledDistance(p, 0, q) - 1e-3);
    const auto starts = conflictingStarts(p, q, d);
    for (double s = -6; s <= 6; s += 0.05) {
      const double dist = sampledDistance(p, s, q);
      const bool inside = starts && s >= starts->lo && s <= starts->hi;
      // Sampling overestimates a distance by at most speed * step; away from the boundary the
      // two must agree.
      if (dist < d - 1e-2) CHECK(inside);
      if (inside && s > starts->lo + 1e-3 && s < starts->hi - 1e-3) CHECK(dist < d + 1e-2);
      conflicts += inside;
    }
  }
  CHECK(conflicts > 0);
}

TEST_CASE("a standing robot is blocked exactly while a passer-by is within d", "[separation]") {
  const TimedSegment q{{0, 0}, {4, 0}, 10, 14};  // 1 m/s along the x axis
  const auto block = closerThan(Vec2(2, 0.3), q, 0.5);
  REQUIRE(block);
  CHECK(block->lo == Approx(12 - 0.4));
  CHECK(block->hi == Approx(12 + 0.4));
  CHECK_FALSE(closerThan(Vec2(2, 0.6), q, 0.5));
}

TEST_CASE("robots entering together and meeting head-on in a corridor are separated", "[separation]") {
  const Instance in = corridorRoom();
  MotionOracle oracle(in);
  MotionCostCache cache(oracle);
  const TimingModel model(cache, true);
  // Robot 0 takes the near object, robot 1 the far one behind it: both leave home at t = 0, and
  // robot 1 waits at the near object's place while robot 0 picks there and comes back. Then the
  // walls go.
  const std::vector<Assignment> order{{2, 0}, {3, 1}, {0, 0}, {1, 1}};
  const auto plain = replay(model, 2, order);
  REQUIRE(plain);
  const ValidationReport unseparated = validatePlan(in, planOf(in, plain->trips, 2, false));
  if (!unseparated.valid()) FAIL("invalid unseparated plan: " << describe(unseparated.violations.front()));
  REQUIRE(unseparated.closest_robots);
  CHECK(unseparated.closest_robots->distance < 2 * in.robot.radius);
  CHECK(plain->trips[0].path.front().t == 0);
  CHECK(plain->trips[1].path.front().t == 0);

  std::string why;
  const auto sep = separateTrips(cache, true, 2, plain->trips, why);
  REQUIRE(sep);
  const Plan plan = planOf(in, sep->trips, 2, true);
  requireSeparatedValid(in, plan);
  REQUIRE(validatePlan(in, plan).closest_robots);
  CHECK(sep->makespan > plain->makespan);
  CHECK(sep->stats["unseparated_makespan"].get<double>() == Approx(plain->makespan));
  CHECK(sep->stats["waits"].get<int>() >= 1);
  // Same geometry: the separated trips visit the same grasp points.
  for (std::size_t i = 0; i < order.size(); ++i) {
    CHECK(sep->trips[i].grasp == plain->trips[i].grasp);
    CHECK(sep->trips[i].robot == plain->trips[i].robot);
    CHECK(sep->trips[i].object == plain->trips[i].object);
  }
}

TEST_CASE("every planner writes valid separated plans in the corridor", "[separation]") {
  const Instance in = corridorRoom();
  for (const char* planner : {"greedy", "crp-dp", "dp", "dp-pareto", "astar", "mcts"})
    for (int k : {2, 3}) {
      test::SolveCall call;
      call.planner = planner;
      call.robots = k;
      call.separation = true;
      INFO(planner << " k=" << k);
      requireSeparatedValid(in, test::solveValidated(in, call));
    }
}

TEST_CASE("separation keeps every planner's sequence and makes its plan valid on random rooms", "[separation]") {
  for (std::uint64_t seed : {1, 2, 3})
    for (int k = 2; k <= 5; ++k)
      for (const char* planner : {"greedy", "crp-dp", "dp", "dp-pareto", "astar", "mcts"}) {
        const bool exact = std::string(planner) == "astar";
        const Instance in = test::randomRoom(exact ? 5 : 8, seed * 10 + k);
        INFO(planner << " k=" << k << " on " << in.name);
        test::SolveCall call;
        call.planner = planner;
        call.robots = k;
        call.lookahead = seed != 2;  // both timing rules
        const Plan plain = test::solveValidated(in, call);
        call.separation = true;
        const Plan sep = test::solveValidated(in, call);
        requireSeparatedValid(in, sep);
        REQUIRE(sep.trips.size() == plain.trips.size());
        for (std::size_t i = 0; i < sep.trips.size(); ++i) {
          CHECK(sep.trips[i].object == plain.trips[i].object);
          CHECK(sep.trips[i].robot == plain.trips[i].robot);
          CHECK(sep.trips[i].exit == plain.trips[i].exit);
        }
        const auto& stats = sep.stats.at("separation");
        // The planner's trips are the timing model's replay of its sequence.
        CHECK(stats.at("unseparated_makespan").get<double>() == Approx(plain.makespan));
      }
}

TEST_CASE("a crowd that must queue at one narrow exit is separated without failing", "[separation]") {
  const Instance in = test::randomRoom(30, 5);
  test::SolveCall call;
  call.robots = 10;
  call.separation = true;
  const Plan plan = test::solveValidated(in, call);
  requireSeparatedValid(in, plan);
  CHECK(plan.trips.size() == 30);
}
