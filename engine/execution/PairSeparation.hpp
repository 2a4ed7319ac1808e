// PairSeparation: the exact, continuous-time robot-robot check of one step (MODEL.md "Robot-robot
// separation": at every instant at which two robots are inside, their centres are >= 2 r apart).
// Both robots move linearly during a step, so their distance is that of a point moving linearly,
// whose minimum has a closed form. ORCA chooses velocities that are collision-free only up to
// its own tolerances; this check is what the guarantee rests on.
#pragma once
#include "engine/model/Instance.hpp"

namespace mrcr {

// The smallest |d0 + s (d1 - d0)| over s in [0, 1]: the closest approach of two robots whose
// difference of positions goes from d0 to d1 during the step.
double closestApproach(const Vec2& d0, const Vec2& d1);

// The largest fraction f in [0, 1] of its displacement `move` that robot a may make, from a0,
// while robot b goes from b0 to b1, keeping their centres >= `separation` apart over the whole
// step. f = 0 (standing still) must already be safe; bisection keeps that invariant.
double allowedFraction(const Vec2& a0, const Vec2& move, const Vec2& b0, const Vec2& b1, double separation);

}  // namespace mrcr
