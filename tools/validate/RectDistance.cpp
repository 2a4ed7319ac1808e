// Exact point- and segment-to-rectangle distances (see RectDistance.hpp for why by hand).
// The segment case rests on a fact of convex geometry: the closest pair of two disjoint convex
// polygons always has a vertex of one of them at one end. A segment is a polygon whose vertices
// are its endpoints, so the distance is the least of (endpoint -> rectangle) and
// (corner -> segment), unless the segment meets the rectangle (slab clipping), when it is 0.
#include "tools/validate/RectDistance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace mrcr::validate {

Rectangle::Rectangle(const Object& o)
    : center_(o.center),
      cos_(std::cos(o.yaw)),
      sin_(std::sin(o.yaw)),
      half_length_(o.length / 2),
      half_width_(o.width / 2),
      circumradius_(std::hypot(o.length / 2, o.width / 2)) {}

Vec2 Rectangle::toLocal(const Vec2& p) const {
  const Vec2 d = p - center_;
  return {cos_ * d.x() + sin_ * d.y(), -sin_ * d.x() + cos_ * d.y()};
}

double Rectangle::localDistance(const Vec2& q) const {
  const double ox = std::max(std::abs(q.x()) - half_length_, 0.0);
  const double oy = std::max(std::abs(q.y()) - half_width_, 0.0);
  return std::hypot(ox, oy);
}

double Rectangle::distanceTo(const Vec2& p) const { return localDistance(toLocal(p)); }

Rectangle::Approach pointToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double len2 = d.squaredNorm();
  const double s = len2 > 0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return {(a + s * d - p).norm(), s};
}

Rectangle::Approach Rectangle::closestApproach(const Vec2& a, const Vec2& b) const {
  const Vec2 qa = toLocal(a), qb = toLocal(b);
  const Vec2 d = qb - qa;
  const std::array<double, 2> half{half_length_, half_width_};

  // Slab clipping (Liang-Barsky): the parameter range of the segment inside the rectangle.
  double enter = 0, leave = 1;
  for (int axis = 0; axis < 2 && enter <= leave; ++axis) {
    const double start = qa[axis], step = d[axis], h = half[axis];
    if (step == 0) {
      if (std::abs(start) > h) leave = -1;  // parallel to this slab and outside it
      continue;
    }
    double t0 = (-h - start) / step, t1 = (h - start) / step;
    if (t0 > t1) std::swap(t0, t1);
    enter = std::max(enter, t0);
    leave = std::min(leave, t1);
  }
  if (enter <= leave) return {0.0, enter};

  Approach best{localDistance(qa), 0.0};
  const double at_b = localDistance(qb);
  if (at_b < best.distance) best = {at_b, 1.0};
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0}) {
      const Approach c = pointToSegment(Vec2(sx * half_length_, sy * half_width_), qa, qb);
      if (c.distance < best.distance) best = c;
    }
  return best;
}

}  // namespace mrcr::validate
