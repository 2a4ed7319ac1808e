// AStarStats: what astar (engine/planners/AStar.cpp) writes into a plan's `stats`: how its
// search ended, where its incumbent came from, the search's counters (parallel/HdaStar.hpp
// SearchOutcome) and its times. The fields are documented where AStar.cpp's header lists them.
#pragma once
#include <optional>
#include <string>

#include "engine/planner/Planner.hpp"  // nlohmann::json, as for the plan's stats
#include "parallel/HdaStar.hpp"

namespace mrcr::astar_stats {

// The name of a search's end in stats.stopped_by.
inline const char* endName(SearchOutcome::End e) {
  switch (e) {
    case SearchOutcome::End::Exhausted: return "exhausted";
    case SearchOutcome::End::Timeout: return "time";
    case SearchOutcome::End::OutOfMemory: return "memory";
    case SearchOutcome::End::Budget: return "budget";
  }
  return "?";
}

// bugprone-exception-escape is reported for the implicit special members, which only move or
// destroy strings, vectors and nlohmann::json: none of them throws there.
struct AStarStats {  // NOLINT(bugprone-exception-escape): see above
  std::string heuristic;
  std::string stopped_by;        // exhausted | time | memory
  std::string incumbent_source;  // the seeding planner whose plan is returned, "search" or "none"
  nlohmann::json seeds;          // each seeding planner's makespan (null: no plan)
  nlohmann::json probe;          // the probe search (option `probe`): expanded, proved, skipped seeds
  nlohmann::json fallback;       // option `fallback`: the planners that ran, or were skipped
  SearchOutcome search;
  int search_threads = 1;
  std::optional<double> best_makespan;  // out_of_memory: the best plan's makespan (its trips are dropped)
  std::optional<double> gap;            // (makespan - lower_bound) / makespan; none without a plan
  double seeded_s = 0;                  // from the planner's start to the search's: the seeds and the probe
  template <class F>
  void fields(F&& f) const {
    f("best_makespan", best_makespan);
    f("gap", gap);
    f("heuristic", heuristic);
    f("stopped_by", stopped_by);
    f("incumbent_source", incumbent_source);
    f("seeds", seeds);
    if (!probe.is_null()) f("probe", probe);
    if (!fallback.is_null()) f("fallback", fallback);
    f("root_bound", search.rootBound);
    f("expanded", search.expanded);
    f("generated", search.generated);
    f("duplicates", search.duplicates);
    f("pruned", search.pruned);
    f("stored", search.stored);
    f("batches", search.batches);
    f("refined", search.refined);
    f("donated", search.donated);
    f("expanded_per_thread", search.expandedPerThread);
    if (search_threads > 1) f("cpu_s_per_thread", search.cpuPerThread);
    f("seeded_s", seeded_s);
    f("search_s", search.seconds);
    f("expansions_per_s", search.seconds > 0 ? static_cast<double>(search.expanded) / search.seconds : 0.0);
    f("peak_state_bytes", search.peakBytes);
    f("search_threads", search_threads);
  }
};

}  // namespace mrcr::astar_stats
