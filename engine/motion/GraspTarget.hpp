// GraspTarget: where a robot may stand to pick one object (paper Sec. II-B grasp planner;
// MODEL.md "Gripper reach"). The target region is the band of points whose distance to the
// rectangle lies in [r + m, r + g - m] (m = clearance margin, so rounding never leaves [r, r+g]),
// inside the free box and outside every other present polygon (objects and static obstacles). A shortest path to the
// band ends on its outer curve, at a point of one of these kinds (the candidates offered to the search):
//  - the point of the curve closest to the path's last bend u (a settled vertex);
//  - where a ray from u continuing one of the edges of u's polygon first meets the curve (the
//    closest point is hidden behind u's own polygon, so the path leaves u as steeply as it can);
//  - an end of a free arc of the curve: where the curve crosses another object's polygon or the
//    edge of the free box (or a static obstacle's polygon). These are fixed points, like the samples below, so their
//    freedom in a set S is a mask test. Without them a target whose band is free only in a narrow window between
//    neighbours came out unreachable (found by tests/test_reference_motion.cpp);
//  - fixed samples on the curve (per side and at the corners), kept as a cheap safety net.
#pragma once
#include <optional>
#include <vector>

#include "engine/geometry/RoundedRect.hpp"
#include "engine/motion/VisibilityGraph.hpp"

namespace mrcr {

class GraspTarget {
 public:
  // `self`: the object's index in `graph` (its own polygon does not cut its band).
  GraspTarget(const Object& object, int self, double inner, double outer, int samples_per_side,
              const VisibilityGraph& graph);

  // Distance band only; the caller checks freedom.
  bool inBand(const Vec2& p) const {
    const double d = rect_.distanceTo(p);
    return d >= inner_ && d <= outer_;
  }
  // A lower bound on the remaining path length from p (1-Lipschitz, so A* stays consistent).
  double remainingLowerBound(const Vec2& p) const { return std::max(0.0, rect_.distanceTo(p) - outer_); }
  // For p outside the band: the closest point of the outer curve.
  Vec2 closestOuterPoint(const Vec2& p) const { return rect_.closestPointAtOffset(p, outer_); }
  // For p outside the band: where the ray p + t d (t > 0) first meets the outer curve, if it does.
  std::optional<Vec2> rayHit(const Vec2& p, const Vec2& d) const {
    double t0 = 0, t1 = 0;
    if (!rect_.lineInterval(p, d, outer_, t0, t1) || t0 <= 0) return std::nullopt;
    return p + t0 * d;
  }

  struct Sample {
    Vec2 position{0, 0};
    bool in_free_box = false;
    std::vector<int> covered_by;  // polygons (objects, obstacles) strictly containing the sample
  };
  const std::vector<Sample>& samples() const { return samples_; }
  static bool usable(const Sample& s, const ObjectSet& present) {
    return s.in_free_box && !VisibilityGraph::anyPresent(s.covered_by, present);
  }
  const OrientedRect& rect() const { return rect_; }
  double outer() const { return outer_; }

 private:
  OrientedRect rect_;
  double inner_, outer_;
  std::vector<Sample> samples_;
};

}  // namespace mrcr
