// Lower bounds on the makespan (paper Prop. III.1 for T1/k). They need no
// search: each remaining object costs at least its minimal trip time p_o = 2 d(o,{o})/v + pick +
// drop (no obstacle can shorten a path, no wait is negative; d from the nearest home, and the
// same least length bounds the way back to any home, so it holds for returns that do not retrace
// and for several exits), so the classic parallel-machine bounds with robot release times apply,
// and the exits add a resource bound on the drops: at most the sum of their capacities drop at
// one instant (MODEL.md "A trip", step 4). All bounds here are admissible for A*.
#pragma once
#include <atomic>
#include <cstdint>
#include <vector>

#include "engine/motion/MotionCostCache.hpp"
#include "engine/timing/DecisionState.hpp"

namespace mrcr {

class TripTimeBounds {
 public:
  explicit TripTimeBounds(const MotionCostCache& motion);
  // p_o, the least time any trip for object o takes from departure to drop end.
  double minimalTrip(int o) const { return minTrip_[o]; }
  const std::vector<double>& minimalTrips() const { return minTrip_; }
  double dropTime() const { return drop_; }
  int exitCapacity() const { return capacity_; }  // the sum over the exits

  // A bound on the makespan of every completion of `state` (its committed trips included):
  //   max( makespan so far, r_min + p_max, (sum r_i + sum p) / k, r_min + p_k + p_(k+1),
  //        exit: max_j e_(j) + ceil((m - j + 1) / c) * drop ), e_o = r_min + p_o - drop,
  //        last drops: min_f max((sum r + sum p + drop g(f)) / k, (sum of the f least r + sum p
  //        + drop g(f)) / f), g(f) = sum_{j<f} floor(j / c): the robots' final drops cannot all
  //        end together at an exit of capacity c ).
  // For k = 2 and c = 1 the last term adds drop / 2 to the load-balance bound.
  double remaining(const DecisionState& state) const;
  // remaining(child), to the last bit, of the child of `state` in which `robot` takes `object`
  // and drops it by `dropEnd` (TimingModel::apply: the robot's release becomes dropEnd), without
  // building the child.
  double remainingAfterTrip(const DecisionState& state, int robot, int object, double dropEnd) const;

  // The paper's f = g + H(s) (Sec. IV-A): the robots' unfinished work (release - now, the
  // paper's d(o_j) / v of the objects being retrieved) plus the remaining objects' minimal travel
  // 2 d(o, {o}) / v, over k; at least the makespan so far. It leaves out pick and drop times and
  // the exit, so it is weaker than remaining(); kept as the paper's heuristic for A*.
  double paperHeuristic(const DecisionState& state) const;

 private:
  double remainingOf(const double* release, int k, const ObjectSet& unassigned, double makespan) const;

  std::vector<double> minTrip_;
  std::vector<double> minTravel_;  // 2 d(o,{o}) / v
  // Objects by minimal trip, longest first: remaining() filters it by the unassigned set instead
  // of sorting the remaining trips at every generated state.
  std::vector<int> byTripDescending_;
  std::vector<int> rank_;           // per object, its place in byTripDescending_
  std::vector<double> tripByRank_;  // minTrip_ in that order
  double drop_ = 0;
  int capacity_ = 1;
  // Unique per bound in the process: the key of remaining()'s per-thread memo of the terms that
  // depend on the remaining objects alone.
  static std::atomic<std::uint64_t> nextSerial_;
  std::uint64_t serial_ = nextSerial_.fetch_add(1, std::memory_order_relaxed);
};

// The best bound on an instance's k-robot makespan known without search; t1 <= 0 means unknown.
double instanceLowerBound(const TripTimeBounds& bounds, int robots, int objects, double t1);

}  // namespace mrcr
