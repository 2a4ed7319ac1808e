// GreedyRule: one decision of the paper's greedy best-first policy (Sec. IV-C), for planners
// that finish a partial plan greedily (mcts after its tree, dp on time-out or after a replay
// that could not go on). The robot released first takes the object it reaches first; with
// lookahead off only objects reachable now count, and a robot with none idles until the next
// lift. (engine/planners/Greedy.cpp is the full planner, with its own pruning.)
#pragma once
#include <vector>

#include "engine/timing/TimingModel.hpp"

namespace mrcr {

// Appends the chosen trip to `trips` and applies it to `state`. False at a dead end: no
// unassigned object can ever be reached from `state`.
bool greedyDecision(const TimingModel& model, DecisionState& state, std::vector<Trip>& trips);

}  // namespace mrcr
