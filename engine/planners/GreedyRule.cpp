// GreedyRule: one decision of the paper's greedy policy, Sec. IV-C (GreedyRule.hpp).
#include "engine/planners/GreedyRule.hpp"

#include <algorithm>
#include <numeric>
#include <optional>

namespace mrcr {

GreedyRule::GreedyRule(const TimingModel& model) : model_(model) {
  const int n = model.instance().size();
  const int exits = model.instance().exitCount();
  approach_.assign(exits, std::vector<double>(n));
  byApproach_.assign(exits, std::vector<int>(n));
  for (int e = 0; e < exits; ++e) {
    std::vector<double>& approach = approach_[e];
    for (int o = 0; o < n; ++o) approach[o] = model.travelTime(model.motion().oracle().minimalLength(o, e));
    std::iota(byApproach_[e].begin(), byApproach_[e].end(), 0);
    std::stable_sort(byApproach_[e].begin(), byApproach_[e].end(),
                     [&](int a, int b) { return approach[a] < approach[b]; });
  }
}

bool GreedyRule::decide(DecisionState& state, std::vector<Trip>& trips) {
  for (;;) {
    const int robot = state.nextRobot();
    const double t0 = state.release[robot];
    std::optional<TripPlan> best;
    const int from = state.exitOf(robot);
    const std::vector<double>& approach = approach_[from];
    for (int o : byApproach_[from]) {
      if (!state.unassigned.test(o)) continue;
      // Strictly slower even at best: cannot win, nor tie (a tie may go to a lower index).
      if (best && t0 + approach[o] > best->arrive) break;
      auto tp = model_.plan(state, robot, o);
      ++evaluated_;
      if (!tp || (!model_.lookahead() && tp->depart > t0)) continue;
      if (!best || tp->arrive < best->arrive || (tp->arrive == best->arrive && o < best->object)) best = std::move(tp);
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
