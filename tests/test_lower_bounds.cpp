// Lower bounds (heuristics/LowerBounds): the parallel-machine and exit bounds
// on hand-made cases, and admissibility against brute force over every (object, robot) sequence
// of the timing model on small generated rooms, together with T1 / k (paper Prop. III.1).
#include <catch2/catch.hpp>

#include <algorithm>
#include <numeric>

#include "engine/timing/TimingModel.hpp"
#include "heuristics/LowerBounds.hpp"
#include "heuristics/SingleRobotOptimum.hpp"
#include "instances/generator/InstanceGenerator.hpp"
#include "tests/support/BruteForce.hpp"
#include "tests/support/Rooms.hpp"

using namespace mrcr;

TEST_CASE("parallel-machine and exit bounds on three equal boxes", "[bounds]") {
  // Three boxes at the same distance from home: p = 2d + 10 each.
  Instance in = test::emptyRoom();
  test::addBox(in, 3.0, 4.0, 0.4, 0.2);
  test::addBox(in, 5.0, 4.5, 0.4, 0.2);
  test::addBox(in, 7.0, 4.0, 0.4, 0.2);
  MotionOracle oracle(in);
  MotionCostCache cache(oracle);
  const TripTimeBounds bounds(cache);
  std::vector<double> p = bounds.minimalTrips();
  for (int o = 0; o < 3; ++o) {
    CHECK(p[o] <= 2 * oracle.minimalLength(o) + 10);
    CHECK(p[o] == Approx(2 * oracle.minimalLength(o) + 10).margin(1e-4));
  }
  std::sort(p.begin(), p.end(), std::greater<>());
  // k = 3: one trip each, then three drops of 5 s through a capacity-1 exit: the last drop ends
  // no earlier than the smallest drop start plus 3 * 5.
  const double k3 = bounds.remaining(DecisionState::initial(3, 3));
  CHECK(k3 >= p[0]);
  CHECK(k3 >= p[2] - 5 + 15 - 1e-12);
  // k = 2: two of the three trips share a robot.
  const double k2 = bounds.remaining(DecisionState::initial(2, 3));
  CHECK(k2 >= p[1] + p[2] - 1e-12);
  CHECK(k2 >= (p[0] + p[1] + p[2]) / 2 - 1e-12);
  // The paper's H(s) is weaker.
  CHECK(bounds.paperHeuristic(DecisionState::initial(2, 3)) <= k2);
}

TEST_CASE("lower bounds never exceed the best makespan of the timing model", "[bounds]") {
  for (LayoutKind kind : {LayoutKind::Pile, LayoutKind::Scattered})
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      const Instance in = generateInstance({kind, 5, seed, ExitWidth::Narrow}).instance;
      MotionOracle oracle(in);
      MotionCostCache cache(oracle);
      const TripTimeBounds bounds(cache);
      const T1Outcome t1 = solveSingleRobot(cache, Termination(Limits{}));
      REQUIRE(t1.solution);
      for (int k : {1, 2}) {
        const TimingModel model(cache, true);
        const double best = test::assignmentOptimum(model, k);
        INFO(in.name << " k=" << k << " brute force " << best);
        REQUIRE(std::isfinite(best));
        CHECK(bounds.remaining(DecisionState::initial(k, in.size())) <= best * (1 + 1e-12));
        CHECK(bounds.paperHeuristic(DecisionState::initial(k, in.size())) <= best * (1 + 1e-12));
        CHECK(instanceLowerBound(bounds, k, in.size(), t1.solution->t1) <= best * (1 + 1e-12));
        // One robot: the timing model's best is T1 itself.
        if (k == 1) CHECK(best == Approx(t1.solution->t1).epsilon(1e-9));
      }
    }
}

TEST_CASE("remainingAfterTrip is remaining() of the child the trip makes, to the last bit", "[bounds][astar]") {
  // A* prunes children on remainingAfterTrip before it builds them (heuristics/SearchHeuristic.hpp,
  // afterTrip): it must agree exactly with the bound of the child TimingModel::apply builds, over
  // decision sequences of several depths, robot counts and exits.
  for (const int exits : {1, 2}) {
    GeneratorOptions g{LayoutKind::Scattered, 9, 4, ExitWidth::Narrow};
    g.exits = exits;
    const Instance in = generateInstance(g).instance;
    MotionOracle oracle(in);
    MotionCostCache cache(oracle);
    const TripTimeBounds bounds(cache);
    const TimingModel model(cache, true);
    for (const int k : {2, 3}) {
      DecisionState s = model.initialState(k);
      int compared = 0;
      while (!s.done()) {
        const int robot = s.nextRobot();
        std::optional<TripPlan> next;
        s.unassigned.forEach([&](int o) {
          const auto trip = model.plan(s, robot, o);
          if (!trip) return;
          DecisionState child = s;
          model.apply(child, *trip);
          INFO("exits " << exits << " k " << k << " object " << o);
          CHECK(bounds.remainingAfterTrip(s, robot, o, trip->drop_end) == bounds.remaining(child));
          ++compared;
          if (!next) next = trip;
        });
        REQUIRE(next);
        model.apply(s, *next);
      }
      CHECK(compared >= in.size());
    }
  }
}
