// SubsetDpRebuild: turns a subset-DP sub-plan (SubsetDp.hpp; paper Sec. IV-B "with proper
// bookkeeping ... the task and motion plan") into a timed plan that satisfies MODEL.md, through
// the TimingModel ("rebuild the chosen sequence through the timing model and
// report that plan's makespan"). The DP's steps name a robot slot (the slot-th earliest released
// robot of the sub-plan it extends), not a robot, so there are two faithful readings:
//  - SlotRank: at replay, the robot whose real release is the slot-th earliest (ties: lower index);
//  - DpRobot: the robot the DP's own float timeline puts in that slot, tracked through it.
// They differ only where the real timing (lookahead waits, exit gaps, lifts not yet done with
// lookahead off) reorders releases; the planners rebuild both and keep the shorter plan.
#pragma once
#include <optional>
#include <vector>

#include "engine/planners/SubsetDp.hpp"
#include "engine/timing/TimingModel.hpp"

namespace mrcr {

enum class RobotChoice { SlotRank, DpRobot };

struct RebuiltPlan {
  std::vector<Trip> trips;   // in the DP's order (each robot's trips in time order)
  DecisionState state;       // after the last trip
  std::size_t replayed = 0;  // steps replayed: all of them, unless the timing model found the
                             // next object unreachable (the DP's d is approximate, see
                             // SubsetDpMotion.hpp); the caller then completes greedily
};

// Replays `steps`, a removal order the DP found valid, as far as the timing model agrees.
RebuiltPlan rebuildSubPlan(const TimingModel& model, int robots, const std::vector<SubsetDpStep>& steps,
                           RobotChoice choice);

// Assigns the objects still unassigned in `plan.state` by the greedy rule of GreedyRule.hpp (paper
// Sec. IV-C: the robot released first takes the object it reaches first); false at a dead end.
bool completeGreedily(const TimingModel& model, RebuiltPlan& plan);

}  // namespace mrcr
