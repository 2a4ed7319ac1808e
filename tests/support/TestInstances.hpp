// TestInstances: small helpers that build Instances in code for tests and benchmarks
// (MODEL.md "Instance"; generator defaults: 10 x 10 workspace, r = 0.3, one south exit at 5).
#pragma once
#include <random>
#include <string>

#include "engine/model/Instance.hpp"

namespace mrcr::test {

inline Instance emptyInstance(double width = 10, double height = 10) {
  Instance inst;
  inst.name = "test";
  inst.width = width;
  inst.height = height;
  inst.exits.push_back(Exit{Side::South, width / 2, 1.0, 1});
  return inst;
}

inline Object makeObject(int id, const Vec2& center, double length, double width, double yaw = 0) {
  Object o;
  o.id = id;
  o.center = center;
  o.length = length;
  o.width = width;
  o.yaw = yaw;
  return o;
}

inline void addObject(Instance& inst, const Vec2& center, double length, double width, double yaw = 0) {
  inst.objects.push_back(makeObject(inst.size(), center, length, width, yaw));
}

// Rectangles overlap (touching counts), via Boost.Geometry (in TestInstances.cpp, so that the
// many tests including this header do not parse Boost.Geometry).
bool overlaps(const Object& a, const Object& b);

// n random non-overlapping rectangles (sides 0.2..1.0 by 0.1..0.4, any yaw) inside the workspace,
// none covering the home disc; deterministic for a seed.
inline Instance randomCluttered(int n, unsigned seed, double size = 10) {
  Instance inst = emptyInstance(size, size);
  inst.name = "random-n" + std::to_string(n) + "-s" + std::to_string(seed);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> coord(0.0, size), length(0.2, 1.0), width(0.1, 0.4),
      yaw(0.0, 3.14159265358979);
  const Vec2 home = inst.home();
  for (int attempts = 0; inst.size() < n && attempts < 100000; ++attempts) {
    const Object o = makeObject(inst.size(), {coord(rng), coord(rng)}, length(rng), width(rng), yaw(rng));
    bool fits = o.distanceTo(home) > 2 * inst.robot.radius;
    for (const Vec2& c : o.corners()) fits = fits && c.x() >= 0 && c.x() <= size && c.y() >= 0 && c.y() <= size;
    for (const Object& other : inst.objects) fits = fits && !overlaps(o, other);
    if (fits) inst.objects.push_back(o);
  }
  return inst;
}

}  // namespace mrcr::test
