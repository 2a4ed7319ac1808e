// One broken rule of MODEL.md found by the validator, with where and when it happens and the
// measured value against the limit it breaks, so that a report line can be acted on.
#pragma once
#include <limits>
#include <string>

namespace mrcr {

// One kind per rule of MODEL.md; the comment names the part of MODEL.md it comes from.
enum class ViolationKind {
  InstanceName,        // Plan file: "instance" names the instance
  RobotCount,          // Instance: k >= 1
  LowerBound,          // Reachable: lower_bound (and T1 / k where it is one) <= a valid makespan
  StatusCarriesTrips,  // Plan file: an infeasible or out_of_memory plan carries no trips
  RobotIndex,          // Instance: robots 0..k-1
  ExitIndex,           // Instance: exits of the file
  UnknownObject,       // Plan file: "object" is an object id of the instance
  ObjectTwice,         // A trip: every object is lifted exactly once
  ObjectNever,         //   "
  EmptyLeg,            // Motion: a path or return has at least one waypoint
  PathStart,           // A trip 1: path starts at the home of the exit the robot is at
  PathEnd,             // A trip 1: path ends at the grasp point
  TimeOrder,           // Motion: waypoint times never decrease
  TooFast,             // Motion: speed at most v
  OutsideBox,          // Motion: centre in [r, W-r] x [r, H-r]
  GraspReach,          // Instance: dist(grasp, rectangle) in [r, r+g]
  PickTooShort,        // A trip 2: lift >= t_arrive + pick_time
  ReturnStart,         // A trip 3: return starts at the grasp point at time lift
  ReturnEnd,           // A trip 3: return ends at the home of the trip's exit
  DropBeforeArrival,   // A trip 4: drop_start >= arrival home
  DropTooShort,        // A trip 4: drop_end >= drop_start + drop_time
  ExitCapacity,        // A trip 4: at most capacity robots dropping at the same instant
  TripOverlap,         // A trip: next departure >= previous drop_end
  NegativeTime,        // Motion: times start at 0 (a robot's first departure)
  Collision,           // Motion: distance to every present object and static obstacle >= r
  Makespan,            // A trip: makespan = the largest drop_end
  Separation,          // Motion: a plan claiming separation keeps robots inside >= 2r apart
};

const char* toString(ViolationKind kind);

struct Violation {
  static constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

  ViolationKind kind;
  int trip = -1;  // index into Plan::trips, -1 for the whole plan
  int robot = -1;
  int object = -1;           // file id of the trip's object (or of the object the rule is about)
  int obstacle = -1;         // collision: file id of the object hit
  int static_obstacle = -1;  // collision: index of the static obstacle hit
  double time = kNone;       // the instant of the violation, when it has one
  double measured = kNone;
  double limit = kNone;
  std::string detail;  // what was measured against what, e.g. "clearance 0.2871 < r 0.3"
};

// One line: "trip 3 (robot 1, object 7) t=12.5: collision: clearance 0.2871 < r 0.3 ...".
std::string describe(const Violation& v);

}  // namespace mrcr
