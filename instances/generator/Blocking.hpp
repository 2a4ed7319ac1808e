// Which objects block which (MODEL.md "Reachable"): reachability when every object stands, the
// objects standing in the way of an unreachable one, and the greedy clearance test that makes an
// instance feasible. Used by `mrcr generate` (feasibility, the unreachable share), `mrcr inspect`
// and `mrcr render`. All answers come from the motion oracle.
#pragma once
#include <vector>

#include "engine/motion/MotionOracle.hpp"

namespace mrcr {

// compute(o, all objects) for every object o: the state at time 0, from the nearest home (MODEL.md
// "Reachable"; with several exits the shortest reachable answer over the exits, lowest exit on ties).
std::vector<MotionResult> startReachability(const MotionOracle& oracle);

// Share of objects unreachable at the start (0 for an empty instance).
double unreachableShare(const std::vector<MotionResult>& start);

// Reachability alone with every object present, from some home: what startReachability says,
// without its distances, through the oracle's reachability proofs (ReachabilityProof.hpp) and
// compute() only for the objects they leave open.
std::vector<bool> startReachable(const MotionOracle& oracle);
double unreachableShare(const std::vector<bool>& reachable);

// Whether o is reachable given `present` from the home of some exit.
bool reachableFromSomeHome(const MotionOracle& oracle, int o, const ObjectSet& present);

// Feasibility (MODEL.md "Reachable", paper Sec. II: instances are assumed feasible): every object
// can eventually be removed. Greedy removal decides it exactly, because removing an object never
// makes another unreachable: if any removal order clears the room, removing whatever is
// reachable, round after round, does too.
// `exit`: the home every approach starts from. The rounds use the oracle's reachability proofs
// (ReachabilityProof.hpp), so a room of n = 1000 costs about one search per object, not one A*
// across the room each.
bool clearableByGreedyRemoval(const MotionOracle& oracle, int exit = 0);

// blocked_by(o, S): a smallest-by-inclusion set B of the other present objects whose removal
// makes o reachable from some home (o reachable given S - B, unreachable given S - B + b for every b in B).
// Found greedily: start with every other object removed, then put them back one at a time,
// farthest from o first (centre distance), keeping each one that leaves o reachable; so B
// prefers o's near neighbours, the objects one would call "in the way". Indices, increasing.
// Empty when o is reachable given S, or when o is unreachable even alone (blocked by the walls).
std::vector<int> blockedBy(const MotionOracle& oracle, int o, const ObjectSet& present);

}  // namespace mrcr
