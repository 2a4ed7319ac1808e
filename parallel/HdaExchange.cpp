// HdaSearch (see HdaSearch.hpp): how states move between the workers: batches of records to each
// owner (parallel/Mailbox.hpp), storing a state in its owner's table (with the eager refinement
// of SearchSettings::eagerRefineGap), and the count of the bytes the workers hold.
#include <algorithm>

#include "parallel/HdaSearch.hpp"

namespace mrcr::hda {

std::size_t Search::bytesOf(const Worker& w) const {
  std::size_t b = w.table.bytes() + w.open.capacity() * sizeof(OpenEntry) + w.pool.bytes() + w.prunedCache.bytes() +
                  w.kids.capacity() * sizeof(std::uint64_t);
  for (const auto& o : w.out) b += o.capacity() * sizeof(std::uint64_t);
  return b;
}

void Search::reportBytes(Worker& w) {
  const std::size_t now = bytesOf(w);
  if (now == w.reportedBytes) return;  // no write to the shared counters (their line is shared)
  const std::size_t total = bytes_.fetch_add(now - w.reportedBytes) + (now - w.reportedBytes);
  w.reportedBytes = now;
  std::size_t peak = peakBytes_.load(std::memory_order_relaxed);
  while (total > peak && !peakBytes_.compare_exchange_weak(peak, total)) {}
}

// Stores a state this worker owns, unless it is a duplicate, pruned, or over the budget.
void Search::receive(Worker& w, const std::uint64_t* words, std::uint32_t length, double f, std::uint64_t parent,
                     std::uint64_t hash, int action) {
  if (f >= incumbent_.load(std::memory_order_relaxed)) {
    ++w.pruned;
    return;
  }
  const std::size_t extra =
      w.table.insertGrowthBytes(length) +
      (w.open.size() == w.open.capacity() ? std::max<std::size_t>(w.open.capacity(), 256) * sizeof(OpenEntry) : 0);
  if (extra > 0 && !term_.memoryAllows(bytes_.load() + extra)) {
    stop(SearchOutcome::End::OutOfMemory);
    // The state is lost; remember its f so that the reported bound stays a bound.
    lostBound(f);
    return;
  }
  std::uint16_t refined = 0;
  if (heuristic_.refine && incumbent_.load(std::memory_order_relaxed) <= eagerBelow_) {
    // SearchSettings::eagerRefineGap: the refined bound now, so that a state it prunes never
    // enters the open list. Nor the table: it can be part of no plan better than the incumbent,
    // which only falls, so a duplicate of it met later is pruned again by the same bound (one
    // more refinement, unless the worker's PrunedCache still holds it) instead of being found
    // there. On scattered-n23-s1 the table then holds 1.33 M states instead of 3.12 M (115 MB
    // instead of 287 MB, pages the kernel no longer zeroes), for 1 % more refinements.
    if (w.table.contains(words, length, hash)) {
      ++w.duplicates;
      return;
    }
    if (w.prunedCache.contains(words, length, hash)) {
      ++w.pruned;
      return;
    }
    ++w.refined;
    codec_.decode(words, w.scratch);
    f = heuristic_.refine(w.scratch, f);
    refined = 1;
    if (f >= incumbent_.load(std::memory_order_relaxed)) {
      ++w.pruned;
      w.prunedCache.add(words, length, hash);
      return;
    }
  }
  const std::uint32_t id = w.table.insert(words, length, hash, parent, action);
  if (id == StateTable::kPresent) {
    ++w.duplicates;
    return;
  }
  const int depth = codec_.objects() - codec_.unassignedCount(words);
  pushOpen(w, {f, static_cast<std::uint16_t>(depth), refined, id});
  if (extra > 0) reportBytes(w);
}

void Search::lostBound(double f) {
  std::lock_guard lock(goalMutex_);
  lost_ = std::min(lost_, f);
}

void Search::flush(int me, int to) {
  Worker& w = workers_[me];
  if (w.out[to].empty()) return;
  busy_.fetch_add(1);  // the batch is in flight from now until its owner has stored it
  Worker& dest = workers_[to];
  {
    std::lock_guard lock(dest.box.mutex);
    dest.box.batches.push_back(std::move(w.out[to]));
    dest.box.waiting.store(dest.box.batches.size(), std::memory_order_release);
  }
  dest.box.wake.notify_one();
  w.out[to] = w.pool.take();
  w.outStates[to] = 0;
  ++w.batches;
}

// Load balance: the expansions a search needs are spread over the workers by the owners' hash,
// and once one worker has none left below the incumbent it idles while another still has many
// (scattered-n24-s2: 47.8 % and 52.2 % of the expansions, the first worker idle a twentieth of
// the search). Any worker may expand a stored state (its children still go to their owners, its
// node stays in its owner's table), so a busy worker hands its best open states to an idle one.
void Search::donate(int me) {
  constexpr std::size_t kDonate = 64;
  Worker& w = workers_[me];
  for (int to = 0; to < static_cast<int>(workers_.size()); ++to) {
    if (to == me || !workers_[to].hungry.load(std::memory_order_relaxed)) continue;
    if (w.open.size() < 4 * kDonate) return;
    workers_[to].hungry.store(false, std::memory_order_relaxed);
    flush(me, to);  // what this worker already had for it goes first
    for (std::size_t n = 0; n < kDonate && w.open.top().f < incumbent_.load(std::memory_order_relaxed); ++n) {
      const OpenEntry e = w.open.pop();
      appendRecord(w.out[to], w.table.words(e.id), w.table.node(e.id).length(), e.refined ? kDonatedRefined : kDonated,
                   e.f, nodeRef(me, e.id), 0);
      ++w.donations;
    }
    flush(me, to);
  }
}

void Search::flushAll(int me) {
  for (int to = 0; to < static_cast<int>(workers_.size()); ++to) flush(me, to);
}

// Stores every batch in the mailbox; returns whether there was any.
bool Search::drain(Worker& w) {
  thread_local std::vector<Batch> taken;  // the worker's thread's, so its capacity is reused
  {
    // A look before the lock: taking the mutex at every step moved its line between the cores
    // at every step; the count is written once per batch. A batch missed here (sent since) is
    // taken at the next step.
    if (w.box.waiting.load(std::memory_order_acquire) == 0) return false;
    std::lock_guard lock(w.box.mutex);
    if (w.box.batches.empty()) return false;
    taken.swap(w.box.batches);
    w.box.waiting.store(0, std::memory_order_relaxed);
  }
  // The index lines a record's store looks up, fetched kLead records ahead: the owner's table
  // index is far larger than the caches, so each lookup of a received state missed to memory.
  // Fetching a whole batch's lines first (as before) lost most of them again to the refinements
  // in between (scattered-n24-s1 on two threads: 40 % of the time storing states was that load).
  constexpr int kLead = 8;
  forEachRecordAhead(
      taken, kLead,
      [&w](const Record& r) {
        w.table.prefetch(r.hash);
        w.prunedCache.prefetch(r.hash);
      },
      [&](const Record& r) {
        if (r.action == kDonated || r.action == kDonatedRefined)
          appendRecord(w.donated, r.words, r.length, r.action, r.f, r.parent, r.hash);
        else
          receive(w, r.words, r.length, r.f, r.parent, r.hash, r.action);
      });
  busy_.fetch_sub(static_cast<std::int64_t>(taken.size()));
  for (auto& batch : taken) w.pool.give(std::move(batch));
  taken.clear();
  return true;
}

}  // namespace mrcr::hda
