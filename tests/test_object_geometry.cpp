// clearanceBelow (instances/io/ObjectGeometry.hpp) against Boost.Geometry's distance: the
// generator's placement decisions, and so every generated room, rest on the two agreeing.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <random>

#include "instances/io/ObjectGeometry.hpp"
#include "tests/support/SampleSize.hpp"

using namespace mrcr;

namespace {

Object rectangle(double x, double y, double length, double width, double yaw) {
  Object o;
  o.center = {x, y};
  o.length = length;
  o.width = width;
  o.yaw = yaw;
  return o;
}

}  // namespace

TEST_CASE("clearanceBelow answers as objectClearance < threshold on random, touching and overlapping pairs",
          "[object_geometry]") {
  std::mt19937_64 rng(20261221);
  std::uniform_real_distribution<double> pos(0, 3), side(0.05, 1.2), turn(0, 2 * std::numbers::pi);
  const int pairs = test::sampleSize(20000, 500);
  int touching = 0, overlapping = 0, apart = 0;
  for (int i = 0; i < pairs; ++i) {
    const Object a = rectangle(pos(rng), pos(rng), side(rng), side(rng), turn(rng));
    Object b = rectangle(pos(rng), pos(rng), side(rng), side(rng), turn(rng));
    if (i % 3 == 0) {
      // b shares part of an edge of a: same yaw, centres (la + lb) / 2 apart along a's axis.
      const Vec2 axis(std::cos(a.yaw), std::sin(a.yaw));
      b.yaw = a.yaw;
      b.center = a.center + axis * ((a.length + b.length) / 2) + Vec2(-axis.y(), axis.x()) * (0.1 * side(rng));
    }
    const double d = objectClearance(a, b);
    (d == 0 ? (objectsOverlap(a, b) ? overlapping : touching) : apart) += 1;
    for (const double t : {d, std::nextafter(d, 1.0), std::nextafter(d, -1.0), d + 1e-12, d - 1e-12, d + 1e-10,
                           d - 1e-10, d + 1e-8, d - 1e-8, d + 1e-3, d - 1e-3, 0.0, 1e-9, 0.1, 0.5, 1.0}) {
      INFO("pair " << i << ", clearance " << d << ", threshold " << t);
      REQUIRE(clearanceBelow(a, b, t) == (d < t));
      REQUIRE(clearanceBelow(b, a, t) == (objectClearance(b, a) < t));
    }
  }
  // All three kinds of pair were drawn.
  CHECK(touching > pairs / 10);
  CHECK(overlapping > pairs / 10);
  CHECK(apart > pairs / 10);
}
