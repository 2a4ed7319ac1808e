// SubsetDpLayer: one popcount layer of the subset DP's table (SubsetDp.hpp; paper Sec. IV-B,
// Alg. 1; "dense arrays indexed by combinatorial rank, not hash maps").
// Subsets are addressed by their colex rank within the layer (SubsetNumbering). The layer is cut
// into chunks of 2^chunkBits consecutive ranks, each filled by exactly one TBB task, so no two
// threads ever write the same memory and the result does not depend on the thread count.
//  - front capacity 1 (`dp`): per subset one back-pointer and one release vector, dense; an
//    empty slot (no valid order removes that subset first) has object == kNoSubPlan;
//  - capacity > 1 (`dp-pareto`): per chunk an offsets array and the fronts' entries packed.
// Back-pointers (and offsets) stay for every layer: they recover the plan. The release times are
// only read by the next layer, so dropValues() frees them once it is done: only two layers of
// values are ever alive.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/planners/SubPlanFront.hpp"

namespace mrcr {

class SubsetDpLayer {
 public:
  static constexpr int kChunkBits = 12;
  static constexpr std::uint64_t kChunk = 1ULL << kChunkBits;

  struct Chunk {
    std::vector<std::uint32_t> start;  // capacity > 1: entries of local subset i are [start[i], start[i+1])
    std::vector<SubPlanBack> backs;
    std::vector<SubPlanTime> values;  // stride floats per entry
  };

  SubsetDpLayer(std::uint64_t size, int stride, int capacity)
      : size_(size),
        stride_(stride),
        capacity_(capacity),
        chunks_((size + kChunk - 1) / kChunk),
        feasible_((size + 63) / 64, 0) {}

  std::uint64_t size() const { return size_; }
  std::size_t chunkCount() const { return chunks_.size(); }
  std::uint64_t chunkBegin(std::size_t c) const { return c * kChunk; }
  std::uint64_t chunkEnd(std::size_t c) const { return std::min(size_, (c + 1) * kChunk); }
  Chunk& chunk(std::size_t c) { return chunks_[c]; }

  int count(std::uint64_t r) const {
    const Chunk& c = chunks_[r >> kChunkBits];
    const std::size_t l = r & (kChunk - 1);
    if (capacity_ == 1) return c.backs[l].object != kNoSubPlan;
    return static_cast<int>(c.start[l + 1] - c.start[l]);
  }
  const SubPlanBack& back(std::uint64_t r, int i) const {
    const Chunk& c = chunks_[r >> kChunkBits];
    return c.backs[entry(c, r, i)];
  }
  const SubPlanTime* value(std::uint64_t r, int i) const {
    const Chunk& c = chunks_[r >> kChunkBits];
    return &c.values[entry(c, r, i) * stride_];
  }

  // One bit per subset, count(r) > 0: the DP reads m predecessors per subset at ranks scattered
  // over a layer of up to C(n, n/2) entries, and in clutter most of them are infeasible (two
  // thirds on cluttered-n25-s1). Testing them in the back-pointers cost a cache miss and a
  // mispredicted branch each; the bitmap is 24 times smaller (C(25, 12) bits = 650 KB) and mostly
  // stays in cache. Bits are set by the task that fills the subset's chunk (chunks are whole
  // multiples of 64 subsets, so no two tasks write one word).
  bool feasible(std::uint64_t r) const { return (feasible_[r >> 6] >> (r & 63)) & 1; }
  void markFeasible(std::uint64_t r) { feasible_[r >> 6] |= std::uint64_t{1} << (r & 63); }

  // The first byte a feasible subset's sub-plans are read from (its release vector, or its
  // front's offsets), for the DP to prefetch ahead of use so that the loads overlap the work on
  // the subset before. The caller issues the prefetch itself: GCC judges a function that only
  // prefetches to have no effect and deletes the calls to it, and the earlier prefetch() here
  // had vanished so from the optimised DP.
  const void* entryAddress(std::uint64_t r) const {
    const Chunk& c = chunks_[r >> kChunkBits];
    const std::size_t l = r & (kChunk - 1);
    if (capacity_ == 1) return c.values.data() + l * static_cast<std::size_t>(stride_);
    return c.start.data() + l;
  }

  void dropValues() {
    for (Chunk& c : chunks_) std::vector<SubPlanTime>().swap(c.values);
  }
  // Front capacity 1: moves the release vectors of the whole chunks (kChunk entries) into `pool`
  // and frees the rest, for the next layer's adoptValues. Fresh memory costs a page fault and the
  // kernel's zeroing per 4 KiB, and value-initialisation writes it once more before the DP does:
  // with two layers alive at a time, all but the two widest layers can live in memory that is
  // already mapped.
  void recycleValues(std::vector<std::vector<SubPlanTime>>& pool) {
    for (Chunk& c : chunks_) {
      if (c.values.size() == kChunk * static_cast<std::size_t>(stride_)) pool.push_back(std::move(c.values));
      std::vector<SubPlanTime>().swap(c.values);
    }
  }
  // Gives the whole chunks of this (not yet computed) layer release vectors from `pool`, already
  // of their final size, so computing them writes each value once; frees what is left over.
  void adoptValues(std::vector<std::vector<SubPlanTime>>& pool) {
    for (std::size_t c = 0; c < chunks_.size() && !pool.empty(); ++c)
      if (chunkEnd(c) - chunkBegin(c) == kChunk) {
        chunks_[c].values = std::move(pool.back());
        pool.pop_back();
      }
    std::vector<std::vector<SubPlanTime>>().swap(pool);
  }
  std::size_t bytes() const {
    std::size_t b = chunks_.capacity() * sizeof(Chunk) + feasible_.capacity() * sizeof(std::uint64_t);
    for (const Chunk& c : chunks_)
      b += c.start.capacity() * sizeof(std::uint32_t) + c.backs.capacity() * sizeof(SubPlanBack) +
           c.values.capacity() * sizeof(SubPlanTime);
    return b;
  }
  std::uint64_t entries() const {
    std::uint64_t e = 0;
    for (const Chunk& c : chunks_) e += c.backs.size();
    return e;
  }

 private:
  std::size_t entry(const Chunk& c, std::uint64_t r, int i) const {
    const std::size_t l = r & (kChunk - 1);
    return capacity_ == 1 ? l : c.start[l] + static_cast<std::size_t>(i);
  }

  std::uint64_t size_;
  int stride_, capacity_;
  std::vector<Chunk> chunks_;
  std::vector<std::uint64_t> feasible_;
};

}  // namespace mrcr
