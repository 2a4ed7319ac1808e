// The validator's own distance geometry (tools/validate/RectDistance): exact point- and
// segment-to-rectangle distances, checked against closed cases and against dense sampling.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "tests/support/PlanBuilders.hpp"
#include "tools/validate/RectDistance.hpp"

using namespace mrcr;
using mrcr::validate::Rectangle;

TEST_CASE("point to rectangle distance", "[validator][geometry]") {
  const Rectangle axis(test::box(0, {5, 3}, 1.0, 0.4));
  CHECK(axis.distanceTo({5, 3}) == 0);
  CHECK(axis.distanceTo({5, 2.45}) == Approx(0.35));
  CHECK(axis.distanceTo({6.5, 3}) == Approx(1.0));
  CHECK(axis.distanceTo({5.8, 3.6}) == Approx(0.5));  // off the corner (5.5, 3.2): 0.3-0.4-0.5
  const Rectangle turned(test::box(0, {0, 0}, 2.0, 0.2, M_PI / 4));
  CHECK(turned.distanceTo({1, 1}) == Approx(std::sqrt(2.0) - 1.0));  // along the long axis
  CHECK(turned.distanceTo({-1, 1}) == Approx(std::sqrt(2.0) - 0.1));
}

TEST_CASE("segment to rectangle: crossing, grazing and corner cases", "[validator][geometry]") {
  const Rectangle r(test::box(0, {0, 0}, 2.0, 1.0));  // [-1, 1] x [-0.5, 0.5]
  auto crossing = r.closestApproach({-3, 0}, {3, 0});
  CHECK(crossing.distance == 0);
  CHECK(crossing.s == Approx(2.0 / 6.0));                                 // first touches the rectangle at x = -1
  CHECK(r.closestApproach({-3, 0.8}, {3, 0.8}).distance == Approx(0.3));  // parallel above
  auto corner = r.closestApproach({2, 0}, {0, 2});                        // past (1, 0.5)
  CHECK(corner.distance == Approx(0.5 / std::sqrt(2.0)));
  CHECK(corner.s == Approx(0.375));
  CHECK(r.closestApproach({1.5, 0}, {1.5, 0}).distance == Approx(0.5));  // a point
  CHECK(r.closestApproach({0, 0}, {0.1, 0}).distance == 0);              // inside
}

TEST_CASE("segment to rectangle equals the minimum over dense sampling", "[validator][geometry]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(-3, 3), size(0.1, 2), angle(0, M_PI);
  for (int trial = 0; trial < 300; ++trial) {
    const Rectangle r(test::box(0, {coord(rng), coord(rng)}, size(rng), size(rng), angle(rng)));
    const Vec2 a(coord(rng), coord(rng)), b(coord(rng), coord(rng));
    const auto exact = r.closestApproach(a, b);
    double sampled = 1e9;
    constexpr int kSamples = 4000;
    for (int i = 0; i <= kSamples; ++i) sampled = std::min(sampled, r.distanceTo(a + (b - a) * (double(i) / kSamples)));
    // Exact is never above a sample and within one sample step of the sampled minimum.
    CHECK(exact.distance <= sampled + 1e-12);
    CHECK(exact.distance >= sampled - (b - a).norm() / kSamples - 1e-12);
    CHECK(r.distanceTo(a + exact.s * (b - a)) == Approx(exact.distance).margin(1e-9));
  }
}
