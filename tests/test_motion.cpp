// The motion-cost oracle d(o, S): straight approaches, detours, pockets, path validity, accuracy
// against a finer oracle, and exactness of the care masks (engine/motion; MODEL.md "Reachable").
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "engine/motion/MotionOracle.hpp"
#include "instances/generator/InstanceGenerator.hpp"
#include "tests/support/TestInstances.hpp"

using namespace mrcr;

namespace {

// r + g - m: the outer curve the oracle aims at.
double outerReach(const MotionOracle& oracle) {
  const RobotSpec& robot = oracle.instance().robot;
  return robot.radius + robot.reach - oracle.options().clearance_margin;
}

double polylineLength(const std::vector<Vec2>& path) {
  double l = 0;
  for (std::size_t i = 1; i < path.size(); ++i) l += (path[i] - path[i - 1]).norm();
  return l;
}

// The path starts at home, keeps clearance r from every present object and the walls, and ends
// at a grasp point; its length is the reported one.
void requireValidPath(const MotionOracle& oracle, int o, const ObjectSet& present, const MotionResult& m) {
  const Instance& inst = oracle.instance();
  const double r = inst.robot.radius;
  REQUIRE(m.path.size() >= 2);
  REQUIRE(m.path.front() == inst.home());
  REQUIRE(m.path.back() == m.grasp);
  REQUIRE(polylineLength(m.path) == Approx(m.length).epsilon(1e-12));
  const double d = inst.objects[o].distanceTo(m.grasp);
  REQUIRE(d >= r);
  REQUIRE(d <= r + inst.robot.reach);
  const ObjectSet obstacles = present.with(o);
  for (std::size_t i = 0; i + 1 < m.path.size(); ++i) {
    for (int k = 0; k <= 200; ++k) {
      const Vec2 p = m.path[i] + (m.path[i + 1] - m.path[i]) * (k / 200.0);
      REQUIRE(p.x() >= r - 1e-12);
      REQUIRE(p.x() <= inst.width - r + 1e-12);
      REQUIRE(p.y() >= r - 1e-12);
      REQUIRE(p.y() <= inst.height - r + 1e-12);
      obstacles.forEach([&](int j) { REQUIRE(inst.objects[j].distanceTo(p) >= r); });
    }
  }
}

ObjectSet randomSubset(int n, double keep, std::mt19937_64& rng) {
  std::bernoulli_distribution coin(keep);
  ObjectSet s;
  for (int i = 0; i < n; ++i)
    if (coin(rng)) s.set(i);
  return s;
}

}  // namespace

TEST_CASE("a free straight approach is the Euclidean distance to the grasp band", "[motion]") {
  Instance inst = test::emptyInstance();
  test::addObject(inst, {6.5, 7.0}, 0.8, 0.3, 0.6);
  const MotionOracle oracle(inst);
  const MotionResult m = oracle.compute(0, ObjectSet::firstN(1));
  REQUIRE(m.reachable);
  CHECK(m.path.size() == 2);
  CHECK(m.length == Approx(inst.objects[0].distanceTo(inst.home()) - outerReach(oracle)).epsilon(1e-12));
  CHECK(oracle.minimalLength(0) == m.length);
  requireValidPath(oracle, 0, ObjectSet::firstN(1), m);
}

TEST_CASE("a detour around one box matches the tangent-and-arc length", "[motion]") {
  // Home (5, 0.3); obstacle x in [4, 6], y in [1.9, 2.1]; target's lower side y = 2.9, x in [3, 7].
  // Shortest route: tangent from home to the disc of radius r around corner c = (6, 1.9), along
  // its arc until heading north, then straight up to the band's outer line y = 2.9 - (r + g).
  Instance inst = test::emptyInstance();
  test::addObject(inst, {5, 2}, 2.0, 0.2);
  test::addObject(inst, {5, 3}, 4.0, 0.2);
  const MotionOracle oracle(inst);
  const double r = inst.robot.radius;
  const Vec2 home = inst.home(), c(6, 1.9);
  const double hc = (home - c).norm();
  const double tangent = std::sqrt(hc * hc - r * r);
  const Vec2 from_c = home - c;
  const double arc = -(std::atan2(from_c.y(), from_c.x()) + std::acos(r / hc));
  const double expected = tangent + r * arc + (2.9 - (r + inst.robot.reach) - 1.9);
  const MotionResult m = oracle.compute(1, ObjectSet::firstN(2));
  REQUIRE(m.reachable);
  CHECK(m.length >= expected);
  CHECK(m.length <= expected * 1.005);
  requireValidPath(oracle, 1, ObjectSet::firstN(2), m);
  // A finer polygon gets closer to the continuous length.
  const MotionOracle fine(inst, OracleOptions{32, 1e-5, 5});
  const double fine_length = fine.compute(1, ObjectSet::firstN(2)).length;
  CHECK(fine_length >= expected);
  CHECK(fine_length <= expected + 1e-3);
  CHECK(fine_length <= m.length);
  // Without the obstacle the approach is straight.
  CHECK(oracle.compute(1, ObjectSet().with(1)).length == Approx(2.9 - outerReach(oracle) - home.y()));
}

TEST_CASE("an object in a pocket is reachable only once the mouth is removed", "[motion]") {
  Instance inst = test::emptyInstance();
  test::addObject(inst, {5, 6}, 0.4, 0.4);      // 0: target
  test::addObject(inst, {4, 6}, 0.2, 2.0);      // 1: left wall
  test::addObject(inst, {6, 6}, 0.2, 2.0);      // 2: right wall
  test::addObject(inst, {5, 7.25}, 2.2, 0.2);   // 3: back wall
  test::addObject(inst, {5, 4.7}, 2.2, 0.2);    // 4: mouth
  test::addObject(inst, {1.5, 2.5}, 0.5, 0.3);  // 5: unrelated
  const MotionOracle oracle(inst);
  const ObjectSet all = ObjectSet::firstN(6);
  const MotionResult blocked = oracle.compute(0, all);
  CHECK_FALSE(blocked.reachable);
  CHECK(blocked.path.empty());
  CHECK(blocked.care.containsAll(ObjectSet::firstN(5).without(0)));
  CHECK_FALSE(blocked.care.test(0));
  // Any superset of the certificate is unreachable as well.
  CHECK_FALSE(oracle.compute(0, blocked.care).reachable);

  const ObjectSet open = all.without(4);
  const MotionResult m = oracle.compute(0, open);
  REQUIRE(m.reachable);
  CHECK(m.path.size() == 2);  // straight up through the mouth
  CHECK(m.length == Approx(5.8 - outerReach(oracle) - inst.home().y()).epsilon(1e-12));
  requireValidPath(oracle, 0, open, m);
  // The mouth lies on the way, so it is in care.
  CHECK(m.care.test(4));
}

TEST_CASE("paths are valid and close to a much finer oracle on cluttered instances", "[motion]") {
  for (unsigned seed : {1u, 2u, 3u}) {
    const Instance inst = test::randomCluttered(20, seed);
    const MotionOracle oracle(inst);
    const MotionOracle fine(inst, OracleOptions{24, 1e-5, 40});
    std::mt19937_64 rng(seed);
    int compared = 0;
    for (int trial = 0; trial < 60; ++trial) {
      const ObjectSet present = randomSubset(inst.size(), 0.5, rng);
      const int o = std::uniform_int_distribution<int>(0, inst.size() - 1)(rng);
      const MotionResult m = oracle.compute(o, present);
      if (!m.reachable) continue;
      requireValidPath(oracle, o, present, m);
      const MotionResult f = fine.compute(o, present);
      if (!f.reachable) continue;
      ++compared;
      // Six edges per quarter circle lengthen a wrap by up to sec(pi/24) - 1 (0.9%).
      CHECK(m.length <= f.length * 1.01 + 1e-9);
      CHECK(m.length >= f.length * 0.995 - 1e-9);
    }
    CHECK(compared > 10);
  }
}

TEST_CASE("answers agree on every present set that agrees on care", "[motion]") {
  // The generator's cluttered layouts have real blocking, so both kinds of answer occur.
  const Instance inst = generateInstance({LayoutKind::Pile, 30, 11, ExitWidth::Narrow}).instance;
  const MotionOracle oracle(inst);
  std::mt19937_64 rng(5);
  int reachable = 0, unreachable = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const ObjectSet present = randomSubset(inst.size(), trial % 2 ? 0.4 : 0.8, rng);
    const int o = std::uniform_int_distribution<int>(0, inst.size() - 1)(rng);
    const MotionResult m = oracle.compute(o, present);
    (m.reachable ? reachable : unreachable)++;
    for (int variant = 0; variant < 4; ++variant) {
      // Same on care, anything elsewhere.
      const ObjectSet other = (present & m.care) | (randomSubset(inst.size(), 0.5, rng) - m.care);
      const MotionResult v = oracle.compute(o, other);
      REQUIRE(v.reachable == m.reachable);
      if (m.reachable) REQUIRE(v.length == m.length);
    }
  }
  CHECK(reachable > 20);
  CHECK(unreachable > 10);
}

TEST_CASE("a band reached through a corridor as narrow as the robot", "[motion]") {
  // The target at (5, 5) is boxed in on every side with 5 cm gaps, except a corridor from the
  // south whose robot-centre width is only x in [5.09, 5.11]; the band's free part is that 2 cm
  // window at y = 4.4, reached up the corridor wall's flat side.
  Instance inst = test::emptyInstance();
  test::addObject(inst, {5, 5}, 0.4, 0.4);            // 0: target, x and y in [4.8, 5.2]
  test::addObject(inst, {4.195, 3.875}, 1.19, 1.75);  // 1: corridor wall, x in [3.6, 4.79]
  test::addObject(inst, {5.905, 3.875}, 0.99, 1.75);  // 2: corridor wall, x in [5.41, 6.4]
  test::addObject(inst, {4.175, 5.4}, 1.15, 1.2);     // 3: west of the target
  test::addObject(inst, {5.825, 5.4}, 1.15, 1.2);     // 4: east of the target
  test::addObject(inst, {5.0, 5.625}, 0.4, 0.75);     // 5: north of the target
  const MotionOracle oracle(inst);
  const ObjectSet all = ObjectSet::firstN(inst.size());
  const MotionResult m = oracle.compute(0, all);
  REQUIRE(m.reachable);
  requireValidPath(oracle, 0, all, m);
  CHECK(m.grasp.y() == Approx(4.4).margin(1e-4));
  CHECK(m.grasp.x() >= 5.09);
  CHECK(m.grasp.x() <= 5.11);
  // Up the corridor: at least the straight line to the window, at most a few millimetres more.
  const double straight = (Vec2(5.09, 4.4) - inst.home()).norm();
  CHECK(m.length >= straight - 1e-9);
  CHECK(m.length <= straight + 0.005);
  // Close the corridor (move wall 2 west by 3 cm): now nothing reaches the target.
  inst.objects[2].center.x() -= 0.03;
  CHECK_FALSE(MotionOracle(inst).compute(0, all).reachable);
}

TEST_CASE("a band whose only free window is off every sample and closest point is found", "[motion]") {
  // Regression, found by tests/test_reference_motion.cpp on generated room cluttered-n25-s1002:
  // the pile around object 17 of that room (its 12 objects, copied). From home the target's
  // closest band point is covered and so are the fixed samples, but a window of the band is in
  // plain sight: the independent reference goes straight to it (7.068 m). Before the oracle
  // offered the ends of free arcs, the target was unreachable in the full room, and on this copy
  // it took a detour round the pile (8.966 m, 27% too long).
  Instance inst = test::emptyInstance();
  test::addObject(inst, {3.119, 8.231}, 0.798, 0.203, 1.179);
  test::addObject(inst, {2.881, 8.301}, 0.493, 0.157, 1.0563);
  test::addObject(inst, {3.41, 8.244}, 0.732, 0.179, 1.1254);
  test::addObject(inst, {2.848, 7.761}, 0.591, 0.169, 2.6364);
  test::addObject(inst, {3.497, 7.852}, 0.534, 0.191, 0.842);  // 4: target
  test::addObject(inst, {2.707, 8.414}, 0.768, 0.169, 1.0424);
  test::addObject(inst, {3.446, 8.786}, 0.471, 0.205, 2.7703);
  test::addObject(inst, {3.84, 8.431}, 0.685, 0.237, 1.0618);
  test::addObject(inst, {2.877, 8.924}, 0.402, 0.184, 2.5439);
  test::addObject(inst, {2.385, 8.336}, 0.35, 0.247, 1.0388);
  test::addObject(inst, {2.951, 7.461}, 0.644, 0.165, 2.7865);
  test::addObject(inst, {3.82, 7.753}, 0.468, 0.255, 1.1175);
  const MotionOracle oracle(inst);
  const ObjectSet all = ObjectSet::firstN(inst.size());
  const MotionResult m = oracle.compute(4, all);
  REQUIRE(m.reachable);
  requireValidPath(oracle, 4, all, m);
  CHECK(m.path.size() == 2);
  CHECK(m.length == Approx(7.0681).epsilon(1e-3));
}
