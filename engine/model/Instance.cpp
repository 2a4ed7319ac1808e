#include "engine/model/Instance.hpp"

#include <algorithm>
#include <cmath>

namespace mrcr {

const char* toString(Side s) {
  switch (s) {
    case Side::South: return "south";
    case Side::North: return "north";
    case Side::West: return "west";
    case Side::East: return "east";
  }
  return "south";
}

std::array<Vec2, 4> Object::corners() const {
  const Vec2 u(std::cos(yaw), std::sin(yaw));
  const Vec2 w(-u.y(), u.x());
  const double a = length / 2, b = width / 2;
  return {center - a * u - b * w, center + a * u - b * w, center + a * u + b * w, center - a * u + b * w};
}

double distanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

double Object::distanceTo(const Vec2& p) const {
  const Vec2 d = p - center;
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double lx = std::abs(c * d.x() + s * d.y()) - length / 2;
  const double ly = std::abs(-s * d.x() + c * d.y()) - width / 2;
  const double ox = std::max(lx, 0.0), oy = std::max(ly, 0.0);
  return std::sqrt(ox * ox + oy * oy);
}

Vec2 Instance::exitCenter(int e) const {
  const Exit& x = exits.at(e);
  switch (x.side) {
    case Side::South: return {x.offset, 0.0};
    case Side::North: return {x.offset, height};
    case Side::West: return {0.0, x.offset};
    case Side::East: return {width, x.offset};
  }
  return {x.offset, 0.0};
}

Vec2 Instance::home(int e) const {
  const double r = robot.radius;
  Vec2 c = exitCenter(e);  // not const, so that the last return can move it
  switch (exits.at(e).side) {
    case Side::South: return {c.x(), r};
    case Side::North: return {c.x(), height - r};
    case Side::West: return {r, c.y()};
    case Side::East: return {width - r, c.y()};
  }
  return c;
}

int Instance::indexOfId(int id) const {
  for (int i = 0; i < size(); ++i)
    if (objects[i].id == id) return i;
  return -1;
}

}  // namespace mrcr
