// RoundedRect: rectangle frame queries and the exact first entry of a polyline into a rounded
// rectangle (MODEL.md "Lookahead").
#include "engine/geometry/RoundedRect.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mrcr {

OrientedRect::OrientedRect(const Object& object)
    : center_(object.center),
      axis_(std::cos(object.yaw), std::sin(object.yaw)),
      half_length_(object.length / 2),
      half_width_(object.width / 2) {}

Vec2 OrientedRect::toLocal(const Vec2& p) const {
  const Vec2 d = p - center_;
  return {axis_.dot(d), axis_.x() * d.y() - axis_.y() * d.x()};
}

Vec2 OrientedRect::toWorld(const Vec2& local) const {
  return center_ + local.x() * axis_ + local.y() * Vec2(-axis_.y(), axis_.x());
}

Vec2 OrientedRect::closestPoint(const Vec2& p) const {
  const Vec2 l = toLocal(p);
  return toWorld({std::clamp(l.x(), -half_length_, half_length_), std::clamp(l.y(), -half_width_, half_width_)});
}

Vec2 OrientedRect::closestPointAtOffset(const Vec2& p, double offset) const {
  const Vec2 q = closestPoint(p);
  const Vec2 d = p - q;
  return q + d * (offset / d.norm());
}

namespace {

// The open interval of t in which a + t d lies in the open box |x| < hx, |y| < hy (slab method).
// Returns false when it is empty.
bool openBoxInterval(const Vec2& a, const Vec2& d, double hx, double hy, double& t0, double& t1) {
  t0 = -std::numeric_limits<double>::infinity();
  t1 = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 2; ++axis) {
    const double h = axis == 0 ? hx : hy;
    if (d[axis] == 0) {
      if (std::abs(a[axis]) >= h) return false;
      continue;
    }
    double lo = (-h - a[axis]) / d[axis], hi = (h - a[axis]) / d[axis];
    if (lo > hi) std::swap(lo, hi);
    t0 = std::max(t0, lo);
    t1 = std::min(t1, hi);
  }
  return t0 < t1;
}

// The open interval of t in which |a + t d - c| < radius.
bool openDiscInterval(const Vec2& a, const Vec2& d, const Vec2& c, double radius, double& t0, double& t1) {
  const Vec2 f = a - c;
  const double qa = d.squaredNorm(), qb = f.dot(d), qc = f.squaredNorm() - radius * radius;
  if (qa == 0) {
    if (qc >= 0) return false;
    t0 = -std::numeric_limits<double>::infinity();
    t1 = std::numeric_limits<double>::infinity();
    return true;
  }
  const double disc = qb * qb - qa * qc;
  if (disc <= 0) return false;
  const double root = std::sqrt(disc);
  t0 = (-qb - root) / qa;
  t1 = (-qb + root) / qa;
  return true;
}

}  // namespace

bool OrientedRect::lineInterval(const Vec2& p, const Vec2& d, double offset, double& t0, double& t1) const {
  // As in firstEntryArcLength: the union of two open boxes and four open corner discs; the line
  // meets the convex union in one interval, from the smallest piece start to the largest end.
  const Vec2 start = toLocal(p);
  const Vec2 dir = toLocal(p + d) - start;
  const double a = half_length_, b = half_width_;
  const Vec2 corners[4] = {{-a, -b}, {a, -b}, {a, b}, {-a, b}};
  t0 = std::numeric_limits<double>::infinity();
  t1 = -std::numeric_limits<double>::infinity();
  double s0 = 0, s1 = 0;
  const auto take = [&](bool nonempty) {
    if (!nonempty) return;
    t0 = std::min(t0, s0);
    t1 = std::max(t1, s1);
  };
  take(openBoxInterval(start, dir, a + offset, b, s0, s1));
  take(openBoxInterval(start, dir, a, b + offset, s0, s1));
  for (const Vec2& c : corners) take(openDiscInterval(start, dir, c, offset, s0, s1));
  return t0 < t1;
}

std::optional<double> firstEntryArcLength(const std::vector<Vec2>& polyline, const Object& object, double radius) {
  // {dist < radius} is the union of two open boxes (the rectangle stretched along each axis) and
  // four open corner discs; it is convex, so a segment meets it in one interval whose start is the
  // smallest start among the pieces.
  const OrientedRect rect(object);
  const double a = rect.halfLength(), b = rect.halfWidth();
  const Vec2 corners[4] = {{-a, -b}, {a, -b}, {a, b}, {-a, b}};
  double walked = 0;
  for (std::size_t i = 0; i < polyline.size(); ++i) {
    const Vec2 start = rect.toLocal(polyline[i]);
    const Vec2 d = i + 1 < polyline.size() ? Vec2(rect.toLocal(polyline[i + 1]) - start) : Vec2(0, 0);
    double entry = std::numeric_limits<double>::infinity();
    double t0 = 0, t1 = 0;
    // Called after the interval is computed: t0 and t1 must not be read as arguments of the same
    // call that writes them (argument evaluation order is unspecified).
    const auto consider = [&](bool nonempty) {
      if (nonempty && t0 < 1 && t1 > 0) entry = std::min(entry, std::max(t0, 0.0));
    };
    consider(openBoxInterval(start, d, a + radius, b, t0, t1));
    consider(openBoxInterval(start, d, a, b + radius, t0, t1));
    for (const Vec2& c : corners) consider(openDiscInterval(start, d, c, radius, t0, t1));
    const double length = d.norm();
    if (entry <= 1) return walked + entry * length;
    walked += length;
  }
  return std::nullopt;
}

}  // namespace mrcr
