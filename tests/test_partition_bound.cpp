// The two-robot partition bound (heuristics/PartitionBound): equal to the least
// split value over every split, by brute force, for both of its algorithms (every split up to 6
// objects, meet in the middle above), and never above the makespan of a plan.
#include <catch2/catch.hpp>

#include <cmath>

#include "heuristics/PartitionBound.hpp"
#include "tests/support/RandomRooms.hpp"

using namespace mrcr;

namespace {

// The header's formula over every split, directly.
double bruteForce(const TripTimeBounds& b, const DecisionState& s) {
  std::vector<double> p;
  s.unassigned.forEach([&](int o) { p.push_back(b.minimalTrip(o)); });
  const int m = static_cast<int>(p.size());
  const double drop = b.exitCapacity() == 1 ? b.dropTime() : 0.0;
  double best = INFINITY;
  for (std::uint32_t a = 0; a < (1u << m); ++a) {
    double x = s.release[0], y = s.release[1];
    for (int i = 0; i < m; ++i) ((a >> i) & 1u ? x : y) += p[i];
    const bool oneSided = a == 0 || a == (1u << m) - 1;
    best = std::min(best, oneSided ? std::max(x, y) : std::max({x, y, std::min(x, y) + drop}));
  }
  return std::max(b.remaining(s), best);
}

}  // namespace

TEST_CASE("partition bound: the least split value, enumerated and met in the middle", "[astar][heuristic]") {
  for (const int n : {7, 16}) {
    Instance in = test::randomRoom(n, 40 + n);
    for (const int capacity : {1, 2}) {
      in.exits[0].capacity = capacity;
      MotionOracle oracle(in);
      MotionCostCache cache(oracle);
      const TripTimeBounds bounds(cache);
      const PartitionBound partition(bounds);
      for (const double ra : {0.0, 3.7, 41.0}) {
        DecisionState s = DecisionState::initial(2, n);
        s.release = {ra, 12.25};
        s.makespan = 12.25;
        s.unassigned.reset(n / 2);  // one object already gone
        INFO("n " << n << " capacity " << capacity << " r_a " << ra);
        const double exact = bruteForce(bounds, s);
        CHECK(partition(s) <= exact);
        CHECK(partition(s) == Approx(exact).epsilon(1e-9));
        CHECK(partition(s) >= bounds.remaining(s));
        // The early-stopping form A* uses: max(floor, the bound) for floors below, at and above it.
        for (const double floor :
             {bounds.remaining(s), std::max(bounds.remaining(s), exact - 1.0), exact, exact + 0.5, exact * (1 + 1e-12)})
          CHECK(partition.atLeast(s, floor) == std::max(floor, partition(s)));
      }
    }
  }
}

TEST_CASE("partition bound: remaining objects split by group, lopsided or not", "[astar][heuristic]") {
  // 24 objects: 12 of even index (one group), 12 of odd. Left: 11 even and 2 odd (groups of 11
  // and 2, the short side binary-searched), then all 12 even and 2 odd (a group above its limit:
  // halves by index).
  const int n = 24;
  const Instance in = test::randomRoom(n, 77);
  MotionOracle oracle(in);
  MotionCostCache cache(oracle);
  const TripTimeBounds bounds(cache);
  const PartitionBound partition(bounds);
  for (const int evens : {11, 12}) {
    DecisionState s = DecisionState::initial(2, n);
    s.unassigned = ObjectSet{};
    for (int o = 0; o < 2 * evens; o += 2) s.unassigned.set(o);
    s.unassigned.set(5);
    s.unassigned.set(9);
    for (const double ra : {0.0, 6.5}) {
      s.release = {ra, 3.0};
      s.makespan = std::max(ra, 3.0);
      INFO("evens " << evens << " r_a " << ra);
      const double exact = bruteForce(bounds, s);
      CHECK(partition(s) <= exact);
      CHECK(partition(s) == Approx(exact).epsilon(1e-9));
      for (const double floor : {bounds.remaining(s), exact - 0.25, exact + 0.5})
        CHECK(partition.atLeast(s, floor) == std::max(floor, partition(s)));
    }
  }
}
