// GreedyRule: one decision of the paper's greedy policy, Sec. IV-C (GreedyRule.hpp).
#include "engine/planners/GreedyRule.hpp"

#include <algorithm>
#include <numeric>
#include <optional>

namespace mrcr {

GreedyRule::GreedyRule(const TimingModel& model) : model_(model) {
  const int n = model.instance().size();
  approach_.resize(n);
  // The least over the homes, so that the bound holds whichever exit the robot is at.
  const int exits = model.instance().exitCount();
  for (int o = 0; o < n; ++o) {
    double least = model.motion().oracle().minimalLength(o, 0);
    for (int e = 1; e < exits; ++e) least = std::min(least, model.motion().oracle().minimalLength(o, e));
    approach_[o] = model.travelTime(least);
  }
  byApproach_.resize(n);
  std::iota(byApproach_.begin(), byApproach_.end(), 0);
  std::stable_sort(byApproach_.begin(), byApproach_.end(), [&](int a, int b) { return approach_[a] < approach_[b]; });
}

bool GreedyRule::decide(DecisionState& state, std::vector<Trip>& trips) {
  for (;;) {
    const int robot = state.nextRobot();
    const double t0 = state.release[robot];
    std::optional<TripPlan> best;
    for (int o : byApproach_) {
      if (!state.unassigned.test(o)) continue;
      // Strictly slower even at best: cannot win, nor tie (a tie may go to a lower index).
      if (best && t0 + approach_[o] > best->arrive) break;
      auto tp = model_.plan(state, robot, o);
      ++evaluated_;
      if (!tp || (!model_.lookahead() && tp->depart > t0)) continue;
      if (!best || tp->arrive < best->arrive || (tp->arrive == best->arrive && o < best->object))
        best = std::move(tp);
    }
    if (best) {
      trips.push_back(model_.materialize(*best));
      model_.apply(state, *best);
      return true;
    }
    if (model_.lookahead() || !model_.idleUntilNextLift(state, robot)) return false;
  }
}

bool completeGreedily(const TimingModel& model, DecisionState& state, std::vector<Trip>& trips) {
  GreedyRule rule(model);
  while (!state.done())
    if (!rule.decide(state, trips)) return false;
  return true;
}

}  // namespace mrcr
