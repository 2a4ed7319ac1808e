// PlanOfInstance: the check that a plan belongs to an instance before it is drawn (MODEL.md
// "Plan file": `instance` names the instance; trips name objects by file id, robots 0..k-1,
// exits 0..E-1). The drawing code indexes by these numbers, so a mismatch is bad input here,
// reported in one line, and never reaches it.
#pragma once
#include <string>

#include "engine/model/Instance.hpp"
#include "engine/plan/Plan.hpp"

namespace mrcr {

// Throws InputError naming `planPath` and the first field that does not fit `instance`.
// `requireSameName` also demands plan.instance == instance.name (the viewer compares plans of
// one instance side by side, so a plan of another instance is refused even if its ids fit).
void requirePlanOfInstance(const Instance& instance, const std::string& instancePath, const Plan& plan,
                           const std::string& planPath, bool requireSameName);

}  // namespace mrcr
