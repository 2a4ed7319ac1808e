// TimingModel: turns "robot j removes object o next" into a timed trip that satisfies MODEL.md
// ("A trip", "Lookahead"), given a DecisionState. Every planner builds plans through it, so every
// plan any planner writes obeys the same timing rules:
//  - the trip departs home at the robot's release time (lookahead on) or, with lookahead off, at
//    the first instant the object is reachable among the objects standing then;
//  - with lookahead on, the path may cross the place of an assigned object that another robot
//    lifts first: the robot waits just outside that object's footprint until the lift. Which
//    pending objects to treat this way is chosen to finish the trip earliest (treating none of
//    them that way is one of the options, so lookahead never makes a single trip later);
//  - pick, retraced return at full speed, and a drop slot at the exit: at most `capacity` robots
//    drop at once, the others queue at home.
// plan() has no side effects; apply() commits; materialize() writes the timed waypoints.
#pragma once
#include <optional>
#include <vector>

#include "engine/motion/MotionResult.hpp"
#include "engine/plan/Plan.hpp"
#include "engine/timing/DecisionState.hpp"
#include "parallel/MotionCostCache.hpp"

namespace mrcr {

// A wait on the way out: stop at arc length `arc` along the path until `until`.
struct PathWait {
  double arc;
  double until;
};

struct TripPlan {
  int robot = 0, object = 0;
  double depart = 0, arrive = 0, lift = 0, home = 0, drop_start = 0, drop_end = 0;
  const MotionResult* motion = nullptr;   // path home -> grasp (owned by the cache)
  std::vector<PathWait> waits;            // sorted by arc
};

class TimingModel {
 public:
  TimingModel(MotionCostCache& motion, bool lookahead);

  const Instance& instance() const { return instance_; }
  MotionCostCache& motion() const { return motion_; }
  bool lookahead() const { return lookahead_; }

  // The trip of `robot` for `object` from `state`, or nullopt if the object cannot be reached
  // (never, given the unassigned objects; or, with lookahead off, never before they move).
  std::optional<TripPlan> plan(const DecisionState& state, int robot, int object) const;
  // Commits the trip and prunes what no later trip can see.
  void apply(DecisionState& state, const TripPlan& trip) const;
  // With lookahead off a robot with nothing reachable waits for the next lift: returns false if
  // no pending lift is later than its release (nothing will ever change).
  bool idleUntilNextLift(DecisionState& state, int robot) const;
  // The trip as MODEL.md's timed waypoints (object as file id).
  Trip materialize(const TripPlan& trip) const;

  // Seconds to drive `length` metres at top speed (rounded up by a relative 1e-9 so that a
  // checker recomputing the speed never sees it above v).
  double travelTime(double length) const { return length / instance_.robot.max_speed * (1.0 + 1e-9); }
  // The earliest start >= t of a drop at the exit given the state's bookings.
  double earliestDropStart(const DecisionState& state, double t) const;

 private:
  std::optional<TripPlan> planAt(const DecisionState& state, int robot, int object, double depart,
                                 const ObjectSet& obstacles,
                                 const std::vector<PendingLift>& crossed) const;

  const Instance& instance_;
  MotionCostCache& motion_;
  bool lookahead_;
};

// Replays a removal order (object, robot) through the timing model. The order must be a valid
// removal order: each object reachable once the objects before it are gone (lookahead on), or
// reachable after waiting for their lifts (lookahead off). Returns the trips in that order, or
// nullopt if some object cannot be reached.
struct Assignment {
  int object, robot;
};
struct Schedule {
  std::vector<Trip> trips;
  double makespan = 0;
};
std::optional<Schedule> replay(const TimingModel& model, int robots, const std::vector<Assignment>& order);

}  // namespace mrcr
