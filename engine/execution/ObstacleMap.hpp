// ObstacleMap: what a robot must keep clear of during execution (MODEL.md "Motion"): the objects
// still present (an object is an obstacle until its real lift in the execution), the static
// obstacles, and the box [r, W - r] x [r, H - r] of the centre. Rectangles sit in a
// Boost.Geometry R-tree, so each query looks only at the rectangles near a robot.
// Two uses: ORCA's obstacle edges near a robot, and the exact check of a straight move that
// turns ORCA's choice (which can cut corners) into a motion that keeps clearance >= r.
#pragma once
#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <vector>

#include "engine/execution/OrcaLines.hpp"
#include "engine/geometry/RoundedRect.hpp"
#include "engine/model/Instance.hpp"

namespace mrcr {

class ObstacleMap {
 public:
  // Exact checks keep clearance r + exact_margin: planned paths keep r + 1e-5, the validator
  // accepts r - 1e-6, and this lies between with room for rounding on both sides.
  static constexpr double kExactMargin = 1e-7;

  explicit ObstacleMap(const Instance& instance);

  // Object `o` (instance index) is lifted: no longer an obstacle.
  void remove(int o);
  bool present(int o) const { return present_[o]; }

  // The largest s in [0, 1] such that the centre moving a -> a + s (b - a) keeps clearance
  // >= r + kExactMargin from every present rectangle and stays in the box. Object `own` (or -1)
  // is the robot's own target: against it `own_clearance` applies instead, so that a grasp
  // point at clearance below r + kExactMargin can still be reached.
  double safeFraction(const Vec2& a, const Vec2& b, int own = -1, double own_clearance = 0) const;
  // The straight move a -> b keeps clearance >= `clearance` from every present rectangle (no box).
  bool segmentClear(const Vec2& a, const Vec2& b, double clearance, int own = -1, double own_clearance = 0) const;

  // The present objects (instance indices, ascending) that the straight move a -> b comes closer
  // than `clearance` to.
  void blockers(const Vec2& a, const Vec2& b, double clearance, std::vector<int>& out) const;

  // ORCA's obstacle edges within `range` of p, nearest first, each seen with radius `radius`
  // (own target: `own_radius`); only edges that face p (p on their outer side), as in RVO2.
  void edgesNear(const Vec2& p, double range, double radius, int own, double own_radius,
                 std::vector<ObstacleEdge>& out) const;
  // ORCA lines that keep the centre inside the box at the end of a step of `dt` (hard lines).
  void addBoxLines(const Vec2& p, double dt, double reach, std::vector<OrcaLine>& lines) const;

  double clearanceTo(int o, const Vec2& p) const { return rects_[o].distanceTo(p); }
  int objectCount() const { return objects_; }

 private:
  using Point = boost::geometry::model::point<double, 2, boost::geometry::cs::cartesian>;
  using Box = boost::geometry::model::box<Point>;
  using Entry = std::pair<Box, int>;

  void query(const Vec2& lo, const Vec2& hi, std::vector<int>& out) const;
  double boxFraction(const Vec2& a, const Vec2& b) const;

  double radius_;
  Vec2 box_lo_, box_hi_;
  int objects_;  // rectangles [0, objects_) are objects, the rest static
  std::vector<OrientedRect> rects_;
  std::vector<std::array<Vec2, 4>> corners_;
  std::vector<Box> bounds_;
  std::vector<bool> present_;
  boost::geometry::index::rtree<Entry, boost::geometry::index::rstar<16>> tree_;
};

}  // namespace mrcr
