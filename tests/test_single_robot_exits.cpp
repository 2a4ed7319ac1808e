// The several-exit T1 (heuristics/SingleRobotExits.cpp; MODEL.md "Reachable": trips go out from
// the exit the robot is at and come back by a shortest path to the exit of their choice) against
// references that share none of its machinery: brute force over every removal order and every
// sequence of return exits on small rooms, and a plain memoised DP over (set, exit) on rooms
// large enough for the dense DP's cost tables and their widening to be in use (n > 12).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <unordered_map>

#include "heuristics/SingleRobotOptimum.hpp"
#include "instances/generator/InstanceGenerator.hpp"
#include "tests/support/GeneratedRooms.hpp"
#include "tests/support/SampleSize.hpp"

using namespace mrcr;

namespace {

// One trip's cost as MODEL.md's several-exit T1 counts it; +inf when o or the exit b is not
// reachable.
double tripCost(MotionCostCache& cache, int o, const ObjectSet& present, int from, int to) {
  const Instance& in = cache.instance();
  const MotionResult& out = cache.query(o, present, from);
  if (!out.reachable) return INFINITY;
  const MotionResult& back = cache.queryReturn(out, o, present.without(o), to);
  if (!back.reachable) return INFINITY;
  return (out.length + back.length) / in.robot.max_speed + in.robot.pick_time + in.robot.drop_time;
}

// The least total over every order and every sequence of return exits (robot starts at exit 0).
double bruteForceExitsT1(MotionCostCache& cache) {
  const Instance& in = cache.instance();
  const int n = in.size(), exits = in.exitCount();
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  int sequences = 1;
  for (int i = 0; i < n; ++i) sequences *= exits;
  double best = INFINITY;
  do {
    for (int code = 0; code < sequences; ++code) {
      ObjectSet s = ObjectSet::firstN(n);
      double total = 0;
      int at = 0;
      for (int i = 0, c = code; i < n && std::isfinite(total); ++i, c /= exits) {
        total += tripCost(cache, order[i], s, at, c % exits);
        s.reset(order[i]);
        at = c % exits;
      }
      best = std::min(best, total);
    }
  } while (std::next_permutation(order.begin(), order.end()));
  return best;
}

// T(R, a) by recursion with a hash-map memo, every cost asked of the cache.
double memoisedExitsT1(MotionCostCache& cache, std::uint64_t r, int a,
                       std::unordered_map<std::uint64_t, double>& memo) {
  if (r == 0) return 0;
  const int exits = cache.instance().exitCount();
  const std::uint64_t key = r * static_cast<std::uint64_t>(exits) + static_cast<std::uint64_t>(a);
  if (auto it = memo.find(key); it != memo.end()) return it->second;
  double best = INFINITY;
  for (std::uint64_t bits = r; bits; bits &= bits - 1) {
    const int o = std::countr_zero(bits);
    for (int b = 0; b < exits; ++b) {
      const double c = tripCost(cache, o, ObjectSet::fromMask(r), a, b);
      if (std::isfinite(c)) best = std::min(best, c + memoisedExitsT1(cache, r & ~(std::uint64_t{1} << o), b, memo));
    }
  }
  memo.emplace(key, best);
  return best;
}

// The DP's order and exits reproduce its T1 through the same costs, trip by trip.
void checkSolutionAchievesT1(MotionCostCache& cache, const SingleRobotSolution& s) {
  const int n = cache.instance().size();
  REQUIRE(s.order.size() == static_cast<std::size_t>(n));
  REQUIRE(s.exits.size() == s.order.size());
  ObjectSet present = ObjectSet::firstN(n);
  double total = 0;
  int at = 0;
  for (std::size_t i = 0; i < s.order.size(); ++i) {
    total += tripCost(cache, s.order[i], present, at, s.exits[i]);
    present.reset(s.order[i]);
    at = s.exits[i];
  }
  CHECK(total == Approx(s.t1).epsilon(1e-12));
}

}  // namespace

TEST_CASE("several-exit T1 equals brute force over orders and return exits", "[t1][exits]") {
  // Seeds 1..3 (under sanitizers seed 1: tests/support/SampleSize.hpp).
  const auto seeds = static_cast<std::uint64_t>(mrcr::test::sampleSize(3, 1));
  for (const LayoutKind kind : {LayoutKind::Scattered, LayoutKind::Cluttered, LayoutKind::Pile})
    for (std::uint64_t seed = 1; seed <= seeds; ++seed)
      for (int exits : {2, 3}) {
        const Instance in = test::generatedRoomWithExits(kind, exits == 2 ? 6 : 5, seed, exits);
        INFO(in.name);
        MotionOracle oracle(in);
        MotionCostCache cache(oracle);
        const T1Outcome out = solveSingleRobot(cache, Termination(Limits{}));
        REQUIRE(out.solution);
        CHECK(out.solution->t1 == Approx(bruteForceExitsT1(cache)).epsilon(1e-12));
        checkSolutionAchievesT1(cache, *out.solution);
      }
}

TEST_CASE("several-exit T1 equals a memoised DP where its cost tables are in use", "[t1][exits][parallel]") {
  for (const LayoutKind kind : {LayoutKind::Scattered, LayoutKind::Cluttered}) {
    const Instance in = test::generatedRoomWithExits(kind, 14, 2, 2);
    INFO(in.name);
    MotionOracle oracle(in);
    MotionCostCache cache(oracle);
    Limits threads;
    threads.threads = 2;
    const T1Outcome out = solveSingleRobot(cache, Termination(threads));
    REQUIRE(out.solution);
    // Both fills are compared: the scattered room reaches nearly every set, so the DP goes over
    // to the dense fill (every state); the cluttered one evaluates only the states it reaches.
    if (kind == LayoutKind::Scattered)
      CHECK(out.solution->states == (std::uint64_t{1} << 14) * 2);
    else
      CHECK(out.solution->states < (std::uint64_t{1} << 14) * 2);
    std::unordered_map<std::uint64_t, double> memo;
    CHECK(out.solution->t1 == Approx(memoisedExitsT1(cache, (std::uint64_t{1} << 14) - 1, 0, memo)).epsilon(1e-12));
    checkSolutionAchievesT1(cache, *out.solution);
    // In the scattered room both exits serve, so the exit state is tested (the cluttered room's
    // pile lies in front of exit 0, and its optimum always comes back there).
    if (kind == LayoutKind::Scattered)
      CHECK(std::set<int>(out.solution->exits.begin(), out.solution->exits.end()).size() == 2);
  }
}

TEST_CASE("several-exit T1's bound pruning keeps the optimum of the unpruned DP", "[t1][exits]") {
  // Cluttered rooms, where the rounds of the bounded fill can start below T1 and must fail
  // before one succeeds, with 2 and 3 exits.
  int pruned = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed)
    for (const int exits : {2, 3}) {
      const Instance in = test::generatedRoomWithExits(LayoutKind::Cluttered, 12, seed, exits);
      INFO(in.name);
      MotionOracle oracle(in);
      MotionCostCache cache(oracle);
      const T1Outcome out = solveSingleRobot(cache, Termination(Limits{}));
      REQUIRE(out.solution);
      std::unordered_map<std::uint64_t, double> memo;
      const double unpruned = memoisedExitsT1(cache, (std::uint64_t{1} << 12) - 1, 0, memo);
      CHECK(out.solution->t1 == Approx(unpruned).epsilon(1e-12));
      // The memo holds every state reachable from (all, 0) but the E empty ones; the dense fill
      // (taken where the bounded one still reaches a quarter of the sets) counts every state.
      const std::uint64_t dense = (std::uint64_t{1} << 12) * exits;
      CHECK((out.solution->states <= memo.size() + exits || out.solution->states == dense));
      pruned += out.solution->states < memo.size();
      checkSolutionAchievesT1(cache, *out.solution);
    }
  CHECK(pruned >= 4);
}

TEST_CASE("several-exit T1 refuses beyond its table and honours its limits", "[t1][exits]") {
  CHECK(maxObjectsSeveralExits(2) == 26);
  CHECK(maxObjectsSeveralExits(4) == 25);
  const Instance in = test::generatedRoomWithExits(LayoutKind::Cluttered, 14, 1, 2);
  MotionOracle oracle(in);
  MotionCostCache cache(oracle);
  Limits none;
  none.time_s = 0;
  CHECK(solveSingleRobot(cache, Termination(none)).status == T1Status::Timeout);
  Limits tiny;
  tiny.memory_mb = 0.1;  // the table alone is 2^14 x 2 doubles, 256 KiB
  const T1Outcome small = solveSingleRobot(cache, Termination(tiny));
  CHECK(small.status == T1Status::OutOfMemory);
  CHECK_FALSE(small.solution);
}
