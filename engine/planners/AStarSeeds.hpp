// AStarSeeds: how astar (engine/planners/AStar.cpp) runs the planners that seed its incumbent
// and the fallbacks that run after a search its time limit cut: each as a child of the search's
// termination, so that a stop of the search (its clock, or one from outside) also ends them.
#pragma once
#include <string>

#include "engine/planner/Planner.hpp"  // SolveResult and its stats (nlohmann::json)

namespace mrcr::astar_seeds {

// A seed may use this share of the time left when it starts (anytime planners such as mcts would
// otherwise take it all); the fallbacks get the same share of the search's time.
inline constexpr double kTimeShare = 0.2;

// The check of a planner-list option (`incumbent`, `fallback`): every name a registered planner
// other than astar, or none. "" when the list is fine, else the message naming `option`.
std::string listProblem(const std::string& option, const std::string& names);

// Whether the registered planner `name` uses --threads > 1 (PlannerCapabilities::threads):
// astar runs such a seed before its search, on all threads, and the others beside it.
bool usesThreads(const std::string& name);

// One seeding planner's plan (none if it refuses the instance or `term` has expired), given a
// `share` of the time left and `threads` threads.
SolveResult run(const std::string& name, const Problem& problem, const SolveRequest& request, const Termination& term,
                int threads, double share = kTimeShare);

// Records a seed's makespan in `seeds` (null: no plan) and keeps its plan in `incumbent`, naming
// it in `source`, if it beats the incumbent.
void take(const std::string& name, SolveResult r, SolveResult& incumbent, std::string& source, nlohmann::json& seeds);

}  // namespace mrcr::astar_seeds
