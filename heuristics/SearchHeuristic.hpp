// SearchHeuristic: admissible estimates, for A*, of the least makespan of any
// completion of a DecisionState, its committed trips included. They are registered by name, as
// Fast Downward registers its heuristics, so that `astar` picks one with `heuristic=NAME`:
//   bounds    (default, the strongest) TripTimeBounds::remaining when a state is generated, then,
//             when it reaches the top of the open list, the exact two-robot partition of the
//             remaining trips (heuristics/PartitionBound.hpp; k = 2 only, <= 16 objects left);
//   machines  TripTimeBounds::remaining alone: parallel-machine bounds with release times,
//             the exit's capacity and the robots' last drops (heuristics/LowerBounds.hpp);
//   paper     the paper's H(s) (Sec. IV-A): unfinished work plus minimal travel, over k;
//   blind     the makespan so far: uninformed, to check the others against on small instances.
// A heuristic is a cheap `estimate`, evaluated on every generated state, and an optional
// `refine`, evaluated once per state when it is about to be expanded (lazy evaluation: a state
// whose refined f reaches the incumbent is never expanded, and states pruned by the cheap
// estimate never pay for the expensive one).
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "engine/timing/DecisionState.hpp"
#include "heuristics/LowerBounds.hpp"

namespace mrcr {

// Thread-safe: A* workers call one instance concurrently.
struct SearchHeuristic {
  std::function<double(const DecisionState&)> estimate;
  // refine(s, f): max(f, a bound of s), given f >= estimate(s) (A*'s f of s); it may stop early
  // once its bound is known not to exceed f, so the result is exact, not the bound itself.
  std::function<double(const DecisionState&, double)> refine;  // may be empty
  // afterTrip(s, robot, o, dropEnd): estimate(child), to the last bit, of the child of s in which
  // `robot` takes object o and drops it by dropEnd, without the child: A* prunes three quarters
  // of the children it generates on their estimate, and building each (copies of the state's
  // lists, their pruning and sorting) cost more than the estimate. May be empty.
  std::function<double(const DecisionState&, int, int, double)> afterTrip;
};

struct HeuristicInfo {
  std::string name;
  std::string description;
  std::function<SearchHeuristic(const TripTimeBounds&)> make;
};

const std::vector<HeuristicInfo>& heuristicRegistry();
// The heuristic called `name`, bound to `bounds` (which must outlive it); throws InputError
// naming the known heuristics. `refine(s, f)`, when set, is never below f.
SearchHeuristic makeHeuristic(const std::string& name, const TripTimeBounds& bounds);

}  // namespace mrcr
