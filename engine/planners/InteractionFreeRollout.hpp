// InteractionFreeRollout: the simulation step of the paper's MCTS (Sec. IV-D): "for high-level
// decision making, we use the greedy best-first strategy; for low-level execution time
// prediction, instead of calling the motion planner, we simply use the picking distance over
// robot speed, and ignore interactions between robots".
// From a decision state the robot with the earliest release repeatedly takes the closest object
// (least d(o, S)) and is busy for 2 d(o, S) / v + pick + drop, S being the objects still
// unassigned. With several exits the robot goes out from the home of the exit it is at and comes
// back to the exit nearest the object, the way back estimated by that home's d(o, S) (the return
// from the grasp point itself would cost a second search per step). Ignored, on purpose, to keep a rollout at a few
// cached distance look-ups per step: robot-robot interaction, lookahead waits, the waits for lifts that lookahead off
// imposes, and queueing at the exit. The result is an estimate, not a bound; the planner's committed trips are always
// timed exactly by TimingModel.
#pragma once
#include <vector>

#include "engine/model/Termination.hpp"
#include "engine/motion/MotionCostCache.hpp"
#include "engine/timing/DecisionState.hpp"

namespace mrcr {

class InteractionFreeRollout {
 public:
  explicit InteractionFreeRollout(MotionCostCache& motion);

  // The estimated makespan of completing `state` greedily (its makespan so far included), or
  // +infinity when at some point no remaining object is reachable (a dead end), or NaN when
  // `stop` expired first (asked once per step: one rollout of a room of thousands of objects is
  // thousands of distance queries, many of them cold). Thread-safe.
  double makespan(const DecisionState& state, const Termination* stop = nullptr) const;

 private:
  double makespanSeveralExits(const DecisionState& state, const Termination* stop) const;

  MotionCostCache& motion_;
  std::vector<double> minLength_;  // d(o, {o}) from the nearest home: no present set gives a shorter approach
  std::vector<int> byMinLength_;   // objects by minLength_, ascending (ties: lower index)
  // The same per exit e, d(o, {o}) from e's home: the bound that stops the scan of a robot at e.
  // With the nearest home's bound alone a robot at a far exit scanned nearly every object at
  // every step (n = 2000, 4 exits: minutes per rollout).
  std::vector<std::vector<double>> minLengthFrom_;
  std::vector<std::vector<int>> byMinLengthFrom_;
  int exits_ = 1;
  double speed_ = 1;
  double handling_ = 0;  // pick + drop
};

}  // namespace mrcr
