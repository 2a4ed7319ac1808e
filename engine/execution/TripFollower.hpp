// TripFollower: a robot's preferred velocity along one leg of its trip (paper Sec. V: robots
// follow their visibility-graph shortest paths; ORCA then bends the preferred velocity around
// other robots). The route is the plan's own waypoints: `path` (home -> grasp point, the shortest
// path among the objects present at planning) or `return` (grasp point -> home). Its segments are
// collision-free when the robot is on them, except a lookahead crossing (MODEL.md "Lookahead"):
// a segment through an object that the plan lifts first. If execution gets there early, the
// robot waits before the object until it is lifted.
#pragma once
#include <vector>

#include "engine/execution/ObstacleMap.hpp"

namespace mrcr {

struct Preference {
  Vec2 velocity{0, 0};
  // The preferred velocity ends this step exactly on `landing` (a waypoint or the leg's end);
  // when ORCA and the checks leave it unchanged, the robot is put exactly there.
  bool lands = false;
  Vec2 landing{0, 0};
  bool final_approach = false;      // heading for the leg's end
  bool waiting_for_object = false;  // stands before a lookahead crossing whose object is present
};

// The velocity from p towards `target` at `speed`, or the one landing on it within this step.
Preference towards(const Vec2& p, const Vec2& target, double dt, double speed);

class TripFollower {
 public:
  TripFollower() = default;
  // `route` runs from the robot's position to the leg's end; repeated points are dropped.
  // `own` is the object the leg approaches (-1 on a return) and `own_clearance` the clearance of
  // its grasp point, which the obstacle checks then allow.
  TripFollower(std::vector<Vec2> route, int own, double own_clearance);

  // Preferred velocity at `p` for a step of `dt` at top speed `speed`; `clearance` is the radius
  // ORCA sees objects with. Advances past waypoints that are reached or visible.
  Preference prefer(const Vec2& p, const ObstacleMap& map, double dt, double speed, double clearance);

  // The route length still ahead of p: the measure of progress for stall detection.
  double remaining(const Vec2& p) const;
  const Vec2& goal() const { return route_.back(); }
  const std::vector<Vec2>& route() const { return route_; }
  int own() const { return own_; }
  double ownClearance() const { return own_clearance_; }
  // The waypoint being approached, so that backing off can restore an earlier one.
  int next() const { return next_; }
  void setNext(int next) { next_ = std::clamp(next, 1, static_cast<int>(route_.size()) - 1); }

 private:
  std::vector<Vec2> route_;
  std::vector<double> suffix_;  // route length from waypoint i to the end
  int next_ = 1;
  int own_ = -1;
  double own_clearance_ = 0;
};

}  // namespace mrcr
