// Exact distances from points and segments to an oriented rectangle, for the validator's
// collision and reach rules (MODEL.md "Motion", "Instance: gripper reach").
// Written by hand rather than taken from engine/geometry or Boost.Geometry on purpose: the
// validator must share no geometry code with the planners it checks, and it needs the segment
// parameter of the closest point (to report the instant of a violation), which
// boost::geometry::distance does not give.
#pragma once
#include "engine/model/Instance.hpp"

namespace mrcr::validate {

// A filled rectangle in its own frame: centre, unit axis along its length, half extents.
class Rectangle {
 public:
  explicit Rectangle(const Object& o);

  // Distance from p to the filled rectangle; 0 inside or on the boundary.
  double distanceTo(const Vec2& p) const;
  // Radius of the smallest disc about the centre holding the rectangle (for quick rejection).
  double circumradius() const { return circumradius_; }
  const Vec2& center() const { return center_; }

  // The closest approach of the segment a -> b to the rectangle: the distance and the segment
  // parameter s in [0, 1] where it is first attained (a + s (b - a)).
  struct Approach {
    double distance;
    double s;
  };
  Approach closestApproach(const Vec2& a, const Vec2& b) const;

 private:
  Vec2 toLocal(const Vec2& p) const;
  double localDistance(const Vec2& q) const;

  Vec2 center_;
  double cos_, sin_;
  double half_length_, half_width_;
  double circumradius_;
};

// Distance from p to the segment a -> b, with the parameter of the closest point.
Rectangle::Approach pointToSegment(const Vec2& p, const Vec2& a, const Vec2& b);

}  // namespace mrcr::validate
