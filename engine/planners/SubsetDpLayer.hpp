// SubsetDpLayer: one popcount layer of the subset DP's table (SubsetDp.hpp; paper Sec. IV-B,
// Alg. 1; "dense arrays indexed by combinatorial rank, not hash maps").
// Subsets are addressed by their colex rank within the layer (SubsetNumbering). The layer is cut
// into chunks of 2^chunkBits consecutive ranks, each filled by exactly one TBB task, so no two
// threads write the same entry and the result does not depend on the thread count (nor on the
// chunk size: each subset is computed alone).
//  - front capacity 1 (`dp`): per subset one back-pointer and one release vector, each in one
//    array of the whole layer (PageBlock, parallel/PageBlock.hpp: zeroed pages from the kernel,
//    huge pages), indexed by rank; an empty slot (no valid order removes that subset first) has object == kNoSubPlan;
//  - capacity > 1 (`dp-pareto`): per chunk an offsets array and the fronts' entries packed.
// Back-pointers (and offsets) stay for every layer: they recover the plan. The release times are
// only read by the next layer, so dropValues() frees them once it is done: only two layers of
// values are ever alive.
#pragma once
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/planners/SubPlanFront.hpp"
#include "parallel/PageBlock.hpp"

namespace mrcr {

class SubsetDpLayer {
 public:
  // Chunks of 2^chunkBits(size) ranks: 4096 (kMaxChunk) in the wide layers, else fewer, so that
  // every layer has at least kMinChunks of them (unless it has fewer subsets). With a fixed 4096
  // the first layers were one or two chunks, run by one thread while the other waited (the
  // blocker trees' deepest descents are there: 3% of cluttered-n20-s3's time in layers 1-4), and
  // a middle layer of n = 20 was 46 chunks of 6 ms each on two threads, so the layer's end waited
  // for its last chunk. Per chunk the DP pays one unrank and m predecessor ranks: nothing.
  static constexpr int kMaxChunkBits = 12;
  static constexpr std::uint64_t kMaxChunk = 1ULL << kMaxChunkBits;
  static constexpr std::uint64_t kMinChunks = 128;
  static int chunkBitsFor(std::uint64_t size) {
    int bits = 0;
    while (bits < kMaxChunkBits && (size >> (bits + 1)) >= kMinChunks) ++bits;
    return bits;  // then size < kMinChunks * 2^(bits + 1): at most 2 kMinChunks chunks, or capped
  }
  // An upper bound on the chunks of all layers of n objects (for the memory check).
  static double chunkBound(double subsets, int n) {
    return subsets / double(kMaxChunk) + double(n + 1) * double(2 * kMinChunks + 1);
  }

  // Capacity 1: a back-pointer without `pred` (always entry 0). For k <= 4 in one byte, the
  // object in the low 6 bits (n <= 62) and the slot in the top 2, else two bytes (object, slot):
  // the back-pointers of every layer stay, 2^n of them, 1 GiB instead of 2 at n = 30, and every
  // page of them is a fresh page the kernel zeroes.
  static constexpr int kPackedRobots = 4;
  static int denseBackBytes(int robots) { return robots <= kPackedRobots ? 1 : 2; }
  static constexpr std::uint8_t kPackedEmpty = 0xFF;  // object 63 never occurs

  struct Chunk {                       // capacity > 1
    std::vector<std::uint32_t> start;  // entries of local subset i are [start[i], start[i+1])
    std::vector<SubPlanBack> backs;
    std::vector<SubPlanTime> values;  // stride floats per entry
  };

  SubsetDpLayer(std::uint64_t size, int stride, int capacity, int robots)
      : size_(size),
        stride_(stride),
        capacity_(capacity),
        backBytes_(denseBackBytes(robots)),
        chunkBits_(chunkBitsFor(size)),
        chunks_((size + (std::uint64_t{1} << chunkBits_) - 1) >> chunkBits_),
        feasible_((size + 63) / 64, 0) {
    if (capacity == 1) denseBacks_ = PageBlock<std::uint8_t>(size * static_cast<std::uint64_t>(backBytes_));
  }

  std::uint64_t size() const { return size_; }
  std::size_t chunkCount() const { return chunks_.size(); }
  std::uint64_t chunkBegin(std::size_t c) const { return std::uint64_t{c} << chunkBits_; }
  std::uint64_t chunkEnd(std::size_t c) const { return std::min(size_, std::uint64_t{c + 1} << chunkBits_); }
  Chunk& chunk(std::size_t c) { return chunks_[c]; }
  // Capacity 1: the layer's back-pointers and release vectors (stride floats per subset), by
  // rank; the values exist between adoptValues and dropValues / recycleValues.
  void setBack(std::uint64_t r, SubPlanBack b) {
    if (backBytes_ == 1) {
      denseBacks_[r] = b.object == kNoSubPlan ? kPackedEmpty : static_cast<std::uint8_t>(b.object | b.slot << 6);
    } else {
      denseBacks_[2 * r] = b.object;
      denseBacks_[2 * r + 1] = b.slot;
    }
  }
  SubPlanTime* denseValues() { return denseValues_.data(); }
  const SubPlanTime* denseValues() const { return denseValues_.data(); }

  int count(std::uint64_t r) const {
    if (capacity_ == 1) return backBytes_ == 1 ? denseBacks_[r] != kPackedEmpty : denseBacks_[2 * r] != kNoSubPlan;
    const Chunk& c = chunks_[r >> chunkBits_];
    const std::size_t l = r & chunkMask();
    return static_cast<int>(c.start[l + 1] - c.start[l]);
  }
  SubPlanBack back(std::uint64_t r, int i) const {
    if (capacity_ == 1 && backBytes_ == 1) {
      const std::uint8_t code = denseBacks_[r];
      if (code == kPackedEmpty) return {kNoSubPlan, 0, 0};
      return {static_cast<std::uint8_t>(code & 63), static_cast<std::uint8_t>(code >> 6), 0};
    }
    if (capacity_ == 1) return {denseBacks_[2 * r], denseBacks_[2 * r + 1], 0};
    const Chunk& c = chunks_[r >> chunkBits_];
    return c.backs[entry(c, r, i)];
  }
  const SubPlanTime* value(std::uint64_t r, int i) const {
    if (capacity_ == 1) return denseValues_.data() + r * static_cast<std::size_t>(stride_);
    const Chunk& c = chunks_[r >> chunkBits_];
    return &c.values[entry(c, r, i) * stride_];
  }

  // One bit per subset, count(r) > 0: the DP reads m predecessors per subset at ranks scattered
  // over a layer of up to C(n, n/2) entries, and in clutter most of them are infeasible (two
  // thirds on cluttered-n25-s1). Testing them in the back-pointers cost a cache miss and a
  // mispredicted branch each; the bitmap is 24 times smaller (C(25, 12) bits = 650 KB) and mostly
  // stays in cache. Bits are set by the task that fills the subset's chunk, through FeasibleBits.
  bool feasible(std::uint64_t r) const { return (feasible_[r >> 6] >> (r & 63)) & 1; }
  void markFeasible(std::uint64_t r) { feasible_[r >> 6] |= std::uint64_t{1} << (r & 63); }  // serial only

  // One task's feasibility bits, gathered a word at a time (ranks in increasing order) and OR-ed
  // into the layer once per word: a small layer's chunks are shorter than 64 subsets, so two
  // tasks may share a word, and one atomic OR per 64 subsets costs nothing.
  class FeasibleBits {
   public:
    explicit FeasibleBits(SubsetDpLayer& layer) : words_(layer.feasible_.data()) {}
    ~FeasibleBits() { flush(); }
    FeasibleBits(const FeasibleBits&) = delete;
    FeasibleBits& operator=(const FeasibleBits&) = delete;
    void set(std::uint64_t r) {
      if (r >> 6 != word_) flush(), word_ = r >> 6;
      bits_ |= std::uint64_t{1} << (r & 63);
    }

   private:
    void flush() {
      if (bits_) std::atomic_ref<std::uint64_t>(words_[word_]).fetch_or(bits_, std::memory_order_relaxed);
      bits_ = 0;
    }
    std::uint64_t* words_;
    std::uint64_t word_ = 0, bits_ = 0;
  };

  // The first byte a feasible subset's sub-plans are read from (its release vector, or its
  // front's offsets), for the DP to prefetch ahead of use so that the loads overlap the work on
  // the subset before. The caller issues the prefetch itself: GCC judges a function that only
  // prefetches to have no effect and deletes the calls to it, so the prefetch() this layer had
  // before never reached the optimised DP (objdump: not one prefetch instruction in it).
  const void* entryAddress(std::uint64_t r) const {
    if (capacity_ == 1) return denseValues_.data() + r * static_cast<std::size_t>(stride_);
    return chunks_[r >> chunkBits_].start.data() + (r & chunkMask());
  }

  // Capacity 1: the release vectors of this (not yet computed) layer, in `spare` (the layer
  // before the last one's, recycleValues) resized to this layer's size. Fresh pages cost a page
  // fault and the kernel's zeroing each (a tenth of the CPU time of the early layers at n = 30),
  // so only the pages beyond the largest two layers so far are fresh; no more memory is alive
  // than the two layers. The old contents are never read (a subset's vector is written before
  // the next layer reads it; layer 0's block is fresh, so zeroed): a block too small for mremap
  // (PageBlock's kMapFrom) is replaced, not copied. Its copy was 11 ms between the layers of
  // cluttered-n20-s3 (layers of about 1 MB), serial while the other thread waited.
  void adoptValues(PageBlock<SubPlanTime>& spare) {
    const std::size_t need = size_ * static_cast<std::size_t>(stride_);
    const bool remap = std::min(need, spare.size()) * sizeof(SubPlanTime) >= page_block::kMapFrom;
    if (remap) {
      spare.resize(need);
    } else if (need != spare.size()) {
      spare = PageBlock<SubPlanTime>();  // released before its successor is allocated
      spare = PageBlock<SubPlanTime>(need);
    }
    denseValues_ = std::move(spare);
  }
  // Capacity 1: hands the release vectors to `spare` once the next layer is done with them.
  void recycleValues(PageBlock<SubPlanTime>& spare) { spare = std::move(denseValues_); }
  void dropValues() {
    denseValues_ = PageBlock<SubPlanTime>();
    for (Chunk& c : chunks_) std::vector<SubPlanTime>().swap(c.values);
  }
  // Bytes held (the figure the memory budget is checked against): chunk headers, feasibility
  // bits and entries (of a PageBlock its elements, not the rest of its last page).
  std::size_t bytes() const {
    std::size_t b = chunks_.capacity() * sizeof(Chunk) + feasible_.capacity() * sizeof(std::uint64_t) +
                    denseBacks_.size() + denseValues_.size() * sizeof(SubPlanTime);
    for (const Chunk& c : chunks_)
      b += c.start.capacity() * sizeof(std::uint32_t) + c.backs.capacity() * sizeof(SubPlanBack) +
           c.values.capacity() * sizeof(SubPlanTime);
    return b;
  }
  std::uint64_t entries() const {
    if (capacity_ == 1) return size_;
    std::uint64_t e = 0;
    for (const Chunk& c : chunks_) e += c.backs.size();
    return e;
  }

 private:
  std::uint64_t chunkMask() const { return (std::uint64_t{1} << chunkBits_) - 1; }
  std::size_t entry(const Chunk& c, std::uint64_t r, int i) const {
    const std::size_t l = r & chunkMask();
    return capacity_ == 1 ? l : c.start[l] + static_cast<std::size_t>(i);
  }

  std::uint64_t size_;
  int stride_, capacity_;
  int backBytes_;              // capacity 1: bytes per back-pointer (denseBackBytes)
  int chunkBits_;              // chunkBitsFor(size_)
  std::vector<Chunk> chunks_;  // capacity 1: all empty (kept for chunkCount and bytes)
  PageBlock<std::uint8_t> denseBacks_;
  PageBlock<SubPlanTime> denseValues_;
  std::vector<std::uint64_t> feasible_;
};

}  // namespace mrcr
