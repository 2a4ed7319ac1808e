// StateCodec: the compact, canonical encoding of a DecisionState (engine/timing/DecisionState.hpp)
// that A* stores and compares for duplicate detection.
// Robots are identical (MODEL.md "Instance": k identical discs), so two states whose release
// times are permutations of each other have the same futures: the encoding sorts the release
// times, which removes the k! robot symmetry. No permutation has to be kept for plan recovery:
// the timing model never looks at a robot's index, so replaying the recorded objects with
// DecisionState::nextRobot() on the real states gives the same trips to the last bit.
// Layout (64-bit words; doubles as their bit patterns, so equality is exact):
//   [unassigned: ceil(n/64) words][release: k words, ascending]
//   [lanes: 16-bit fields, four per word: #pending, #drops | explicit-makespan flag << 14 |
//    explicit-ends flag << 15, then the pending objects][makespan, only with its flag]
//   [pending lifts][drop starts][drop ends, only with their flag]
// With several exits (MODEL.md "A trip": a robot's future depends on the exit it is at too) the
// robots are sorted by (release, exit), and the lanes go on with each robot's exit in that order
// and each drop's exit; one-exit encodings are exactly as before.
// Compact because A*'s memory is its states: an object index takes 16 bits, not a word, and a
// drop's end is not stored when it is start + drop time (every drop the timing model books;
// recomputing it gives the same bits), which made a typical state about a third smaller. Nor is
// the makespan when it is the latest release (a robot's release is its last drop's end, unless
// it idled: with lookahead on always), a word of the seven of a typical state.
#pragma once
#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>
#include <vector>

#include "engine/timing/DecisionState.hpp"

namespace mrcr {

class StateCodec {
 public:
  // `dropTime`: the instance's drop duration (Robot::drop_time), so that drop ends equal to
  // start + dropTime need not be stored; NaN (the default) stores every end.
  StateCodec(int robots, int objects, double dropTime = std::numeric_limits<double>::quiet_NaN(), int exits = 1)
      : robots_(robots), objects_(objects), setWords_((objects + 63) / 64), dropTime_(dropTime), exits_(exits) {}

  int robots() const { return robots_; }
  int objects() const { return objects_; }
  int setWords() const { return setWords_; }  // the leading words: the unassigned objects

  // Appends the canonical encoding of `s` to `out`; returns the number of words written.
  std::size_t encode(const DecisionState& s, std::vector<std::uint64_t>& out) const {
    const std::size_t start = out.size();
    for (int w = 0; w < setWords_; ++w) out.push_back(s.unassigned.word(w));
    const std::size_t releaseAt = out.size();
    // Releases are non-negative doubles, whose bit patterns order like their values.
    thread_local std::vector<std::pair<std::uint64_t, int>> robots;
    if (exits_ > 1) {
      robots.clear();
      for (int r = 0; r < robots_; ++r) robots.emplace_back(std::bit_cast<std::uint64_t>(s.release[r]), s.exitOf(r));
      std::sort(robots.begin(), robots.end());
      for (const auto& [release, exit] : robots) out.push_back(release);
    } else {
      for (double r : s.release) out.push_back(std::bit_cast<std::uint64_t>(r));
      std::sort(out.begin() + static_cast<std::ptrdiff_t>(releaseAt), out.end());
    }
    // The latest release, read back from the words just written (the same bits as decode's).
    std::uint64_t latest = 0;
    for (int r = 0; r < robots_; ++r) latest = std::max(latest, out[releaseAt + static_cast<std::size_t>(r)]);
    const bool explicitMakespan = std::bit_cast<std::uint64_t>(s.makespan) != latest;
    bool explicitEnds = false;
    for (const auto& d : s.drops) explicitEnds = explicitEnds || !(d.end == d.start + dropTime_);
    const std::size_t lanesAt = out.size();
    out.resize(lanesAt + laneWords(s.pending.size(), s.drops.size()), 0);
    auto lane = [&](std::size_t i, std::uint64_t v) { out[lanesAt + i / 4] |= v << (16 * (i % 4)); };
    lane(0, s.pending.size());
    lane(1, s.drops.size() | (std::uint64_t{explicitMakespan} << 14) | (std::uint64_t{explicitEnds} << 15));
    for (std::size_t i = 0; i < s.pending.size(); ++i) lane(2 + i, static_cast<std::uint64_t>(s.pending[i].object));
    if (exits_ > 1) {
      std::size_t i = 2 + s.pending.size();
      for (const auto& [release, exit] : robots) lane(i++, static_cast<std::uint64_t>(exit));
      for (const auto& d : s.drops) lane(i++, static_cast<std::uint64_t>(d.exit));
    }
    if (explicitMakespan) out.push_back(std::bit_cast<std::uint64_t>(s.makespan));
    for (const auto& p : s.pending) out.push_back(std::bit_cast<std::uint64_t>(p.lift));
    for (const auto& d : s.drops) out.push_back(std::bit_cast<std::uint64_t>(d.start));
    if (explicitEnds)
      for (const auto& d : s.drops) out.push_back(std::bit_cast<std::uint64_t>(d.end));
    return out.size() - start;
  }

  // Rebuilds the (canonical) state from its encoding into `s`, reusing its buffers.
  void decode(const std::uint64_t* words, DecisionState& s) const {
    s.unassigned = ObjectSet{};
    for (int w = 0; w < setWords_; ++w) s.unassigned.setWord(w, *words++);
    s.release.resize(robots_);
    std::uint64_t latest = 0;
    for (int r = 0; r < robots_; ++r) {
      latest = std::max(latest, *words);
      s.release[r] = std::bit_cast<double>(*words++);
    }
    const std::uint64_t* lanes = words;
    auto lane = [lanes](std::size_t i) { return (lanes[i / 4] >> (16 * (i % 4))) & 0xFFFFu; };
    const std::uint64_t drops = lane(1);
    const bool explicitEnds = (drops >> 15) != 0;
    const bool explicitMakespan = ((drops >> 14) & 1u) != 0;
    s.pending.resize(lane(0));
    s.drops.resize(drops & 0x3FFFu);
    for (std::size_t i = 0; i < s.pending.size(); ++i) s.pending[i].object = static_cast<int>(lane(2 + i));
    if (exits_ > 1) {
      std::size_t i = 2 + s.pending.size();
      s.at_exit.resize(robots_);
      for (int r = 0; r < robots_; ++r) s.at_exit[r] = static_cast<int>(lane(i++));
      for (auto& d : s.drops) d.exit = static_cast<int>(lane(i++));
    } else {
      s.at_exit.clear();
    }
    words += laneWords(s.pending.size(), s.drops.size());
    s.makespan = std::bit_cast<double>(explicitMakespan ? *words++ : latest);
    for (auto& p : s.pending) p.lift = std::bit_cast<double>(*words++);
    for (auto& d : s.drops) d.start = std::bit_cast<double>(*words++);
    for (auto& d : s.drops) d.end = explicitEnds ? std::bit_cast<double>(*words++) : d.start + dropTime_;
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

  // A word loop, not memcmp: encodings are a handful of words, and the library call (its size
  // dispatch) cost more than the comparison on every duplicate lookup.
  static bool equal(const std::uint64_t* a, std::size_t la, const std::uint64_t* b, std::size_t lb) {
    if (la != lb) return false;
    std::uint64_t diff = 0;
    for (std::size_t i = 0; i < la; ++i) diff |= a[i] ^ b[i];
    return diff == 0;
  }

 private:
  int robots_;
  int objects_;
  int setWords_;
  double dropTime_;
  int exits_;

  // Words of 16-bit lanes for the two counts and `pending` objects (and, with several exits, the
  // robots' and the drops' exits).
  std::size_t laneWords(std::size_t pending, std::size_t drops) const {
    const std::size_t exitLanes = exits_ > 1 ? static_cast<std::size_t>(robots_) + drops : 0;
    return (2 + pending + exitLanes + 3) / 4;
  }
};

}  // namespace mrcr
