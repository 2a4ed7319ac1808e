// SnapshotSvg: the picture of `mrcr render INSTANCE PLAN --time T`: the state of a plan at time T
// (PlanState; MODEL.md "Inside and outside"): static obstacles, the objects still present, robots
// inside as discs in their colours with the object they carry on them, and below the room, per
// exit, who is dropping, waiting or idle outside. Labels never overlap (LabelPlacer): an id that
// has no room beside its object gets a leader line, and where objects are too dense for that the
// rest go to a legend table under the picture.
#pragma once
#include <string>

#include "engine/model/Instance.hpp"
#include "engine/plan/Plan.hpp"

namespace mrcr {

// The plan must be of `instance` (requirePlanOfInstance).
std::string renderSnapshotSvg(const Instance& instance, const Plan& plan, double time);

}  // namespace mrcr
