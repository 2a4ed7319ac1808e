// Reachability and d(o, S) of the motion oracle agree with an independent
// implementation (tests/support/ReferenceMotion.hpp: Boost.Geometry buffers, dense goal points,
// plain Dijkstra) on instances this project has not seen: the same reachable sets and lengths
// within 1%, with static obstacles too.
// Known limit, by design: the oracle's obstacles are conservative polygons (6 edges per quarter
// circle, corners up to 2.6 mm beyond r), so a gap whose true width is within about 5 mm of 2 r
// is closed for the oracle but open for the reference (64-gons, 0.4 mm). Then the oracle's path
// is longer or missing, never invalid. Seen on random rooms with arbitrary gaps (randomRoom(17,
// 305, 0.02), object 6: 3.888 m against 3.533 m; 24 edges per quarter give 3.533 m); the rooms
// below have none. `OracleOptions::arc_segments` trades this band against speed (12 edges: band
// 1.3 mm, misses about 3 times slower; bench_motion --arc-segments).
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <tuple>

#include "engine/motion/MotionOracle.hpp"
#include "instances/generator/InstanceGenerator.hpp"
#include "tests/support/RandomRooms.hpp"
#include "tests/support/ReferenceMotion.hpp"
#include "tests/support/SampleSize.hpp"
#include "tests/support/TestInstances.hpp"

using namespace mrcr;

namespace {

struct Tally {
  int reachable = 0, unreachable = 0;
  double worst_relative = 0;
};

// Compares oracle and reference for every object of `present`.
void compareOn(const Instance& inst, const MotionOracle& oracle, const test::ReferenceMotion& reference,
               const ObjectSet& present, Tally& tally) {
  const std::vector<double> expected = reference.distances(present);
  present.forEach([&](int o) {
    const MotionResult m = oracle.compute(o, present);
    const bool reference_reachable = std::isfinite(expected[o]);
    INFO(inst.name << ": object " << o << " with " << present.count() << " present; oracle " << m.length
                   << ", reference " << expected[o]);
    REQUIRE(m.reachable == reference_reachable);
    if (!m.reachable) {
      ++tally.unreachable;
      return;
    }
    ++tally.reachable;
    const double relative = std::abs(m.length - expected[o]) / std::max(expected[o], 1e-9);
    tally.worst_relative = std::max(tally.worst_relative, relative);
    CHECK(relative <= 0.01);
  });
}

}  // namespace

TEST_CASE("the reference keeps clearance r and matches a hand-computed detour", "[motion][reference]") {
  // The detour of test_motion.cpp: home (5, 0.3), a box x in [4, 6], y in [1.9, 2.1] in the way of
  // a target whose lower side is y = 2.9.
  Instance inst = test::emptyInstance();
  test::addObject(inst, {5, 2}, 2.0, 0.2);
  test::addObject(inst, {5, 3}, 4.0, 0.2);
  const test::ReferenceMotion reference(inst);
  CHECK(reference.minimumClearance() >= inst.robot.radius * (1 - 1e-12));
  const double r = inst.robot.radius;
  const Vec2 home = inst.home(), c(6, 1.9);
  const double hc = (home - c).norm();
  const Vec2 from_c = home - c;
  const double arc = -(std::atan2(from_c.y(), from_c.x()) + std::acos(r / hc));
  const double expected = std::sqrt(hc * hc - r * r) + r * arc + (2.9 - (r + inst.robot.reach) - 1.9);
  const double got = reference.distances(ObjectSet::firstN(2))[1];
  CHECK(got >= expected);
  CHECK(got <= expected * 1.001);
  // A target nobody can reach: boxed in on every side against the west wall.
  Instance boxed = test::emptyInstance();
  test::addObject(boxed, {0.5, 5}, 0.4, 0.4);     // 0: target
  test::addObject(boxed, {0.55, 5.5}, 1.1, 0.2);  // 1: north
  test::addObject(boxed, {0.55, 4.5}, 1.1, 0.2);  // 2: south
  test::addObject(boxed, {1.2, 5}, 0.2, 1.2);     // 3: east
  const test::ReferenceMotion walled(boxed);
  const std::vector<double> d = walled.distances(ObjectSet::firstN(4));
  CHECK(std::isinf(d[0]));
  CHECK(std::isfinite(d[3]));
}

TEST_CASE("oracle and independent reference agree on unseen instances", "[motion][reference]") {
  // Seeds far from instances/paper's 1..10, and rooms from two samplers that are not the generator.
  // The first two rooms exposed the oracle's missing free-arc ends (object 17 of n25-s1002 was
  // unreachable, reference 7.068 m) and hidden closest points (object 9 of n15-s1001 at 8.103 m,
  // reference 7.900 m); they stay here as regressions.
  // Under sanitizers the two regression rooms and one room of each other sampler, in the same
  // order (tests/support/SampleSize.hpp).
  const bool small = test::smallSamples();
  std::vector<Instance> rooms = {
      generateInstance({LayoutKind::Pile, 15, 1001, ExitWidth::Narrow}).instance,
      generateInstance({LayoutKind::Pile, 25, 1002, ExitWidth::Wide}).instance,
  };
  if (!small) {
    rooms.push_back(generateInstance({LayoutKind::Pile, 20, 2001, ExitWidth::Narrow}).instance);
    rooms.push_back(generateInstance({LayoutKind::Pile, 12, 2002, ExitWidth::Narrow}).instance);
    rooms.push_back(generateInstance({LayoutKind::Scattered, 20, 1003, ExitWidth::Narrow}).instance);
  }
  rooms.push_back(test::randomRoom(18, 77));
  if (!small) rooms.push_back(test::randomRoom(25, 78, 0.02));
  rooms.push_back(test::randomCluttered(15, 99));
  // Every room with all objects present, then random subsets of it (under sanitizers one subset
  // per room).
  const std::vector<double> keeps = {0.85, 0.7, 0.5};
  const int subsets = test::sampleSize(3, 1);
  std::mt19937_64 rng(2024);
  Tally tally;
  for (const Instance& inst : rooms) {
    const MotionOracle oracle(inst);
    const test::ReferenceMotion reference(inst);
    const ObjectSet all = ObjectSet::firstN(inst.size());
    compareOn(inst, oracle, reference, all, tally);
    for (int s = 0; s < subsets; ++s) {
      std::bernoulli_distribution coin(keeps[s]);
      ObjectSet present;
      for (int i = 0; i < inst.size(); ++i)
        if (coin(rng)) present.set(i);
      compareOn(inst, oracle, reference, present, tally);
    }
  }
  INFO("worst relative difference " << tally.worst_relative);
  CHECK(tally.reachable > test::sampleSize(100, 80));
  CHECK(tally.unreachable > 10);
  WARN("oracle vs reference: " << tally.reachable << " reachable, " << tally.unreachable
                               << " unreachable answers agree; worst length difference " << 100 * tally.worst_relative
                               << "%");
}

TEST_CASE("oracle and reference agree around static obstacles", "[motion][reference][obstacles]") {
  // The reference knows objects only: it gets the obstacles as extra objects (indices n..n+m-1)
  // that stand in every set, which is what the model makes them (MODEL.md "Static obstacles").
  std::vector<Instance> rooms;
  // Under sanitizers the first two rooms, as generated only (tests/support/SampleSize.hpp).
  const std::size_t room_count = static_cast<std::size_t>(test::sampleSize(4, 2));
  for (const auto& [kind, n, seed, m] :
       {std::tuple{LayoutKind::Cluttered, 12, 1001, 4}, std::tuple{LayoutKind::Cluttered, 15, 1002, 6},
        std::tuple{LayoutKind::Scattered, 15, 1003, 5}, std::tuple{LayoutKind::Pile, 12, 1004, 3}}) {
    if (rooms.size() == room_count) break;
    GeneratorOptions g{kind, n, static_cast<std::uint64_t>(seed), ExitWidth::Narrow};
    g.obstacles = m;
    rooms.push_back(generateInstance(g).instance);
  }
  const std::vector<double> keeps = {1.0, 0.7, 0.4};
  const int sets = test::sampleSize(3, 1);
  std::mt19937_64 rng(2026);
  Tally tally;
  for (const Instance& inst : rooms) {
    Instance as_objects = inst;
    ObjectSet obstacles;
    for (const Object& o : inst.obstacles) {
      obstacles.set(as_objects.size());
      as_objects.objects.push_back(o);
      as_objects.objects.back().id = as_objects.size() - 1;
    }
    as_objects.obstacles.clear();
    const MotionOracle oracle(inst);
    const test::ReferenceMotion reference(as_objects);
    for (int s = 0; s < sets; ++s) {
      std::bernoulli_distribution coin(keeps[s]);
      ObjectSet present;
      for (int i = 0; i < inst.size(); ++i)
        if (coin(rng)) present.set(i);
      const std::vector<double> expected = reference.distances(present | obstacles);
      present.forEach([&](int o) {
        const MotionResult got = oracle.compute(o, present);
        INFO(inst.name << ": object " << o << " with " << present.count() << " present; oracle " << got.length
                       << ", reference " << expected[o]);
        REQUIRE(got.reachable == std::isfinite(expected[o]));
        if (!got.reachable) {
          ++tally.unreachable;
          return;
        }
        ++tally.reachable;
        const double relative = std::abs(got.length - expected[o]) / std::max(expected[o], 1e-9);
        tally.worst_relative = std::max(tally.worst_relative, relative);
        CHECK(relative <= 0.01);
      });
    }
  }
  CHECK(tally.reachable > test::sampleSize(50, 15));
  WARN("with obstacles: " << tally.reachable << " reachable, " << tally.unreachable
                          << " unreachable answers agree; worst length difference " << 100 * tally.worst_relative
                          << "%");
}
