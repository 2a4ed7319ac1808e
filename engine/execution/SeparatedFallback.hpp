// SeparatedFallback: the last resort of `mrcr execute` (MODEL.md "Robot-robot separation"). When
// the reactive run cannot complete (a stall persists after StallResolver and the completion
// fallback of SimulationFallback.cpp, or the simulated-time bound is reached), the executor
// abandons the reactive motion and re-times the whole plan with the separated timing of
// SeparatedReplay (path-velocity decomposition against the trips booked before: a trip can
// always wait until the room is empty, so the re-timing never fails on a plan the timing model
// can replay). The robots then follow that timing; the executed plan is separated by
// construction and keeps every robot's objects, order and exits.
#pragma once
#include <optional>
#include <string>

#include "engine/model/Instance.hpp"
#include "engine/plan/Plan.hpp"
#include "engine/timing/SeparatedReplay.hpp"

namespace mrcr {

// The plan's trip sequence re-timed with separation, under the plan's own lookahead setting
// (stats.lookahead; on when absent), or the other one if its sequence does not replay under it.
// nullopt, with `why` set, if neither replays (a plan no planner of the engine writes).
std::optional<SeparatedPlan> retimeSeparated(const Instance& instance, const Plan& plan, std::string& why);

}  // namespace mrcr
