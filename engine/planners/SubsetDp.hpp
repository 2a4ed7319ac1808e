// SubsetDp: the paper's approximate dynamic programme over object subsets (Sec. IV-B, Alg. 1),
// shared by the planners `dp` (one sub-plan per subset, as in the
// paper) and `dp-pareto` (a front of sub-plans per subset, beyond the paper).
//
// C(M), for a set M of objects, is the best sub-plan that removes exactly the objects of M
// first. Unlike the paper, the objects outside M are not ignored: they stand, so an object is
// only taken when it is reachable among them (MODEL.md "Reachable") and every sub-plan is a
// valid removal order. A sub-plan is summarised by the robots' release times (sorted: robots are
// identical; see SubPlanModel). C(M) is pulled from C(M \ {o}) for every o in M and every robot
// slot: the trip takes 2 d(o, All \ M) / v + pick (o's own bit is ignored by the oracle; d comes
// from SubsetDpMotion's blocker trees over the shared MotionCostCache), then its drop waits for
// a free exit slot. The estimate ignores lookahead waits and when the objects
// removed earlier are really lifted, hence "approximate"; the planners rebuild the chosen order
// through the TimingModel (SubsetDpRebuild) and report that plan's makespan.
// Several exits (MODEL.md "A trip"), a documented approximation of the estimate: a sub-plan does
// not know where its robots are, so every trip is costed as going out from and back to the
// object's nearest home (2 d(o, S) / v with d from the nearest home, MODEL.md "Reachable"), and
// the drops of all exits share one pooled exit whose capacity is the sum of theirs
// (pooledExitCapacity). Neither is a bound: a robot may stand at the far exit, and two drops
// at one exit of capacity 1 cannot overlap. The rebuild then plans each trip from the exit its
// robot really is at and returns it to the exit where its drop ends earliest (the timing model's
// choice, as greedy's), so the plan is valid and its makespan real; one exit is unchanged.
//
// Layout: one popcount layer at a time (layer m only reads layer m - 1), each a SubsetDpLayer
// indexed by colex rank (SubsetNumbering). A layer is computed in parallel chunks with TBB; each
// subset is written by exactly one task and depends only on the layer below, so the result does
// not depend on the thread count.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/model/Termination.hpp"
#include "engine/motion/MotionCostCache.hpp"
#include "engine/planners/SubsetDpMotion.hpp"

namespace mrcr {

struct SubsetDpSettings {
  int robots = 2;
  // Sub-plans kept per subset: 1 is the paper's DP (the best by makespan, then by the sum of
  // release times); more also keeps up to front_cap - 1 non-dominated ones. At most 255.
  int front_cap = 1;
  // How the DP gets d(o, S): the blocker trees (fast, exact where the oracle is monotone) or
  // the cache for every query (exact; see SubsetDpMotion.hpp).
  DpMotionMode motion = DpMotionMode::BlockerTree;
};

enum class SubsetDpStatus { Solved, Timeout, OutOfMemory, Infeasible };

struct SubsetDpStats {
  std::uint64_t states = 0;           // subsets of the completed layers
  std::uint64_t feasible_states = 0;  // of them, subsets some valid order removes first
  std::uint64_t sub_plans = 0;        // sub-plans stored (front entries)
  std::uint64_t capped_fronts = 0;    // subsets whose front was cut to front_cap
  int max_front = 0;
  int layers = 0;                    // popcount layers completed (n when solved)
  std::size_t memory_bytes = 0;      // peak bytes of the DP table
  std::size_t memory_need = 0;       // the bound checked before allocating
  std::uint64_t motion_answers = 0;  // blocker-tree nodes (shared), or exact answers of all threads
  double seconds = 0;
};

// One trip of a DP sub-plan: the object and the robot slot (the slot-th earliest released robot).
struct SubsetDpStep {
  int object, slot;
};

// A complete sub-plan (or, on timeout, the best one of the deepest finished layer).
struct SubsetDpCandidate {
  std::vector<SubsetDpStep> steps;
  double estimate = 0;  // the DP's own makespan of `steps`
};

struct SubsetDpRun {
  SubsetDpStatus status = SubsetDpStatus::Solved;
  std::string message;
  // Solved: every entry of the full set's front, entry 0 (the paper's C(All)) first.
  // Timeout: the best sub-plan of the deepest completed layer (a prefix), if any layer finished.
  std::vector<SubsetDpCandidate> candidates;
  SubsetDpStats stats;
};

// The capacity of the one exit the DP's estimate drops at: with several exits their capacities
// pooled (see the header: the estimate's approximation of several exits).
inline int pooledExitCapacity(const Instance& instance) {
  int capacity = 0;
  for (const Exit& x : instance.exits) capacity += x.capacity;
  return capacity;
}

// The most objects the DP accepts: masks are 64-bit and ranks need C(n, n/2) < 2^63.
inline constexpr int kMaxSubsetDpObjects = 62;

// Bytes the table needs when every subset has one sub-plan (exact for front_cap 1 up to vector
// headers; with a larger cap the fronts grow on top of it and are checked layer by layer).
std::size_t subsetDpMemoryNeed(int objects, int robots, int exitCapacity, int frontCap);

// Bytes of physical memory the machine has available now (MemAvailable), 0 if unknown.
std::size_t machineAvailableMemory();

SubsetDpRun runSubsetDp(MotionCostCache& motion, const SubsetDpSettings& settings, const Termination& term);

}  // namespace mrcr
