// WaypointMerge: the executed trajectory has one waypoint per simulation step; consecutive steps
// on one line at one speed say nothing that their end points do not, so they are merged and
// files stay small. Only merges that move no point of the motion by more than `tolerance` (m):
// the motion the checks approved is the motion written.
#pragma once
#include <vector>

#include "engine/plan/Plan.hpp"

namespace mrcr {

std::vector<Waypoint> mergeCollinear(const std::vector<Waypoint>& steps, double tolerance = 1e-9);

}  // namespace mrcr
