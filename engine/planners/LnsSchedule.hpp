// LnsSchedule: the lns planner's plan (engine/planners/Lns.cpp) as one sequence of visits per
// robot, and its exact timing. A visit is an object and the exit its trip returns to; the plan is
// re-timed through the TimingModel (MODEL.md "A trip", "Lookahead"), the one place where every
// planner's trips get their times, so every schedule retime() returns is a valid plan and its
// makespan is the makespan of the trips it writes.
//
// Re-timing is list scheduling over the sequences, as every planner dispatches (DecisionState::
// nextRobot): the robot released first (ties: the lower exit, then the lower index) plans the
// next visit of its sequence. When that object cannot be reached yet (it stands behind objects
// that other robots' later visits remove) the robot is passed over and the next robot in release
// order plans instead; the passed-over robot plans again at its own release, and with lookahead
// its path may then cross the places those visits free, waiting for their lifts. A sequence in
// which no robot can go on is refused (nullopt). A visit whose exit cannot be reached from its
// grasp point in the state re-timing meets takes the timing model's choice (kBestExit) instead.
//
// The objective (improves()): the makespan, then the sum of the robots' finish times, so that a
// move that leaves the makespan but frees a robot earlier counts (plateaus still progress).
#pragma once
#include <optional>
#include <vector>

#include "engine/plan/Plan.hpp"
#include "engine/timing/TimingModel.hpp"

namespace mrcr {

struct LnsVisit {
  int object = 0;        // engine index
  int exit = kBestExit;  // the return exit; kBestExit: the timing model's choice
  bool operator==(const LnsVisit&) const = default;
};
using LnsRobotSequence = std::vector<LnsVisit>;
using LnsSequences = std::vector<LnsRobotSequence>;  // one per robot

struct LnsSchedule {
  std::vector<TripPlan> trips;           // in dispatch order
  std::vector<std::vector<int>> tripOf;  // tripOf[robot][i]: the index in `trips` of its i-th visit
  std::vector<double> finish;            // per robot: its last drop end, 0 without trips
  double makespan = 0;
  double finishSum = 0;

  const TripPlan& visit(int robot, int i) const { return trips[tripOf[robot][i]]; }
  int robots() const { return static_cast<int>(tripOf.size()); }
  // The sequences with each visit's exit as timed (explicit), so that re-timing them again gives
  // these trips.
  LnsSequences sequences() const;
  std::vector<Trip> materialize(const TimingModel& model) const;
};

// The schedule of `sequences` (every object of the instance once), or nullopt when re-timing
// meets a state in which no robot's next visit can be planned.
std::optional<LnsSchedule> retime(const TimingModel& model, const LnsSequences& sequences);

// True when `candidate` is better than `incumbent`: a shorter makespan (by more than a relative
// 1e-9), or a makespan no longer and a smaller sum of finish times (by as much).
bool improves(const LnsSchedule& candidate, const LnsSchedule& incumbent);

// The sequences of a complete plan's trips (object fields are file ids): each robot's trips by
// departure, with their exits. Throws InputError, prefixed by `source`, when the trips do not
// remove every object of the instance exactly once with robots 0..robots-1.
LnsSequences sequencesOfTrips(const Instance& instance, int robots, const std::vector<Trip>& trips,
                              const std::string& source);

}  // namespace mrcr
