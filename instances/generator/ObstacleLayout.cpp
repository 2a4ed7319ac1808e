// The static obstacles of a generated room (ObstacleLayout.hpp; MODEL.md "Static obstacles").
#include "instances/generator/ObstacleLayout.hpp"

#include <algorithm>
#include <array>
#include <numbers>

#include "instances/generator/LayoutSampling.hpp"
#include "instances/io/ObjectGeometry.hpp"

namespace mrcr {

namespace {

constexpr double kPillarMin = 0.3, kPillarMax = 0.6;               // side (m)
constexpr double kSegmentThickness = 0.15;                         // m
constexpr double kSegmentShareMin = 0.25, kSegmentShareMax = 0.5;  // length / room side

// Distance from the rectangle to each wall: west, east, south, north.
std::array<double, 4> wallDistances(const Instance& room, const Object& o) {
  std::array<double, 4> d{room.width, room.width, room.height, room.height};
  for (const Vec2& c : o.corners()) {
    d[0] = std::min(d[0], c.x());
    d[1] = std::min(d[1], room.width - c.x());
    d[2] = std::min(d[2], c.y());
    d[3] = std::min(d[3], room.height - c.y());
  }
  return d;
}

// Rule 3 of ObstacleLayout.hpp; `foot` is the wall a segment stands on (-1 for a pillar).
bool fitsObstacle(const Instance& room, const std::vector<Object>& placed, const Object& c, int foot, double passage) {
  const auto walls = wallDistances(room, c);
  for (int w = 0; w < 4; ++w)
    if (walls[w] < (w == foot ? -1e-9 : passage)) return false;  // a foot on the east or north wall may round past it
  for (int e = 0; e < room.exitCount(); ++e)
    if (c.distanceTo(room.home(e)) < kHomeKeepOut + passage) return false;
  for (const Object& p : placed)
    if (clearanceBelow(p, c, passage)) return false;
  return true;
}

Object drawPillar(const Instance& room, Xoshiro256& rng, int id) {
  Object o;
  o.id = id;
  o.length = o.width = quantize(rng.uniform(kPillarMin, kPillarMax), 1e3);
  o.yaw = quantize(rng.uniform(0.0, std::numbers::pi / 2), 1e4);
  const double x = rng.uniform(0.0, room.width);
  const double y = rng.uniform(0.0, room.height);
  o.center = Vec2(quantize(x, 1e3), quantize(y, 1e3));
  return o;
}

// Axis-aligned (yaw 0), so that its foot lies exactly on the wall: `length` runs along x.
Object drawSegment(const Instance& room, Xoshiro256& rng, int id, int& foot) {
  foot = static_cast<int>(rng.below(4));  // west, east, south, north
  const bool vertical_wall = foot < 2;
  const double side = vertical_wall ? room.width : room.height;
  const double along_wall = vertical_wall ? room.height : room.width;
  const double reach = quantize(rng.uniform(kSegmentShareMin, kSegmentShareMax) * side, 1e3);
  const double at = quantize(rng.uniform(0.0, along_wall), 1e3);
  Object o;
  o.id = id;
  o.yaw = 0;
  if (vertical_wall) {
    o.length = reach;
    o.width = kSegmentThickness;
    o.center = Vec2(foot == 0 ? reach / 2 : room.width - reach / 2, at);
  } else {
    o.length = kSegmentThickness;
    o.width = reach;
    o.center = Vec2(at, foot == 2 ? reach / 2 : room.height - reach / 2);
  }
  return o;
}

}  // namespace

std::optional<std::vector<Object>> sampleObstacleLayout(const Instance& room, int count, Xoshiro256& rng) {
  const double passage = 2 * room.robot.radius + 0.1;
  std::vector<Object> placed;
  for (int id = 0; id < count; ++id) {
    bool done = false;
    for (int t = 0; t < kTriesPerObject && !done; ++t) {
      int foot = -1;
      const bool segment = rng.uniform01() < 0.5;
      const Object c = segment ? drawSegment(room, rng, id, foot) : drawPillar(room, rng, id);
      if ((done = fitsObstacle(room, placed, c, foot, passage))) placed.push_back(c);
    }
    if (!done) return std::nullopt;
  }
  return placed;
}

}  // namespace mrcr
