// ClosestApproach: exact continuous-time distance questions about robot centres that move
// linearly between timed waypoints (MODEL.md "Motion", "Robot-robot separation"). Everything is
// a quadratic in time solved in closed form, never a sampling: between two waypoints the
// difference of two centres is affine in time, so its squared length is a quadratic.
#pragma once
#include <optional>

#include "engine/model/Instance.hpp"

namespace mrcr {

// A centre moving linearly from `a` at time t0 to `b` at time t1 (t0 <= t1; a == b is a wait).
struct TimedSegment {
  Vec2 a{0, 0}, b{0, 0};
  double t0 = 0, t1 = 0;
  Vec2 velocity() const { return t1 > t0 ? Vec2((b - a) / (t1 - t0)) : Vec2(0, 0); }
  Vec2 at(double t) const { return a + velocity() * (t - t0); }
};

// A closed interval of times [lo, hi], lo <= hi (a conflict at a single instant counts: MODEL.md's
// inside intervals are closed).
struct TimeInterval {
  double lo, hi;
};

// The smallest distance between the two centres over the times both segments cover, or
// +infinity when the time intervals do not meet.
double closestApproach(const TimedSegment& p, const TimedSegment& q);

// The times in [q.t0, q.t1] at which q's centre is closer than `d` (or exactly `d`) to the fixed point `p`.
std::optional<TimeInterval> closerThan(const Vec2& p, const TimedSegment& q, double d);

// `p` is given in times relative to a start s still to be chosen (it runs over [s + p.t0,
// s + p.t1]). Returns the starts s for which p comes closer than `d` (or exactly `d`) to q at some common instant:
// a convex set, so an interval. Exact: the extremes of s over {(s, t): t - s in [p.t0, p.t1],
// t in [q.t0, q.t1], |p(t - s) - q(t)| <= d} lie at the parallelogram's corners, where its edges
// cross the ellipse |.| = d, or at the ellipse's points with a tangent parallel to the t axis.
std::optional<TimeInterval> conflictingStarts(const TimedSegment& p, const TimedSegment& q, double d);

}  // namespace mrcr
