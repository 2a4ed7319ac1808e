// LabelPlacer (instances/render/LabelPlacer.hpp): labels of the snapshot and the plan picture
// never overlap each other nor a blocked shape; a label moved off its anchor says so (leader
// line); when no spot is left, it is refused (the caller lists it in a legend table).
#include <catch2/catch.hpp>

#include <vector>

#include "instances/render/LabelPlacer.hpp"

using mrcr::svg::Box;
using mrcr::svg::LabelPlacer;

TEST_CASE("labels of a dense cluster never overlap; the overflow is refused", "[view][labels]") {
  LabelPlacer placer({0, 0, 300, 200});
  const Box robot{140, 90, 160, 110};
  placer.block(robot);
  std::vector<Box> placed;
  int refused = 0, leaders = 0;
  // 200 labels anchored at the same few points: far more than fit
  for (int i = 0; i < 200; ++i) {
    const double ax = 150 + (i % 3) * 4, ay = 100;
    const auto at = placer.place(ax, ay, 20, 12);
    if (!at) {
      ++refused;
      continue;
    }
    leaders += at->leader;
    const Box b{at->x - 10, at->y - 6, at->x + 10, at->y + 6};
    CHECK(!b.overlaps(robot));
    CHECK(b.x0 >= 0);
    CHECK(b.x1 <= 300);
    for (const Box& other : placed) CHECK(!b.overlaps(other));
    placed.push_back(b);
  }
  CHECK(refused > 0);
  CHECK(leaders == static_cast<int>(placed.size()));  // every anchor is on the robot: all moved
  CHECK(placed.size() > 10);
}

TEST_CASE("a label whose anchor is free stays there, without a leader line", "[view][labels]") {
  LabelPlacer placer({0, 0, 100, 100});
  const auto at = placer.place(50, 50, 20, 12);
  REQUIRE(at);
  CHECK(at->x == 50);
  CHECK(at->y == 50);
  CHECK(!at->leader);
}
