#include "heuristics/PartitionBound.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "engine/model/ObjectSet.hpp"

namespace mrcr {
namespace {

// Up to this many objects every split is enumerated (Gray code); above, meet in the middle, whose
// 2 * 2^(m/2) sorted sums cost less than the 2^m splits from 7 objects on (at 12 the enumeration
// was a quarter of A*'s time per expansion).
constexpr int kEnumerateAll = 6;

// The value of a split whose robot a takes trips summing to `sumA`: see the header. x + y = T is
// fixed, so as a function of x it falls to (T - drop) / 2, rises to T / 2, falls to (T + drop) / 2
// and rises again: over any set of sums its least value is at a neighbour of those two minima.
struct SplitValue {
  double ra, rb, total, drop;
  double operator()(double sumA) const {
    const double x = ra + sumA, y = rb + (total - sumA);
    return std::max(std::max(x, y), std::min(x, y) + drop);
  }
};

// Both searches below return as soon as their least value is <= `stop`: the caller takes the
// max with a floor >= stop, so the value found then is the value the full search would give.
double enumerateAll(const std::vector<double>& p, const SplitValue& value, double stop) {
  const int m = static_cast<int>(p.size());
  double best = std::numeric_limits<double>::infinity(), sumA = 0;
  const std::uint32_t splits = std::uint32_t{1} << m;
  for (std::uint32_t i = 1; i < splits; ++i) {
    const int flip = std::countr_zero(i);
    const std::uint32_t gray = i ^ (i >> 1);
    sumA += (gray >> flip) & 1u ? p[flip] : -p[flip];
    if (gray != splits - 1) best = std::min(best, value(sumA));
    if (best <= stop) return best;
  }
  return best;
}

// Every subset sum of p[from, to) in ascending order, the empty sum first. Each new trip's sums
// are the old ones shifted by it, so one merge per trip keeps them sorted: O(2^h) instead of a
// sort's O(2^h h), which was half of the bound's time. Every sum adds its trips in index order,
// as the unsorted enumeration did, so the values are the same to the last bit.
void sortedSubsetSums(const std::vector<double>& p, int from, int to, std::vector<double>& sums,
                      std::vector<double>& scratch) {
  sums.assign(1, 0.0);
  for (int i = from; i < to; ++i) {
    const double add = p[i];
    scratch.resize(2 * sums.size());
    std::size_t a = 0, b = 0, out = 0;
    const std::size_t n = sums.size();
    while (a < n && b < n) {
      const double shifted = sums[b] + add;
      scratch[out++] = sums[a] <= shifted ? sums[a++] : (++b, shifted);
    }
    while (a < n) scratch[out++] = sums[a++];
    while (b < n) scratch[out++] = sums[b++] + add;
    sums.swap(scratch);
  }
}

constexpr double kInf = std::numeric_limits<double>::infinity();

// Sorted subset sums between sentinels: kLowSentinels times -inf below, +inf above (see
// meetInTheMiddle).
constexpr int kLowSentinels = 8;
void withSentinels(std::vector<double>& sums) {
  sums.insert(sums.begin(), kLowSentinels, -kInf);
  sums.push_back(kInf);
}

// The least j' <= j with r[j' - 1] < want, given r ascending and r[-kLowSentinels .. -1] = -inf:
// how far a target's neighbour moves down the right sums for the next left sum. It counts the
// sums >= want among the kLowSentinels below j (a suffix of them, r being sorted) instead of
// stepping one at a time: a move of 0 to 3 places, at random, mispredicted the step loop's exit
// about once per left sum and target, most of the bound's time; the count is branch-free, and
// the loop repeats only after a move of a full kLowSentinels. It counts two sums at a time (GCC's
// vector extensions: SSE2 on x86-64's baseline) and adds the four compares' lanes in a tree: a
// scalar count was a chain of eight compare-and-adds on the path from one left sum's j to the
// next one's (scattered-n22: 3 % more expansions per second).
[[gnu::always_inline]] inline std::ptrdiff_t moveDown(const double* r, std::ptrdiff_t j, double want) {
  using Pair = double __attribute__((vector_size(16)));
  using Mask = std::int64_t __attribute__((vector_size(16)));
  static_assert(kLowSentinels == 8);
  const Pair w = {want, want};
  for (;;) {
    Pair a, b, c, d;
    std::memcpy(&a, r + j - 8, sizeof a);
    std::memcpy(&b, r + j - 6, sizeof b);
    std::memcpy(&c, r + j - 4, sizeof c);
    std::memcpy(&d, r + j - 2, sizeof d);
    const Mask m = ((a >= w) + (b >= w)) + ((c >= w) + (d >= w));  // -1 per sum >= want
    const auto below = static_cast<std::ptrdiff_t>(-(m[0] + m[1]));
    j -= below;
    if (below < kLowSentinels) return j;
  }
}

// The sorted subset sums of both halves of a set of remaining objects, each between sentinels,
// and the sum of all their trips.
struct HalfSums {
  std::uint64_t owner = 0;  // PartitionBound::serial_ of the bound they belong to; 0: empty
  ObjectSet objects;
  double total = 0;
  std::vector<double> left, right;
};

void fillHalfSums(const std::vector<double>& p, HalfSums& hs) {
  const int m = static_cast<int>(p.size()), h = m / 2;
  thread_local std::vector<double> scratch;
  sortedSubsetSums(p, 0, h, hs.left, scratch);
  sortedSubsetSums(p, h, m, hs.right, scratch);
  withSentinels(hs.left);
  withSentinels(hs.right);
}

// The sorted subset sums (between sentinels) of the remaining objects of one of the two fixed
// groups of objects (PartitionBound.hpp), and their total.
struct GroupSums {
  std::uint64_t owner = 0;  // as HalfSums::owner
  ObjectSet objects;
  double total = 0;
  std::vector<double> sums;
};

// The least value of a two-sided split, met in the middle. With u = x - y, the value is
// max((T + |u|) / 2, (T - |u|) / 2 + drop) = (T + drop) / 2 + ||u| - drop| / 2, and |u| = drop at
// sumA = t0, t1 (the two minima, SplitValue), where ||u| - drop| / 2 is the distance from sumA to
// the nearer of them: so the least value is (T + drop) / 2 plus the least distance of a sum of
// robot a's trips to {t0, t1}, and the scan below looks for that distance alone (two
// subtractions per neighbour instead of a split value's four maxima and minima, which were most
// of the bound's time: 85% of A*'s refinements raise f, and each of those scans every left sum).
// `left` and `right`: the subset sums of two disjoint parts of the remaining objects, each
// sorted and between sentinels; every split is a sum of one and a sum of the other.
double meetInTheMiddle(const std::vector<double>& left, const std::vector<double>& right, const SplitValue& value,
                       double stop) {
  // The longer list inside: every left sum costs a step, and the walk in the right sums costs one
  // step per right sum over the whole scan; a left list many times shorter binary-searches.
  if (left.size() > right.size()) return meetInTheMiddle(right, left, value, stop);
  const double T = value.ra + value.rb + value.total;
  const double base = (T + value.drop) / 2;
  const double t0 = (T - value.drop) / 2 - value.ra, t1 = (T + value.drop) / 2 - value.ra;
  // Once the distance is <= stopAt the least value is <= stop (up to a rounding, which the
  // caller's relative shave of 1e-10 covers): the caller returns its floor then.
  const double stopAt = stop - base;
  // For each left sum s1 the right sums next to t - s1, for both targets in one pass. The left
  // sums ascend, so t - s1 descends and the first right sum >= t - s1 (what std::lower_bound
  // finds) only moves left: one pass over both lists instead of a binary search per left sum.
  // Sentinels -inf and +inf around the right sums end the moves without a bound check; a
  // sentinel's distance is +inf, so the least distance is that of the real pairs.
  const double* r = right.data() + kLowSentinels;  // r[-1] = -inf, r[R] = +inf
  const double* end = right.data() + right.size() - 1;
  const std::ptrdiff_t R = end - r;
  const double* l = left.data() + kLowSentinels;
  const std::size_t L = left.size() - kLowSentinels - 1;
  // The distances from `want` to its neighbours r[j - 1] < want <= r[j]: both >= 0.
  const auto nearest = [r](std::ptrdiff_t j, double want) { return std::min(r[j] - want, want - r[j - 1]); };
  double best = kInf;
  if (16 * L < static_cast<std::size_t>(R)) {
    for (std::size_t i = 0; i < L; ++i) {
      const double want0 = t0 - l[i], want1 = t1 - l[i];
      const std::ptrdiff_t j0 = std::lower_bound(r, end, want0) - r;
      const std::ptrdiff_t j1 = std::lower_bound(r + j0, end, want1) - r;
      best = std::min(best, std::min(nearest(j0, want0), nearest(j1, want1)));
      if (best <= stopAt) return stop;
    }
    return base + best;
  }
  // Two walks at once, over the first and the second half of the left sums: a walk's next j
  // depends on its last (moveDown), so one walk alone waited for that chain at every left sum;
  // two interleaved keep twice the compares in flight (scattered-n22: 4 % more expansions per
  // second; four walks were slower than two). The second starts where a binary search puts it.
  // The least distance, and whether it is <= stopAt, do not depend on the order.
  const std::size_t half = (L + 1) / 2;  // the first walk's share; the second has L - half
  std::ptrdiff_t a0 = R, a1 = R, b0 = R, b1 = R;
  if (half < L) {
    b0 = std::lower_bound(r, end, t0 - l[half]) - r;
    b1 = std::lower_bound(r + b0, end, t1 - l[half]) - r;
  }
  for (std::size_t k = 0; k < half; ++k) {
    const double wa0 = t0 - l[k], wa1 = t1 - l[k];
    a0 = moveDown(r, a0, wa0);
    a1 = moveDown(r, a1, wa1);
    double d = std::min(nearest(a0, wa0), nearest(a1, wa1));
    if (half + k < L) {
      const double wb0 = t0 - l[half + k], wb1 = t1 - l[half + k];
      b0 = moveDown(r, b0, wb0);
      b1 = moveDown(r, b1, wb1);
      d = std::min(d, std::min(nearest(b0, wb0), nearest(b1, wb1)));
    }
    best = std::min(best, d);
    if (best <= stopAt) return stop;
  }
  // The empty and the full split were valued as two-sided splits, which is never below their
  // one-sided value (counted by the caller), so the least value is unchanged.
  return base + best;
}

}  // namespace

PartitionBound::PartitionBound(const TripTimeBounds& bounds)
    : bounds_(bounds), serial_(nextSerial_.fetch_add(1, std::memory_order_relaxed)) {
  for (std::size_t o = 0; o < bounds.minimalTrips().size(); o += 2) group_.set(static_cast<int>(o));
}

double PartitionBound::operator()(const DecisionState& s) const { return atLeast(s, bounds_.remaining(s)); }

std::atomic<std::uint64_t> PartitionBound::nextSerial_{1};

double PartitionBound::atLeast(const DecisionState& s, double floor) const {
  const int m = s.unassigned.count();
  if (s.robots() != 2 || m < 2 || m > kMaxObjects) return floor;
  // The subset sums depend on the remaining objects alone, so they are memoised per thread by
  // set (keyed by this bound's serial too, unique in the process). The remaining objects are
  // split by the two fixed groups of objects when neither has more than kGroupMax of them: a
  // decision removes one object, which leaves the other group's sums as they were, and the
  // states A* refines one after another differ in a few objects, so one group's sets recur far
  // more often than whole sets (scattered-n22-s2: 39% of whole sets missed a memo of 256 slots,
  // 23% one of 4096). Otherwise the set is split in two halves by index and memoised whole.
  constexpr int kMemoBits = 12;
  constexpr int kGroupMax = 11;
  thread_local std::vector<HalfSums> memo(std::size_t{1} << 8);
  thread_local std::vector<GroupSums> groupMemo(std::size_t{1} << kMemoBits);
  thread_local std::vector<double> p, scratch;
  const std::vector<double>* left = nullptr;
  const std::vector<double>* right = nullptr;
  double total = 0;
  // Group 0's sets in even slots, group 1's in odd ones: the two lookups never evict each other.
  const auto groupSums = [&](const ObjectSet& g, std::size_t group) -> const GroupSums& {
    GroupSums& e = groupMemo[((g.hash() * 0x9E3779B97F4A7C15ULL) >> (65 - kMemoBits)) * 2 + group];
    if (e.owner != serial_ || e.objects != g) {
      p.clear();
      g.forEach([&](int o) { p.push_back(bounds_.minimalTrip(o)); });
      e.total = 0;
      for (double x : p) e.total += x;
      sortedSubsetSums(p, 0, static_cast<int>(p.size()), e.sums, scratch);
      withSentinels(e.sums);
      e.owner = serial_;
      e.objects = g;
    }
    return e;
  };
  if (m > kEnumerateAll) {
    const ObjectSet a = s.unassigned & group_, b = s.unassigned - group_;
    const int ma = a.count();
    if (ma <= kGroupMax && m - ma <= kGroupMax) {
      const GroupSums& ga = groupSums(a, 0);
      const GroupSums& gb = groupSums(b, 1);
      left = &ga.sums;
      right = &gb.sums;
      total = ga.total + gb.total;
    } else {
      HalfSums* hs = &memo[(s.unassigned.hash() * 0x9E3779B97F4A7C15ULL) >> 56];
      if (hs->owner != serial_ || hs->objects != s.unassigned) {
        p.clear();
        s.unassigned.forEach([&](int o) { p.push_back(bounds_.minimalTrip(o)); });
        hs->total = 0;
        for (double x : p) hs->total += x;
        fillHalfSums(p, *hs);
        hs->owner = serial_;
        hs->objects = s.unassigned;
      }
      left = &hs->left;
      right = &hs->right;
      total = hs->total;
    }
  } else {
    p.clear();
    s.unassigned.forEach([&](int o) { p.push_back(bounds_.minimalTrip(o)); });
    for (double x : p) total += x;
  }
  const SplitValue value{s.release[0], s.release[1], total, bounds_.exitCapacity() == 1 ? bounds_.dropTime() : 0.0};
  // The bound is best * (1 - 1e-10) (below), never above best: once best <= floor the result is
  // floor whatever the rest of the search would find, so the searches stop there.
  const double stop = floor;
  // The two one-sided splits: one robot takes every remaining trip.
  double best = std::min(std::max(value.ra + total, value.rb), std::max(value.ra, value.rb + total));
  if (best > stop)
    best = std::min(best, left ? meetInTheMiddle(*left, *right, value, stop) : enumerateAll(p, value, stop));
  // Sums drift by at most one rounding per addition; shaving a relative 1e-10 keeps the bound
  // below the exact value (2^kMaxObjects additions at 1e-16 each are far less).
  return std::max(floor, best * (1 - 1e-10));
}

}  // namespace mrcr
