// greedy: the paper's greedy best-first search (Sec. IV-C): whenever a robot is idle it takes the
// closest available object, closeness being the time until it stands at the grasp point (waits
// for lookahead included). Without lookahead only objects reachable among the objects standing
// now are available; a robot with none waits for the next lift.
#include <algorithm>
#include <numeric>

#include "engine/planner/Planner.hpp"
#include "engine/timing/TimingModel.hpp"

namespace mrcr {
namespace {

class GreedyPlanner final : public Planner {
 public:
  SolveResult solve(const Problem& problem, const SolveRequest& request, const Termination& term) override {
    requireNoOptions(request.options, "greedy");
    const TimingModel model(problem.motion, request.lookahead);
    const int n = problem.instance.size();
    // Objects by their shortest conceivable approach: once that alone is slower than the best
    // candidate, no later object can win, so most decisions look at a few objects only.
    std::vector<double> approach(n);
    for (int o = 0; o < n; ++o) approach[o] = model.travelTime(problem.motion.oracle().minimalLength(o));
    std::vector<int> byApproach(n);
    std::iota(byApproach.begin(), byApproach.end(), 0);
    std::stable_sort(byApproach.begin(), byApproach.end(), [&](int a, int b) { return approach[a] < approach[b]; });

    SolveResult result;
    DecisionState state = DecisionState::initial(request.robots, n);
    std::uint64_t evaluated = 0;
    while (!state.done()) {
      if (term.expired()) {
        result.status = PlanStatus::Timeout;
        result.trips.clear();  // a partial removal is not a plan
        result.message = "time limit reached before every object was assigned";
        return result;
      }
      const int robot = state.nextRobot();
      const double t0 = state.release[robot];
      std::optional<TripPlan> best;
      for (int o : byApproach) {
        if (!state.unassigned.test(o)) continue;
        if (best && t0 + approach[o] >= best->arrive) break;
        auto tp = model.plan(state, robot, o);
        ++evaluated;
        if (!tp || (!request.lookahead && tp->depart > t0)) continue;
        if (!best || tp->arrive < best->arrive) best = std::move(tp);
      }
      if (best) {
        result.trips.push_back(model.materialize(*best));
        model.apply(state, *best);
      } else if (request.lookahead || !model.idleUntilNextLift(state, robot)) {
        result.status = PlanStatus::Infeasible;
        result.trips.clear();
        result.message = "no unassigned object can be reached";
        return result;
      }
    }
    result.makespan = state.makespan;
    result.stats["trips_evaluated"] = evaluated;
    return result;
  }
};

}  // namespace

std::unique_ptr<Planner> makeGreedyPlanner() { return std::make_unique<GreedyPlanner>(); }

}  // namespace mrcr
