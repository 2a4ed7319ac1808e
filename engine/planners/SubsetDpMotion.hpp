// SubsetDpMotion: the motion costs d(o, S) of the subset DP (paper Sec. IV-B; MODEL.md
// "Reachable"), for present sets given as 64-bit masks. The DP asks about 2^n * n / 2 of them
// and every (o, S) exactly once, so what makes it affordable is that one answer of the shared
// MotionCostCache holds for every S that agrees with it on its `care` mask. Each thread keeps,
// per object, the answers it has seen as (care, S & care, length) and scans them before asking
// the shared cache: no locks and no 256-bit sets on the hot path, and the lengths are the
// cache's own, so the DP sees exactly the oracle's d.
#pragma once
#include <tbb/enumerable_thread_specific.h>

#include <cstdint>
#include <vector>

#include "parallel/MotionCostCache.hpp"

namespace mrcr {

class SubsetDpMotion {
 public:
  explicit SubsetDpMotion(MotionCostCache& cache);

  // One thread's memo; obtain it once per chunk of work with local().
  class Memo {
   public:
    // d(o, S) in metres for the objects of `present` standing (o's own bit is ignored);
    // +infinity when o cannot be reached.
    double length(int o, std::uint64_t present) {
      present &= ~(1ULL << o);
      auto& answers = perObject_[o];
      for (std::size_t i = 0; i < answers.size(); ++i) {
        if ((present & answers[i].care) != answers[i].key) continue;
        // Move the hit one place forward: answers that cover many sets drift to the front.
        if (i > 0) std::swap(answers[i], answers[i - 1]), --i;
        return answers[i].length;
      }
      return miss(o, present);
    }
    std::uint64_t misses() const { return misses_; }

   private:
    friend class SubsetDpMotion;
    struct Answer {
      std::uint64_t care, key;
      double length;
    };
    explicit Memo(MotionCostCache& cache, int objects) : cache_(&cache), perObject_(objects) {}
    double miss(int o, std::uint64_t present);

    MotionCostCache* cache_;
    std::vector<std::vector<Answer>> perObject_;
    std::uint64_t misses_ = 0;
  };

  Memo& local() { return memos_.local(); }
  // Answers held by all threads together (a measure of how many distinct d values the DP met).
  std::uint64_t answers() const;

 private:
  tbb::enumerable_thread_specific<Memo> memos_;
};

}  // namespace mrcr
