// Feasibility (MODEL.md "Reachable"): an object can ever be removed iff it is in the closure of
// "remove anything reachable" from the full set, because removing objects never makes another
// one unreachable. Every planner may assume a feasible instance; `mrcr solve` checks first.
#pragma once
#include <string>
#include <vector>

#include "engine/motion/MotionCostCache.hpp"

namespace mrcr {

// Indices of the objects that can never be reached (empty for a feasible instance).
std::vector<int> neverReachable(MotionCostCache& motion);

// Objects that overlap a robot standing at the home of some exit (MODEL.md "Home"): no robot
// can start or return there, which is why everything is unreachable. Messages name these
// rather than "the walls".
struct HomeCover {
  int object;  // index
  int exit;
};
std::vector<HomeCover> objectsCoveringHomes(const Instance& instance);
// " (object id 3 covers the home of exits[0])", or "" when no object covers a home.
std::string describeHomeCovers(const Instance& instance);

}  // namespace mrcr
