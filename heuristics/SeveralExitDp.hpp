// SeveralExitDp: the single-robot optimum T1 with several exits (MODEL.md "Reachable": the least makespan for
// k = 1 of plans whose trips go out by a shortest path from the exit the robot is at and come
// back by a shortest path, in the free space after the lift, to the exit of their choice).
// DP over (remaining set R, exit a the robot is at), as the CRP study the paper builds on
// (Tang & Yu, ISRR 2019) does over R alone, the exit being the one piece of history a trip
// depends on:
//   T(R, a) = min over o in R reachable from a, exits b reachable from o's grasp point in R \ {o}
//             of c(o, R, a, b) + T(R \ {o}, b),   c = (d_a(o, R) + back_b(o, R \ {o})) / v + pick + drop,
// T({}, a) = 0, T1 = T(all, 0) (robot 0 starts at exit 0). The costs are the motion cache's
// queries the timing model makes for such a trip (MotionCostCache::query and queryReturn), so a
// k = 1 plan of this order and these exits through TimingModel has makespan T1 (up to travel-time
// rounding).
// Why not the one-exit DP's pile rules (SingleRobotOptimum.hpp): with exits, independent piles
// still interleave (a trip of one pile moves the robot to the exit the next trip of the other
// starts from), and a trip's cost is not monotone in R (its return starts at the grasp point the
// approach picked, which moves as R shrinks), so neither "remove a final-cost object at once"
// nor "solve piles apart" is exact here. What makes n = 25 feasible instead:
//  - only the states reachable from (all, 0) are evaluated: a forward pass, layer by layer from
//    the full set down, marks (R \ {o}, b) for every trip from a marked (R, a), and the backward
//    pass fills T bottom-up over the marked states alone. T(all, 0) reads only states reachable
//    from it, so the value is the same; in clutter, where a buried object leaves only after the
//    ones over it, few sets are reachable (cluttered-n20-s1-e2: 5% of the 2^20), and the table
//    (2^n E doubles, 2^n exit bits, left untouched where nothing is reached) is written there
//    only. Within a layer the sets are taken in ascending order, in parallel chunks (TBB);
//  - an object that has been unreachable from an exit is asked, per set, of one breadth-first
//    component of the homes shared with the other such objects and with the exits it joins
//    (MotionOracle::unreachableAmong, HomeComponent.hpp) rather than of the cache: there a buried
//    object's answer is a search of home's whole component plus a certificate whose walls change
//    with nearly every set, so the cache kept thousands of certificates per object and every
//    miss walked them (78% of the time in cluttered-n20-s1-e2). The forward pass keeps what it
//    found per state for the backward one;
//  - the cost of removing o from R depends only on R & care (the care masks of its approach and
//    returns, CareMask.hpp), so per (o, a) the costs to every b sit in a table indexed by R
//    restricted to `keys`, the union of the care masks seen so far: nearly every one of the
//    n 2^(n-1) E lookups is four byte-table reads and one load instead of a cache query. An
//    answer whose care is not inside `keys` is used directly (exact) and widens `keys` between
//    layers; an (o, a) whose keys would exceed kMaxKeyBits keeps asking the cache.
// The result is the exact optimum over these costs: the choice is recovered by re-evaluating the
// same doubles, and the table is filled in an order independent of the thread count.
// An internal header of the heuristics layer: solveSingleRobotExits (SingleRobotExits.cpp) is
// its one user.
#pragma once

#include <array>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <limits>
#include <memory>
#include <vector>

#include "engine/model/Termination.hpp"
#include "engine/motion/MotionCostCache.hpp"
#include "heuristics/SingleRobotOptimum.hpp"
#include "heuristics/TripCostTable.hpp"

namespace mrcr {

inline constexpr int kMaxExitsInDp = 16;  // the fills' per-state scratch arrays

// Thrown out of the fills when they stop short of T1.
struct ExitDpStop {
  T1Status status;
};

class SeveralExitDp {
 public:
  using Mask = std::uint64_t;

  SeveralExitDp(MotionCostCache& motion, const Termination& term);
  // Marks the states reachable from (all, 0), then fills their values; returns T(all, 0).
  double solve();
  // An optimal order and its exits, by finding at each state the choice that gives its value.
  void recover(SingleRobotSolution& s);
  // The reached states (R, a): the ones whose value the last round computed.
  std::uint64_t states() const;

 private:
  enum class Phase { Mark, Compute, Dense };
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  static constexpr std::size_t kChunk = 1024;  // sets per parallel task
  static constexpr int kBlockBits = 12;        // the dense fill's masks per block: 4096 (32 KiB of one exit's values)
  // After kDenseCheckDepth objects are gone, a forward pass that has reached kDenseShare of the
  // sets or more goes over to the dense fill (solveDense).
  static constexpr int kDenseCheckDepth = 4;
  static constexpr double kDenseShare = 0.25;
  static constexpr int kMaxKeyBits = 20;  // a cost table of 2^20 E doubles per (object, exit) at most

  double solveWithin();
  double solveDense();
  void computeBlock(Mask first, Mask count);
  static double binomial(int n, int k);
  std::size_t tableBytes() const;
  void runLayer(Phase phase, int p);
  // runRange over [0, count) in parallel (parallelRanges); throws ExitDpStop on a stop.
  void runParallel(std::size_t count);
  void runRange(std::size_t begin, std::size_t end);
  void markSuccessors(int p, std::size_t i, Mask r, std::vector<std::uint32_t>& found);
  void computeState(int p, std::size_t i, Mask r);
  Mask askCache(int o, int a, Mask r, double* out);
  double greedyUpperBound();
  double minimalRest(Mask r) const;
  double forwardValue(Mask r, int a) const;
  void lowerForwardValue(Mask r, int b, double g);
  void widenKeys();

  // Inline: the fills' innermost calls.
  bool anyBuried() const {
    for (const auto& b : buried_)
      if (b.load(std::memory_order_relaxed)) return true;
    return false;
  }

  // Whether o's table holds c(o, r, a, .).
  bool tabledAt(int o, int a, Mask r) const {
    const TripCostTable& t = tables_[std::size_t(o) * exits_ + a];
    return t.tabled && !std::isnan(t.cost[t.index(r) * exits_].load(std::memory_order_acquire));
  }

  // The objects the forward pass found unreachable from exit a in the i-th set of layer p.
  Mask unreachableAt(int p, std::size_t i, int a) const {
    return dense_ || unreachable_[p].empty() ? 0 : unreachable_[p][i * exits_ + a];
  }

  // c(o, r, a, b) for every b into out (+inf where o or b cannot be reached); `unreachable`:
  // objects known unreachable from a in r (MotionOracle::unreachableAmong), answered without
  // the cache (and not tabled: such an answer has no care mask).
  void tripCosts(int o, int a, Mask r, double* out, Mask unreachable) {
    TripCostTable& t = tables_[std::size_t(o) * exits_ + a];
    std::size_t at = 0;
    if (t.tabled) {
      at = t.index(r) * exits_;
      if (!std::isnan(t.cost[at].load(std::memory_order_acquire))) {
        for (int b = exits_ - 1; b >= 0; --b) out[b] = t.cost[at + b].load(std::memory_order_relaxed);
        return;
      }
    }
    if (unreachable >> o & 1) {
      std::fill(out, out + exits_, kInf);
      return;
    }
    const Mask care = askCache(o, a, r, out);
    if (!t.tabled) return;
    if ((care & ~t.keys) != 0) {
      t.wanted.fetch_or(care, std::memory_order_relaxed);
      return;
    }
    for (int b = exits_ - 1; b > 0; --b) t.cost[at + b].store(out[b], std::memory_order_relaxed);
    t.cost[at].store(out[0], std::memory_order_release);  // entry 0 last: it marks the entry filled
  }

  MotionCostCache& motion_;
  const Termination& term_;
  int n_, exits_;
  double fixed_ = 0, speed_ = 1;
  std::vector<TripCostTable> tables_;                      // slot o * E + a
  std::unique_ptr<double[]> value_;                        // T(R, a) at R * E + a; only reached ones written
  std::unique_ptr<std::atomic<std::uint16_t>[]> reached_;  // per R: bit a when (R, a) is reached
  std::vector<std::vector<std::uint32_t>> layers_;         // layers_[p]: the reached sets of p objects, ascending
  std::vector<std::vector<std::uint32_t>> found_;          // per chunk of the current layer
  // Per layer, parallel to layers_: per set and exit the objects the forward pass found
  // unreachable by MotionOracle::unreachableAmong (empty while no object has been unreachable).
  std::vector<std::vector<std::uint32_t>> unreachable_;
  // Per (o, a): o has been unreachable from a in some set; only such objects are asked of
  // unreachableAmong, so a scattered room asks it nothing. Which ones are set changes only the work.
  std::deque<std::atomic<bool>> buried_;
  bool dense_ = false;  // solveDense: every state filled, nothing marked
  std::atomic<bool> stopped_{false};
  // The bound pruning of the marked fill (SeveralExitDp.cpp, "Pruning"): per object its least
  // trip time p_o, the upper bound, and per state its forward value g (0: not reached, else the
  // bits of g + 1, so that integer order is the order of g).
  std::vector<double> minTrip_;
  double upper_ = kInf;
  struct FreeDeleter {
    void operator()(std::uint64_t* p) const;
  };
  std::unique_ptr<std::uint64_t[], FreeDeleter> forward_;
  // The phase runParallel's bodies run, and its data.
  Phase phase_ = Phase::Mark;
  int layer_ = 0;
  const std::vector<Mask>* blocks_ = nullptr;
  int blockBits_ = 0;
};

}  // namespace mrcr
