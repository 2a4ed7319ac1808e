// dp and dp-pareto: the subset DP (SubsetDp.hpp; paper Sec. IV-B, Alg. 1; issue #4 items 1, 2
// and 6) as planners. Both rebuild the DP's chosen removal order through the TimingModel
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
//   dp         none.
#include <algorithm>

#include "engine/model/InputError.hpp"
#include "engine/planner/Planner.hpp"
#include "engine/planners/SubsetDp.hpp"
#include "engine/planners/SubsetDpRebuild.hpp"

namespace mrcr {
namespace {

int parseFrontCap(const nlohmann::json& options, bool pareto) {
  int cap = pareto ? 8 : 1;
  for (const auto& [key, value] : options.items()) {
    if (pareto && key == "front_cap") {
      if (!value.is_number_integer() || value.get<long long>() < 2 || value.get<long long>() > 255)
        throw InputError("--option front_cap: planner dp-pareto expects an integer from 2 to 255");
      cap = value.get<int>();
    } else {
      throw InputError("--option " + key + ": unknown option of planner " + (pareto ? "dp-pareto (known: front_cap)" : "dp (it has none)"));
    }
  }
  return cap;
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
    SubsetDpSettings settings;
    settings.robots = request.robots;
    settings.front_cap = parseFrontCap(request.options, pareto_);
    const SubsetDpRun run = runSubsetDp(problem.motion, settings, term);
    const TimingModel model(problem.motion, request.lookahead);

    SolveResult result;
    writeStats(result.stats, run.stats, settings);
    result.message = run.message;
    std::optional<Chosen> best;
    switch (run.status) {
      case SubsetDpStatus::OutOfMemory:
        result.status = PlanStatus::OutOfMemory;
        return result;
      case SubsetDpStatus::Infeasible:
        result.status = PlanStatus::Infeasible;
        return result;
      case SubsetDpStatus::Solved:
        for (std::size_t c = 0; c < run.candidates.size(); ++c)
          for (RobotChoice choice : {RobotChoice::SlotRank, RobotChoice::DpRobot})
            if (auto plan = rebuildSubPlan(model, request.robots, run.candidates[c].steps, choice))
              keepShorter(best, std::move(*plan), "front entry " + std::to_string(c) + ", " + toString(choice));
        if (!best) {  // cannot happen for a valid removal order; say so rather than hide it
          result.status = PlanStatus::Infeasible;
          result.message = "subset DP: the timing model could not replay the DP's removal order";
          return result;
        }
        result.stats["dp_estimate"] = run.candidates.front().estimate;
        break;
      case SubsetDpStatus::Timeout: {
        result.status = PlanStatus::Timeout;
        if (!run.candidates.empty()) {
          result.stats["dp_prefix"] = run.candidates.front().steps.size();
          for (RobotChoice choice : {RobotChoice::SlotRank, RobotChoice::DpRobot}) {
            auto plan = rebuildSubPlan(model, request.robots, run.candidates.front().steps, choice);
            if (plan && completeGreedily(model, *plan))
              keepShorter(best, std::move(*plan), std::string("dp prefix, ") + toString(choice) + ", greedy completion");
          }
        }
        RebuiltPlan greedy{{}, DecisionState::initial(request.robots, problem.instance.size())};
        if (completeGreedily(model, greedy)) keepShorter(best, std::move(greedy), "greedy");
        if (!best) {
          result.message += "; no complete plan";
          return result;
        }
        break;
      }
    }
    std::stable_sort(best->plan.trips.begin(), best->plan.trips.end(),
                     [](const Trip& a, const Trip& b) { return a.path.front().t < b.path.front().t; });
    result.trips = std::move(best->plan.trips);
    result.makespan = best->makespan;
    result.stats["rebuild"] = best->how;
    return result;
  }

 private:
  static void writeStats(nlohmann::json& j, const SubsetDpStats& s, const SubsetDpSettings& settings) {
    j["front_cap"] = settings.front_cap;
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

std::unique_ptr<Planner> makeSubsetDpPlanner() { return std::make_unique<SubsetDpPlanner>(false); }
std::unique_ptr<Planner> makeSubsetDpParetoPlanner() { return std::make_unique<SubsetDpPlanner>(true); }

}  // namespace mrcr
