// Geometry primitives of the motion oracle: inflation clearance, polygon tests and the lookahead
// entry point (engine/geometry; MODEL.md "Collision with objects", "Lookahead").
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <random>

#include "engine/geometry/ConvexPolygon.hpp"
#include "engine/geometry/Inflation.hpp"
#include "engine/geometry/RoundedRect.hpp"
#include "tests/support/TestInstances.hpp"

using namespace mrcr;

TEST_CASE("inflated polygon contains the rounded rectangle and hugs it", "[geometry]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> side(0.05, 1.5), angle(-4.0, 4.0);
  const double radius = 0.3;
  for (int segments : {1, 2, 6, 16}) {
    const double bound = radius / std::cos(std::numbers::pi / 4 / segments);
    for (int trial = 0; trial < 20; ++trial) {
      const Object o = test::makeObject(0, {3, 4}, side(rng), side(rng), angle(rng));
      const auto poly = inflatedRectangle(o, radius, segments);
      REQUIRE(poly.size() == static_cast<std::size_t>(4 * segments));
      for (std::size_t i = 0; i < poly.size(); ++i) {
        const Vec2& a = poly[i];
        const Vec2& b = poly[(i + 1) % poly.size()];
        const Vec2& c = poly[(i + 2) % poly.size()];
        const Vec2 e = b - a, f = c - b;
        REQUIRE(e.x() * f.y() - e.y() * f.x() > 0);  // strictly convex, counter-clockwise
        for (int k = 0; k <= 50; ++k) {
          const double d = o.distanceTo(a + e * (k / 50.0));
          REQUIRE(d >= radius - 1e-12);
          REQUIRE(d <= bound + 1e-12);
        }
      }
    }
  }
}

TEST_CASE("convex polygon interior tests allow sliding and touching", "[geometry]") {
  const ConvexPolygon square({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  const double tol = 1e-9;
  CHECK(square.containsStrictly({0.5, 0.5}, tol));
  CHECK_FALSE(square.containsStrictly({1.0, 0.5}, tol));
  CHECK_FALSE(square.containsStrictly({2.0, 0.5}, tol));
  CHECK(square.segmentEntersInterior({-1, 0.5}, {2, 0.5}, tol));
  CHECK(square.segmentEntersInterior({0.5, 0.5}, {3, 3}, tol));      // starts inside
  CHECK_FALSE(square.segmentEntersInterior({-1, 0}, {2, 0}, tol));   // slides along an edge
  CHECK_FALSE(square.segmentEntersInterior({0, 0}, {1, 0}, tol));    // is an edge
  CHECK_FALSE(square.segmentEntersInterior({-1, 1}, {1, -1}, tol));  // touches a vertex
  CHECK_FALSE(square.segmentEntersInterior({1, 1}, {3, 0}, tol));    // leaves from a vertex
  CHECK(square.segmentEntersInterior({0, 0}, {1, 1}, tol));          // diagonal chord
  CHECK_FALSE(square.segmentEntersInterior({-1, 2}, {3, 2}, tol));
}

TEST_CASE("segment clipping gives one answer whichever edge it starts from", "[geometry]") {
  // ConvexPolygon::segmentEntersInterior with a first edge (the visibility graph starts at the
  // edges at a segment's end): the same answer as from edge 0, on chords, misses, grazes and
  // segments from and to the polygon's own vertices.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> coordinate(0.0, 6.0), side(0.1, 1.2), angle(-4.0, 4.0);
  const double tol = 1e-9;
  int entering = 0, total = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const ConvexPolygon polygon(
        inflatedRectangle(test::makeObject(0, {3, 3}, side(rng), side(rng), angle(rng)), 0.3, 6));
    std::vector<Vec2> ends = polygon.vertices();
    for (int k = 0; k < 30; ++k) ends.emplace_back(coordinate(rng), coordinate(rng));
    for (const Vec2& a : ends)
      for (const Vec2& b : ends) {
        const bool expected = polygon.segmentEntersInterior(a, b, tol);
        for (int first = 0; first < polygon.size(); ++first)
          REQUIRE(polygon.segmentEntersInterior(a, b, tol, first) == expected);
        entering += expected;
        ++total;
      }
  }
  CHECK(entering > total / 10);  // both answers are compared
  CHECK(entering < total * 9 / 10);
}

TEST_CASE("first entry into a rounded rectangle along a polyline", "[geometry]") {
  const Object o = test::makeObject(0, {5, 5}, 2.0, 1.0);  // x in [4, 6], y in [4.5, 5.5]
  const double r = 0.5;
  SECTION("head-on into a side") {
    const auto s = firstEntryArcLength({{5, 0}, {5, 10}}, o, r);
    REQUIRE(s);
    CHECK(*s == Approx(4.0).margin(1e-12));
  }
  SECTION("second segment, through a corner disc") {
    // From (7, 2) towards (5, 9): enters the disc around corner (6, 4.5) before either box.
    const auto s = firstEntryArcLength({{0, 2}, {7, 2}, {5, 9}}, o, r);
    REQUIRE(s);
    const Vec2 d = Vec2(5, 9) - Vec2(7, 2);
    // Solve |(7, 2) + t d - (6, 4.5)| = 0.5 for the smaller t.
    const Vec2 f = Vec2(7, 2) - Vec2(6, 4.5);
    const double qa = d.squaredNorm(), qb = f.dot(d), qc = f.squaredNorm() - r * r;
    const double t = (-qb - std::sqrt(qb * qb - qa * qc)) / qa;
    CHECK(*s == Approx(7.0 + t * d.norm()).epsilon(1e-12));
  }
  SECTION("passing at exactly the radius is not an entry") {
    CHECK_FALSE(firstEntryArcLength({{0, 3.5}, {10, 3.5}}, o, 1.0));  // bottom side at y = 4.5
    const auto s = firstEntryArcLength({{0, 3.5}, {10, 3.5}}, o, 1.0 + 1e-6);
    REQUIRE(s);
    CHECK(*s == Approx(4.0 - std::sqrt(std::pow(1.0 + 1e-6, 2) - 1.0)).epsilon(1e-9));
  }
  SECTION("starting inside and single points") {
    CHECK(*firstEntryArcLength({{5, 4.2}, {5, 0}}, o, r) == 0.0);
    CHECK(*firstEntryArcLength({{5, 1}, {5, 1}, {5, 2}, {5, 5}}, o, r) ==
          Approx(3.0).margin(1e-12));  // enters at y = 4.5 - r
    CHECK(*firstEntryArcLength({{5, 4.2}}, o, r) == 0.0);
    CHECK_FALSE(firstEntryArcLength({{1, 1}}, o, r));
  }
  SECTION("agrees with dense sampling on random polylines") {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> coord(0, 10), yaw(0, 3.14);
    const double radius = 0.7;
    for (int trial = 0; trial < 200; ++trial) {
      const Object rot = test::makeObject(0, {5, 5}, 1.5, 0.6, yaw(rng));
      std::vector<Vec2> line;
      line.reserve(4);
      for (int k = 0; k < 4; ++k) {
        const double x = coord(rng), y = coord(rng);  // in this order: emplace_back's arguments are unsequenced
        line.emplace_back(x, y);
      }
      const auto entry = firstEntryArcLength(line, rot, radius);
      // Every sampled point before the entry is outside; the entry point is on the boundary.
      double walked = 0;
      bool entered = false;
      for (std::size_t i = 0; i + 1 < line.size(); ++i) {
        const Vec2 d = line[i + 1] - line[i];
        for (int k = 0; k <= 2000; ++k) {
          const double at = walked + d.norm() * k / 2000;
          const Vec2 p = line[i] + d * (k / 2000.0);
          if (entry && at < *entry) REQUIRE(rot.distanceTo(p) >= radius - 1e-9);
          if (!entry) REQUIRE(rot.distanceTo(p) >= radius - 1e-9);
          if (entry && !entered && at >= *entry) {
            entered = true;
            const Vec2 q = line[i] + d * ((*entry - walked) / d.norm());
            if (*entry > 0)
              REQUIRE(rot.distanceTo(q) == Approx(radius).margin(1e-9));
            else
              REQUIRE(rot.distanceTo(q) < radius);
          }
        }
        walked += d.norm();
      }
      if (entry) REQUIRE(entered);
    }
  }
}

TEST_CASE("oriented rectangle distance matches Object::distanceTo", "[geometry]") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> coord(0, 10), yaw(-3, 3);
  const Object o = test::makeObject(0, {4, 6}, 1.2, 0.4, 0.8);
  const OrientedRect rect(o);
  for (int k = 0; k < 500; ++k) {
    const Vec2 p(coord(rng), coord(rng));
    REQUIRE(rect.distanceTo(p) == Approx(o.distanceTo(p)).margin(1e-12));
    if (o.distanceTo(p) > 0.5) REQUIRE(o.distanceTo(rect.closestPointAtOffset(p, 0.5)) == Approx(0.5).margin(1e-12));
  }
}

TEST_CASE("a line meets a rounded rectangle in one interval", "[geometry]") {
  // Rectangle x in [4, 6], y in [4.9, 5.1], rounded by 0.5.
  const OrientedRect rect(test::makeObject(0, {5, 5}, 2.0, 0.2));
  double t0 = 0, t1 = 0;
  // Straight up through the middle: enters at y = 4.4, leaves at y = 5.6.
  REQUIRE(rect.lineInterval({5, 0}, {0, 1}, 0.5, t0, t1));
  CHECK(t0 == Approx(4.4));
  CHECK(t1 == Approx(5.6));
  // Through a corner disc: x = 6.3 meets the disc around (6, 5.1) and (6, 4.9) of radius 0.5.
  REQUIRE(rect.lineInterval({6.3, 0}, {0, 2}, 0.5, t0, t1));
  CHECK(2 * t0 == Approx(4.9 - 0.4));
  CHECK(2 * t1 == Approx(5.1 + 0.4));
  // Past it.
  CHECK_FALSE(rect.lineInterval({6.6, 0}, {0, 1}, 0.5, t0, t1));
  // A rotated rectangle gives the same interval as the rotated line.
  const OrientedRect turned(test::makeObject(0, {5, 5}, 2.0, 0.2, 1.5707963267948966));
  REQUIRE(turned.lineInterval({0, 5}, {1, 0}, 0.5, t0, t1));
  CHECK(t0 == Approx(4.4));
  CHECK(t1 == Approx(5.6));
}
