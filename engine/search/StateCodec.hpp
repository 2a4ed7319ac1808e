// StateCodec: the compact, canonical encoding of a DecisionState (engine/timing/DecisionState.hpp)
// that A* stores and compares for duplicate detection.
// Robots are identical (MODEL.md "Instance": k identical discs), so two states whose release
// times are permutations of each other have the same futures: the encoding sorts the release
// times, which removes the k! robot symmetry. No permutation has to be kept for plan recovery:
// the timing model never looks at a robot's index, so replaying the recorded objects with
// DecisionState::nextRobot() on the real states gives the same trips to the last bit.
// Layout (64-bit words; doubles as their bit patterns, so equality is exact):
//   [unassigned: ceil(n/64) words][release: k words, ascending][makespan]
//   [#pending | #drops << 32][pending: object, lift]...[drops: start, end]...
#pragma once
#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <vector>

#include "engine/timing/DecisionState.hpp"

namespace mrcr {

class StateCodec {
 public:
  StateCodec(int robots, int objects) : robots_(robots), objects_(objects), setWords_((objects + 63) / 64) {}

  int robots() const { return robots_; }
  int objects() const { return objects_; }

  // Appends the canonical encoding of `s` to `out`; returns the number of words written.
  std::size_t encode(const DecisionState& s, std::vector<std::uint64_t>& out) const {
    const std::size_t start = out.size();
    for (int w = 0; w < setWords_; ++w) out.push_back(s.unassigned.word(w));
    const std::size_t releaseAt = out.size();
    for (double r : s.release) out.push_back(std::bit_cast<std::uint64_t>(r));
    // Releases are non-negative doubles, whose bit patterns order like their values.
    std::sort(out.begin() + static_cast<std::ptrdiff_t>(releaseAt), out.end());
    out.push_back(std::bit_cast<std::uint64_t>(s.makespan));
    out.push_back(s.pending.size() | (std::uint64_t{s.drops.size()} << 32));
    for (const auto& p : s.pending) {
      out.push_back(static_cast<std::uint64_t>(p.object));
      out.push_back(std::bit_cast<std::uint64_t>(p.lift));
    }
    for (const auto& d : s.drops) {
      out.push_back(std::bit_cast<std::uint64_t>(d.start));
      out.push_back(std::bit_cast<std::uint64_t>(d.end));
    }
    return out.size() - start;
  }

  // Rebuilds the (canonical) state from its encoding into `s`, reusing its buffers.
  void decode(const std::uint64_t* words, DecisionState& s) const {
    s.unassigned = ObjectSet{};
    for (int w = 0; w < setWords_; ++w) s.unassigned.setWord(w, *words++);
    s.release.resize(robots_);
    for (int r = 0; r < robots_; ++r) s.release[r] = std::bit_cast<double>(*words++);
    s.makespan = std::bit_cast<double>(*words++);
    const std::uint64_t counts = *words++;
    s.pending.resize(counts & 0xFFFFFFFFu);
    s.drops.resize(counts >> 32);
    for (auto& p : s.pending) {
      p.object = static_cast<int>(*words++);
      p.lift = std::bit_cast<double>(*words++);
    }
    for (auto& d : s.drops) {
      d.start = std::bit_cast<double>(*words++);
      d.end = std::bit_cast<double>(*words++);
    }
  }

  // Cheap facts read straight from an encoding (open-list tie-breaking).
  int unassignedCount(const std::uint64_t* words) const {
    int c = 0;
    for (int w = 0; w < setWords_; ++w) c += std::popcount(words[w]);
    return c;
  }
  double releaseSum(const std::uint64_t* words) const {
    double sum = 0;
    for (int r = 0; r < robots_; ++r) sum += std::bit_cast<double>(words[setWords_ + r]);
    return sum;
  }

  // A 64-bit hash of an encoding (splitmix64's finaliser over a multiplicative combine): its
  // high bits pick the owning thread in HDA*, its low bits the slot in that thread's table.
  static std::uint64_t hash(const std::uint64_t* words, std::size_t length) {
    std::uint64_t h = 0x9E3779B97F4A7C15ULL ^ length;
    for (std::size_t i = 0; i < length; ++i) h = (h ^ words[i]) * 0xBF58476D1CE4E5B9ULL + (h >> 29);
    h ^= h >> 30;
    h *= 0xBF58476D1CE4E5B9ULL;
    h ^= h >> 27;
    h *= 0x94D049BB133111EBULL;
    return h ^ (h >> 31);
  }

  static bool equal(const std::uint64_t* a, std::size_t la, const std::uint64_t* b, std::size_t lb) {
    return la == lb && std::memcmp(a, b, la * sizeof(std::uint64_t)) == 0;
  }

 private:
  int robots_;
  int objects_;
  int setWords_;
};

}  // namespace mrcr
