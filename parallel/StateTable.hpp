// StateTable: the states one A* worker has generated (its open and closed states alike), for
// duplicate detection and plan recovery ("duplicate detection on a compact
// state encoding"). Encodings (parallel/StateCodec.hpp) live back to back in a word arena
// and the index is an open-addressing table of (hash tag, node + 1) words, so storing a state
// costs no allocation of its own and a lookup touches the arena only on a tag match.
// Memory (parallel/PageBlock.hpp): the arena and the node records are each one array that grows
// by remapping its pages, never by copying what it holds (a doubling std::vector copied
// everything and touched twice the memory at each step, which cost serial A* a seventh of its
// time in memmove and page faults); an empty index slot is 0, so a doubled index needs no fill;
// large arrays ask for huge pages. bytes() counts, of a mapped array, the pages written (in 2 MiB
// steps: a huge page is resident once touched), not the address space reserved ahead.
// A node is 16 bytes: its parent, and its arena offset, length and action packed in one word.
// Hand-written because Boost 1.74 has no flat hash set and std::unordered_set allocates a
// node per element. One table per worker; it is never shared between threads. A pointer from
// words() is valid until the next insert (the arena may move).
#pragma once
#include <algorithm>
#include <cstdint>
#include <stdexcept>

#include "parallel/PageBlock.hpp"
#include "parallel/StateCodec.hpp"

namespace mrcr {

class StateTable {
 public:
  struct Node {
    std::uint64_t parent;  // the producing node (a worker-qualified reference), kNoParent at the root
    std::uint64_t packed;  // arena offset | length << kOffsetBits | (action + 1) << kActionShift
    std::uint64_t offset() const { return packed & ((std::uint64_t{1} << kOffsetBits) - 1); }
    std::uint32_t length() const { return static_cast<std::uint32_t>((packed >> kOffsetBits) & kLengthMask); }
    int action() const { return static_cast<int>(packed >> kActionShift) - 1; }  // the decision that produced it
  };
  static constexpr std::uint64_t kNoParent = ~std::uint64_t{0};
  static constexpr std::uint32_t kPresent = ~std::uint32_t{0};

  StateTable() : slots_(kInitialSlots) {}

  // Stores the state unless an equal one is stored; returns its new index, or kPresent.
  std::uint32_t insert(const std::uint64_t* words, std::uint32_t length, std::uint64_t hash, std::uint64_t parent,
                       int action) {
    if (mustGrow()) grow();
    const Probe at = probe(words, length, hash);
    if (at.found) return kPresent;
    if (length > kLengthMask || action + 1 < 0 || action + 1 > 0xFFFF || size_ >= kPresent - 1 ||
        arena_.size() + length > (std::uint64_t{1} << kOffsetBits))
      throw std::length_error("StateTable: a state beyond the node format");
    const auto id = static_cast<std::uint32_t>(size_);
    const std::uint64_t offset = arena_.size();
    arena_.append(words, length);
    nodes_.push_back({parent, offset | (std::uint64_t{length} << kOffsetBits) |
                                  (static_cast<std::uint64_t>(action + 1) << kActionShift)});
    ++size_;
    slots_[at.slot] = ((hash & 0xFFFFFFFFu) << 32) | (std::uint64_t{id} + 1);
    return id;
  }

  // Whether an equal state is stored (a lookup without the insert).
  bool contains(const std::uint64_t* words, std::uint32_t length, std::uint64_t hash) const {
    return probe(words, length, hash).found;
  }

  // Brings the index line where a state of this hash would be looked up into the cache (the
  // workers prefetch a whole expansion's children before storing them, and the states another
  // worker sent a few records ahead of storing each).
  void prefetch(std::uint64_t hash) const {
    __builtin_prefetch(slots_.data() + ((hash & 0xFFFFFFFFu) & (slots_.size() - 1)));
  }

  void prefetchNode(std::uint32_t id) const { __builtin_prefetch(nodes_.begin() + id); }

  const Node& node(std::uint32_t id) const { return nodes_.begin()[id]; }
  const std::uint64_t* words(std::uint32_t id) const { return arena_.begin() + node(id).offset(); }
  std::size_t size() const { return size_; }

  // Bytes held now: the arena's and the nodes' (PodBuffer::bytes) and the index.
  std::size_t bytes() const { return arena_.bytes() + nodes_.bytes() + slots_.size() * sizeof(std::uint64_t); }
  // The bytes that inserting a state of `length` words may add to bytes() (0 when it fits in the
  // memory already counted); while the index doubles, old and new index coexist, so a budget
  // must allow this on top.
  std::size_t insertGrowthBytes(std::size_t length) const {
    std::size_t extra = arena_.growthBytes(length) + nodes_.growthBytes(1);
    if (mustGrow()) extra += 2 * slots_.size() * sizeof(std::uint64_t);
    return extra;
  }

 private:
  // Node ids are 32-bit, so the table holds at most 2^32 - 2 states per worker; the arena at most
  // 2^37 words (1 TiB); a state at most 2^11 - 1 words (astar refuses more than
  // ObjectSet::kInlineBits = 256 objects, PlannerCapabilities::max_objects, so its states have a
  // few hundred words at most); an action + 1 at most 2^16 - 1. insert() throws beyond them.
  static constexpr std::uint64_t kEmpty = 0;
  static constexpr std::size_t kInitialSlots = 1 << 12;
  static constexpr int kOffsetBits = 37;
  static constexpr std::uint64_t kLengthMask = (1 << 11) - 1;
  static constexpr int kActionShift = kOffsetBits + 11;
  // The index doubles above a load of 0.7: linear probing then looks at about two slots for a
  // stored state and six for a new one, mostly in the cache line prefetch() fetched, and the
  // index takes 11-23 bytes per state instead of 16-32 (every byte is a page the kernel zeroes).
  bool mustGrow() const { return 10 * (size_ + 1) > 7 * slots_.size(); }

  // Linear probing from the hash's slot: the slot holding an equal state (found), or the empty
  // slot that ends the run, where the state would go.
  struct Probe {
    std::size_t slot;
    bool found;
  };
  Probe probe(const std::uint64_t* words, std::uint32_t length, std::uint64_t hash) const {
    const std::uint64_t tag = hash & 0xFFFFFFFFu;
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = tag & mask;; i = (i + 1) & mask) {
      const std::uint64_t slot = slots_[i];
      if (slot == kEmpty) return {i, false};
      if ((slot >> 32) == tag) {
        const Node& n = nodes_.begin()[(slot & 0xFFFFFFFFu) - 1];
        if (StateCodec::equal(arena_.begin() + n.offset(), n.length(), words, length)) return {i, true};
      }
    }
  }

  void grow() {
    PageBlock<std::uint64_t> bigger(slots_.size() * 2);
    const std::size_t mask = bigger.size() - 1;
    for (std::size_t k = 0; k < slots_.size(); ++k) {
      const std::uint64_t slot = slots_[k];
      if (slot == kEmpty) continue;
      std::size_t i = (slot >> 32) & mask;
      while (bigger[i] != kEmpty) i = (i + 1) & mask;
      bigger[i] = slot;
    }
    slots_ = std::move(bigger);
  }

  PodBuffer<std::uint64_t> arena_;
  PodBuffer<Node> nodes_;
  std::size_t size_ = 0;
  PageBlock<std::uint64_t> slots_;
};

}  // namespace mrcr
