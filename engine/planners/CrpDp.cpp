// crp-dp: the exact single-robot optimum (SingleRobotOptimum) as a planner. With k = 1 its plan
// is optimal; with k > 1 the optimal single-robot order is dealt to whichever robot is free
// first, a baseline that shows what a good order alone is worth without multi-robot reasoning.
#include "engine/planner/Planner.hpp"
#include "engine/planner/PlannerStats.hpp"
#include "heuristics/SingleRobotOptimum.hpp"
#include "engine/timing/TimingModel.hpp"

namespace mrcr {
namespace {

struct CrpDpStats {
  double t1 = 0;                // the single-robot optimum the order achieves
  std::uint64_t dp_states = 0;  // subsets the single-robot DP evaluated
  template <class F>
  void fields(F&& f) const {
    f("t1", t1);
    f("dp_states", dp_states);
  }
};

class CrpDpPlanner final : public Planner {
 public:
  SolveResult solve(const Problem& problem, const SolveRequest& request, const PlannerOptions&,
                    const Termination& term) override {
    SolveResult result;
    const T1Outcome t1 = solveSingleRobot(problem.motion, term);
    if (!t1.solution) {
      switch (t1.status) {
        case T1Status::Timeout: result.status = PlanStatus::Timeout; break;
        case T1Status::OutOfMemory: result.status = PlanStatus::OutOfMemory; break;
        default: result.status = PlanStatus::Infeasible; break;
      }
      result.message = "single-robot DP did not finish";
      return result;
    }
    const auto& s = *t1.solution;
    result.stats = statsJson(CrpDpStats{s.t1, s.states});
    result.lower_bound = s.t1 / request.robots;
    const TimingModel model(problem.motion, request.lookahead);
    DecisionState state = DecisionState::initial(request.robots, problem.instance.size());
    for (int o : s.order) {
      for (;;) {
        const int robot = state.nextRobot();
        if (auto tp = model.plan(state, robot, o)) {
          result.trips.push_back(model.materialize(*tp));
          model.apply(state, *tp);
          break;
        }
        // Only possible without lookahead: wait for the lift that frees the object.
        if (!model.idleUntilNextLift(state, robot)) {
          result.status = PlanStatus::Infeasible;
          result.trips.clear();
          return result;
        }
      }
    }
    result.makespan = state.makespan;
    return result;
  }
};

const RegisterPlanner crpDpRegistration{{
    "crp-dp",
    "exact single-robot optimum by subset DP; its order dealt to the first free robot",
    {.exact = false, .threads = false, .seeded = false, .max_objects = ObjectSet::kInlineBits},
    {},
    [] { return std::make_unique<CrpDpPlanner>(); },
}};

}  // namespace

}  // namespace mrcr
