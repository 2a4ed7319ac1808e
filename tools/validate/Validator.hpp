// The independent plan checker: does a plan obey every rule of MODEL.md for its instance?
// It shares no code with the planners (no engine/geometry, engine/motion, planner or cache):
// every rule is recomputed from the plan's own waypoints with the validator's own geometry
// (RectDistance.hpp), so a bug in a planner cannot hide behind the same bug here.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "engine/model/Instance.hpp"
#include "engine/plan/Plan.hpp"
#include "tools/validate/Separation.hpp"
#include "tools/validate/Violation.hpp"

namespace mrcr {

// Every tolerance of the validator, in one place. Plans are written with full double precision,
// so these only absorb floating-point error of the planner's arithmetic, never a modelling
// shortcut: each is many orders of magnitude below any quantity of the model.
struct Tolerances {
  // Metres. Clearance >= r - length, robot separation >= 2r - length, reach within
  // [r - length, r + g + length], the box, and "same point" (path ends, repeated points of a
  // wait) all allow this much.
  double length = 1e-6;
  // Seconds. Event order: lift after pick, drops, trip sequence, return at lift, makespan.
  double time = 1e-6;
  // Relative. A segment may cover v * dt * (1 + speed_relative) + length metres.
  double speed_relative = 1e-6;
  // Seconds. Drop intervals are half-open [start, end): a robot may start dropping at the
  // instant another ends. Two intervals that overlap by no more than this do not conflict.
  double drop_overlap = 1e-9;
};

struct ValidatorOptions {
  Tolerances tolerances;
};

struct ValidationReport {
  std::vector<Violation> violations;
  // False when the status (infeasible, out_of_memory, or timeout without trips) leaves no
  // trips to check: MODEL.md "Plan file" checks only solved and timeout plans with trips.
  bool trips_checked = false;
  // The largest drop_end of the plan's trips: what its makespan must be.
  double makespan = 0;
  // MODEL.md "Motion": checkers always report the smallest centre distance of two robots both
  // inside, whether or not the plan claims separation; nullopt when no two robots are ever
  // inside at once (or no trips were checked).
  std::optional<RobotApproach> closest_robots;

  bool valid() const { return violations.empty(); }
};

ValidationReport validatePlan(const Instance& instance, const Plan& plan, const ValidatorOptions& options = {});

// The report's smallest robot distance in words, for the `valid makespan` line:
// "smallest robot distance 0.62 m (separated)" or "no two robots inside at once".
std::string describeSeparation(const ValidationReport& report, const Plan& plan);

}  // namespace mrcr
