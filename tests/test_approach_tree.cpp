// The approach lengths of all objects at once (engine/motion/AllApproachLengths.hpp, one
// shortest-path tree per home, ApproachTree.hpp) against the oracle's A* per object and exit
// (MotionOracle::compute; MODEL.md "Reachable"): equal bit for bit, unreachable exactly where it is,
// on rooms with one, two and four exits, with and without static obstacles, with every object
// present and with subsets. The objects are read off the trees in a TBB loop: [parallel].
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "engine/motion/AllApproachLengths.hpp"
#include "engine/motion/MotionOracle.hpp"
#include "instances/generator/InstanceGenerator.hpp"
#include "tests/support/GeneratedRooms.hpp"
#include "tests/support/RandomRooms.hpp"
#include "tests/support/Rooms.hpp"
#include "tests/support/SampleSize.hpp"

using namespace mrcr;

namespace {

// Compares every object of `present` from every exit; returns how many answers were unreachable.
int requireOracleLengths(const Instance& in, const ObjectSet& present, const OracleOptions& options = {}) {
  const MotionOracle oracle(in, options);
  const std::vector<std::vector<double>> lengths = allApproachLengths(in, present, options);
  REQUIRE(static_cast<int>(lengths.size()) == in.exitCount());
  int unreachable = 0;
  for (int e = 0; e < in.exitCount(); ++e) {
    REQUIRE(static_cast<int>(lengths[e].size()) == in.size());
    for (int o = 0; o < in.size(); ++o) {
      INFO(in.name << " object " << o << " exit " << e << " of " << present.count() << " present");
      if (!present.test(o)) {
        CHECK(std::isnan(lengths[e][o]));
        continue;
      }
      const MotionResult m = oracle.compute(o, present, e);
      CHECK(std::isfinite(lengths[e][o]) == m.reachable);
      CHECK(lengths[e][o] == m.length);  // bit for bit; infinity == infinity where unreachable
      unreachable += !m.reachable;
    }
  }
  return unreachable;
}

}  // namespace

TEST_CASE("all approach lengths at once equal the oracle's per object, every object present",
          "[motion][approach-tree][parallel]") {
  std::vector<Instance> rooms = {
      test::generatedRoomWith(LayoutKind::Cluttered, 15, 1, 1, 0),
      test::generatedRoomWith(LayoutKind::Cluttered, 30, 2, 2, 3),
      test::generatedRoomWith(LayoutKind::Cluttered, 40, 5, 4, 0),
      test::generatedRoomWith(LayoutKind::Pile, 25, 3, 2, 2),
  };
  if (!test::smallSamples()) {
    rooms.push_back(test::generatedRoomWith(LayoutKind::Scattered, 100, 1, 4, 10, 20));
    rooms.push_back(test::generatedRoomWith(LayoutKind::Scattered, 200, 1, 2, 10, 28.3));
  }
  int unreachable = 0;
  for (const Instance& in : rooms) unreachable += requireOracleLengths(in, ObjectSet::firstN(in.size()));
  CHECK(unreachable > 10);  // the cluttered rooms wall objects in: both kinds of answer are compared
}

TEST_CASE("all approach lengths at once equal the oracle's on larger rooms, far exits and walled-in objects",
          "[motion][approach-tree][parallel]") {
  // Rooms where most vertices a read visits are far from the object (the skip of vertices whose
  // interior angle holds the band's disc, ApproachTree.cpp) and where each object is read from
  // four homes (the band's least offers shared by the reads), and cluttered rooms with obstacles
  // and two exits where many objects are walled in.
  if (test::smallSamples()) return;
  const std::vector<Instance> rooms = {
      test::generatedRoomWith(LayoutKind::Scattered, 200, 2, 4, 10, 28.3),
      test::generatedRoomWith(LayoutKind::Cluttered, 100, 1, 2, 6, 14),
      test::generatedRoomWith(LayoutKind::Cluttered, 80, 9, 4, 10, 12),
  };
  int unreachable = 0;
  for (const Instance& in : rooms) unreachable += requireOracleLengths(in, ObjectSet::firstN(in.size()));
  CHECK(unreachable > 20);
}

TEST_CASE("all approach lengths at once equal the oracle's on subsets, indexed or exhaustive",
          "[motion][approach-tree][parallel]") {
  const std::vector<Instance> rooms = {
      test::generatedRoomWith(LayoutKind::Cluttered, 30, 7, 2, 4),
      test::generatedRoomWith(LayoutKind::Scattered, 40, 8, 4, 3, 14),
      test::randomRoom(40, 11),
  };
  OracleOptions exhaustive;
  exhaustive.spatial_index = false;
  std::mt19937_64 rng(5);
  for (const Instance& in : rooms) {
    for (double keep : {0.8, 0.4}) {
      std::bernoulli_distribution coin(keep);
      ObjectSet present;
      for (int i = 0; i < in.size(); ++i)
        if (coin(rng)) present.set(i);
      requireOracleLengths(in, present);
      requireOracleLengths(in, present, exhaustive);
    }
  }
}

TEST_CASE("all approach lengths at once: a pocket, and a home under an object", "[motion][approach-tree][parallel]") {
  // The pocket's prize is unreachable while the plug stands and reachable once it is gone.
  const Instance pocket = test::pocketRoom();
  CHECK(requireOracleLengths(pocket, ObjectSet::firstN(pocket.size())) == 1);
  CHECK(requireOracleLengths(pocket, ObjectSet::firstN(pocket.size()).without(4)) == 0);
  // A box standing on the home: no object is reachable, the box itself included.
  Instance covered = test::pocketRoom();
  const Vec2 home = covered.home(0);
  test::addBox(covered, home.x(), home.y() + 0.2, 0.8, 0.4);
  CHECK(requireOracleLengths(covered, ObjectSet::firstN(covered.size())) == covered.size());
}

TEST_CASE("unreachableAmong names exactly the objects the oracle finds unreachable", "[motion][approach-tree]") {
  // MotionOracle::unreachableAmong (HomeComponent.hpp) answers every exit from one component per
  // home, as the several-exit T1 asks it for the objects of one set; on random subsets of
  // walled-in rooms, from every exit, each exit asking all objects or every other one.
  const std::vector<Instance> rooms = {
      test::generatedRoomWith(LayoutKind::Cluttered, 20, 1, 2, 0),
      test::generatedRoomWith(LayoutKind::Cluttered, 25, 2, 2, 2),
      test::generatedRoomWith(LayoutKind::Pile, 20, 3, 3, 0),
      test::generatedRoomWith(LayoutKind::Cluttered, 30, 4, 4, 0),
  };
  std::mt19937_64 rng(9);
  int unreachable = 0;
  for (const Instance& in : rooms) {
    const MotionOracle oracle(in);
    for (double keep : {1.0, 0.8, 0.6}) {
      std::bernoulli_distribution coin(keep);
      ObjectSet present;
      for (int i = 0; i < in.size(); ++i)
        if (coin(rng)) present.set(i);
      std::vector<ObjectSet> among(in.exitCount());
      for (int e = 0; e < in.exitCount(); ++e)
        present.forEach([&](int o) {
          if (e % 2 == 0 || o % 2 == 0) among[e].set(o);
        });
      const std::vector<ObjectSet> found = oracle.unreachableAmong(present, among);
      REQUIRE(static_cast<int>(found.size()) == in.exitCount());
      for (int e = 0; e < in.exitCount(); ++e) {
        CHECK((found[e] - among[e]).count() == 0);
        among[e].forEach([&](int o) {
          INFO(in.name << " object " << o << " exit " << e << " of " << present.count() << " present");
          CHECK(found[e].test(o) == !oracle.compute(o, present, e).reachable);
          unreachable += found[e].test(o);
        });
      }
    }
  }
  CHECK(unreachable > 10);  // both kinds of answer are compared
}
