// SearchWorker: what one HDA* worker (parallel/HdaStar.hpp) owns: the states whose hash maps to
// it (its StateTable), its open list, its outgoing batches and its mailbox (parallel/Mailbox.hpp),
// and its counters. Only its own thread touches it, but for the mailbox (under its mutex).
#pragma once
#include <time.h>  // NOLINT(modernize-deprecated-headers): POSIX clock_gettime, not in <ctime>

#include <cstdint>
#include <vector>

#include "parallel/HdaStar.hpp"
#include "parallel/Mailbox.hpp"
#include "parallel/OpenList.hpp"
#include "parallel/PageBlock.hpp"
#include "parallel/StateTable.hpp"

namespace mrcr::hda {

// A reference to a node in some worker's table: worker in the high 32 bits, node in the low.
inline std::uint64_t nodeRef(int worker, std::uint32_t id) { return (std::uint64_t(worker) << 32) | id; }

// Aligned to cache lines: another thread writes this worker's mailbox, and its own counters
// and buffers are written at every step; neither should share a line with the other's.
struct alignas(64) Worker {
  StateTable table;
  OpenList open;
  std::vector<Batch> out;  // per destination worker
  std::vector<std::size_t> outStates;
  Batch kids;  // this worker's own children of the state it expands, until they are stored
  BatchPool pool;
  Mailbox box;
  std::size_t reportedBytes = 0;
  double cpu = 0;  // CPU seconds of the thread that ran this worker (warm-up not included)
  std::uint64_t expanded = 0, generated = 0, duplicates = 0, pruned = 0, batches = 0, refined = 0;
};

// Adds a worker's counters to the search's.
inline void addCounters(const Worker& w, SearchOutcome& out) {
  out.expanded += w.expanded;
  out.generated += w.generated;
  out.duplicates += w.duplicates;
  out.pruned += w.pruned;
  out.batches += w.batches;
  out.refined += w.refined;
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
