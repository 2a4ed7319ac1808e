#include "engine/planners/GreedyRule.hpp"

#include <optional>

namespace mrcr {

bool greedyDecision(const TimingModel& model, DecisionState& state, std::vector<Trip>& trips) {
  for (;;) {
    const int robot = state.nextRobot();
    const double t0 = state.release[robot];
    std::optional<TripPlan> best;
    state.unassigned.forEach([&](int o) {
      auto tp = model.plan(state, robot, o);
      if (!tp || (!model.lookahead() && tp->depart > t0)) return;
      if (!best || tp->arrive < best->arrive) best = std::move(tp);
    });
    if (best) {
      trips.push_back(model.materialize(*best));
      model.apply(state, *best);
      return true;
    }
    if (model.lookahead() || !model.idleUntilNextLift(state, robot)) return false;
  }
}

}  // namespace mrcr
