// Feasibility (MODEL.md "Reachable"): an object can ever be removed iff it is in the closure of
// "remove anything reachable" from the full set, because removing objects never makes another
// one unreachable. Every planner may assume a feasible instance; `mrcr solve` checks first.
#pragma once
#include <vector>

#include "parallel/MotionCostCache.hpp"

namespace mrcr {

// Indices of the objects that can never be reached (empty for a feasible instance).
std::vector<int> neverReachable(MotionCostCache& motion);

}  // namespace mrcr
