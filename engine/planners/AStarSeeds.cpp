// AStarSeeds (see AStarSeeds.hpp).
#include "engine/planners/AStarSeeds.hpp"

#include <algorithm>
#include <sstream>

#include "engine/model/InputError.hpp"
#include "instances/io/JsonFile.hpp"

namespace mrcr::astar_seeds {

std::string listProblem(const std::string& option, const std::string& names) {
  std::stringstream list(names);
  for (std::string name; std::getline(list, name, ',');) {
    if (name == "none" || name.empty()) continue;
    if (name == "astar") return "--option " + option + ": astar cannot seed itself";
    const auto& registry = plannerRegistry();
    if (std::none_of(registry.begin(), registry.end(), [&](const PlannerInfo& p) { return p.name == name; }))
      return "--option " + option + ": unknown planner '" + shownText(name, 60) + "' (known: " + knownPlanners() + ")";
  }
  return "";
}

bool usesThreads(const std::string& name) {
  const auto& registry = plannerRegistry();
  const auto it = std::find_if(registry.begin(), registry.end(), [&](const PlannerInfo& p) { return p.name == name; });
  return it != registry.end() && it->capabilities.threads;
}

SolveResult run(const std::string& name, const Problem& problem, const SolveRequest& request, const Termination& term,
                int threads, double share) {
  SolveRequest seedRequest = request;
  seedRequest.options = nlohmann::json::object();
  seedRequest.limits.threads = threads;
  seedRequest.limits.time_s = std::max(1e-3, term.remaining() * share);
  const Termination seedTerm = term.child(seedRequest.limits.time_s);
  if (seedTerm.expired()) return SolveResult{};  // stopped already: dp would still return its greedy fallback
  try {
    return runPlanner(name, problem, seedRequest, seedTerm);
  } catch (const InputError&) {
    return SolveResult{};  // a seed that refuses the instance (crp-dp beyond its several-exit limit)
  }
}

void take(const std::string& name, SolveResult r, SolveResult& incumbent, std::string& source, nlohmann::json& seeds) {
  seeds[name] = r.trips.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.makespan);
  if (!r.trips.empty() && (incumbent.trips.empty() || r.makespan < incumbent.makespan)) {
    incumbent = std::move(r);
    source = name;
  }
}

}  // namespace mrcr::astar_seeds
