// SubsetDp: the paper's approximate dynamic programme over object subsets (Sec. IV-B, Alg. 1),
// shared by the planners `dp` (one sub-plan per subset, as in the paper) and `dp-pareto` (a
// Pareto front of sub-plans per subset, beyond the paper).
//
// C(M), for a set M of objects, is the best sub-plan that removes exactly the objects of M
// first. Unlike the paper, the objects outside M are not ignored: they stand, so an object is
// only taken when it is reachable among them (MODEL.md "Reachable") and every sub-plan is a
// valid removal order. A sub-plan is summarised by the robots' release times (sorted: robots are
// identical) and, when the exit admits fewer robots than there are, the ends of the last
// `capacity` drops. C(M) is pulled from C(M \ {o}) for every o in M and every robot: the trip
// takes 2 d(o, All \ M) / v + pick, then its drop waits for a free exit slot. The estimate
// ignores lookahead waits and lifts of other objects, hence "approximate"; the planners rebuild
// the chosen order through the TimingModel.
//
// Layout: one popcount layer at a time (layer m only reads layer m - 1), layer m's subsets
// numbered by colex rank (SubsetNumbering); per subset a front of sub-plans stored compactly
// (offsets + back-pointers for every layer, release times only for the two live layers). A layer
// is computed in parallel chunks with TBB; each subset is written by exactly one task and
// depends only on the layer below, so the result does not depend on the thread count.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/planner/Termination.hpp"
#include "engine/timing/TimingModel.hpp"
#include "parallel/MotionCostCache.hpp"

namespace mrcr {

struct SubsetDpSettings {
  int robots = 2;
  // Sub-plans kept per subset: 1 is the paper's DP (the best by makespan, then by the sum of
  // release times); more keeps the non-dominated ones, the best `front_cap` of them. At most 255.
  int front_cap = 1;
};

enum class SubsetDpStatus { Solved, Timeout, OutOfMemory, Infeasible };

struct SubsetDpStats {
  std::uint64_t states = 0;            // subsets of the completed layers
  std::uint64_t feasible_states = 0;   // of them, subsets some valid order removes first
  std::uint64_t sub_plans = 0;         // sub-plans stored (front entries)
  std::uint64_t capped_fronts = 0;     // subsets whose front was cut to front_cap
  int max_front = 0;
  int layers = 0;                      // popcount layers completed (n when solved)
  std::size_t memory_bytes = 0;        // peak bytes of the DP table
  std::size_t memory_need = 0;         // the bound checked before allocating
  std::uint64_t motion_answers = 0;    // distinct d(o, S) answers the DP used
  double seconds = 0;
};

struct SubsetDpRun {
  SubsetDpStatus status = SubsetDpStatus::Solved;
  std::string message;
  std::vector<Assignment> order;  // the chosen sub-plan of all objects: (object index, robot)
  double estimate = 0;            // the DP's own makespan of `order`
  SubsetDpStats stats;
};

// The most objects the DP accepts: beyond this even its offsets alone outgrow any machine.
inline constexpr int kMaxSubsetDpObjects = 40;

// Bytes the DP needs when every subset has one sub-plan (exact bound for front_cap 1; with a
// larger cap the fronts grow on top of it and are checked as they are built).
std::size_t subsetDpMemoryNeed(int objects, int robots, int exitCapacity);

SubsetDpRun runSubsetDp(MotionCostCache& motion, const SubsetDpSettings& settings, const Termination& term);

}  // namespace mrcr
