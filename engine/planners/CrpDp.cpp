// crp-dp: the exact single-robot optimum (SingleRobotOptimum) as a planner. With k = 1 its plan
// is optimal; with k > 1 the optimal single-robot order is dealt to whichever robot is free
// first, a baseline that shows what a good order alone is worth without multi-robot reasoning.
// Several exits: T1 is the DP over (remaining set, exit the robot is at) of SingleRobotExits.cpp,
// exact as in the CRP study (Tang and Yu, ISRR 2019: the state holds the exit the robot is at),
// for k = 1 (each trip returns to the exit the DP chose); with k > 1 a trip keeps the DP's
// exit where its return reaches it and otherwise takes the timing model's choice. That DP is a
// dense table of 2^n E states, so crp-dp refuses several exits beyond maxObjectsSeveralExits(E)
// objects (26 with two exits). When solveInstance has computed T1 already (Problem::single_robot)
// its solution is followed rather than computed twice.
#include "engine/model/InputError.hpp"
#include "engine/planner/Planner.hpp"
#include "engine/planner/PlannerStats.hpp"
#include "engine/timing/TimingModel.hpp"
#include "heuristics/SingleRobotOptimum.hpp"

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
    const int exits = problem.instance.exitCount();
    if (exits > 1 && problem.instance.size() > maxObjectsSeveralExits(exits))
      throw InputError(problem.instance.name + ": planner crp-dp handles at most " +
                       std::to_string(maxObjectsSeveralExits(exits)) + " objects with " + std::to_string(exits) +
                       " exits (an exact DP over subsets and exits), this instance has " +
                       std::to_string(problem.instance.size()) + "; use greedy or mcts");
    T1Outcome t1;
    if (problem.single_robot)
      t1.solution = *problem.single_robot;
    else
      t1 = solveSingleRobot(problem.motion, term);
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
    // T1 / k bounds the plans of one exit that retrace (Prop. III.1); not with several exits.
    result.lower_bound = exits == 1 ? s.t1 / request.robots : 0.0;
    const TimingModel model(problem.motion, request.lookahead);
    DecisionState state = model.initialState(request.robots);
    for (std::size_t i = 0; i < s.order.size(); ++i) {
      const int o = s.order[i];
      for (;;) {
        const int robot = state.nextRobot();
        auto tp = s.exits.empty() ? model.plan(state, robot, o) : model.plan(state, robot, o, s.exits[i]);
        if (!tp && !s.exits.empty()) tp = model.plan(state, robot, o);
        if (tp) {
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
    {.exact = false, .threads = false, .seeded = false, .max_exits = 0, .max_objects = ObjectSet::kInlineBits},
    {},
    [] { return std::make_unique<CrpDpPlanner>(); },
}};

}  // namespace

}  // namespace mrcr
