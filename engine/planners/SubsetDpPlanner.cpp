// dp and dp-pareto: the subset DP (SubsetDp.hpp; paper Sec. IV-B, Alg. 1) as
// planners. Both rebuild the DP's chosen removal order through the TimingModel
// (SubsetDpRebuild), so the plan is valid under MODEL.md with lookahead on or off, and report
// that plan's makespan; the DP's own estimate is in stats.dp_estimate.
//  - dp: one sub-plan per subset (the paper's C(M)).
//  - dp-pareto: a front of non-dominated sub-plans per subset; every entry of the full set's
//    front (which always holds dp's own, see SubPlanFront) is rebuilt and the shortest kept, so
//    it is never worse than dp.
// Limits: the table's size is computed before anything is allocated; over the memory budget
// (--memory-limit) or the machine's available memory the planner refuses with status
// out_of_memory and says how much it needed. On timeout it returns the better of two plans,
// status timeout: the most promising sub-plan of the deepest finished layer completed by the
// greedy rule, and the greedy plan itself.
//
// Options (SolveRequest::options):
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

#include "engine/model/InputError.hpp"
#include "engine/planner/Planner.hpp"
#include "engine/planners/SubsetDp.hpp"
#include "engine/planners/SubsetDpRebuild.hpp"

namespace mrcr {
namespace {

SubsetDpSettings parseOptions(const nlohmann::json& options, bool pareto, int robots) {
  const std::string planner = pareto ? "dp-pareto" : "dp";
  SubsetDpSettings s;
  s.robots = robots;
  s.front_cap = pareto ? 8 : 1;
  for (const auto& [key, value] : options.items()) {
    if (pareto && key == "front_cap") {
      if (!value.is_number_integer() || value.get<long long>() < 2 || value.get<long long>() > 255)
        throw InputError("--option front_cap: planner dp-pareto expects an integer from 2 to 255");
      s.front_cap = value.get<int>();
    } else if (key == "motion") {
      if (!value.is_string() || (value != "tree" && value != "exact"))
        throw InputError("--option motion: planner " + planner + " expects tree or exact");
      s.motion = value == "exact" ? DpMotionMode::Exact : DpMotionMode::BlockerTree;
    } else {
      throw InputError("--option " + key + ": unknown option of planner " + planner + " (known: " +
                       (pareto ? "front_cap, motion)" : "motion)"));
    }
  }
  return s;
}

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

  SolveResult solve(const Problem& problem, const SolveRequest& request, const Termination& term) override {
    const SubsetDpSettings settings = parseOptions(request.options, pareto_, request.robots);
    const SubsetDpRun run = runSubsetDp(problem.motion, settings, term);
    const TimingModel model(problem.motion, request.lookahead);

    SolveResult result;
    writeStats(result.stats, run.stats, settings);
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
      RebuiltPlan greedy{{}, DecisionState::initial(request.robots, problem.instance.size()), 0};
      if (completeGreedily(model, greedy)) keepShorter(best, std::move(greedy), "greedy");
    };
    switch (run.status) {
      case SubsetDpStatus::OutOfMemory:
        result.status = PlanStatus::OutOfMemory;
        return result;
      case SubsetDpStatus::Infeasible:
        // solveInstance has checked that every object can be reached: the DP's approximate d
        // must have cut the last valid order. Say so and return the greedy plan.
        offerGreedy();
        if (!best) {
          result.status = PlanStatus::Infeasible;
          return result;
        }
        result.message += "; returning the greedy plan";
        break;
      case SubsetDpStatus::Solved:
        for (std::size_t c = 0; c < run.candidates.size(); ++c)
          offer(run.candidates[c].steps, "front entry " + std::to_string(c));
        // The DP's own makespan: the least over the full set's front (entry 0 for dp).
        result.stats["dp_estimate"] = std::min_element(run.candidates.begin(), run.candidates.end(),
                                                       [](auto& a, auto& b) { return a.estimate < b.estimate; })->estimate;
        result.stats["full_set_front"] = run.candidates.size();
        break;
      case SubsetDpStatus::Timeout:
        result.status = PlanStatus::Timeout;
        if (!run.candidates.empty()) {
          result.stats["dp_prefix"] = run.candidates.front().steps.size();
          offer(run.candidates.front().steps, "dp prefix + greedy completion");
        }
        offerGreedy();
        break;
    }
    if (!best) {
      result.status = PlanStatus::Infeasible;
      result.message += "; the timing model found no complete plan";
      return result;
    }
    // In dispatch order (Planner.hpp), as the timing model built them: a replay of this order
    // (mrcr solve --separation on) reproduces the plan.
    result.trips = std::move(best->plan.trips);
    result.makespan = best->makespan;
    result.stats["rebuild"] = best->how;
    return result;
  }

 private:
  static void writeStats(nlohmann::json& j, const SubsetDpStats& s, const SubsetDpSettings& settings) {
    j["front_cap"] = settings.front_cap;
    j["motion"] = settings.motion == DpMotionMode::Exact ? "exact" : "tree";
    j["states"] = s.states;
    j["feasible_states"] = s.feasible_states;
    j["sub_plans"] = s.sub_plans;
    j["capped_fronts"] = s.capped_fronts;
    j["max_front"] = s.max_front;
    j["layers"] = s.layers;
    j["memory_bytes"] = s.memory_bytes;
    j["memory_need"] = s.memory_need;
    j["motion_answers"] = s.motion_answers;
    j["dp_s"] = s.seconds;
    if (s.seconds > 0) j["states_per_s"] = double(s.states) / s.seconds;
  }

  bool pareto_;
};

}  // namespace

void checkSubsetDpOptions(const nlohmann::json& options) { parseOptions(options, false, 1); }
void checkSubsetDpParetoOptions(const nlohmann::json& options) { parseOptions(options, true, 1); }

std::unique_ptr<Planner> makeSubsetDpPlanner() { return std::make_unique<SubsetDpPlanner>(false); }
std::unique_ptr<Planner> makeSubsetDpParetoPlanner() { return std::make_unique<SubsetDpPlanner>(true); }

}  // namespace mrcr
