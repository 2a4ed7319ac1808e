#include "engine/planners/SubsetDp.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "engine/motion/TsanHandOff.hpp"
#include "engine/planners/SubPlanFront.hpp"
#include "engine/planners/SubsetDpLayer.hpp"
#include "engine/planners/SubsetDpMotion.hpp"
#include "engine/planners/SubsetNumbering.hpp"

namespace mrcr {
namespace {

constexpr int kMaxStride = 128;  // k + exit slots, k <= 64 (Solve.cpp)

std::string gib(double bytes) {
  std::ostringstream s;
  s.precision(3);
  s << bytes / (1024.0 * 1024.0 * 1024.0) << " GiB";
  return s.str();
}

int strideFor(int robots, int exitCapacity) { return SubPlanModel(robots, exitCapacity, 1, 0, 0).stride(); }

double memoryNeed(int n, int robots, int exitCapacity, int frontCap) {
  if (n > kMaxSubsetDpObjects) return std::numeric_limits<double>::infinity();
  const SubsetNumbering numbering(n);
  const double subsets = std::ldexp(1.0, n);
  const double chunks = std::ceil(subsets / SubsetDpLayer::kChunk) + n + 1;
  double bytes = subsets * sizeof(SubPlanBack) + subsets / 8 + chunks * sizeof(SubsetDpLayer::Chunk) +
                 (n + 1) * (sizeof(SubsetDpLayer) + sizeof(std::uint64_t));
  if (frontCap > 1) bytes += (subsets + chunks) * sizeof(std::uint32_t);
  double widest = 0;  // two live layers of release vectors
  for (int m = 0; m <= n; ++m)
    widest = std::max(widest, double(numbering.layerSize(m)) + (m > 0 ? double(numbering.layerSize(m - 1)) : 0.0));
  return bytes + widest * strideFor(robots, exitCapacity) * sizeof(SubPlanTime);
}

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
        memo_(motion, settings.motion),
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
    const double need = memoryNeed(n_, settings_.robots, pooledExitCapacity(instance_), cap);
    st.memory_need = std::isfinite(need) ? static_cast<std::size_t>(need) : std::numeric_limits<std::size_t>::max();
    if (n_ > kMaxSubsetDpObjects)
      return refuse(out, "subset DP: " + std::to_string(n_) + " objects is more than it can index (at most " +
                             std::to_string(kMaxSubsetDpObjects) + ")");
    const double budget = term_.limits().memory_mb * 1024.0 * 1024.0;
    if (!term_.memoryAllows(st.memory_need))
      return refuse(out, "subset DP: needs " + gib(need) + " for " + std::to_string(n_) +
                             " objects, over the memory budget of " + gib(budget));
    if (const double avail = double(machineAvailableMemory()); avail > 0 && need > avail)
      return refuse(out, "subset DP: needs " + gib(need) + " for " + std::to_string(n_) +
                             " objects, more than the machine has available (" + gib(avail) + ")");

    layers_.reserve(n_ + 1);
    layers_.emplace_back(1, model_.stride(), cap);  // the empty set: everyone released at 0
    auto& zero = layers_[0].chunk(0);
    if (cap > 1) zero.start = {0, 1};
    zero.backs = {SubPlanBack{0, 0, 0}};
    zero.values.assign(model_.stride(), 0);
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
          return refuse(out, "subset DP: fronts would outgrow the memory budget of " + gib(budget) + " at layer " +
                                 std::to_string(m) + " (about " + gib(projected) + ")");
      }
      layers_.emplace_back(numbering_.layerSize(m), model_.stride(), cap);
      std::vector<ChunkStats> chunkStats(layers_[m].chunkCount());
      std::atomic<bool> stopped{false};
      TsanHandOff handOff;
      handOff.publish();
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, layers_[m].chunkCount(), 1),
                        [&](const tbb::blocked_range<std::size_t>& range) {
                          const TsanHandOff::Body body(handOff);
                          for (std::size_t c = range.begin(); c != range.end(); ++c) {
                            if (stopped.load(std::memory_order_relaxed)) return;
                            if (cap == 1)
                              computeChunk<false>(m, c, chunkStats[c], stopped);
                            else
                              computeChunk<true>(m, c, chunkStats[c], stopped);
                          }
                        });
      handOff.join();
      if (stopped) {
        layers_.pop_back();
        return timeout(out, "time limit reached in layer " + std::to_string(m));
      }
      std::uint64_t feasible = 0;
      for (const ChunkStats& cs : chunkStats) {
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
        return refuse(out, "subset DP: stopped by the memory budget of " + gib(budget) + " at layer " +
                               std::to_string(m) + " (" + gib(double(bytes)) + " used)");
      bytes -= layers_[m - 1].bytes();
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
    const SubsetDpLayer& layer = layers_[m];
    struct Best {
      double score = std::numeric_limits<double>::infinity();
      std::uint64_t rank = 0;
    };
    TsanHandOff handOff;
    handOff.publish();
    const Best best = tbb::parallel_reduce(
        tbb::blocked_range<std::uint64_t>(0, layer.size(), SubsetDpLayer::kChunk), Best{},
        [&](const tbb::blocked_range<std::uint64_t>& range, Best b) {
          const TsanHandOff::Body body(handOff);
          std::uint64_t mask = numbering_.unrank(range.begin(), m);
          for (std::uint64_t r = range.begin(); r != range.end(); ++r, mask = SubsetNumbering::next(mask)) {
            if (layer.count(r) == 0) continue;
            double rest = allTrips;
            for (std::uint64_t b2 = mask; b2; b2 &= b2 - 1) rest -= minTrip[std::countr_zero(b2)];
            const SubPlanTime* v = layer.value(r, 0);
            const double score = std::max<double>(model_.makespan(v), (model_.releaseSum(v) + rest) / model_.robots());
            if (score < b.score || (score == b.score && r < b.rank)) b = {score, r};
          }
          return b;
        },
        [&](const Best& a, const Best& b) {
          const TsanHandOff::Body body(handOff);
          return b.score < a.score || (b.score == a.score && b.rank < a.rank) ? b : a;
        });
    handOff.join();
    if (std::isfinite(best.score)) out.candidates.push_back(candidate(m, best.rank, 0));
    return out;
  }

  SubsetDpCandidate candidate(int m, std::uint64_t rank, int entry) const {
    SubsetDpCandidate c;
    c.estimate = model_.makespan(layers_[m].value(rank, entry));
    std::uint64_t mask = numbering_.unrank(rank, m);
    for (int level = m; level >= 1; --level) {
      const SubPlanBack& b = layers_[level].back(rank, entry);
      c.steps.push_back({b.object, b.slot});
      mask &= ~(1ULL << b.object);
      rank = numbering_.rank(mask);
      entry = b.pred;
    }
    std::reverse(c.steps.begin(), c.steps.end());
    return c;
  }

  template <bool Pareto>
  void computeChunk(int m, std::size_t c, ChunkStats& cs, std::atomic<bool>& stopped) {
    const SubsetDpLayer& prev = layers_[m - 1];
    SubsetDpLayer& cur = layers_[m];
    SubsetDpLayer::Chunk& out = cur.chunk(c);
    const std::uint64_t first = cur.chunkBegin(c), last = cur.chunkEnd(c);
    const int k = model_.robots(), stride = model_.stride();
    SubsetDpMotion::Memo& memo = memo_.local();
    SubPlanTime bufA[kMaxStride], bufB[kMaxStride];
    int bits[64];
    std::uint64_t preds[64];
    SubPlanFront front(model_, settings_.front_cap);
    if constexpr (Pareto) {
      out.start.reserve(last - first + 1);
    } else {
      out.backs.resize(last - first);
      out.values.resize((last - first) * stride);
    }

    // Software-pipelined by one subset: the predecessors of the next subset are ranked and
    // prefetched (SubsetDpLayer::prefetch) before this one is evaluated, so their loads overlap
    // this subset's motion queries and extensions.
    int bitsNext[64];
    std::uint64_t predsNext[64];
    std::uint64_t mask = numbering_.unrank(first, m);
    int sizeNext = numbering_.predecessorRanks(mask, bitsNext, predsNext);
    for (std::uint64_t r = first; r != last; ++r, mask = r != last ? SubsetNumbering::next(mask) : mask) {
      if (((r - first) & 255) == 0 && term_.expired()) {
        stopped.store(true, std::memory_order_relaxed);
        return;
      }
      const int size = sizeNext;
      std::copy(bitsNext, bitsNext + size, bits);
      std::copy(predsNext, predsNext + size, preds);
      if (r + 1 != last) {
        sizeNext = numbering_.predecessorRanks(SubsetNumbering::next(mask), bitsNext, predsNext);
        for (int i = 0; i < sizeNext; ++i) prev.prefetch(predsNext[i]);
      }
      const std::uint64_t present = full_ & ~mask;  // d(o, All \ M): o's own bit is ignored
      if constexpr (Pareto) {
        front.clear();
        for (int i = 0; i < size; ++i) {
          if (!prev.feasible(preds[i])) continue;
          const int count = prev.count(preds[i]);
          const int o = bits[i];
          const double len = memo.length(o, present);
          if (!std::isfinite(len)) continue;
          const SubPlanTime trip = model_.tripTime(len);
          for (int p = 0; p < count; ++p) {
            const SubPlanTime* v = prev.value(preds[i], p);
            for (int s = 0; s < k; ++s) {
              if (!model_.distinctSlot(v, s)) continue;
              model_.extend(v, s, trip, bufA);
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
        if (front.size() > 0) cur.markFeasible(r);
        cs.feasible += front.size() > 0;
        cs.entries += front.size();
        cs.capped += front.capped();
        cs.maxFront = std::max(cs.maxFront, front.size());
      } else {
        SubPlanTime* best = bufA;
        SubPlanTime* cand = bufB;
        SubPlanBack bestBack{kNoSubPlan, 0, 0};
        for (int i = 0; i < size; ++i) {
          if (!prev.feasible(preds[i])) continue;
          const int o = bits[i];
          const double len = memo.length(o, present);
          if (!std::isfinite(len)) continue;
          const SubPlanTime trip = model_.tripTime(len);
          const SubPlanTime* v = prev.value(preds[i], 0);
          for (int s = 0; s < k; ++s) {
            if (!model_.distinctSlot(v, s)) continue;
            model_.extend(v, s, trip, cand);
            if (bestBack.object == kNoSubPlan || model_.better(cand, best)) {
              std::swap(best, cand);
              bestBack = {static_cast<std::uint8_t>(o), static_cast<std::uint8_t>(s), 0};
            }
          }
        }
        const std::size_t l = r - first;
        out.backs[l] = bestBack;
        if (bestBack.object != kNoSubPlan) {
          std::copy(best, best + stride, &out.values[l * stride]);
          cur.markFeasible(r);
          ++cs.feasible;
          ++cs.entries;
          cs.maxFront = 1;
        }
      }
    }
    if constexpr (Pareto) {
      out.start.push_back(static_cast<std::uint32_t>(out.backs.size()));
      out.backs.shrink_to_fit();
      out.values.shrink_to_fit();
    }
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
};

}  // namespace

std::size_t subsetDpMemoryNeed(int objects, int robots, int exitCapacity, int frontCap) {
  const double need = memoryNeed(objects, robots, exitCapacity, frontCap);
  return need < 1.8e19 ? static_cast<std::size_t>(need) : std::numeric_limits<std::size_t>::max();
}

std::size_t machineAvailableMemory() {
  std::size_t avail = 0;
  std::ifstream meminfo("/proc/meminfo");
  for (std::string key; meminfo >> key;) {
    std::size_t kb = 0;
    meminfo >> kb;
    if (key == "MemAvailable:") {
      avail = kb * 1024;
      break;
    }
    meminfo.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
  }
  // A cgroup (v2) limit, when there is one, caps what this process may use.
  std::ifstream maxFile("/sys/fs/cgroup/memory.max"), curFile("/sys/fs/cgroup/memory.current");
  std::string max;
  std::size_t current = 0;
  if (maxFile >> max && max != "max" && curFile >> current) {
    const std::size_t limit = std::stoull(max);
    const std::size_t left = limit > current ? limit - current : 0;
    avail = avail ? std::min(avail, left) : left;
  }
  return avail;
}

SubsetDpRun runSubsetDp(MotionCostCache& motion, const SubsetDpSettings& settings, const Termination& term) {
  return SubsetDpRunner(motion, settings, term).run();
}

}  // namespace mrcr
