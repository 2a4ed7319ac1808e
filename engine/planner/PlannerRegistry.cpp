// The planner registry: one line per planner. Each factory lives in its planner's own file.
#include "engine/model/InputError.hpp"
#include "engine/planner/Planner.hpp"
#include "engine/planners/SubsetDp.hpp"

namespace mrcr {

// The widths of the exact planners (engine/model/ObjectSet.hpp): A*'s state codec and the
// single-robot DP's memo keep their sets in ObjectSet's inline words.
constexpr int kMaxAStarObjects = ObjectSet::kInlineBits;
constexpr int kMaxSingleRobotObjects = ObjectSet::kInlineBits;

// Factories (one per file in engine/planners/ or parallel/).
std::unique_ptr<Planner> makeGreedyPlanner();
std::unique_ptr<Planner> makeCrpDpPlanner();
std::unique_ptr<Planner> makeMctsPlanner();
std::unique_ptr<Planner> makeSubsetDpPlanner();
std::unique_ptr<Planner> makeSubsetDpParetoPlanner();
std::unique_ptr<Planner> makeAStarPlanner();
// Option checks (in the same files).
void checkMctsOptions(const nlohmann::json& options);
void checkSubsetDpOptions(const nlohmann::json& options);
void checkSubsetDpParetoOptions(const nlohmann::json& options);
void checkAStarOptions(const nlohmann::json& options);

const std::vector<PlannerInfo>& plannerRegistry() {
  static const std::vector<PlannerInfo> registry = {
      {"greedy", "paper Sec. IV-C: each idle robot takes the closest available object", makeGreedyPlanner,
       [](const nlohmann::json& o) { requireNoOptions(o, "greedy"); }},
      {"crp-dp", "exact single-robot optimum by subset DP; its order dealt to the first free robot", makeCrpDpPlanner,
       [](const nlohmann::json& o) { requireNoOptions(o, "crp-dp"); }, kMaxSingleRobotObjects},
      {"mcts", "paper Sec. IV-D: UCB tree search over decision states with greedy interaction-free rollouts", makeMctsPlanner, checkMctsOptions},
      {"dp", "paper Sec. IV-B Alg. 1: approximate subset DP by popcount layer (TBB), rebuilt through the timing model", makeSubsetDpPlanner, checkSubsetDpOptions, kMaxSubsetDpObjects},
      {"dp-pareto", "subset DP keeping the non-dominated release-time vectors per subset (option front_cap)", makeSubsetDpParetoPlanner, checkSubsetDpParetoOptions, kMaxSubsetDpObjects},
      {"astar", "paper Sec. IV-A: exact A* over decision epochs (hash-distributed with --threads > 1), seeded with greedy", makeAStarPlanner, checkAStarOptions, kMaxAStarObjects},
  };
  return registry;
}

void requireNoOptions(const nlohmann::json& options, const std::string& planner) {
  if (options.is_object() && !options.empty())
    throw InputError("--option " + options.begin().key() + ": planner " + planner + " takes no options");
}

std::string knownPlanners() {
  std::string known;
  for (const auto& p : plannerRegistry()) known += (known.empty() ? "" : ", ") + p.name;
  return known;
}

const PlannerInfo& plannerInfo(const std::string& name) {
  for (const auto& p : plannerRegistry())
    if (p.name == name) return p;
  throw InputError("--planner: unknown planner '" + name + "' (known: " + knownPlanners() + ")");
}

void checkPlannerWidth(const std::string& name, const Instance& instance) {
  const PlannerInfo& info = plannerInfo(name);
  if (info.max_objects > 0 && instance.size() > info.max_objects)
    throw InputError(instance.name + ": planner " + name + " handles at most " + std::to_string(info.max_objects) +
                     " objects (an exact search over fixed-width sets), this instance has " +
                     std::to_string(instance.size()) + "; use greedy or mcts");
}

std::unique_ptr<Planner> makePlanner(const std::string& name) { return plannerInfo(name).make(); }

void checkPlannerOptions(const std::string& name, const nlohmann::json& options) {
  const PlannerInfo& info = plannerInfo(name);
  if (info.checkOptions) info.checkOptions(options);
  else requireNoOptions(options, name);  // a planner that declares no check takes no options
}

}  // namespace mrcr
