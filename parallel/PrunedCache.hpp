// PrunedCache: the encodings of states an HDA* worker (parallel/HdaStar.hpp) pruned by their
// refined bound without storing them (SearchSettings::eagerRefineGap), the most recent one per
// slot, so that a duplicate of one met soon after is pruned without decoding and refining it
// again. Exact: a hit compares the whole encoding, so it only ever prunes a state equal to one
// whose bound already reached the incumbent (which only falls since). A miss costs one
// refinement, as without the cache. Direct-mapped, fixed size, allocated on first use.
#pragma once
#include <algorithm>
#include <cstdint>
#include <vector>

#include "parallel/StateCodec.hpp"

namespace mrcr::hda {

class PrunedCache {
 public:
  bool contains(const std::uint64_t* words, std::uint32_t length, std::uint64_t hash) const {
    if (entries_.empty() || length > kMaxWords) return false;
    const Entry& e = entries_[slot(hash)];
    return e.hash == hash && StateCodec::equal(words, length, e.words, e.length);
  }
  void add(const std::uint64_t* words, std::uint32_t length, std::uint64_t hash) {
    if (length > kMaxWords) return;
    if (entries_.empty()) entries_.resize(std::size_t{1} << kBits);
    Entry& e = entries_[slot(hash)];
    e.hash = hash;
    e.length = length;
    std::copy(words, words + length, e.words);
  }
  // The slot of `hash` fetched ahead of contains(): the cache is as large as a core's L2, and the
  // slot's miss was most of the time a worker took to store a state.
  void prefetch(std::uint64_t hash) const {
    if (!entries_.empty()) __builtin_prefetch(&entries_[slot(hash)]);
  }
  std::size_t bytes() const { return entries_.size() * sizeof(Entry); }

 private:
  // 2^14 slots of 128 bytes: 2 MiB per worker, about a core's L2. Encodings of k = 2 states are
  // 5-9 words; longer ones (more robots, several exits) are not cached.
  static constexpr int kBits = 14;
  static constexpr std::uint32_t kMaxWords = 14;
  struct Entry {
    std::uint64_t hash = 0;
    std::uint32_t length = 0;  // 0: empty (no encoding is empty)
    std::uint64_t words[kMaxWords];
  };
  static std::size_t slot(std::uint64_t hash) { return static_cast<std::size_t>(hash >> (64 - kBits)); }
  std::vector<Entry> entries_;
};

}  // namespace mrcr::hda
