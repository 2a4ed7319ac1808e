#include "heuristics/LowerBounds.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cstdint>
#include <functional>
#include <limits>
#include <numeric>

namespace mrcr {

TripTimeBounds::TripTimeBounds(const MotionCostCache& motion) {
  const Instance& in = motion.instance();
  const auto& oracle = motion.oracle();
  drop_ = in.robot.drop_time;
  // Drops of all exits together: at most the sum of the capacities at one instant.
  capacity_ = 0;
  for (const Exit& x : in.exits) capacity_ += x.capacity;
  const double grasp = in.robot.radius + in.robot.reach;
  for (int o = 0; o < in.size(); ++o) {
    // Any grasp point lies within r + g of the rectangle, so every approach is at least
    // dist(home, rect) - (r + g) long, whatever the oracle's discretisation does. The oracle's
    // d(o, {o}) is equal but for its clearance margin (1e-5 m) where the straight approach is
    // free, yet it is not guaranteed below every d(o, S) near walls (its grasp candidates are
    // samples), and a bound must never exceed a real plan. Static obstacles only lengthen
    // paths, so the straight-line term stays a bound, and d(o, {o}) is taken among them.
    // The same holds for the way back from any grasp point to any home, whatever path it takes
    // (a return need not retrace), so each leg costs at least the least of these over the homes.
    double shortest = std::numeric_limits<double>::infinity();
    for (int e = 0; e < in.exitCount(); ++e)
      shortest =
          std::min({shortest, oracle.minimalLength(o, e), std::max(0.0, in.objects[o].distanceTo(in.home(e)) - grasp)});
    const double travel = 2 * shortest / in.robot.max_speed;
    minTravel_.push_back(travel);
    minTrip_.push_back(travel + in.robot.pick_time + in.robot.drop_time);
  }
  byTripDescending_.resize(minTrip_.size());
  std::iota(byTripDescending_.begin(), byTripDescending_.end(), 0);
  std::stable_sort(byTripDescending_.begin(), byTripDescending_.end(),
                   [this](int a, int b) { return minTrip_[a] > minTrip_[b]; });
  rank_.resize(minTrip_.size());
  for (std::size_t r = 0; r < byTripDescending_.size(); ++r) {
    rank_[byTripDescending_[r]] = static_cast<int>(r);
    tripByRank_.push_back(minTrip_[byTripDescending_[r]]);
  }
}

std::atomic<std::uint64_t> TripTimeBounds::nextSerial_{1};

namespace {
// What remaining() needs of the remaining objects alone (for k robots): see there.
// The key (owner, k, objects) fills the first cache line of an entry, the terms the second: a
// lookup reads two lines, where the 112-byte entries packed end to end straddled up to three.
struct alignas(64) SetTerms {
  std::uint64_t owner = 0;  // TripTimeBounds::serial_; 0: empty
  int k = 0;
  int m = 0;
  ObjectSet objects;
  double psum = 0, p1 = 0, pk = 0, pk1 = 0;
  double exitMax = 0;  // max_j (p_j - drop) + ceil(j / c) drop: the exit term less r_min
};

// One pass over the remaining trips, longest first (p_1 >= p_2 >= ...): their sum (added longest
// first, as it always was), the few largest, and the exit term less r_min.
void fillTerms(const std::vector<double>& minTrip, const std::vector<int>& rank, const std::vector<double>& tripByRank,
               const std::vector<int>& byTripDescending, const ObjectSet& objects, int k, int capacity, double drop,
               SetTerms& t) {
  double psum = 0, p1 = 0, pk = 0, pk1 = 0, exitMax = -std::numeric_limits<double>::infinity();
  int m = 0, rounds = 0, left = 0;  // ceil(m / c) kept without a division per trip
  const auto take = [&](double p) {
    ++m;
    psum += p;
    if (m == 1) p1 = p;
    if (m == k) pk = p;
    if (m == k + 1) pk1 = p;
    if (left == 0) {
      ++rounds;
      left = capacity;
    }
    --left;
    exitMax = std::max(exitMax, (p - drop) + rounds * drop);
  };
  if (rank.size() <= static_cast<std::size_t>(ObjectSet::kInlineBits)) {
    // The remaining objects as a set of ranks (longest trip first), read in rank order: m steps
    // of a predictable loop instead of n tests of a coin-toss branch.
    std::uint64_t ranks[ObjectSet::kInlineWords] = {};
    objects.forEach([&](int o) { ranks[rank[o] >> 6] |= std::uint64_t{1} << (rank[o] & 63); });
    for (int w = 0; w < ObjectSet::kInlineWords; ++w)
      for (std::uint64_t bits = ranks[w]; bits; bits &= bits - 1) take(tripByRank[w * 64 + std::countr_zero(bits)]);
  } else {
    for (int o : byTripDescending)
      if (objects.test(o)) take(minTrip[o]);
  }
  t.m = m;
  t.psum = psum;
  t.p1 = p1;
  t.pk = pk;
  t.pk1 = pk1;
  t.exitMax = exitMax;
}

// A copy of k release times: on the stack up to kOnStack robots, beyond in `heap` (a per-thread
// vector of the caller's own: remainingAfterTrip's copy is still read while remainingOf sorts its).
struct ReleaseCopy {
  static constexpr int kOnStack = 8;
  double onStack[kOnStack];
  double* data = onStack;
  ReleaseCopy(const double* from, int k, std::vector<double>& heap) {
    if (k > kOnStack) {
      heap.resize(k);
      data = heap.data();
    }
    std::copy(from, from + k, data);
  }
  ReleaseCopy(const ReleaseCopy&) = delete;
  ReleaseCopy& operator=(const ReleaseCopy&) = delete;
};

}  // namespace

double TripTimeBounds::remaining(const DecisionState& s) const {
  if (s.unassigned.empty()) return s.makespan;
  return remainingOf(s.release.data(), s.robots(), s.unassigned, s.makespan);
}

double TripTimeBounds::remainingAfterTrip(const DecisionState& s, int robot, int object, double dropEnd) const {
  const int k = s.robots();
  thread_local std::vector<double> onHeap;
  ReleaseCopy copy(s.release.data(), k, onHeap);
  double* release = copy.data;
  release[robot] = dropEnd;
  ObjectSet left = s.unassigned;
  left.reset(object);
  const double makespan = std::max(s.makespan, dropEnd);
  if (left.empty()) return makespan;
  return remainingOf(release, k, left, makespan);
}

double TripTimeBounds::remainingOf(const double* release, int k, const ObjectSet& unassigned, double makespan) const {
  double lb = makespan;
  const double rmin = *std::min_element(release, release + k);
  const double rsum = std::accumulate(release, release + k, 0.0);
  // The terms that depend on the remaining objects alone are memoised per thread by the set (and
  // this bound's serial, unique in the process): A* generates many states with the same objects
  // left (those that differ in the order the others went), and the pass over them was most of
  // this bound's cost, once per generated state.
  constexpr int kMemoBits = 12;
  thread_local std::vector<SetTerms> memo(std::size_t{1} << kMemoBits);
  SetTerms& t = memo[(unassigned.hash() * 0x9E3779B97F4A7C15ULL) >> (64 - kMemoBits)];
  if (t.owner != serial_ || t.k != k || t.objects != unassigned) {
    fillTerms(minTrip_, rank_, tripByRank_, byTripDescending_, unassigned, k, capacity_, drop_, t);
    t.owner = serial_;
    t.k = k;
    t.objects = unassigned;
  }
  const int m = t.m;
  const double psum = t.psum, p1 = t.p1, pk = t.pk, pk1 = t.pk1;
  // The drops of the last j objects (by earliest possible drop start) all start after the j-th
  // latest such start and need ceil(j / c) rounds of `drop` seconds:
  // max_j e_(j) + ceil(j / c) drop with e_(j) = r_min + p_j - drop; r_min is added last, so a
  // term may differ from the one summed in that order by a rounding (a few 1e-14 s), far below
  // anything the search compares.
  const double exitTerm = rmin + t.exitMax;
  lb = std::max(lb, rmin + p1);
  lb = std::max(lb, (rsum + psum) / k);
  if (m > k) lb = std::max(lb, rmin + pk + pk1);
  // Last drops: let F be the robots that take a future trip (|F| = f >= 1). Robot i in F ends
  // with a drop at e_i >= r_i + (its share of sum p), and no more than c drops share an instant,
  // so the j-th latest of those ends is at most M - floor((j - 1) / c) * drop. Summing over F,
  // f M >= sum_F r_i + sum p + drop * g(f), g(f) = sum_{j<f} floor(j / c); with M >= r_i for
  // the robots outside F (a release is a past drop end or a lift before a later drop end),
  // k M >= sum r + sum p + drop * g(f). F is unknown, so take the least over f (for each f the
  // f earliest releases give the least sum_F r_i).
  {
    thread_local std::vector<double> onHeap;
    ReleaseCopy copy(release, k, onHeap);
    double* r = copy.data;
    std::sort(r, r + k);
    double spaced = std::numeric_limits<double>::infinity(), prefix = 0, g = 0;
    for (int f = 1; f <= std::min(k, m); ++f) {
      prefix += r[f - 1];
      const int waits = (f - 1) / capacity_;  // whole drops ahead of the f-th robot at its exit
      g += waits;
      spaced = std::min(spaced, std::max((rsum + psum + drop_ * g) / k, (prefix + psum + drop_ * g) / f));
    }
    lb = std::max(lb, spaced);
  }
  return std::max(lb, exitTerm);
}

double TripTimeBounds::paperHeuristic(const DecisionState& s) const {
  // The paper's g + h with g = now = r_min: h = (sum_j (r_j - r_min) + sum_o 2 d(o) / v) / k,
  // the robots' unfinished work plus the remaining minimal travel, shared by k robots.
  double travel = 0;
  s.unassigned.forEach([&](int o) { travel += minTravel_[o]; });
  const double rsum = std::accumulate(s.release.begin(), s.release.end(), 0.0);
  return std::max(s.makespan, (rsum + travel) / s.robots());
}

double instanceLowerBound(const TripTimeBounds& bounds, int robots, int objects, double t1) {
  const double lb = bounds.remaining(DecisionState::initial(robots, objects));
  // T1 / k (Prop. III.1) is left out with several exits: there the robots start at different
  // exits and T1's trips take their shortest returns, and neither makes T1 / k a bound of every
  // plan (MODEL.md "Reachable"); the caller passes t1 <= 0 then.
  return t1 > 0 ? std::max(lb, t1 / robots) : lb;
}

}  // namespace mrcr
