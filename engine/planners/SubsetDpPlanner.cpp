// dp and dp-pareto: the subset DP (SubsetDp.hpp; paper Sec. IV-B, Alg. 1) as
// planners. Both rebuild the DP's chosen removal order through the TimingModel
// (SubsetDpRebuild), so the plan is valid under MODEL.md with lookahead on or off, and report
// that plan's makespan; the DP's own estimate is in stats.dp_estimate.
//  - dp: one sub-plan per subset (the paper's C(M)).
//  - dp-pareto: a front of non-dominated sub-plans per subset; every entry of the full set's
//    front (which always holds dp's own, see SubPlanFront) is rebuilt and the shortest kept, so
//    it is never worse than dp.
// Several exits: the DP's estimate approximates them (SubsetDp.hpp: nearest home, pooled drop
// capacity); the rebuild plans every trip from the exit its robot is at to the exit where its
// drop ends earliest, so the plans are valid and their makespans real, with no optimality claim.
// Limits: the table's size is computed before anything is allocated; over the memory budget
// (--memory-limit) or the machine's available memory the planner refuses with status
// out_of_memory and says how much it needed. On timeout it returns the better of two plans,
// status timeout: the most promising sub-plan of the deepest finished layer completed by the
// greedy rule, and the greedy plan itself.
//
// Options (declared in the registrations below; `mrcr planners dp` prints them):
//   dp-pareto  front_cap  integer 2..255, default 8: sub-plans kept per subset (entry 0 = dp's
//                         own, plus up to front_cap - 1 non-dominated ones; when there are more,
//                         the best by makespan, then release sum). Memory and time grow about
//                         linearly with the fronts' mean size (stats.sub_plans / stats.states).
//                         Measured (k = 2, n = 14, seeds 1-3, narrow exit): dp-pareto's plans
//                         are 0.05-1.2% shorter than dp's with cap 8 (0.4-1.3% with cap 255),
//                         for 1.2-25x dp's time with cap 8 (10-1000x with cap 255).
//   both       motion     tree (default) or exact: how the DP gets d(o, S) (SubsetDpMotion.hpp;
//                         exact asks the cache for every query: exact, slow beyond ~14 objects).
#include <algorithm>
#include <optional>

#include "engine/planner/Planner.hpp"
#include "engine/planner/PlannerStats.hpp"
#include "engine/planners/SubsetDp.hpp"
#include "engine/planners/SubsetDpRebuild.hpp"

namespace mrcr {
namespace {

OptionSpec motionOption() {
  return OptionSpec::oneOf("motion", "tree", {"tree", "exact"}, "how the DP gets d(o, S): blocker tree or the cache");
}

SubsetDpSettings settingsOf(const PlannerOptions& options, bool pareto, int robots) {
  SubsetDpSettings s;
  s.robots = robots;
  s.front_cap = pareto ? static_cast<int>(options.integer("front_cap")) : 1;
  s.motion = options.text("motion") == "exact" ? DpMotionMode::Exact : DpMotionMode::BlockerTree;
  return s;
}

// Both planners' statistics; the DP's own counters (SubsetDpStats) plus what the rebuild chose.
struct DpPlannerStats {
  int front_cap = 1;
  std::string motion;
  SubsetDpStats dp;
  std::optional<double> dp_estimate;          // solved: the DP's own makespan (best of the front)
  std::optional<std::size_t> full_set_front;  // solved: sub-plans of the full set rebuilt
  std::optional<std::size_t> dp_prefix;       // timeout: steps of the deepest layer's best sub-plan
  std::optional<std::string> rebuild;         // which sub-plan and robot choice became the plan
  template <class F>
  void fields(F&& f) const {
    f("front_cap", front_cap);
    f("motion", motion);
    f("states", dp.states);
    f("feasible_states", dp.feasible_states);
    f("sub_plans", dp.sub_plans);
    f("capped_fronts", dp.capped_fronts);
    f("max_front", dp.max_front);
    f("layers", dp.layers);
    f("memory_bytes", dp.memory_bytes);
    f("memory_need", dp.memory_need);
    f("motion_answers", dp.motion_answers);
    f("dp_s", dp.seconds);
    if (dp.seconds > 0) f("states_per_s", double(dp.states) / dp.seconds);
    f("dp_estimate", dp_estimate);
    f("full_set_front", full_set_front);
    f("dp_prefix", dp_prefix);
    f("rebuild", rebuild);
  }
};

const char* toString(RobotChoice c) { return c == RobotChoice::SlotRank ? "slot_rank" : "dp_robot"; }

struct Chosen {
  RebuiltPlan plan;
  double makespan = 0;
  std::string how;
};

void keepShorter(std::optional<Chosen>& best, RebuiltPlan plan, const std::string& how) {
  const double makespan = plan.state.makespan;
  if (!best || makespan < best->makespan) best = Chosen{std::move(plan), makespan, how};
}

class SubsetDpPlanner final : public Planner {
 public:
  explicit SubsetDpPlanner(bool pareto) : pareto_(pareto) {}

  SolveResult solve(const Problem& problem, const SolveRequest& request, const PlannerOptions& options,
                    const Termination& term) override {
    const SubsetDpSettings settings = settingsOf(options, pareto_, request.robots);
    const SubsetDpRun run = runSubsetDp(problem.motion, settings, term);
    const TimingModel model(problem.motion, request.lookahead);

    SolveResult result;
    DpPlannerStats stats;
    stats.front_cap = settings.front_cap;
    stats.motion = settings.motion == DpMotionMode::Exact ? "exact" : "tree";
    stats.dp = run.stats;
    // Every return below carries the statistics gathered so far.
    auto finish = [&]() -> SolveResult& {
      result.stats = statsJson(stats);
      return result;
    };
    result.message = run.message;
    std::optional<Chosen> best;
    // A DP sub-plan through the timing model; where the model finds an object the DP's
    // approximate d called reachable out of reach (never seen, but possible, SubsetDpMotion.hpp)
    // the rest is completed greedily and `how` says so.
    auto offer = [&](const std::vector<SubsetDpStep>& steps, const std::string& how) {
      for (RobotChoice choice : {RobotChoice::SlotRank, RobotChoice::DpRobot}) {
        RebuiltPlan plan = rebuildSubPlan(model, request.robots, steps, choice);
        const bool whole = plan.replayed == steps.size();
        if (completeGreedily(model, plan))
          keepShorter(best, std::move(plan), how + ", " + toString(choice) + (whole ? "" : ", greedy repair"));
      }
    };
    auto offerGreedy = [&] {
      RebuiltPlan greedy{{}, model.initialState(request.robots), 0};
      if (completeGreedily(model, greedy)) keepShorter(best, std::move(greedy), "greedy");
    };
    switch (run.status) {
      case SubsetDpStatus::OutOfMemory: result.status = PlanStatus::OutOfMemory; return finish();
      case SubsetDpStatus::Infeasible:
        // solveInstance has checked that every object can be reached: the DP's approximate d
        // must have cut the last valid order. Say so and return the greedy plan.
        offerGreedy();
        if (!best) {
          result.status = PlanStatus::Infeasible;
          return finish();
        }
        result.message += "; returning the greedy plan";
        break;
      case SubsetDpStatus::Solved:
        for (std::size_t c = 0; c < run.candidates.size(); ++c)
          offer(run.candidates[c].steps, "front entry " + std::to_string(c));
        // The DP's own makespan: the least over the full set's front (entry 0 for dp).
        stats.dp_estimate = std::min_element(run.candidates.begin(), run.candidates.end(), [](auto& a, auto& b) {
                              return a.estimate < b.estimate;
                            })->estimate;
        stats.full_set_front = run.candidates.size();
        break;
      case SubsetDpStatus::Timeout:
        result.status = PlanStatus::Timeout;
        if (!run.candidates.empty()) {
          stats.dp_prefix = run.candidates.front().steps.size();
          offer(run.candidates.front().steps, "dp prefix + greedy completion");
        }
        offerGreedy();
        break;
    }
    if (!best) {
      result.status = PlanStatus::Infeasible;
      result.message += "; the timing model found no complete plan";
      return finish();
    }
    // In dispatch order (Planner.hpp), as the timing model built them: a replay of this order
    // (mrcr solve --separation on) reproduces the plan.
    result.trips = std::move(best->plan.trips);
    result.makespan = best->makespan;
    stats.rebuild = best->how;
    return finish();
  }

 private:
  bool pareto_;
};

const RegisterPlanner dp{{
    "dp",
    "paper Sec. IV-B Alg. 1: approximate subset DP by popcount layer (TBB), rebuilt through the timing model",
    {.exact = false, .threads = true, .seeded = false, .max_exits = 0, .max_objects = kMaxSubsetDpObjects},
    {motionOption()},
    [] { return std::make_unique<SubsetDpPlanner>(false); },
}};

const RegisterPlanner dpPareto{{
    "dp-pareto",
    "subset DP keeping the non-dominated release-time vectors per subset (option front_cap)",
    {.exact = false, .threads = true, .seeded = false, .max_exits = 0, .max_objects = kMaxSubsetDpObjects},
    {OptionSpec::integer("front_cap", 8, 2, 255, "sub-plans kept per subset"), motionOption()},
    [] { return std::make_unique<SubsetDpPlanner>(true); },
}};

}  // namespace
}  // namespace mrcr
