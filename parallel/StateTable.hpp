// StateTable: the states one A* worker has generated (its open and closed states alike), for
// duplicate detection and plan recovery ("duplicate detection on a compact
// state encoding"). Encodings (parallel/StateCodec.hpp) live back to back in a word arena
// and the index is an open-addressing table of (hash tag, node) words, so storing a state costs
// no allocation of its own and a lookup touches the arena only on a tag match.
// The arena and the node records grow in fixed chunks, never by moving what they hold: a
// doubling vector copies everything it holds and touches twice the memory at each step, which
// cost serial A* a seventh of its time in memmove and page faults, and parallel A* more (the
// threads' page faults contend in the kernel). Only the index doubles (it must rehash anyway).
// Hand-written because Boost 1.74 has no flat hash set and std::unordered_set allocates a
// node per element. One table per worker; it is never shared between threads.
#pragma once
#include <algorithm>
#include <cstdint>
#include <memory>
#include <vector>

#include "parallel/StateCodec.hpp"

namespace mrcr {

class StateTable {
 public:
  struct Node {
    std::uint64_t offset;  // first word in the arena (chunk << kChunkBits | word in chunk)
    std::uint32_t length;  // words
    std::int32_t action;   // the decision that produced it (DecisionSuccessors)
    std::uint64_t parent;  // the producing node (a worker-qualified reference), kNoParent at the root
  };
  static constexpr std::uint64_t kNoParent = ~std::uint64_t{0};
  static constexpr std::uint32_t kPresent = ~std::uint32_t{0};

  StateTable() : slots_(kInitialSlots, kEmpty) {}

  // Stores the state unless an equal one is stored; returns its new index, or kPresent.
  std::uint32_t insert(const std::uint64_t* words, std::uint32_t length, std::uint64_t hash, std::uint64_t parent,
                       int action) {
    if (2 * (size_ + 1) > slots_.size()) grow();
    const std::uint64_t tag = hash & 0xFFFFFFFFu;
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = tag & mask;; i = (i + 1) & mask) {
      const std::uint64_t slot = slots_[i];
      if (slot == kEmpty) {
        const auto id = static_cast<std::uint32_t>(size_);
        if ((size_ & (kNodesPerChunk - 1)) == 0)
          nodeChunks_.push_back(std::make_unique_for_overwrite<Node[]>(kNodesPerChunk));
        nodeAt(id) = {store(words, length), length, action, parent};
        ++size_;
        slots_[i] = (tag << 32) | id;
        return id;
      }
      if ((slot >> 32) == tag) {
        const Node& n = node(static_cast<std::uint32_t>(slot & 0xFFFFFFFFu));
        if (StateCodec::equal(wordsAt(n.offset), n.length, words, length)) return kPresent;
      }
    }
  }

  const Node& node(std::uint32_t id) const { return nodeChunks_[id >> kNodeBits][id & (kNodesPerChunk - 1)]; }
  const std::uint64_t* words(std::uint32_t id) const { return wordsAt(node(id).offset); }
  std::size_t size() const { return size_; }

  // Bytes held now.
  std::size_t bytes() const {
    return arena_.size() * kChunkWords * sizeof(std::uint64_t) + nodeChunks_.size() * kNodesPerChunk * sizeof(Node) +
           slots_.capacity() * sizeof(std::uint64_t);
  }
  // The bytes that inserting a state of `length` words may allocate (0 when it fits in place);
  // while the index doubles, old and new index coexist, so a budget must allow this on top.
  std::size_t insertGrowthBytes(std::size_t length) const {
    std::size_t extra = 0;
    if (arena_.empty() || used_ + length > kChunkWords) extra += kChunkWords * sizeof(std::uint64_t);
    if ((size_ & (kNodesPerChunk - 1)) == 0) extra += kNodesPerChunk * sizeof(Node);
    if (2 * (size_ + 1) > slots_.size()) extra += 2 * slots_.size() * sizeof(std::uint64_t);
    return extra;
  }

 private:
  // Node ids are 32-bit, so the table holds at most 2^32 - 1 states per worker. A state of more
  // than kChunkWords words (over 32 000 objects) cannot occur: astar refuses more than
  // ObjectSet::kInlineBits objects (PlannerCapabilities::max_objects).
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
  static constexpr std::size_t kInitialSlots = 1 << 12;
  static constexpr int kChunkBits = 15;  // 256 KiB of words per chunk
  static constexpr std::size_t kChunkWords = std::size_t{1} << kChunkBits;
  static constexpr int kNodeBits = 13;  // 192 KiB of nodes per chunk
  static constexpr std::size_t kNodesPerChunk = std::size_t{1} << kNodeBits;

  Node& nodeAt(std::uint32_t id) { return nodeChunks_[id >> kNodeBits][id & (kNodesPerChunk - 1)]; }
  const std::uint64_t* wordsAt(std::uint64_t offset) const {
    return arena_[offset >> kChunkBits].get() + (offset & (kChunkWords - 1));
  }
  std::uint64_t store(const std::uint64_t* words, std::uint32_t length) {
    if (arena_.empty() || used_ + length > kChunkWords) {
      arena_.push_back(std::make_unique_for_overwrite<std::uint64_t[]>(kChunkWords));
      used_ = 0;
    }
    const std::uint64_t offset = ((arena_.size() - 1) << kChunkBits) | used_;
    std::copy(words, words + length, arena_.back().get() + used_);
    used_ += length;
    return offset;
  }

  void grow() {
    std::vector<std::uint64_t> bigger(slots_.size() * 2, kEmpty);
    const std::size_t mask = bigger.size() - 1;
    for (std::uint64_t slot : slots_) {
      if (slot == kEmpty) continue;
      std::size_t i = (slot >> 32) & mask;
      while (bigger[i] != kEmpty) i = (i + 1) & mask;
      bigger[i] = slot;
    }
    slots_.swap(bigger);
  }

  std::vector<std::unique_ptr<std::uint64_t[]>> arena_;
  std::size_t used_ = 0;  // words used in the last arena chunk
  std::vector<std::unique_ptr<Node[]>> nodeChunks_;
  std::size_t size_ = 0;
  std::vector<std::uint64_t> slots_;
};

}  // namespace mrcr
