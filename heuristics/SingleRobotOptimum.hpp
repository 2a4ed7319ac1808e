// The exact single-robot optimum T1 (MODEL.md "Reachable": the least sum over a removal order of
// 2 d(o,S)/v + pick + drop), by DP over subsets as in the single-robot study the paper builds on
// (Tang & Yu, "Taming combinatorial challenges in clutter removal"). Three rules keep it exact and
// make it fast:
//  1. only objects reachable among the remaining ones branch;
//  2. an object whose cost cannot change any more (d(o,R) already equals d(o,{o})) is removed at
//     once without branching: removing it first never makes another object dearer;
//  3. independent piles are solved apart and their costs add up: o depends only on the objects
//     in the `care` mask of its motion answer (see MotionCostCache), so the remaining set splits
//     into the connected components of that dependency.
// States are remaining sets (bitsets) memoised in a hash map: with rule 2 and 3 the states
// visited are a tiny fraction of 2^n, so a dense 2^n table would waste memory.
// Several exits (MODEL.md "Reachable", the several-exit T1): the robot starts at exit 0, goes
// out by a shortest path from the exit it is at and back by a shortest path in the free space
// after the lift to the exit of its choice; SeveralExitDp.hpp solves that by a DP over
// (remaining set, exit), without rules 2 and 3 (neither is exact with exits, see there), so it
// refuses more than maxObjectsSeveralExits(E) objects (status TooLarge).
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "engine/model/Termination.hpp"
#include "engine/motion/MotionCostCache.hpp"

namespace mrcr {

struct SingleRobotSolution {
  double t1 = 0;             // the optimum (seconds)
  std::vector<int> order;    // an optimal removal order (object indices)
  std::vector<int> exits;    // several exits: the return exit of each trip of `order`; else empty
  std::uint64_t states = 0;  // memoised DP states
};

enum class T1Status { Solved, Timeout, OutOfMemory, Infeasible, TooLarge };

// The several-exit DP's limit: its dense table holds 2^n E doubles, at most kMaxSeveralExitStates
// of them (1 GiB): n = 26 with 2 exits, 25 with 3 or 4.
inline constexpr std::uint64_t kMaxSeveralExitStates = std::uint64_t{1} << 27;
inline constexpr int kMaxObjectsSeveralExitsAtAll = 30;  // its masks index 32-bit byte tables
// The most objects the several-exit DP takes with `exits` exits.
int maxObjectsSeveralExits(int exits);

struct T1Outcome {
  T1Status status = T1Status::Solved;
  std::optional<SingleRobotSolution> solution;
};

// T1 of the motion's instance (one exit or several).
T1Outcome solveSingleRobot(MotionCostCache& motion, const Termination& termination);
// The several-exit DP (SeveralExitDp.hpp); solveSingleRobot calls it when E > 1.
T1Outcome solveSingleRobotExits(MotionCostCache& motion, const Termination& termination);

}  // namespace mrcr
