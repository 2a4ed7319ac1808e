// greedy: the paper's greedy best-first search (Sec. IV-C): whenever a robot is idle it takes the
// closest available object (GreedyRule.hpp: closeness, lookahead off, ties, and with several
// exits the return exit: the one whose drop ends earliest).
#include "engine/planner/Planner.hpp"
#include "engine/planner/PlannerStats.hpp"
#include "engine/planners/GreedyRule.hpp"

namespace mrcr {
namespace {

struct GreedyStats {
  std::uint64_t trips_evaluated = 0;  // trips the timing model planned: the rule's cost
  template <class F>
  void fields(F&& f) const {
    f("trips_evaluated", trips_evaluated);
  }
};

class GreedyPlanner final : public Planner {
 public:
  SolveResult solve(const Problem& problem, const SolveRequest& request, const PlannerOptions&,
                    const Termination& term) override {
    const TimingModel model(problem.motion, request.lookahead);
    GreedyRule rule(model);
    SolveResult result;
    DecisionState state = model.initialState(request.robots);
    while (!state.done()) {
      if (term.expired()) {
        result.status = PlanStatus::Timeout;
        result.trips.clear();  // a partial removal is not a plan
        result.message = "time limit reached before every object was assigned";
        return result;
      }
      if (!rule.decide(state, result.trips)) {
        result.status = PlanStatus::Infeasible;
        result.trips.clear();
        result.message = "no unassigned object can be reached";
        return result;
      }
    }
    result.makespan = state.makespan;
    result.stats = statsJson(GreedyStats{rule.evaluated()});
    return result;
  }
};

const RegisterPlanner greedyRegistration{{
    "greedy",
    "paper Sec. IV-C: each idle robot takes the closest available object",
    {.exact = false, .threads = false, .seeded = false, .max_exits = 0},
    {},
    [] { return std::make_unique<GreedyPlanner>(); },
}};

}  // namespace
}  // namespace mrcr
