// SeveralExitDp: the several-exit T1's DP over (remaining set, exit), its reached-states fill and
// its recovery (SeveralExitDp.hpp; the dense fill is SeveralExitDense.cpp).
#include "heuristics/SeveralExitDp.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <new>

#include "engine/motion/ParallelRanges.hpp"
#include "heuristics/LowerBounds.hpp"

namespace mrcr {

SeveralExitDp::SeveralExitDp(MotionCostCache& motion, const Termination& term)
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
  minTrip_ = TripTimeBounds(motion).minimalTrips();
}

void SeveralExitDp::FreeDeleter::operator()(std::uint64_t* p) const { std::free(p); }

// Rounds of the bounded fill under a growing bound U (see "Pruning" below): a round whose U is
// below T1 ends with T(all, 0) = +inf, having dropped every state, and the next one allows 1.5
// times the slack over h(all); the last allows the greedy order's time, which is at least T1.
// The slack starts at 0.1 %: in clutter T1 lies 0.2-0.6 % over h(all). The states within a
// bound grow so steeply with it that what counts is how far the succeeding round's U overshoots
// T1, not the failed rounds: on five cluttered n = 25 rooms with 2 exits a factor of 1.5 took
// 0.16-0.65 of the time of a factor of 2 (1.25: overshot more often, and more rounds).
double SeveralExitDp::solve() {
  const Mask all = (Mask{1} << n_) - 1;
  const double greedy = greedyUpperBound(), floor = minimalRest(all);
  for (double slack = 1e-3;; slack *= 1.5) {
    const double bound = std::min(greedy, floor * (1 + slack));
    upper_ = bound < kInf ? bound * (1 + 1e-9) : kInf;
    const double t1 = solveWithin();
    if (t1 < kInf || bound >= greedy) return t1;
  }
}

// One round: marks the states reachable from (all, 0) within upper_, then fills their values;
// returns T(all, 0).
double SeveralExitDp::solveWithin() {
  const std::size_t sets = std::size_t{1} << n_;
  const std::size_t states = sets * exits_;
  if (!term_.memoryAllows(2 * states * sizeof(double) + sets * sizeof(std::uint16_t) + tableBytes()))
    throw ExitDpStop{T1Status::OutOfMemory};
  // The values are not initialised, and the forward values are calloc's zero pages: only
  // reached sets are written or read, so in clutter most of their pages are never touched.
  value_.reset();
  value_.reset(new double[states]);
  forward_.reset();
  forward_.reset(static_cast<std::uint64_t*>(std::calloc(states, sizeof(std::uint64_t))));
  if (!forward_) throw std::bad_alloc();
  reached_.reset();
  reached_ = std::make_unique<std::atomic<std::uint16_t>[]>(sets);  // all 0
  layers_.assign(n_ + 1, {});
  unreachable_.assign(n_ + 1, {});
  const Mask all = sets - 1;
  reached_[all].store(1, std::memory_order_relaxed);
  lowerForwardValue(all, 0, 0.0);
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
  forward_.reset();
  for (int p = 0; p <= n_; ++p) {
    runLayer(Phase::Compute, p);
    widenKeys();
  }
  return value_[all * exits_];
}

// Pruning. The marked fill keeps a state (R, a) only while g(R, a) + h(R) <= U, where g is the
// least time from (all, 0) to it (the forward pass is a DP over the same layers), h(R) the sum
// of the remaining objects' least trip times p_o (TripTimeBounds::minimalTrip: no trip of o is
// shorter, whatever R and the exits; LowerBounds.hpp), and U the time of a feasible order
// (greedyUpperBound), so U >= T1, or a smaller U of a round of solve(). A state on an optimal path has g + h <= g + T =
// T1 <= U: none is dropped, and T(all, 0) is the same double as without pruning (the backward pass takes the same
// minimum over a set of choices that still holds the one attaining it). In clutter, where T1 is within a fraction of a
// percent of the sum of the p_o, this drops most of the states that removal orders with detours would reach. The bound
// holds a relative margin of 1e-9 for the rounding of g, h and U, which are sums in different orders.
double SeveralExitDp::minimalRest(Mask r) const {
  double h = 0;
  for (Mask bits = r; bits; bits &= bits - 1) h += minTrip_[std::countr_zero(bits)];
  return h;
}

double SeveralExitDp::forwardValue(Mask r, int a) const {
  const std::uint64_t key = std::atomic_ref<std::uint64_t>(forward_[r * exits_ + a]).load(std::memory_order_relaxed);
  return key == 0 ? kInf : std::bit_cast<double>(key - 1);
}

void SeveralExitDp::lowerForwardValue(Mask r, int b, double g) {
  std::atomic_ref<std::uint64_t> slot(forward_[r * exits_ + b]);
  const std::uint64_t want = std::bit_cast<std::uint64_t>(g) + 1;  // g >= 0: bit order is value order
  std::uint64_t seen = slot.load(std::memory_order_relaxed);
  while ((seen == 0 || want < seen) && !slot.compare_exchange_weak(seen, want, std::memory_order_relaxed)) {}
}

// U: the better of two greedy orders through the DP's own trip costs, each taking at every step
// the trip of least cost, or of least cost over its p_o (the detour it adds); +inf when neither
// completes (then nothing is pruned).
double SeveralExitDp::greedyUpperBound() {
  std::array<double, kMaxExitsInDp> c{};
  double best = kInf;
  for (const bool byDetour : {false, true}) {
    Mask r = (Mask{1} << n_) - 1;
    int a = 0;
    double total = 0;
    while (r && total < kInf) {
      double pick = kInf, cost = kInf;
      int po = -1, pb = 0;
      for (Mask bits = r; bits; bits &= bits - 1) {
        const int o = std::countr_zero(bits);
        tripCosts(o, a, r, c.data(), 0);
        for (int b = 0; b < exits_; ++b) {
          const double score = byDetour ? c[b] - minTrip_[o] : c[b];
          if (c[b] < kInf && score < pick) {
            pick = score;
            cost = c[b];
            po = o;
            pb = b;
          }
        }
      }
      if (po < 0)
        total = kInf;
      else {
        total += cost;
        r &= ~(Mask{1} << po);
        a = pb;
      }
    }
    best = std::min(best, total);
  }
  widenKeys();
  return best < kInf ? best * (1 + 1e-9) : kInf;
}

// An optimal order and its exits, by finding at each state the choice that gives its value.
void SeveralExitDp::recover(SingleRobotSolution& s) {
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
      const unsigned there = dense_ ? ~0U : reached_[r & ~(Mask{1} << o)].load(std::memory_order_relaxed);
      for (int b = 0; b < exits_ && !found; ++b)
        if ((there >> b & 1) && c[b] + below[b] == target) {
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
std::uint64_t SeveralExitDp::states() const {
  if (dense_) return (std::uint64_t{1} << n_) * exits_;
  std::uint64_t count = 0;
  for (const auto& layer : layers_)
    for (const std::uint32_t r : layer) count += std::popcount(unsigned{reached_[r].load(std::memory_order_relaxed)});
  return count;
}

double SeveralExitDp::binomial(int n, int k) {
  double b = 1;
  for (int i = 1; i <= k; ++i) b = b * (n - k + i) / i;
  return b;
}

std::size_t SeveralExitDp::tableBytes() const {
  std::size_t b = 0;
  for (const auto& t : tables_) b += t.bytes(exits_);
  return b;
}

// Runs the phase on every set of layers_[p], in parallel chunks of kChunk sets; each chunk's
// finds go to found_[chunk].
void SeveralExitDp::runLayer(Phase phase, int p) {
  phase_ = phase;
  layer_ = p;
  const std::size_t chunks = (layers_[p].size() + kChunk - 1) / kChunk;
  found_.assign(chunks, {});
  runParallel(chunks);
}

void SeveralExitDp::runParallel(std::size_t count) {
  stopped_.store(false, std::memory_order_relaxed);
  parallelRanges(count, 1, [this](std::size_t begin, std::size_t end) { runRange(begin, end); });
  if (stopped_.load(std::memory_order_relaxed)) throw ExitDpStop{T1Status::Timeout};
}

// One body's share of the current phase: chunks of layers_[layer_], or blocks of *blocks_.
void SeveralExitDp::runRange(std::size_t begin, std::size_t end) {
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
}

// Forward pass: every (r \ {o}, b) a trip from a reached (r, a) leads to is reached; the sets
// reached first here go to `found`.
void SeveralExitDp::markSuccessors(int p, std::size_t i, Mask r, std::vector<std::uint32_t>& found) {
  std::array<double, kMaxExitsInDp> c{};
  std::array<double, kMaxExitsInDp> g{};
  const double h = minimalRest(r);
  unsigned from = reached_[r].load(std::memory_order_relaxed);
  // Final now: every trip into layer p came from layer p + 1, done. Only this body writes r's bits.
  for (int a = 0; a < exits_; ++a) {
    g[a] = from >> a & 1 ? forwardValue(r, a) : kInf;
    if ((from >> a & 1) && g[a] + h > upper_) from &= ~(1U << a);
  }
  reached_[r].store(static_cast<std::uint16_t>(from), std::memory_order_relaxed);
  if (from == 0) return;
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
    const Mask rest = r & ~(Mask{1} << o);
    const double hRest = h - minTrip_[o];
    unsigned to = 0;
    for (int a = 0; a < exits_; ++a) {
      if (!(from >> a & 1)) continue;
      tripCosts(o, a, r, c.data(), unreachableAt(p, i, a));
      for (int b = 0; b < exits_; ++b)
        if (c[b] < kInf && g[a] + c[b] + hRest <= upper_) {
          to |= 1U << b;
          lowerForwardValue(rest, b, g[a] + c[b]);
        }
    }
    if (to == 0) continue;
    if (reached_[rest].fetch_or(static_cast<std::uint16_t>(to), std::memory_order_relaxed) == 0)
      found.push_back(static_cast<std::uint32_t>(rest));
  }
}

// Backward pass: T(r, a) for every reached exit a of r, from the reached states below.
void SeveralExitDp::computeState(int p, std::size_t i, Mask r) {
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

// The costs from the cache's answers; returns the union of their care masks.
SeveralExitDp::Mask SeveralExitDp::askCache(int o, int a, Mask r, double* out) {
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
void SeveralExitDp::widenKeys() {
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

}  // namespace mrcr
