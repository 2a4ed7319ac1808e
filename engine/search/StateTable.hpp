// StateTable: the states one A* worker has generated (its open and closed states alike), for
// duplicate detection and plan recovery (issue #4 item 3, "duplicate detection on a compact
// state encoding"). Encodings (engine/search/StateCodec.hpp) live back to back in one word
// arena and the index is an open-addressing table of (hash tag, node) words, so storing a state
// costs no allocation of its own and a lookup touches the arena only on a tag match.
// Hand-written because Boost 1.74 has no flat hash set and std::unordered_set allocates a
// node per element. One table per worker; it is never shared between threads.
#pragma once
#include <algorithm>
#include <cstdint>
#include <vector>

#include "engine/search/StateCodec.hpp"

namespace mrcr {

class StateTable {
 public:
  struct Node {
    std::uint64_t offset;   // first word in the arena
    std::uint32_t length;   // words
    std::int32_t action;    // the decision that produced it (DecisionSuccessors)
    std::uint64_t parent;   // the producing node (a worker-qualified reference), kNoParent at the root
  };
  static constexpr std::uint64_t kNoParent = ~std::uint64_t{0};
  static constexpr std::uint32_t kPresent = ~std::uint32_t{0};

  StateTable() : slots_(kInitialSlots, kEmpty) {}

  // Stores the state unless an equal one is stored; returns its new index, or kPresent.
  std::uint32_t insert(const std::uint64_t* words, std::uint32_t length, std::uint64_t hash,
                       std::uint64_t parent, int action) {
    if (2 * (nodes_.size() + 1) > slots_.size()) grow();
    const std::uint64_t tag = hash & 0xFFFFFFFFu;
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = tag & mask;; i = (i + 1) & mask) {
      const std::uint64_t slot = slots_[i];
      if (slot == kEmpty) {
        const auto id = static_cast<std::uint32_t>(nodes_.size());
        nodes_.push_back({arena_.size(), length, action, parent});
        arena_.insert(arena_.end(), words, words + length);
        slots_[i] = (tag << 32) | id;
        return id;
      }
      if ((slot >> 32) == tag) {
        const Node& n = nodes_[slot & 0xFFFFFFFFu];
        if (StateCodec::equal(arena_.data() + n.offset, n.length, words, length)) return kPresent;
      }
    }
  }

  const Node& node(std::uint32_t id) const { return nodes_[id]; }
  const std::uint64_t* words(std::uint32_t id) const { return arena_.data() + nodes_[id].offset; }
  std::size_t size() const { return nodes_.size(); }

  // Bytes held now, and the most one insert() can add on top of them while a container moves
  // (old and new buffers coexist during the move).
  std::size_t bytes() const {
    return arena_.capacity() * sizeof(std::uint64_t) + nodes_.capacity() * sizeof(Node) +
           slots_.capacity() * sizeof(std::uint64_t);
  }
  // The bytes of the new buffers that inserting a state of `length` words would allocate (0 when
  // it fits in place): old and new buffers coexist while a container moves, so a memory budget
  // must allow this much on top of bytes().
  std::size_t insertGrowthBytes(std::size_t length) const {
    std::size_t extra = 0;
    if (arena_.size() + length > arena_.capacity())
      extra += std::max(2 * arena_.capacity(), arena_.size() + length) * sizeof(std::uint64_t);
    if (nodes_.size() == nodes_.capacity()) extra += std::max<std::size_t>(2 * nodes_.capacity(), 1) * sizeof(Node);
    if (2 * (nodes_.size() + 1) > slots_.size()) extra += 2 * slots_.size() * sizeof(std::uint64_t);
    return extra;
  }

 private:
  // Node ids are 32-bit, so the table holds at most 2^32 - 1 states per worker.
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
  static constexpr std::size_t kInitialSlots = 1 << 12;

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

  std::vector<std::uint64_t> arena_;
  std::vector<Node> nodes_;
  std::vector<std::uint64_t> slots_;
};

}  // namespace mrcr
