// InteractionFreeRollout: the simulation step of the paper's MCTS (Sec. IV-D): "for high-level
// decision making, we use the greedy best-first strategy; for low-level execution time
// prediction, instead of calling the motion planner, we simply use the picking distance over
// robot speed, and ignore interactions between robots".
// From a decision state the robot with the earliest release repeatedly takes the closest object
// (least d(o, S)) and is busy for 2 d(o, S) / v + pick + drop, S being the objects still
// unassigned. Ignored, on purpose, to keep a rollout at a few cached distance look-ups per step:
// robot-robot interaction, lookahead waits, the waits for lifts that lookahead off imposes, and
// queueing at the exit. The result is an estimate, not a bound; the planner's committed trips
// are always timed exactly by TimingModel.
#pragma once
#include <vector>

#include "engine/timing/DecisionState.hpp"
#include "engine/motion/MotionCostCache.hpp"

namespace mrcr {

class InteractionFreeRollout {
 public:
  explicit InteractionFreeRollout(MotionCostCache& motion);

  // The estimated makespan of completing `state` greedily (its makespan so far included), or
  // +infinity when at some point no remaining object is reachable (a dead end). Thread-safe.
  double makespan(const DecisionState& state) const;

 private:
  MotionCostCache& motion_;
  std::vector<double> minLength_;  // d(o, {o}): no present set gives a shorter approach
  std::vector<int> byMinLength_;   // objects by minLength_, ascending (ties: lower index)
  double speed_ = 1;
  double handling_ = 0;            // pick + drop
};

}  // namespace mrcr
