// GraspTarget: where a robot may stand to pick one object (paper Sec. II-B grasp planner;
// MODEL.md "Gripper reach"). The target region is the band of points whose distance to the
// rectangle lies in [r + m, r + g - m] (m = clearance margin, so rounding never leaves [r, r+g]),
// inside the free box and outside every other present polygon. Candidates offered to the search:
// the point of the band's outer curve closest to a settled vertex, and fixed samples on that
// curve (per side and at the corners) for when the closest point is covered or hidden.
#pragma once
#include <vector>

#include "engine/geometry/RoundedRect.hpp"
#include "engine/motion/VisibilityGraph.hpp"

namespace mrcr {

class GraspTarget {
 public:
  GraspTarget(const Object& object, double inner, double outer, int samples_per_side,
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

  struct Sample {
    Vec2 position{0, 0};
    bool in_free_box = false;
    ObjectSet covered_by;  // objects whose polygon strictly contains the sample
  };
  const std::vector<Sample>& samples() const { return samples_; }
  static bool usable(const Sample& s, const ObjectSet& present) {
    return s.in_free_box && !s.covered_by.intersects(present);
  }
  const OrientedRect& rect() const { return rect_; }
  double outer() const { return outer_; }

 private:
  OrientedRect rect_;
  double inner_, outer_;
  std::vector<Sample> samples_;
};

}  // namespace mrcr
