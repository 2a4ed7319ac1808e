// PartitionBound: for two robots, the exact two-machine partition of the remaining objects'
// minimal trip times, given the robots' release times and the exit's drop spacing (a
// stronger admissible heuristic for A*). TripTimeBounds::remaining() shares the remaining
// work out evenly; here it must be shared as whole trips: over every split A | B of the
// unassigned objects U between robots a and b,
//   M >= min_{A} value(A),   x = r_a + sum_A p,  y = r_b + sum_B p,
//   value(A) = max(x, y)                       with A or B empty (that robot ends with no trip),
//            = max(x, y, min(x, y) + drop)     otherwise, at an exit of capacity 1 (the two last
//                                              drops do not overlap), max(x, y) at a wider one.
// It enumerates every split for |U| <= 6 and meets in the middle above (2^(|U|/2) sums each
// side, generated in sorted order and scanned once per target: the value is least next to
// x = (T -+ drop) / 2, T = r_a + r_b + sum p), so A* applies it lazily (when a state reaches the
// top of its open list, not when it is generated) and only for |U| <= kMaxObjects = 16. Above
// that the subset sums are so dense that the best split is within milliseconds of the even share
// remaining() already charges ((T + drop) / 2), while the cost grows as 2^(|U|/2): on
// scattered-n25-s1 the bound up to 30 objects made A* three times slower per expansion for no
// measurable gain in f (its lower bound after 5 s agreed to 1e-4 s), and scattered-n22-s1
// proved with 99 303 expansions with it against 99 446 without it above 16.
#pragma once
#include <atomic>
#include <cstdint>

#include "engine/model/ObjectSet.hpp"
#include "heuristics/LowerBounds.hpp"

namespace mrcr {

class PartitionBound {
 public:
  static constexpr int kMaxObjects = 16;

  explicit PartitionBound(const TripTimeBounds& bounds);

  // max(bounds.remaining(s), the partition bound) when s has two robots and at most kMaxObjects
  // unassigned objects; bounds.remaining(s) otherwise.
  double operator()(const DecisionState& s) const;
  // max(floor, the partition bound), where floor is already a bound of s (A*'s f, which includes
  // bounds.remaining(s)): equal to max(floor, operator()(s)), but it skips remaining() and stops
  // its split search at the first split whose value is <= floor (the rest cannot raise it).
  double atLeast(const DecisionState& s, double floor) const;

 private:
  static std::atomic<std::uint64_t> nextSerial_;
  const TripTimeBounds& bounds_;
  std::uint64_t serial_;  // unique per bound in the process: the key of its memoised sums
  // The objects of even index: the remaining objects of this group and of the others are the
  // two sides of the meet in the middle (their subset sums memoised per group) when neither side
  // is much larger than the other.
  ObjectSet group_;
};

}  // namespace mrcr
