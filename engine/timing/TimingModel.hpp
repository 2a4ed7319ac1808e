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
// With a SeparationBooking (MODEL.md "Robot-robot separation"), plan() re-times the trip it
// would make against the trips booked so far (same path, later departure or longer waits) and
// apply() books it: the model then follows one sequence of decisions (replay), not a search
// tree, because the booked trajectories are history that DecisionState does not hold.
#pragma once
#include <optional>
#include <span>
#include <vector>

#include "engine/motion/MotionResult.hpp"
#include "engine/plan/Plan.hpp"
#include "engine/timing/DecisionState.hpp"
#include "engine/timing/SeparationBooking.hpp"
#include "engine/timing/TripWalk.hpp"
#include "engine/motion/MotionCostCache.hpp"

namespace mrcr {

struct TripPlan {
  int robot = 0, object = 0;
  double depart = 0, arrive = 0, lift = 0, home = 0, drop_start = 0, drop_end = 0;
  const MotionResult* motion = nullptr;   // path home -> grasp (owned by the cache)
  std::vector<PathWait> waits;            // sorted by arc
};

class TimingModel {
 public:
  // `separation`: nullptr for the paper's model (robots ignore each other); otherwise the
  // booking that plan() times against and apply() adds to (not owned).
  TimingModel(MotionCostCache& motion, bool lookahead, SeparationBooking* separation = nullptr);

  const Instance& instance() const { return instance_; }
  MotionCostCache& motion() const { return motion_; }
  bool lookahead() const { return lookahead_; }
  bool separated() const { return separation_ != nullptr; }

  // The trip of `robot` for `object` from `state`, or nullopt if the object cannot be reached
  // (never, given the unassigned objects; or, with lookahead off, never before they move).
  std::optional<TripPlan> plan(const DecisionState& state, int robot, int object) const;
  // Commits the trip and prunes what no later trip can see (and books it, with separation).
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
                                 const ObjectSet& obstacles, std::span<const PendingLift> crossed) const;

  // Arrival, lift, home and drop of a trip whose departure and waits are set.
  void finishTiming(const DecisionState& state, TripPlan& tp) const;
  void separate(const DecisionState& state, TripPlan& tp) const;

  const Instance& instance_;
  MotionCostCache& motion_;
  bool lookahead_;
  SeparationBooking* separation_;
};

// Replays a removal order (object, robot) through the timing model (separated, if the model
// has a booking: then each trip is booked in this order). The order must be a valid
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
