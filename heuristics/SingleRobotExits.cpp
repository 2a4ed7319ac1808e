// The single-robot optimum T1 with several exits (MODEL.md "Reachable": the least makespan for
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
//  - a dense table over all 2^n E states (doubles), filled bottom-up in blocks of 2^12
//    consecutive masks: a block only reads itself and the blocks with one high bit fewer, so
//    blocks of the same high popcount run in parallel (TBB) and every read streams through memory;
//  - the cost of removing o from R depends only on R & care (the care masks of its approach and
//    returns, CareMask.hpp), so per (o, a) the costs to every b sit in a table indexed by R
//    restricted to `keys`, the union of the care masks seen so far: nearly every one of the
//    n 2^(n-1) E lookups is four byte-table reads and one load instead of a cache query. An
//    answer whose care is not inside `keys` is used directly (exact) and widens `keys` between
//    layers; an (o, a) whose keys would exceed kMaxKeyBits keeps asking the cache.
// The result is the exact optimum over these costs: the choice is recovered by re-evaluating the
// same doubles, and the table is filled in an order independent of the thread count.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <array>
#include <atomic>
#include <bit>
#include <cmath>
#include <limits>
#include <memory>
#include <new>
#include <vector>

#include "engine/motion/TsanHandOff.hpp"
#include "heuristics/SingleRobotOptimum.hpp"

namespace mrcr {

int maxObjectsSeveralExits(int exits) {
  int n = 0;
  while (n < kMaxObjectsSeveralExitsAtAll &&
         (std::uint64_t{1} << (n + 1)) * std::uint64_t(exits) <= kMaxSeveralExitStates)
    ++n;
  return n;
}

namespace {

using Mask = std::uint64_t;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kBlockBits = 12;     // masks per block: 4096 (32 KiB of one exit's values)
constexpr int kMaxKeyBits = 20;    // a cost table of 2^20 E doubles per (object, exit) at most
constexpr int kMaxExitsInDp = 16;  // per-state scratch arrays

struct ExitDpStop {
  T1Status status;
};

// The costs c(o, R, a, b) of one (object o, departure exit a) for every return exit b, valid for
// every R that agrees with the R they were computed at on `keys`. Entries are NaN until filled;
// two threads may fill the same entry, with equal values (both come from the same cache answers).
struct TripCostTable {
  Mask keys = 0;
  bool tabled = true;                                         // false: too many keys, every lookup asks the cache
  std::atomic<Mask> wanted{0};                                // care bits seen outside `keys` during the current layer
  std::array<std::array<std::uint32_t, 256>, 4> byteIndex{};  // pext(R, keys) byte by byte
  std::unique_ptr<std::atomic<double>[]> cost;                // (2^|keys|) x E

  std::size_t index(Mask r) const {
    return byteIndex[0][r & 255] + byteIndex[1][(r >> 8) & 255] + byteIndex[2][(r >> 16) & 255] +
           byteIndex[3][(r >> 24) & 255];
  }
  std::size_t bytes(int exits) const { return tabled ? (std::size_t{1} << std::popcount(keys)) * exits * 8 : 0; }

  void rebuild(Mask k, int exits) {
    keys = k;
    int below = 0;
    for (int byte = 0; byte < 4; ++byte) {
      const Mask part = (keys >> (8 * byte)) & 255;
      for (std::uint32_t x = 0; x < 256; ++x) {
        std::uint32_t packed = 0;
        int pos = 0;
        for (Mask m = part; m; m &= m - 1, ++pos)
          if (x >> std::countr_zero(m) & 1) packed |= 1U << pos;
        byteIndex[byte][x] = packed << below;
      }
      below += std::popcount(part);
    }
    const std::size_t size = (std::size_t{1} << std::popcount(keys)) * exits;
    cost.reset(new std::atomic<double>[size]);
    for (std::size_t i = 0; i < size; ++i)
      cost[i].store(std::numeric_limits<double>::quiet_NaN(), std::memory_order_relaxed);
  }
};

class SeveralExitDp {
 public:
  SeveralExitDp(MotionCostCache& motion, const Termination& term)
      : motion_(motion),
        term_(term),
        n_(motion.instance().size()),
        exits_(motion.instance().exitCount()),
        tables_(std::size_t(n_) * exits_) {
    const Instance& in = motion.instance();
    fixed_ = in.robot.pick_time + in.robot.drop_time;
    speed_ = in.robot.max_speed;
    for (auto& t : tables_) t.rebuild(0, exits_);
  }

  // Fills the whole table; returns T(all, 0).
  double solve() {
    const std::size_t states = (std::size_t{1} << n_) * exits_;
    if (!term_.memoryAllows(states * sizeof(double) + tableBytes())) throw ExitDpStop{T1Status::OutOfMemory};
    value_.reset(new double[states]);
    const int blockBits = std::min(n_, kBlockBits);
    const int highBits = n_ - blockBits;
    std::vector<std::vector<Mask>> layers(highBits + 1);
    for (Mask j = 0; j < (Mask{1} << highBits); ++j) layers[std::popcount(j)].push_back(j);
    std::atomic<bool> stopped{false};
    for (const auto& layer : layers) {
      if (term_.expired()) throw ExitDpStop{T1Status::Timeout};
      TsanHandOff handOff;
      handOff.publish();
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, layer.size(), 1),
                        [&](const tbb::blocked_range<std::size_t>& range) {
                          const TsanHandOff::Body body(handOff);
                          for (std::size_t i = range.begin(); i != range.end(); ++i) {
                            if (stopped.load(std::memory_order_relaxed) || term_.expired()) {
                              stopped.store(true, std::memory_order_relaxed);
                              return;
                            }
                            computeBlock(layer[i] << blockBits, Mask{1} << blockBits);
                          }
                        });
      handOff.join();
      if (stopped) throw ExitDpStop{T1Status::Timeout};
      widenKeys();
    }
    return value_[((Mask{1} << n_) - 1) * exits_];
  }

  // An optimal order and its exits, by finding at each state the choice that gives its value.
  void recover(SingleRobotSolution& s) {
    Mask r = (Mask{1} << n_) - 1;
    int a = 0;
    std::array<double, kMaxExitsInDp> c{};
    while (r) {
      const double target = value_[r * exits_ + a];
      bool found = false;
      for (Mask bits = r; bits && !found; bits &= bits - 1) {
        const int o = std::countr_zero(bits);
        const double* below = &value_[(r & ~(Mask{1} << o)) * exits_];
        tripCosts(o, a, r, c.data());
        for (int b = 0; b < exits_ && !found; ++b)
          if (c[b] + below[b] == target) {
            s.order.push_back(o);
            s.exits.push_back(b);
            r &= ~(Mask{1} << o);
            a = b;
            found = true;
          }
      }
      if (!found) throw ExitDpStop{T1Status::Infeasible};  // cannot happen: the value came from a choice
    }
  }

  std::uint64_t states() const { return (std::uint64_t{1} << n_) * exits_; }

 private:
  std::size_t tableBytes() const {
    std::size_t b = 0;
    for (const auto& t : tables_) b += t.bytes(exits_);
    return b;
  }

  void computeBlock(Mask first, Mask count) {
    std::array<double, kMaxExitsInDp> c{};
    std::array<double, kMaxExitsInDp> best{};
    for (Mask r = first; r != first + count; ++r) {
      double* out = &value_[r * exits_];
      if (r == 0) {
        std::fill(out, out + exits_, 0.0);
        continue;
      }
      std::fill(best.begin(), best.begin() + exits_, kInf);
      for (Mask bits = r; bits; bits &= bits - 1) {
        const int o = std::countr_zero(bits);
        const double* below = &value_[(r & ~(Mask{1} << o)) * exits_];
        for (int a = 0; a < exits_; ++a) {
          tripCosts(o, a, r, c.data());
          for (int b = 0; b < exits_; ++b) best[a] = std::min(best[a], c[b] + below[b]);
        }
      }
      std::copy(best.begin(), best.begin() + exits_, out);
    }
  }

  // c(o, r, a, b) for every b into out (+inf where o or b cannot be reached).
  void tripCosts(int o, int a, Mask r, double* out) {
    TripCostTable& t = tables_[std::size_t(o) * exits_ + a];
    std::size_t at = 0;
    if (t.tabled) {
      at = t.index(r) * exits_;
      if (!std::isnan(t.cost[at].load(std::memory_order_acquire))) {
        for (int b = exits_ - 1; b >= 0; --b) out[b] = t.cost[at + b].load(std::memory_order_relaxed);
        return;
      }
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

  // The costs from the cache's answers; returns the union of their care masks.
  Mask askCache(int o, int a, Mask r, double* out) {
    const MotionResult& approach = motion_.query(o, ObjectSet::fromMask(r), a);
    Mask care = approach.care.low64();
    if (!approach.reachable) {
      std::fill(out, out + exits_, kInf);
      return care;
    }
    const ObjectSet rest = ObjectSet::fromMask(r & ~(Mask{1} << o));
    for (int b = 0; b < exits_; ++b) {
      const MotionResult& back = motion_.queryReturn(approach, o, rest, b);
      care |= back.care.low64();
      out[b] = back.reachable ? (approach.length + back.length) / speed_ + fixed_ : kInf;
    }
    return care & ~(Mask{1} << o);
  }

  // Between layers (no thread reads the tables): widen each table's keys by the care bits its
  // lookups met outside them, or give it up for the cache when that makes it too large.
  void widenKeys() {
    for (auto& t : tables_) {
      const Mask wanted = t.wanted.exchange(0, std::memory_order_relaxed);
      if (!t.tabled || (wanted & ~t.keys) == 0) continue;
      const Mask keys = t.keys | wanted;
      if (std::popcount(keys) > kMaxKeyBits ||
          !term_.memoryAllows((std::size_t{1} << n_) * exits_ * sizeof(double) + tableBytes() +
                              (std::size_t{1} << std::popcount(keys)) * exits_ * sizeof(double))) {
        t.tabled = false;
        t.cost.reset();
        continue;
      }
      t.rebuild(keys, exits_);
    }
  }

  MotionCostCache& motion_;
  const Termination& term_;
  int n_, exits_;
  double fixed_ = 0, speed_ = 1;
  std::vector<TripCostTable> tables_;  // slot o * E + a
  std::unique_ptr<double[]> value_;    // T(R, a) at R * E + a
};

}  // namespace

T1Outcome solveSingleRobotExits(MotionCostCache& motion, const Termination& termination) {
  T1Outcome out;
  const int n = motion.instance().size();
  const int exits = motion.instance().exitCount();
  if (n > maxObjectsSeveralExits(exits) || exits > kMaxExitsInDp) {
    out.status = T1Status::TooLarge;
    return out;
  }
  try {
    SeveralExitDp dp(motion, termination);
    const double t1 = dp.solve();
    if (!std::isfinite(t1)) {
      out.status = T1Status::Infeasible;
      return out;
    }
    SingleRobotSolution s;
    s.t1 = t1;
    dp.recover(s);
    s.states = dp.states();
    out.solution = std::move(s);
  } catch (const ExitDpStop& stop) {
    out.status = stop.status;
  } catch (const std::bad_alloc&) {
    out.status = T1Status::OutOfMemory;
  }
  return out;
}

}  // namespace mrcr
