// SearchHeuristic: admissible estimates, for A* (issue #4 item 3), of the least makespan of any
// completion of a DecisionState, its committed trips included. They are registered by name, as
// Fast Downward registers its heuristics, so that `astar` picks one with `heuristic=NAME`:
//   bounds  TripTimeBounds::remaining: parallel-machine bounds with release times plus the exit
//           (heuristics/LowerBounds.hpp); the default, and the stronger one;
//   paper   the paper's H(s) (Sec. IV-A): remaining minimal travel over k v;
//   blind   the makespan so far: uninformed, to check the others against on small instances.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "engine/timing/DecisionState.hpp"
#include "heuristics/LowerBounds.hpp"

namespace mrcr {

// Thread-safe: A* workers call one instance concurrently.
using SearchHeuristic = std::function<double(const DecisionState&)>;

struct HeuristicInfo {
  std::string name;
  std::string description;
  std::function<SearchHeuristic(const TripTimeBounds&)> make;
};

const std::vector<HeuristicInfo>& heuristicRegistry();
// The heuristic called `name`, bound to `bounds` (which must outlive it); throws InputError
// naming the known heuristics.
SearchHeuristic makeHeuristic(const std::string& name, const TripTimeBounds& bounds);

}  // namespace mrcr
