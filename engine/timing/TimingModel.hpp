// TimingModel: turns "robot j removes object o next" into a timed trip that satisfies MODEL.md
// ("A trip", "Lookahead"), given a DecisionState. Every planner builds plans through it, so every
// plan any planner writes obeys the same timing rules:
//  - the trip departs home at the robot's release time (lookahead on) or, with lookahead off, at
//    the first instant the object is reachable among the objects standing then;
//  - with lookahead on, the path may cross the place of an assigned object that another robot
//    lifts first: the robot waits just outside that object's footprint until the lift. Which
//    pending objects to treat this way is chosen to finish the trip earliest (treating none of
//    them that way is one of the options, so lookahead never makes a single trip later);
//  - pick, return at full speed, and a drop slot at the trip's exit: at most that exit's
//    `capacity` robots drop at once, the others queue at its home. With one exit the return
//    retraces the path (as the paper's robots do); with several (MODEL.md "A trip") the trip
//    departs from the home of the exit its robot is at and returns by the shortest path in the
//    free space after the lift (MotionCostCache::queryReturn) to the exit of its choice: by
//    default the one whose drop ends earliest (ties: the lower exit index).
// plan() has no side effects; apply() commits; materialize() writes the timed waypoints.
// A sub-problem's model (FixedTrips below; the lns planner's windows) plans some trips while
// others stay as they are: their objects may stand throughout, and their lifts may be known to a
// trip only from some time on.
// With a SeparationBooking (MODEL.md "Robot-robot separation"), plan() re-times the trip it
// would make against the trips booked so far (same path, later departure or longer waits) and
// apply() books it: the model then follows one sequence of decisions (replay), not a search
// tree, because the booked trajectories are history that DecisionState does not hold.
#pragma once
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "engine/motion/MotionCostCache.hpp"
#include "engine/motion/MotionResult.hpp"
#include "engine/plan/Plan.hpp"
#include "engine/timing/DecisionState.hpp"
#include "engine/timing/SeparationBooking.hpp"
#include "engine/timing/TripWalk.hpp"

namespace mrcr {

struct TripPlan {
  int robot = 0, object = 0;
  int from_exit = 0, exit = 0;  // the exit it departs from; the exit it returns to
  double depart = 0, arrive = 0, lift = 0, home = 0, drop_start = 0, drop_end = 0;
  const MotionResult* motion = nullptr;  // path home -> grasp (owned by the cache)
  const MotionResult* back = nullptr;    // return grasp -> home of `exit`; nullptr: retraced
  std::vector<PathWait> waits;           // sorted by arc
};

// plan()'s exit argument: the return exit the trip ends earliest at.
inline constexpr int kBestExit = -1;

// A sub-problem's view of the trips outside it (engine/planners/LnsWindowSolve.hpp).
struct FixedTrips {
  // Obstacles for every trip the model plans, never lifted within the sub-problem (trips outside
  // it lift them later). Kept here rather than as pending lifts at +infinity, which would cost
  // every plan() one lookahead option per object and every A* state their encoding.
  ObjectSet standing;
  // Per object (empty: every lift is known): a trip whose robot is released before this time
  // does not know the object's pending lift, so the object is an obstacle for that whole trip
  // (no lookahead crossing, no departure at that lift with lookahead off, standing for the
  // return). A plan re-timed dispatch by dispatch (DecisionState::nextRobot) knows exactly the
  // lifts of the trips dispatched before, those that depart no later than the one it plans.
  std::vector<double> knownFrom;
};

class TimingModel {
 public:
  // `separation`: nullptr for the paper's model (robots ignore each other); otherwise the
  // booking that plan() times against and apply() adds to (not owned).
  TimingModel(MotionCostCache& motion, bool lookahead, SeparationBooking* separation = nullptr);
  // A sub-problem's model (no separation).
  TimingModel(MotionCostCache& motion, bool lookahead, FixedTrips fixed);

  const Instance& instance() const { return instance_; }
  MotionCostCache& motion() const { return motion_; }
  bool lookahead() const { return lookahead_; }
  bool separated() const { return separation_ != nullptr; }

  // The root state of a plan for `robots` robots (each at its start exit).
  DecisionState initialState(int robots) const {
    return DecisionState::initial(robots, instance_.size(), instance_.exitCount());
  }

  // The trip of `robot` for `object` from `state` returning to `exit` (kBestExit: the exit whose
  // drop ends earliest), or nullopt if the object cannot be reached (never, given the unassigned
  // objects; or, with lookahead off, never before they move) or, with several exits, `exit` not
  // from the grasp point.
  std::optional<TripPlan> plan(const DecisionState& state, int robot, int object, int exit = kBestExit) const;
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
  // The earliest start >= t of a drop at `exit` given the state's bookings there.
  double earliestDropStart(const DecisionState& state, double t, int exit = 0) const;

 private:
  std::optional<TripPlan> planAt(const DecisionState& state, int robot, int object, double depart,
                                 const ObjectSet& obstacles, std::span<const PendingLift> crossed, int exit) const;
  // planAt with the approach already looked up.
  std::optional<TripPlan> planOn(const DecisionState& state, int robot, int object, double depart,
                                 const MotionResult& m, std::span<const PendingLift> crossed, int exit) const;

  // Arrival, lift, home and drop of a trip whose departure, waits and exits are set (with
  // several exits its return path is looked up here).
  void finishTiming(const DecisionState& state, TripPlan& tp) const;
  // With several exits: sets the trip's return exit (`exit`, or the earliest drop end), its return
  // path and the times after the lift; false if no wanted exit is reachable from the grasp point.
  bool chooseReturn(const DecisionState& state, TripPlan& tp, int exit) const;
  // Home and drop times of a trip whose lift and return are set.
  // `legs`: the lengths of outbound's legs (MotionResult::legs) when outbound is the path itself;
  // null otherwise.
  void finishReturn(const DecisionState& state, TripPlan& tp, const std::vector<Vec2>& outbound,
                    const std::vector<double>* legs) const;
  void separate(const DecisionState& state, TripPlan& tp) const;
  // A sub-problem's obstacles beyond the state's for a trip of a robot released at t0: the
  // standing objects and the pending ones whose lift it does not know (FixedTrips).
  ObjectSet fixedObstacles(const DecisionState& state, double t0) const;
  // Where a trip on approach `m` waits for `object`'s lift: just before its footprint (snapped to
  // a vertex closer than the setback), or NaN if the path never comes near it.
  double waitArc(const MotionResult& m, int object) const;
  bool liftKnown(int object, double t0) const { return fixed_.knownFrom.empty() || fixed_.knownFrom[object] <= t0; }

  const Instance& instance_;
  MotionCostCache& motion_;
  bool lookahead_;
  SeparationBooking* separation_;
  FixedTrips fixed_;
  bool hasFixed_ = false;
  std::uint64_t serial_;  // unique per model in the process (waitArc's memo key)
};

// Replays a removal order (object, robot) through the timing model (separated, if the model
// has a booking: then each trip is booked in this order). The order must be a valid
// removal order: each object reachable once the objects before it are gone (lookahead on), or
// reachable after waiting for their lifts (lookahead off). Returns the trips in that order, or
// nullopt if some object cannot be reached.
struct Assignment {
  int object, robot;
  int exit = kBestExit;  // the return exit (kBestExit: the timing model's choice)
};
struct Schedule {
  std::vector<Trip> trips;
  double makespan = 0;
};
std::optional<Schedule> replay(const TimingModel& model, int robots, const std::vector<Assignment>& order);

}  // namespace mrcr
