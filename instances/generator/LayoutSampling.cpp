// Shared pieces of the object layouts (LayoutSampling.hpp; paper Sec. V).
#include "instances/generator/LayoutSampling.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "instances/io/ObjectGeometry.hpp"

namespace mrcr {

namespace {

double halfDiagonal(const Object& o) { return 0.5 * std::hypot(o.length, o.width); }

}  // namespace

double ShapeRange::meanArea() const {
  const double box = 0.25 * (length_min + length_max) * (width_min + width_max);
  const double bar = 0.25 * (thin_length_min + thin_length_max) * (thin_width_min + thin_width_max);
  return (1 - thin_share) * box + thin_share * bar;
}

double quantize(double x, double perUnit) { return std::round(x * perUnit) / perUnit; }

Object sampleObject(Xoshiro256& rng, const ShapeRange& shapes, int id, double x, double y) {
  Object o;
  o.id = id;
  o.center = Vec2(quantize(x, 1e3), quantize(y, 1e3));
  // Shapes without bars draw no class: the stream of kind `pile` stays what it always was.
  const bool bar = shapes.thin_share > 0 && rng.uniform01() < shapes.thin_share;
  if (bar) {
    o.length = quantize(rng.uniform(shapes.thin_length_min, shapes.thin_length_max), 1e3);
    o.width = quantize(rng.uniform(shapes.thin_width_min, shapes.thin_width_max), 1e3);
  } else {
    o.length = quantize(rng.uniform(shapes.length_min, shapes.length_max), 1e3);
    o.width = quantize(rng.uniform(shapes.width_min, shapes.width_max), 1e3);
  }
  // A rectangle is symmetric under a half turn: [0, pi) covers every orientation once.
  o.yaw = quantize(rng.uniform(0.0, std::numbers::pi), 1e4);
  return o;
}

bool fitsLayout(const Instance& room, const std::vector<Object>& placed, const Object& c, double wallMargin,
                double gap) {
  for (const Vec2& p : c.corners())
    if (p.x() < wallMargin || p.x() > room.width - wallMargin || p.y() < wallMargin || p.y() > room.height - wallMargin)
      return false;
  if (c.distanceTo(room.home(0)) < kHomeKeepOut) return false;
  // Static obstacles (ObstacleLayout.hpp) keep a robot's passage from every object, whatever the
  // layout's own gap: a pile never seals itself against a pillar or a wall segment.
  const double passage = std::max(gap, 2 * room.robot.radius + 0.1);
  for (const Object& p : room.obstacles) {
    if ((p.center - c.center).norm() - halfDiagonal(p) - halfDiagonal(c) >= passage) continue;
    if (clearanceBelow(p, c, passage)) return false;
  }
  for (const Object& p : placed) {
    // Bounding circles first: most pairs are far apart, and the exact distance is costlier.
    if ((p.center - c.center).norm() - halfDiagonal(p) - halfDiagonal(c) >= gap) continue;
    if (clearanceBelow(p, c, gap)) return false;
  }
  return true;
}

Vec2 uniformInUnitDisc(Xoshiro256& rng) {
  for (;;) {
    const double x = rng.uniform(-1.0, 1.0);
    const double y = rng.uniform(-1.0, 1.0);
    if (x * x + y * y <= 1.0) return {x, y};
  }
}

}  // namespace mrcr
