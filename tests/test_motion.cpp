// The motion-cost oracle d(o, S): straight approaches, detours, pockets, path validity, accuracy
// against a finer oracle, and exactness of the care masks (engine/motion; MODEL.md "Reachable").
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "engine/motion/MotionOracle.hpp"
#include "instances/generator/InstanceGenerator.hpp"
#include "tests/TestInstances.hpp"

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
  test::addObject(inst, {5, 6}, 0.4, 0.4);     // 0: target
  test::addObject(inst, {4, 6}, 0.2, 2.0);     // 1: left wall
  test::addObject(inst, {6, 6}, 0.2, 2.0);     // 2: right wall
  test::addObject(inst, {5, 7.25}, 2.2, 0.2);  // 3: back wall
  test::addObject(inst, {5, 4.7}, 2.2, 0.2);   // 4: mouth
  test::addObject(inst, {1.5, 2.5}, 0.5, 0.3); // 5: unrelated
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
  const Instance inst = generateInstance({LayoutKind::Cluttered, 30, 11, ExitWidth::Narrow}).instance;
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
