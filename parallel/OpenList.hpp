// OpenList: one HDA* worker's open states (parallel/HdaStar.hpp), best first. A 4-ary heap in
// remapped memory (parallel/PageBlock.hpp): half the levels of a binary heap, whose deep levels
// are cache misses once the list holds a million states, and the four children of a node share
// a cache line (64 bytes of 16-byte entries, the array aligned to pages).
// The order is a strict total order (f, then depth, then the unique id), so the states come out
// in the same order from any correct heap: which heap is used changes no search.
#pragma once
#include <cstdint>

#include "parallel/PageBlock.hpp"

namespace mrcr::hda {

struct OpenEntry {
  double f;
  std::uint16_t depth;    // decisions made: deeper first among equal f, to reach goals sooner
  std::uint16_t refined;  // f includes SearchHeuristic::refine
  std::uint32_t id;
};

// Whether `a` is expanded before `b`.
inline bool expandsBefore(const OpenEntry& a, const OpenEntry& b) {
  if (a.f != b.f) return a.f < b.f;
  if (a.depth != b.depth) return a.depth > b.depth;
  return a.id < b.id;
}

class OpenList {
 public:
  OpenList() {
    for (std::size_t i = 0; i < kPad; ++i) heap_.push_back({});
  }
  bool empty() const { return size() == 0; }
  std::size_t size() const { return heap_.size() - kPad; }
  std::size_t capacity() const { return heap_.capacity(); }
  const OpenEntry& top() const { return heap_.begin()[kPad]; }
  const OpenEntry* begin() const { return heap_.begin() + kPad; }
  const OpenEntry* end() const { return heap_.end(); }
  void clear() { heap_.resize(kPad); }

  void push(const OpenEntry& e) {
    heap_.push_back(e);
    OpenEntry* h = heap_.begin() + kPad;
    std::size_t i = size() - 1;
    while (i > 0) {
      const std::size_t parent = (i - 1) / kArity;
      if (!expandsBefore(e, h[parent])) break;
      h[i] = h[parent];
      i = parent;
    }
    h[i] = e;
  }
  OpenEntry pop() {
    const OpenEntry first = top();
    const OpenEntry last = heap_.back();
    heap_.pop_back();
    if (!empty()) siftDown(last);
    return first;
  }

 private:
  static constexpr std::size_t kArity = 4;
  // Entries before the root, so that the four children of a node, from index 4i + 1, start at a
  // multiple of 64 bytes (a mapped array starts at a page).
  static constexpr std::size_t kPad = 3;

  // Places `e` at the root's place and moves it down to where it belongs.
  void siftDown(const OpenEntry& e) {
    OpenEntry* h = heap_.begin() + kPad;
    const std::size_t n = size();
    std::size_t i = 0;
    for (;;) {
      const std::size_t first = kArity * i + 1;
      if (first >= n) break;
      std::size_t best = first;
      const std::size_t last = first + kArity < n ? first + kArity : n;
      for (std::size_t c = first + 1; c < last; ++c)
        if (expandsBefore(h[c], h[best])) best = c;
      if (!expandsBefore(h[best], e)) break;
      h[i] = h[best];
      i = best;
    }
    h[i] = e;
  }

  PodBuffer<OpenEntry> heap_;
};

}  // namespace mrcr::hda
