// RoundedRect: an object's rectangle in its own frame and the rounded rectangles
// {x : dist(x, rect) <= radius} around it: the robot's collision zone (MODEL.md "Collision with
// objects"), the grasp band (MODEL.md "Gripper reach") and the lookahead entry point used by the
// timing model (MODEL.md "Lookahead", paper Sec. IV).
#pragma once
#include <cmath>
#include <optional>
#include <vector>

#include "engine/model/Instance.hpp"

namespace mrcr {

// The rectangle of an Object with its frame precomputed, so distance queries need no trigonometry.
class OrientedRect {
 public:
  explicit OrientedRect(const Object& object);

  const Vec2& center() const { return center_; }
  double halfLength() const { return half_length_; }
  double halfWidth() const { return half_width_; }
  double halfDiagonal() const { return std::hypot(half_length_, half_width_); }

  Vec2 toLocal(const Vec2& p) const;
  Vec2 toWorld(const Vec2& local) const;
  // Closest point of the filled rectangle to p (p itself when inside).
  Vec2 closestPoint(const Vec2& p) const;
  double distanceTo(const Vec2& p) const { return (p - closestPoint(p)).norm(); }
  // The point at distance `offset` (> 0) from the rectangle closest to p, for p farther than
  // `offset`: p moved straight towards the rectangle.
  Vec2 closestPointAtOffset(const Vec2& p, double offset) const;
  // The open interval (t0, t1) of the line p + t d (world frame, d != 0) inside the open rounded
  // rectangle {x : dist(x, rect) < offset}, which is convex, so the interval is one piece.
  // False when the line misses it.
  bool lineInterval(const Vec2& p, const Vec2& d, double offset, double& t0, double& t1) const;

 private:
  Vec2 center_, axis_;
  double half_length_, half_width_;
};

// Arc length along `polyline` of the first point whose distance to the object's rectangle is
// < radius (the infimum, so the point itself is at distance == radius unless the polyline starts
// inside); nullopt if the polyline never comes that close.
std::optional<double> firstEntryArcLength(const std::vector<Vec2>& polyline, const Object& object, double radius);

}  // namespace mrcr
