// Robot-robot separation (MODEL.md "Motion: robot-robot separation", "Inside and outside"):
// the smallest distance between the centres of two robots at an instant when both are inside,
// computed in continuous time. A robot is inside during each trip from its departure (first
// waypoint of `path`) to its arrival home (last waypoint of `return`), closed at both ends, and
// moves linearly between waypoints; on every common time interval of two linear motions the
// closest approach is the minimum of a quadratic in time, taken exactly.
// Part of the independent validator: it reads only the plan's waypoints.
#pragma once
#include <optional>
#include <vector>

#include "engine/plan/Plan.hpp"

namespace mrcr {

// Where two robots came closest: centre distance, instant, robots and trips (indices into
// Plan::trips). robot_a < robot_b.
struct RobotApproach {
  double distance = 0;
  double time = 0;
  int robot_a = -1, robot_b = -1;
  int trip_a = -1, trip_b = -1;
};

struct SeparationMeasure {
  // The smallest centre distance over the whole plan; nullopt when no two robots are ever
  // inside at the same instant.
  std::optional<RobotApproach> closest;
  // Per pair of trips of different robots that are inside at once and come closer than the
  // `limit` passed to measureSeparation: that pair's closest approach. Ordered by time.
  std::vector<RobotApproach> below_limit;
};

// Sweeps the trips in order of departure keeping the trips still inside, so each trip is
// compared only with the trips of other robots inside during its own interval (at most k - 1
// at a time in a valid plan), and each such pair costs the waypoints of their common interval.
// Waypoints whose time goes back are skipped (the validator reports them as time-order
// violations); a trip with an empty leg has no inside interval.
SeparationMeasure measureSeparation(const Plan& plan, double limit);

}  // namespace mrcr
