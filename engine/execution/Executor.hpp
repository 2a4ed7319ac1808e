// Executor: `mrcr execute` as a library call (paper Sec. V; MODEL.md "Robot-robot separation":
// an executed plan is a separated plan). A tiny facade over the simulation, as RVO2's
// RVOSimulator is over its agents: it checks that the plan can be executed on the instance,
// runs the Simulation and writes the executed plan, whose stats.execution records the method,
// the source plan's planner and makespan, the executed makespan, the smallest separation seen,
// the steps, the stalls, the resolution ("reactive", or "separated re-timing" when a stall
// persisted and the last resort of SeparatedFallback.hpp re-timed the plan; then
// separated_retiming names the stall's robots, place and time) and the wall time.
#pragma once
#include <string>

#include "engine/execution/ExecutionOptions.hpp"
#include "engine/plan/Plan.hpp"

namespace mrcr {

struct ExecutionOutcome {
  bool completed = false;
  Plan plan;            // the executed plan (separated = true) when completed
  std::string failure;  // one line naming the robots and places when not (only if even the
                        // separated re-timing cannot replay the plan)
};

// Throws InputError (naming `plan_source` and the trip or field) when the plan cannot be executed
// on the instance: wrong instance, status without trips, robots, objects or exits out of range,
// a trip without waypoints, a grasp point out of reach, an unknown method, a bad time step.
ExecutionOutcome executePlan(const Instance& instance, const Plan& plan, const ExecutionOptions& options,
                             const std::string& plan_source = "plan");

}  // namespace mrcr
