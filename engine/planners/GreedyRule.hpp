// GreedyRule: the paper's greedy best-first policy (Sec. IV-C), the one implementation every
// planner uses: the greedy planner, mcts after its tree and for its incumbent, dp on time-out or
// after a replay that could not go on. The robot released first takes the closest available
// object, closeness being the time until it stands at the grasp point (lookahead waits included);
// with lookahead off only objects reachable now count, and a robot with none idles until the
// next lift.
// Several exits (MODEL.md "A trip"): closeness is measured from the home of the exit the robot is
// at, and the chosen trip returns to the exit where its drop ends earliest (TimingModel::plan,
// kBestExit; ties to the lower exit), so a robot comes home where it can drop soonest, not
// necessarily where it left.
// Ties: the paper names no tie order. Equal arrival times go to the object listed first in the
// instance file, so that the plan is a function of the file alone.
#pragma once
#include <cstdint>
#include <vector>

#include "engine/timing/TimingModel.hpp"

namespace mrcr {

class GreedyRule {
 public:
  // `model` must outlive the rule.
  explicit GreedyRule(const TimingModel& model);

  // One decision: appends the chosen trip to `trips` and applies it to `state`. False at a dead
  // end: no unassigned object can ever be reached from `state`.
  bool decide(DecisionState& state, std::vector<Trip>& trips);
  // Trips the timing model planned for all decisions so far (the cost of the rule).
  std::uint64_t evaluated() const { return evaluated_; }

 private:
  const TimingModel& model_;
  // Objects by their shortest conceivable approach: once that alone is slower than the best
  // candidate, no later object can win, so most decisions look at a few objects only.
  // Per exit (the robot's departure home), since with several exits an object near one home
  // is far from another.
  std::vector<std::vector<double>> approach_;
  std::vector<std::vector<int>> byApproach_;
  std::uint64_t evaluated_ = 0;
};

// Greedy decisions until `state` is done; false at a dead end.
bool completeGreedily(const TimingModel& model, DecisionState& state, std::vector<Trip>& trips);

}  // namespace mrcr
