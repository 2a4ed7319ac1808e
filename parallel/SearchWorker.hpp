// SearchWorker: what one HDA* worker (parallel/HdaStar.hpp) owns: the states whose hash maps to
// it (its StateTable), its open list, its outgoing batches and its mailbox (parallel/Mailbox.hpp),
// and its counters. Only its own thread touches it, but for the mailbox (under its mutex).
#pragma once
#include <time.h>  // NOLINT(modernize-deprecated-headers): POSIX clock_gettime, not in <ctime>

#include <atomic>
#include <cstdint>
#include <vector>

#include "engine/timing/DecisionState.hpp"
#include "parallel/HdaStar.hpp"
#include "parallel/Mailbox.hpp"
#include "parallel/OpenList.hpp"
#include "parallel/PageBlock.hpp"
#include "parallel/PrunedCache.hpp"
#include "parallel/StateTable.hpp"

namespace mrcr::hda {

// A reference to a node in some worker's table: worker in the high 32 bits, node in the low.
inline std::uint64_t nodeRef(int worker, std::uint32_t id) { return (std::uint64_t(worker) << 32) | id; }

// The worker that owns a state: picked by which objects are still unassigned, leaving out
// those whose index is 3 mod 4 (Jinnai and Fukunaga's abstract Zobrist hashing: the hash of an
// abstraction of the state). Equal states have equal objects left, so duplicates still meet;
// states with the same objects left, which plan the same trips among the same obstacles, meet
// in one worker and share its thread's memos (the motion-cost cache's, TimingModel's,
// PartitionBound's); and a decision that takes an object left out keeps its child with its
// parent's owner, so five children in eight stay with the worker that made them instead of
// one in two (each one sent costs a copy into a batch and cache misses on the other core).
// Leaving out one object in two kept three in four but split scattered-n22-s2's expansions
// 53:47 between two workers; one in four splits them 50:50.
inline int ownerOf(const std::uint64_t* words, int setWords, std::size_t workers) {
  if (workers == 1) return 0;
  std::uint64_t h = 0x9E3779B97F4A7C15ULL;
  for (int i = 0; i < setWords; ++i) h = (h ^ (words[i] & 0x7777777777777777ULL)) * 0xBF58476D1CE4E5B9ULL;
  h ^= h >> 31;
  h *= 0x94D049BB133111EBULL;
  return static_cast<int>(((h >> 32) * workers) >> 32);
}

// Aligned to cache lines: another thread writes this worker's mailbox, and its own counters
// and buffers are written at every step; neither should share a line with the other's.
struct alignas(64) Worker {
  StateTable table;
  OpenList open;
  std::vector<Batch> out;  // per destination worker
  std::vector<std::size_t> outStates;
  Batch kids;               // this worker's own children of the state it expands, until they are stored
  DecisionState scratch;    // a state decoded to be refined when stored (SearchSettings::eagerRefineGap)
  PrunedCache prunedCache;  // states pruned then, not stored
  BatchPool pool;
  Mailbox box;
  // Set while the worker is idle, so that another with open states to spare donates some
  // (HdaSearch.cpp, donate()); a line of its own: the others read it every few steps.
  alignas(64) std::atomic<bool> hungry{false};
  Batch donated;  // donated records to expand, from donatedAt on
  std::size_t donatedAt = 0;
  alignas(64) std::size_t reportedBytes = 0;
  double cpu = 0;  // CPU seconds of the thread that ran this worker (warm-up not included)
  std::uint64_t expanded = 0, generated = 0, duplicates = 0, pruned = 0, batches = 0, refined = 0;
  std::uint64_t donations = 0;  // open states this worker handed to idle ones
};

// Adds a worker's counters to the search's.
inline void addCounters(const Worker& w, SearchOutcome& out) {
  out.expanded += w.expanded;
  out.generated += w.generated;
  out.duplicates += w.duplicates;
  out.pruned += w.pruned;
  out.batches += w.batches;
  out.refined += w.refined;
  out.donated += w.donations;
  out.stored += w.table.size();
  out.expandedPerThread.push_back(w.expanded);
  out.cpuPerThread.push_back(w.cpu);
}

inline double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace mrcr::hda
