// The exact single-robot optimum T1 (heuristics/SingleRobotOptimum) against brute force over
// every removal order on small rooms, cluttered ones included so that blocking matters.
#include <catch2/catch.hpp>

#include <algorithm>
#include <numeric>

#include "heuristics/SingleRobotOptimum.hpp"
#include "tests/support/RandomRooms.hpp"

using namespace mrcr;

namespace {

// min over all orders of the sum of 2 d(o, S)/v + pick + drop (MODEL.md "Reachable").
double bruteForceT1(MotionCostCache& cache) {
  const Instance& in = cache.instance();
  std::vector<int> order(in.size());
  std::iota(order.begin(), order.end(), 0);
  double best = INFINITY;
  do {
    ObjectSet s = ObjectSet::firstN(in.size());
    double total = 0;
    for (int o : order) {
      const MotionResult& m = cache.query(o, s);
      if (!m.reachable) {
        total = INFINITY;
        break;
      }
      total += 2 * m.length / in.robot.max_speed + in.robot.pick_time + in.robot.drop_time;
      s.reset(o);
    }
    best = std::min(best, total);
  } while (std::next_permutation(order.begin(), order.end()));
  return best;
}

void checkAgainstBruteForce(const Instance& in) {
  MotionOracle oracle(in);
  MotionCostCache cache(oracle);
  const Termination term(Limits{});
  const T1Outcome out = solveSingleRobot(cache, term);
  REQUIRE(out.solution);
  const double brute = bruteForceT1(cache);
  CHECK(out.solution->t1 == Approx(brute).epsilon(1e-9));
  // The order it returns achieves it.
  ObjectSet s = ObjectSet::firstN(in.size());
  double total = 0;
  REQUIRE(out.solution->order.size() == static_cast<std::size_t>(in.size()));
  for (int o : out.solution->order) {
    const MotionResult& m = cache.query(o, s);
    REQUIRE(m.reachable);
    total += 2 * m.length / in.robot.max_speed + in.robot.pick_time + in.robot.drop_time;
    s.reset(o);
  }
  CHECK(total == Approx(out.solution->t1).epsilon(1e-9));
}

}  // namespace

TEST_CASE("T1 equals brute force on the pocket", "[t1]") { checkAgainstBruteForce(test::pocketRoom()); }

TEST_CASE("T1 equals brute force on random rooms", "[t1]") {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    INFO("scattered seed " << seed);
    checkAgainstBruteForce(test::randomRoom(6, seed));
  }
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    INFO("cluttered seed " << seed);  // a 3 x 3 m patch in front of the exit: real blocking
    checkAgainstBruteForce(test::randomRoom(7, seed, 0.02, 3.5, 1.0, 6.5, 4.0));
  }
}

TEST_CASE("T1 honours its time limit", "[t1]") {
  const Instance in = test::randomRoom(12, 9, 0.02, 3.0, 1.0, 7.0, 4.5);
  MotionOracle oracle(in);
  MotionCostCache cache(oracle);
  Limits l;
  l.time_s = 0;
  const T1Outcome out = solveSingleRobot(cache, Termination(l));
  CHECK(out.status == T1Status::Timeout);
  CHECK_FALSE(out.solution.has_value());
}
