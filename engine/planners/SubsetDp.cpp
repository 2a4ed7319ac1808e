#include "engine/planners/SubsetDp.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <iterator>
#include <limits>

#include "engine/motion/ParallelRanges.hpp"
#include "engine/planners/SubPlanFront.hpp"
#include "engine/planners/SubsetDpLayer.hpp"
#include "engine/planners/SubsetDpMemory.hpp"
#include "engine/planners/SubsetDpMotion.hpp"
#include "engine/planners/SubsetNumbering.hpp"

namespace mrcr {
namespace {

constexpr int kMaxStride = 128;  // k + exit slots, k <= 64 (Solve.cpp)

struct ChunkStats {
  std::uint64_t feasible = 0, entries = 0, capped = 0;
  int maxFront = 0;
};

class SubsetDpRunner {
 public:
  SubsetDpRunner(MotionCostCache& motion, const SubsetDpSettings& settings, const Termination& term)
      : instance_(motion.instance()),
        settings_(settings),
        term_(term),
        n_(instance_.size()),
        model_(settings.robots, pooledExitCapacity(instance_), instance_.robot.max_speed, instance_.robot.pick_time,
               instance_.robot.drop_time),
        numbering_(std::min(n_, kMaxSubsetDpObjects)),
        memo_(motion, settings.motion, [this](double length) { return model_.tripTime(length); }),
        full_(n_ >= 64 ? ~0ULL : (1ULL << n_) - 1) {}

  SubsetDpRun run() {
    const auto start = std::chrono::steady_clock::now();
    SubsetDpRun out = runLayers();
    out.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out.stats.motion_answers = memo_.answers();
    return out;
  }

 private:
  SubsetDpRun refuse(SubsetDpRun& out, const std::string& why) {
    out.status = SubsetDpStatus::OutOfMemory;
    out.message = why;
    return out;
  }

  SubsetDpRun runLayers() {
    SubsetDpRun out;
    SubsetDpStats& st = out.stats;
    const int cap = settings_.front_cap;
    const double need = subsetDpMemoryNeedBytes(n_, settings_.robots, pooledExitCapacity(instance_), cap);
    st.memory_need = std::isfinite(need) ? static_cast<std::size_t>(need) : std::numeric_limits<std::size_t>::max();
    if (const std::string why = subsetDpRefusal(n_, need, term_); !why.empty()) return refuse(out, why);
    const double budget = term_.limits().memory_mb * 1024.0 * 1024.0;

    layers_.reserve(n_ + 1);
    layers_.emplace_back(1, model_.stride(), cap, model_.robots());  // the empty set: everyone released at 0
    if (cap == 1) {
      layers_[0].adoptValues(valueSpare_);  // zeroed
      layers_[0].setBack(0, SubPlanBack{0, 0, 0});
    } else {
      auto& zero = layers_[0].chunk(0);
      zero.start = {0, 1};
      zero.backs = {SubPlanBack{0, 0, 0}};
      zero.values.assign(model_.stride(), 0);
    }
    layers_[0].markFeasible(0);
    std::size_t bytes = layers_[0].bytes();
    st.states = st.feasible_states = st.sub_plans = 1;

    for (int m = 1; m <= n_; ++m) {
      if (term_.expired()) return timeout(out, "time limit reached after layer " + std::to_string(m - 1));
      const SubsetDpLayer& prev = layers_[m - 1];
      if (cap > 1) {  // fronts grow beyond the up-front bound: project this layer before building it
        const double perSubset = double(prev.entries()) / double(prev.size());
        const double projected =
            double(bytes) +
            double(numbering_.layerSize(m)) *
                (sizeof(std::uint32_t) + perSubset * (sizeof(SubPlanBack) + model_.stride() * sizeof(SubPlanTime)));
        if (!term_.memoryAllows(static_cast<std::size_t>(projected)))
          return refuse(out, "subset DP: fronts would outgrow the memory budget of " + gibText(budget) + " at layer " +
                                 std::to_string(m) + " (about " + gibText(projected) + ")");
      }
      layers_.emplace_back(numbering_.layerSize(m), model_.stride(), cap, model_.robots());
      if (cap == 1) layers_[m].adoptValues(valueSpare_);
      layer_ = m;
      chunkStats_.assign(layers_[m].chunkCount(), ChunkStats{});
      stopped_.store(false, std::memory_order_relaxed);
      parallelRanges(layers_[m].chunkCount(), 1, [this](std::size_t begin, std::size_t end) {
        for (std::size_t c = begin; c != end; ++c) {
          if (stopped_.load(std::memory_order_relaxed)) break;
          if (settings_.front_cap > 1)
            computeChunk<true, 0>(layer_, c, chunkStats_[c]);
          else if (model_.robots() == 2 && model_.singleDrop())  // the paper's and the figures' k, one exit slot
            computeChunk<false, 2, true>(layer_, c, chunkStats_[c]);
          else if (model_.robots() == 2)
            computeChunk<false, 2>(layer_, c, chunkStats_[c]);
          else
            computeChunk<false, 0>(layer_, c, chunkStats_[c]);
        }
      });
      if (stopped_.load(std::memory_order_relaxed)) {
        layers_.pop_back();
        return timeout(out, "time limit reached in layer " + std::to_string(m));
      }
      std::uint64_t feasible = 0;
      for (const ChunkStats& cs : chunkStats_) {
        feasible += cs.feasible;
        st.sub_plans += cs.entries;
        st.capped_fronts += cs.capped;
        st.max_front = std::max(st.max_front, cs.maxFront);
      }
      st.states += layers_[m].size();
      st.feasible_states += feasible;
      st.layers = m;
      bytes += layers_[m].bytes();
      st.memory_bytes = std::max(st.memory_bytes, bytes);
      if (feasible == 0) {
        out.status = SubsetDpStatus::Infeasible;
        out.message = "subset DP: no valid removal order of " + std::to_string(m) + " objects";
        return out;
      }
      if (!term_.memoryAllows(bytes))
        return refuse(out, "subset DP: stopped by the memory budget of " + gibText(budget) + " at layer " +
                               std::to_string(m) + " (" + gibText(double(bytes)) + " used)");
      bytes -= layers_[m - 1].bytes();
      if (cap == 1)
        layers_[m - 1].recycleValues(valueSpare_);
      else
        layers_[m - 1].dropValues();
      bytes += layers_[m - 1].bytes();
    }
    const SubsetDpLayer& top = layers_[n_];
    for (int e = 0; e < top.count(0); ++e) out.candidates.push_back(candidate(n_, 0, e));
    return out;
  }

  // Status timeout with the most promising sub-plan of the deepest finished layer: the least
  // lower bound on finishing from it, max(makespan, (release sum + minimal trips of the rest) / k).
  SubsetDpRun timeout(SubsetDpRun& out, const std::string& why) {
    out.status = SubsetDpStatus::Timeout;
    out.message = why;
    const int m = static_cast<int>(layers_.size()) - 1;
    if (m < 1) return out;
    std::vector<double> minTrip(n_);
    double allTrips = 0;
    const double drop = instance_.robot.drop_time;
    for (int o = 0; o < n_; ++o) {
      const double len = memo_.local().length(o, 1ULL << o);  // d(o, {o})
      minTrip[o] = std::isfinite(len) ? model_.tripTime(len) + drop : 0;
      allTrips += minTrip[o];
    }
    // Per chunk of the layer its best subset, then the best of them here; the order (score, then
    // rank) is total, so the result does not depend on how the chunks were shared out.
    minTrip_ = std::move(minTrip);
    allTrips_ = allTrips;
    layer_ = m;
    chunkBest_.assign(layers_[m].chunkCount(), Best{});
    parallelRanges(layers_[m].chunkCount(), 1, [this](std::size_t begin, std::size_t end) {
      for (std::size_t c = begin; c != end; ++c) chunkBest_[c] = bestOfChunk(c);
    });
    Best best;
    for (const Best& b : chunkBest_)
      if (b.score < best.score || (b.score == best.score && b.rank < best.rank)) best = b;
    if (std::isfinite(best.score)) out.candidates.push_back(candidate(m, best.rank, 0));
    return out;
  }

  struct Best {
    double score = std::numeric_limits<double>::infinity();
    std::uint64_t rank = 0;
  };

  // The timeout's score of every feasible subset of chunk c of layer layer_.
  Best bestOfChunk(std::size_t c) const {
    const SubsetDpLayer& layer = layers_[layer_];
    Best b;
    std::uint64_t mask = numbering_.unrank(layer.chunkBegin(c), layer_);
    for (std::uint64_t r = layer.chunkBegin(c); r != layer.chunkEnd(c); ++r, mask = SubsetNumbering::next(mask)) {
      if (layer.count(r) == 0) continue;
      double rest = allTrips_;
      for (std::uint64_t b2 = mask; b2; b2 &= b2 - 1) rest -= minTrip_[std::countr_zero(b2)];
      const SubPlanTime* v = layer.value(r, 0);
      const double score = std::max<double>(model_.makespan(v), (model_.releaseSum(v) + rest) / model_.robots());
      if (score < b.score || (score == b.score && r < b.rank)) b = {score, r};
    }
    return b;
  }

  SubsetDpCandidate candidate(int m, std::uint64_t rank, int entry) const {
    SubsetDpCandidate c;
    c.estimate = model_.makespan(layers_[m].value(rank, entry));
    std::uint64_t mask = numbering_.unrank(rank, m);
    for (int level = m; level >= 1; --level) {
      const SubPlanBack b = layers_[level].back(rank, entry);
      c.steps.push_back({b.object, b.slot});
      mask &= ~(1ULL << b.object);
      rank = numbering_.rank(mask);
      entry = b.pred;
    }
    std::reverse(c.steps.begin(), c.steps.end());
    return c;
  }

  // Fills chunk c of layer m. Its counts go to `cs` once at the end: the ChunkStats of
  // neighbouring chunks share cache lines, and two threads' chunks meet at every boundary.
  // K > 0: k = K at compile time (SubPlanModel's K), the same arithmetic unrolled.
  template <bool Pareto, int K, bool OneDrop = false>
  void computeChunk(int m, std::size_t c, ChunkStats& cs) {
    const SubsetDpLayer& prev = layers_[m - 1];
    SubsetDpLayer& cur = layers_[m];
    SubsetDpLayer::Chunk& out = cur.chunk(c);
    const std::uint64_t first = cur.chunkBegin(c), last = cur.chunkEnd(c);
    const int k = K > 0 ? K : model_.robots(), stride = model_.stride();
    const SubPlanTime drop = model_.dropTime();
    const SubPlanTime* dense = Pareto ? nullptr : prev.denseValues();
    SubsetDpMotion::Memo& memo = memo_.local();
    ChunkStats local;
    SubsetDpLayer::FeasibleBits feasibleOut(cur);
    SubPlanTime bufA[kMaxStride], bufB[kMaxStride];
    SubPlanFront front(model_, settings_.front_cap);
    if constexpr (Pareto) out.start.reserve(last - first + 1);
    // The trip of the last length seen per object: a subset's objects mostly get the length
    // their previous subset got (SubsetDpMotion's last answer), so the division is mostly saved.
    double tripLength[64];
    SubPlanTime tripTime[64];
    std::fill(std::begin(tripLength), std::end(tripLength), std::numeric_limits<double>::quiet_NaN());

    // Software-pipelined by one subset: the predecessors of the next subset are ranked (from
    // those of this one, SubsetNumbering::nextPredecessorRanks), the
    // infeasible ones dropped and the others' entries prefetched (SubsetDpLayer::entryAddress) before
    // this one is evaluated, so their loads overlap this subset's motion queries and extensions.
    // Kept in increasing order of the removed object, as before: ties keep the first sub-plan.
    int bitsAll[64];
    std::uint64_t predsAll[64];
    int objA[64], objB[64];
    std::uint64_t predA[64], predB[64];
    int* objs = objA;
    std::uint64_t* preds = predA;
    int* objsNext = objB;
    std::uint64_t* predsNext = predB;
    const auto keepFeasible = [&](int* objOut, std::uint64_t* predOut) {
      int kept = 0;
      for (int i = 0; i < m; ++i) {
        const std::uint64_t p = predsAll[i];
        if (!prev.feasible(p)) continue;
        __builtin_prefetch(Pareto ? prev.entryAddress(p) : static_cast<const void*>(dense + p * stride));
        objOut[kept] = bitsAll[i];
        predOut[kept++] = p;
      }
      return kept;
    };
    std::uint64_t mask = numbering_.unrank(first, m);
    std::uint64_t ranked = mask;  // the mask bitsAll and predsAll are of
    numbering_.predecessorRanks(ranked, bitsAll, predsAll);
    int sizeNext = keepFeasible(objsNext, predsNext);
    for (std::uint64_t r = first; r != last; ++r, mask = r != last ? SubsetNumbering::next(mask) : mask) {
      if (((r - first) & 255) == 0 && term_.expired()) {
        stopped_.store(true, std::memory_order_relaxed);
        return;
      }
      const int size = sizeNext;
      std::swap(objs, objsNext);
      std::swap(preds, predsNext);
      if (r + 1 != last) {
        ranked = numbering_.nextPredecessorRanks(ranked, m, bitsAll, predsAll);
        sizeNext = keepFeasible(objsNext, predsNext);
      }
      const std::uint64_t present = full_ & ~mask;  // d(o, All \ M): o's own bit is ignored
      const auto trip = [&](int o, double len) {
        if (len != tripLength[o]) tripLength[o] = len, tripTime[o] = model_.tripTime(len);
        return tripTime[o];
      };
      if constexpr (Pareto) {
        front.clear();
        for (int i = 0; i < size; ++i) {
          const int count = prev.count(preds[i]);
          const int o = objs[i];
          const double len = memo.length(o, present);
          if (!std::isfinite(len)) continue;
          const SubPlanTime t = trip(o, len);
          for (int p = 0; p < count; ++p) {
            const SubPlanTime* v = prev.value(preds[i], p);
            for (int s = 0; s < k; ++s) {
              if (!model_.distinctSlot(v, s)) continue;
              model_.extend(v, s, t, bufA);
              const SubPlanBack back{static_cast<std::uint8_t>(o), static_cast<std::uint8_t>(s),
                                     static_cast<std::uint8_t>(p)};
              if (p == 0) front.offerChain(bufA, back);
              front.offerExtra(bufA, back);
            }
          }
        }
        front.finish();
        out.start.push_back(static_cast<std::uint32_t>(out.backs.size()));
        for (int e = 0; e < front.size(); ++e) {
          out.backs.push_back(front.back(e));
          out.values.insert(out.values.end(), front.value(e), front.value(e) + stride);
        }
        if (front.size() > 0) feasibleOut.set(r);
        local.feasible += front.size() > 0;
        local.entries += front.size();
        local.capped += front.capped();
        local.maxFront = std::max(local.maxFront, front.size());
      } else if constexpr (OneDrop) {
        const SubPlanTime* values = prev.denseValues();
        PairOneDropBest best(drop);
        for (int i = 0; i < size; ++i) {
          const int o = objs[i];
          const SubPlanTime t = memo.trip(o, present);  // +infinity exactly when d is
          if (!std::isfinite(t)) continue;
          best.offer(values[2 * preds[i]], values[2 * preds[i] + 1], t, o);
        }
        cur.setBack(r, best.back);
        if (best.back.object != kNoSubPlan) {
          SubPlanTime* w = cur.denseValues() + 2 * r;
          w[0] = best.a, w[1] = best.b;
          feasibleOut.set(r);
          ++local.feasible;
          ++local.entries;
          local.maxFront = 1;
        }
      } else {
        SubPlanTime* best = bufA;
        SubPlanTime* cand = bufB;
        SubPlanBack bestBack{kNoSubPlan, 0, 0};
        for (int i = 0; i < size; ++i) {
          const int o = objs[i];
          const double len = memo.length(o, present);
          if (!std::isfinite(len)) continue;
          const SubPlanTime t = trip(o, len);
          const SubPlanTime* v = prev.value(preds[i], 0);
          for (int s = 0; s < k; ++s) {
            if (!model_.distinctSlot(v, s)) continue;
            model_.extend<K>(v, s, t, cand);
            if (bestBack.object == kNoSubPlan || model_.better<K>(cand, best)) {
              std::swap(best, cand);
              bestBack = {static_cast<std::uint8_t>(o), static_cast<std::uint8_t>(s), 0};
            }
          }
        }
        cur.setBack(r, bestBack);
        if (bestBack.object != kNoSubPlan) {
          std::copy(best, best + stride, cur.denseValues() + r * static_cast<std::size_t>(stride));
          feasibleOut.set(r);
          ++local.feasible;
          ++local.entries;
          local.maxFront = 1;
        }
      }
    }
    if constexpr (Pareto) {
      out.start.push_back(static_cast<std::uint32_t>(out.backs.size()));
      out.backs.shrink_to_fit();
      out.values.shrink_to_fit();
    }
    cs = local;
  }

  const Instance& instance_;
  const SubsetDpSettings& settings_;
  const Termination& term_;
  int n_;
  SubPlanModel model_;
  SubsetNumbering numbering_;
  SubsetDpMotion memo_;
  std::uint64_t full_;
  std::vector<SubsetDpLayer> layers_;
  PageBlock<SubPlanTime> valueSpare_;  // release vectors between two layers (recycleValues)
  // What the parallel bodies read (through currentRunner): the layer in work, its chunks'
  // counts, the stop flag; the timeout's scores.
  int layer_ = 0;
  std::vector<ChunkStats> chunkStats_;
  std::atomic<bool> stopped_{false};
  std::vector<double> minTrip_;
  double allTrips_ = 0;
  std::vector<Best> chunkBest_;
};

}  // namespace

SubsetDpRun runSubsetDp(MotionCostCache& motion, const SubsetDpSettings& settings, const Termination& term) {
  return SubsetDpRunner(motion, settings, term).run();
}

}  // namespace mrcr
