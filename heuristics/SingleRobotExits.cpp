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
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <cmath>
#include <deque>
#include <limits>
#include <memory>
#include <mutex>
#include <new>
#include <vector>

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
constexpr std::size_t kChunk = 1024;  // sets per parallel task
constexpr int kBlockBits = 12;        // the dense fill's masks per block: 4096 (32 KiB of one exit's values)
// After kDenseCheckDepth objects are gone, a forward pass that has reached kDenseShare of the
// sets or more goes over to the dense fill (solveDense).
constexpr int kDenseCheckDepth = 4;
constexpr double kDenseShare = 0.9;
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
    cost = std::make_unique<std::atomic<double>[]>(size);
    for (std::size_t i = 0; i < size; ++i)
      cost[i].store(std::numeric_limits<double>::quiet_NaN(), std::memory_order_relaxed);
  }
};

enum class Phase { Mark, Compute, Dense };
class SeveralExitDp;

// The DP whose parallel loop is running. The loops' bodies capture nothing and take it from here
// (runParallel): a body with state is copied into oneTBB's tasks, whose memory oneTBB's own pool
// hands from thread to thread, and TSan saw the copy's construction race with the read of an
// earlier task's copy at the same address (the pool's hand-off is inside libtbb.so). One DP at a
// time (dpCallMutex, held by solveSingleRobotExits): each already uses every core.
std::mutex dpCallMutex;
std::atomic<SeveralExitDp*> currentDp{nullptr};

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
    for (std::size_t i = 0; i < tables_.size(); ++i) buried_.emplace_back(false);
  }

  // Marks the states reachable from (all, 0), then fills their values; returns T(all, 0).
  double solve() {
    const std::size_t sets = std::size_t{1} << n_;
    const std::size_t states = sets * exits_;
    if (!term_.memoryAllows(states * sizeof(double) + sets * sizeof(std::uint16_t) + tableBytes()))
      throw ExitDpStop{T1Status::OutOfMemory};
    // The values are not initialised: only reached sets are written or read, so in clutter most
    // of their pages are never touched.
    value_.reset(new double[states]);
    reached_ = std::make_unique<std::atomic<std::uint16_t>[]>(sets);  // all 0
    layers_.assign(n_ + 1, {});
    unreachable_.assign(n_ + 1, {});
    const Mask all = sets - 1;
    reached_[all].store(1, std::memory_order_relaxed);
    layers_[n_].push_back(static_cast<std::uint32_t>(all));
    for (int p = n_; p > 0; --p) {
      if (anyBuried()) unreachable_[p].assign(layers_[p].size() * exits_, 0);
      runLayer(Phase::Mark, p);
      std::vector<std::uint32_t> next;
      for (auto& part : found_) next.insert(next.end(), part.begin(), part.end());
      std::sort(next.begin(), next.end());
      layers_[p - 1] = std::move(next);
      widenKeys();
      if (p - 1 == n_ - kDenseCheckDepth && n_ >= 2 * kDenseCheckDepth &&
          double(layers_[p - 1].size()) >= kDenseShare * binomial(n_, p - 1))
        return solveDense();
    }
    for (int p = 0; p <= n_; ++p) {
      runLayer(Phase::Compute, p);
      widenKeys();
    }
    return value_[all * exits_];
  }

  // The fill of every state, bottom-up in blocks of 2^kBlockBits consecutive masks: a block
  // reads only itself and the blocks with one high bit fewer, so the blocks of one high
  // popcount run in parallel and every read streams through memory. Where nearly every set is
  // reached (a scattered room) this beats the marked fill's scattered reads.
  double solveDense() {
    dense_ = true;
    layers_.assign(n_ + 1, {});
    unreachable_.assign(n_ + 1, {});
    reached_.reset();
    const int blockBits = std::min(n_, kBlockBits);
    const int highBits = n_ - blockBits;
    std::vector<std::vector<Mask>> blocks(highBits + 1);
    for (Mask j = 0; j < (Mask{1} << highBits); ++j) blocks[std::popcount(j)].push_back(j);
    blockBits_ = blockBits;
    for (const auto& layer : blocks) {
      phase_ = Phase::Dense;
      blocks_ = &layer;
      runParallel(layer.size());
      widenKeys();
    }
    return value_[((Mask{1} << n_) - 1) * exits_];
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
          tripCosts(o, a, r, c.data(), 0);
          for (int b = 0; b < exits_; ++b) best[a] = std::min(best[a], c[b] + below[b]);
        }
      }
      std::copy(best.begin(), best.begin() + exits_, out);
    }
  }

  static double binomial(int n, int k) {
    double b = 1;
    for (int i = 1; i <= k; ++i) b = b * (n - k + i) / i;
    return b;
  }

  // An optimal order and its exits, by finding at each state the choice that gives its value.
  void recover(SingleRobotSolution& s) {
    Mask r = (Mask{1} << n_) - 1;
    int a = 0;
    std::array<double, kMaxExitsInDp> c{};
    while (r) {
      const int p = std::popcount(r);
      const auto at = std::lower_bound(layers_[p].begin(), layers_[p].end(), static_cast<std::uint32_t>(r));
      const auto i = static_cast<std::size_t>(at - layers_[p].begin());
      const double target = value_[r * exits_ + a];
      bool found = false;
      for (Mask bits = r; bits && !found; bits &= bits - 1) {
        const int o = std::countr_zero(bits);
        const double* below = &value_[(r & ~(Mask{1} << o)) * exits_];
        tripCosts(o, a, r, c.data(), unreachableAt(p, i, a));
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

  // The reached states (R, a): the ones whose value was computed.
  std::uint64_t states() const {
    if (dense_) return (std::uint64_t{1} << n_) * exits_;
    std::uint64_t count = 0;
    for (const auto& layer : layers_)
      for (const std::uint32_t r : layer) count += std::popcount(unsigned{reached_[r].load(std::memory_order_relaxed)});
    return count;
  }

 private:
  std::size_t tableBytes() const {
    std::size_t b = 0;
    for (const auto& t : tables_) b += t.bytes(exits_);
    return b;
  }

  // Runs the phase on every set of layers_[p], in parallel chunks of kChunk sets; each chunk's
  // finds go to found_[chunk].
  void runLayer(Phase phase, int p) {
    phase_ = phase;
    layer_ = p;
    const std::size_t chunks = (layers_[p].size() + kChunk - 1) / kChunk;
    found_.assign(chunks, {});
    runParallel(chunks);
  }

  // runRange over [0, count) in parallel. The body captures nothing and reaches this DP through
  // currentDp, and every body's end is a release on done_ that the caller acquires, so
  // ThreadSanitizer sees both hand-offs (see engine/motion/AllApproachLengths.cpp: a capturing
  // body is copied into oneTBB's tasks, and a thief's read of that copy is ordered only inside
  // libtbb.so).
  void runParallel(std::size_t count) {
    stopped_.store(false, std::memory_order_relaxed);
    currentDp.store(this, std::memory_order_release);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, 1), [](const tbb::blocked_range<std::size_t>& range) {
      currentDp.load(std::memory_order_acquire)->runRange(range.begin(), range.end());
    });
    (void)done_.load(std::memory_order_acquire);
    if (stopped_.load(std::memory_order_relaxed)) throw ExitDpStop{T1Status::Timeout};
  }

 public:
  // One body's share of the current phase: chunks of layers_[layer_], or blocks of *blocks_.
  void runRange(std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k != end; ++k) {
      if (stopped_.load(std::memory_order_relaxed) || term_.expired()) {
        stopped_.store(true, std::memory_order_relaxed);
        break;
      }
      if (phase_ == Phase::Dense) {
        computeBlock((*blocks_)[k] << blockBits_, Mask{1} << blockBits_);
        continue;
      }
      const std::vector<std::uint32_t>& layer = layers_[layer_];
      const std::size_t last = std::min(layer.size(), (k + 1) * kChunk);
      for (std::size_t i = k * kChunk; i != last; ++i) {
        if (phase_ == Phase::Mark)
          markSuccessors(layer_, i, layer[i], found_[k]);
        else
          computeState(layer_, i, layer[i]);
      }
    }
    done_.fetch_add(1, std::memory_order_release);
  }

 private:
  // Forward pass: every (r \ {o}, b) a trip from a reached (r, a) leads to is reached; the sets
  // reached first here go to `found`.
  void markSuccessors(int p, std::size_t i, Mask r, std::vector<std::uint32_t>& found) {
    std::array<double, kMaxExitsInDp> c{};
    const unsigned from = reached_[r].load(std::memory_order_relaxed);
    if (!unreachable_[p].empty()) {
      std::vector<ObjectSet> ask(exits_);  // per exit: the table cannot answer them, and they have been unreachable
      bool any = false;
      for (int a = 0; a < exits_; ++a) {
        if (!(from >> a & 1)) continue;
        for (Mask bits = r; bits; bits &= bits - 1) {
          const int o = std::countr_zero(bits);
          if (buried_[std::size_t(o) * exits_ + a].load(std::memory_order_relaxed) && !tabledAt(o, a, r)) {
            ask[a].set(o);
            any = true;
          }
        }
      }
      if (any) {
        const std::vector<ObjectSet> found = motion_.oracle().unreachableAmong(ObjectSet::fromMask(r), ask);
        for (int a = 0; a < exits_; ++a) unreachable_[p][i * exits_ + a] = static_cast<std::uint32_t>(found[a].low64());
      }
    }
    for (Mask bits = r; bits; bits &= bits - 1) {
      const int o = std::countr_zero(bits);
      unsigned to = 0;
      for (int a = 0; a < exits_; ++a) {
        if (!(from >> a & 1)) continue;
        tripCosts(o, a, r, c.data(), unreachableAt(p, i, a));
        for (int b = 0; b < exits_; ++b)
          if (c[b] < kInf) to |= 1U << b;
      }
      if (to == 0) continue;
      const Mask rest = r & ~(Mask{1} << o);
      if (reached_[rest].fetch_or(static_cast<std::uint16_t>(to), std::memory_order_relaxed) == 0)
        found.push_back(static_cast<std::uint32_t>(rest));
    }
  }

  // Backward pass: T(r, a) for every reached exit a of r, from the reached states below.
  void computeState(int p, std::size_t i, Mask r) {
    std::array<double, kMaxExitsInDp> c{};
    std::array<double, kMaxExitsInDp> best{};
    double* out = &value_[r * exits_];
    const unsigned at = reached_[r].load(std::memory_order_relaxed);
    if (r == 0) {
      std::fill(out, out + exits_, 0.0);
      return;
    }
    std::fill(best.begin(), best.begin() + exits_, kInf);
    for (Mask bits = r; bits; bits &= bits - 1) {
      const int o = std::countr_zero(bits);
      const Mask rest = r & ~(Mask{1} << o);
      const double* below = &value_[rest * exits_];
      const unsigned there = reached_[rest].load(std::memory_order_relaxed);
      for (int a = 0; a < exits_; ++a) {
        if (!(at >> a & 1)) continue;
        tripCosts(o, a, r, c.data(), unreachableAt(p, i, a));
        for (int b = 0; b < exits_; ++b)
          if (c[b] < kInf && (there >> b & 1)) best[a] = std::min(best[a], c[b] + below[b]);
      }
    }
    std::copy(best.begin(), best.begin() + exits_, out);
  }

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

  // The costs from the cache's answers; returns the union of their care masks.
  Mask askCache(int o, int a, Mask r, double* out) {
    const MotionResult& approach = motion_.query(o, ObjectSet::fromMask(r), a);
    Mask care = approach.care.low64();
    if (!approach.reachable) {
      buried_[std::size_t(o) * exits_ + a].store(true, std::memory_order_relaxed);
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
  std::atomic<int> done_{0};  // bumped (release) at the end of every body
  // The phase runParallel's bodies run, and its data.
  Phase phase_ = Phase::Mark;
  int layer_ = 0;
  const std::vector<Mask>* blocks_ = nullptr;
  int blockBits_ = 0;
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
    const std::lock_guard lock(dpCallMutex);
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
