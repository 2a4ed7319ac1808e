// HdaStar (see HdaStar.hpp): workers, mailboxes and the termination rule.
#include "parallel/HdaStar.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

#include "parallel/SearchWorker.hpp"

namespace mrcr {
namespace {

using hda::expandsBefore;
using hda::nodeRef;
using hda::OpenEntry;
using hda::threadCpuSeconds;
using hda::Worker;

struct Goal {
  double makespan = std::numeric_limits<double>::infinity();
  std::uint64_t parent = StateTable::kNoParent;
  int action = 0;
};

class Search {
 public:
  Search(const DecisionSuccessors& successors, const StateCodec& codec, const SearchHeuristic& heuristic,
         const SearchSettings& settings, const Termination& termination)
      : successors_(successors),
        codec_(codec),
        heuristic_(heuristic),
        settings_(settings),
        term_(termination),
        workers_(settings.threads),
        incumbent_(settings.incumbent),
        busy_(settings.threads) {
    for (auto& w : workers_) {
      // Room for a full batch of typical states (a few words each), so that filling one rarely
      // reallocates.
      w.pool.setReserve(settings.batchStates * (kRecordHeader + 12));
      for (std::size_t i = 0; i < workers_.size(); ++i) w.out.push_back(workers_.size() > 1 ? w.pool.take() : Batch{});
      w.outStates.assign(workers_.size(), 0);
    }
  }

  SearchOutcome run(const DecisionState& root) {
    const auto start = std::chrono::steady_clock::now();
    SearchOutcome out;
    out.rootBound = heuristic_.estimate(root);
    if (heuristic_.refine) out.rootBound = heuristic_.refine(root, out.rootBound);
    eagerBelow_ = out.rootBound * (1 + settings_.eagerRefineGap);
    std::vector<std::uint64_t> enc;
    const auto len = static_cast<std::uint32_t>(codec_.encode(root, enc));
    const std::uint64_t h = StateCodec::hash(enc.data(), len);
    if (out.rootBound < incumbent_.load()) {
      Worker& w = workers_[owner(enc.data())];
      const std::uint32_t id = w.table.insert(enc.data(), len, h, StateTable::kNoParent, 0);
      pushOpen(w, {out.rootBound, 0, 1, id});
    }
    if (workers_.size() == 1) {
      work(0);
    } else if (warmUp()) {
      std::vector<std::thread> threads;
      for (std::size_t i = 0; i < workers_.size(); ++i)
        threads.emplace_back([this, i] {
          const double cpu0 = threadCpuSeconds();
          work(int(i));
          workers_[i].cpu = threadCpuSeconds() - cpu0;
        });
      for (auto& t : threads) t.join();
    }
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out.end = end_.load() < 0 ? SearchOutcome::End::Exhausted : static_cast<SearchOutcome::End>(end_.load());
    for (const auto& w : workers_) hda::addCounters(w, out);
    out.peakBytes = peakBytes_.load();
    if (out.end != SearchOutcome::End::Exhausted) out.openBound = unexploredBound();
    if (goal_.parent != StateTable::kNoParent) {
      out.best = goal_.makespan;
      out.actions = recover(goal_);
    }
    return out;
  }

 private:
  // The worker that owns a state (hda::ownerOf says how it is picked).
  int owner(const std::uint64_t* words) const { return hda::ownerOf(words, codec_.setWords(), workers_.size()); }

  void pushOpen(Worker& w, OpenEntry e) { w.open.push(e); }

  std::size_t bytesOf(const Worker& w) const {
    std::size_t b = w.table.bytes() + w.open.capacity() * sizeof(OpenEntry) + w.pool.bytes() + w.prunedCache.bytes() +
                    w.kids.capacity() * sizeof(std::uint64_t);
    for (const auto& o : w.out) b += o.capacity() * sizeof(std::uint64_t);
    return b;
  }
  void reportBytes(Worker& w) {
    const std::size_t now = bytesOf(w);
    if (now == w.reportedBytes) return;  // no write to the shared counters (their line is shared)
    const std::size_t total = bytes_.fetch_add(now - w.reportedBytes) + (now - w.reportedBytes);
    w.reportedBytes = now;
    std::size_t peak = peakBytes_.load(std::memory_order_relaxed);
    while (total > peak && !peakBytes_.compare_exchange_weak(peak, total)) {}
  }

  void stop(SearchOutcome::End why) {
    int expected = -1;
    end_.compare_exchange_strong(expected, static_cast<int>(why));
    stop_.store(true);
    for (auto& w : workers_) w.box.wake.notify_all();
  }

  // Stores a state this worker owns, unless it is a duplicate, pruned, or over the budget.
  void receive(Worker& w, const std::uint64_t* words, std::uint32_t length, double f, std::uint64_t parent,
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
      // more refinement) instead of being found there. On scattered-n23-s1 the table then holds
      // 1.33 M states instead of 3.12 M (115 MB instead of 287 MB, pages the kernel no longer
      // zeroes), for 36 % more refinements, and the search takes 5-10 % less time.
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

  void lostBound(double f) {
    std::lock_guard lock(goalMutex_);
    lost_ = std::min(lost_, f);
  }

  void flush(int me, int to) {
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
  void flushAll(int me) {
    for (int to = 0; to < static_cast<int>(workers_.size()); ++to) flush(me, to);
  }

  // Stores every batch in the mailbox; returns whether there was any.
  bool drain(Worker& w) {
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
    for (const auto& batch : taken) {
      // The index lines of the whole batch first, so that their cache misses overlap.
      forEachRecord(batch, [&w](const std::uint64_t*, std::uint32_t, double, std::uint64_t, std::uint64_t hash, int) {
        w.table.prefetch(hash);
      });
      forEachRecord(batch, [&](const std::uint64_t* words, std::uint32_t length, double f, std::uint64_t parent,
                               std::uint64_t hash, int action) { receive(w, words, length, f, parent, hash, action); });
    }
    busy_.fetch_sub(static_cast<std::int64_t>(taken.size()));
    for (auto& batch : taken) w.pool.give(std::move(batch));
    taken.clear();
    return true;
  }

  void recordGoal(std::uint64_t parent, int action, double makespan) {
    std::lock_guard lock(goalMutex_);
    if (makespan >= goal_.makespan || makespan >= incumbent_.load()) return;
    goal_ = {makespan, parent, action};
    lowerIncumbent(makespan);
  }
  // The incumbent only falls (a goal and SearchSettings::sharedIncumbent may lower it at once).
  void lowerIncumbent(double makespan) {
    double now = incumbent_.load();
    while (makespan < now && !incumbent_.compare_exchange_weak(now, makespan)) {}
  }
  bool overBudget(const Worker& w) const {
    return settings_.expansionBudget > 0 && w.expanded >= settings_.expansionBudget;
  }
  void pullSharedIncumbent() {
    if (settings_.sharedIncumbent) lowerIncumbent(settings_.sharedIncumbent->load(std::memory_order_relaxed));
  }

  // Expands the decoded state `s` of entry `e`.
  void expand(int me, const OpenEntry& e, const DecisionState& s, DecisionState& child,
              std::vector<std::uint64_t>& enc) {
    Worker& w = workers_[me];
    ++w.expanded;
    const std::uint64_t parent = nodeRef(me, e.id);
    successors_.expand(s, child, [&](int action, const DecisionState& c) {
      ++w.generated;
      if (c.done()) {
        if (c.makespan < incumbent_.load()) recordGoal(parent, action, c.makespan);
        return;
      }
      const double f = std::max(e.f, heuristic_.estimate(c));
      if (f >= incumbent_.load(std::memory_order_relaxed)) {
        ++w.pruned;
        return;
      }
      enc.clear();
      const auto length = static_cast<std::uint32_t>(codec_.encode(c, enc));
      const std::uint64_t h = StateCodec::hash(enc.data(), length);
      const int to = owner(enc.data());
      if (to == me || serialPhase_) {  // alone, a worker may store into any table
        // Stored after the expansion: the table's index line is fetched meanwhile (the lookups
        // were cache misses, a tenth of the time per expansion), and a goal found among the
        // siblings prunes the others before they take room.
        workers_[to].table.prefetch(h);
        appendRecord(w.kids, enc.data(), length, action, f, parent, h);
        return;
      }
      appendRecord(w.out[to], enc.data(), length, action, f, parent, h);
      if (++w.outStates[to] >= settings_.batchStates) flush(me, to);
    });
    forEachRecord(w.kids, [&](const std::uint64_t* words, std::uint32_t length, double f, std::uint64_t from,
                              std::uint64_t hash, int action) {
      receive(workers_[serialPhase_ ? owner(words) : me], words, length, f, from, hash, action);
    });
    w.kids.clear();
  }

  // Serial A* over the workers' tables until settings_.warmupExpansions states are expanded:
  // each step expands the best open state of any worker, as that worker, and stores children
  // straight into their owners' tables. Easy instances end here without starting a thread (whose
  // start and hand-offs would cost more than the search), and the threads then start with full
  // open lists. Returns whether the search goes on in parallel.
  bool warmUp() {
    serialPhase_ = true;
    DecisionState s, child;
    std::vector<std::uint64_t> enc;
    for (std::uint64_t done = 0; done < settings_.warmupExpansions; ++done) {
      int best = -1;
      for (int i = 0; i < static_cast<int>(workers_.size()); ++i) {
        const auto& open = workers_[i].open;
        if (!open.empty() && (best < 0 || expandsBefore(open.top(), workers_[best].open.top()))) best = i;
      }
      if (best < 0 || !(workers_[best].open.top().f < incumbent_.load())) {
        stop(SearchOutcome::End::Exhausted);
        break;
      }
      step(best, s, child, enc);
      if (done % 16 == 15) {
        pullSharedIncumbent();
        if (term_.expired()) stop(SearchOutcome::End::Timeout);
        if (overBudget(workers_[best])) stop(SearchOutcome::End::Budget);
      }
      if (stop_.load()) break;
    }
    serialPhase_ = false;
    for (auto& w : workers_) reportBytes(w);
    return !stop_.load();
  }

  // Takes worker `me`'s best open state and refines or expands it.
  void step(int me, DecisionState& s, DecisionState& child, std::vector<std::uint64_t>& enc) {
    Worker& w = workers_[me];
    // The state's words are a cache miss (its node was prefetched by the step before): fetch
    // them while the heap sifts, which misses too. The arena moves only on insert, not here.
    OpenEntry e = w.open.pop();
    const std::uint64_t* words = w.table.words(e.id);
    __builtin_prefetch(words);
    if (!w.open.empty()) w.table.prefetchNode(w.open.top().id);
    codec_.decode(words, s);
    if (!e.refined && heuristic_.refine) {
      // Lazy evaluation: the expensive bound once per state, when it is about to be expanded.
      ++w.refined;
      const double f = heuristic_.refine(s, e.f);
      e.refined = 1;
      if (f > e.f) {
        e.f = f;
        if (f >= incumbent_.load(std::memory_order_relaxed)) {
          ++w.pruned;
        } else {
          w.open.push(e);
        }
        return;
      }
    }
    expand(me, e, s, child, enc);
  }

  void work(int me) {
    Worker& w = workers_[me];
    DecisionState s, child;
    std::vector<std::uint64_t> enc;
    std::uint64_t sinceCheck = 0;
    while (!stop_.load(std::memory_order_relaxed)) {
      drain(w);
      if (!w.open.empty() && w.open.top().f < incumbent_.load(std::memory_order_relaxed)) {
        step(me, s, child, enc);
        if (++sinceCheck >= 16) {  // refinements count: one can cost as much as an expansion
          sinceCheck = 0;
          flushAll(me);  // keep the others fed even while this worker has work of its own
          reportBytes(w);
          pullSharedIncumbent();
          if (term_.expired()) stop(SearchOutcome::End::Timeout);
          if (overBudget(w)) stop(SearchOutcome::End::Budget);
        }
        continue;
      }
      // Nothing here can beat the incumbent (which only falls): drop it, hand off, go idle.
      w.open.clear();
      flushAll(me);
      if (awaitBatch(w)) continue;
      reportBytes(w);
      busy_.fetch_sub(1);
      for (;;) {
        if (busy_.load() == 0) {  // every worker idle and no batch in flight: done, for good
          stop(SearchOutcome::End::Exhausted);
          return;
        }
        if (stop_.load()) return;
        if (term_.expired()) {
          stop(SearchOutcome::End::Timeout);
          return;
        }
        std::unique_lock lock(w.box.mutex);
        if (!w.box.batches.empty()) {
          busy_.fetch_add(1);  // busy again before the batches stop counting as in flight
          break;
        }
        w.box.wake.wait_for(lock, std::chrono::milliseconds(1));
      }
    }
  }

  // Watches the mailbox for up to kSpin before the worker goes idle; returns whether a batch came.
  // With a near-optimal incumbent a worker's open list runs dry thousands of times a second (its
  // states pruned as they are stored), and going idle costs a futex wait and the sender's wake-up
  // (scattered-n23-s1: 18,000 times in 3.9 s). Still busy meanwhile: the search cannot end during
  // the spin, only after it.
  bool awaitBatch(const Worker& w) const {
    if (workers_.size() == 1) return false;
    const auto until = std::chrono::steady_clock::now() + kSpin;
    do {
      for (int i = 0; i < 64; ++i)
        if (w.box.waiting.load(std::memory_order_acquire) > 0 || stop_.load(std::memory_order_relaxed)) return true;
    } while (std::chrono::steady_clock::now() < until);
    return false;
  }
  static constexpr auto kSpin = std::chrono::microseconds(50);

  // The least f of any state that was generated, not pruned, and not expanded: open, in a
  // mailbox, in an outgoing buffer, or lost to the memory budget.
  double unexploredBound() const {
    double b = lost_;
    for (const auto& w : workers_) {
      for (const auto& e : w.open) b = std::min(b, e.f);
      for (const auto& batch : w.box.batches) b = leastF(batch, b);
      for (const auto& batch : w.out) b = leastF(batch, b);
      b = leastF(w.kids, b);
    }
    return b;
  }

  std::vector<int> recover(const Goal& g) const {
    std::vector<int> actions{g.action};
    for (std::uint64_t ref = g.parent;;) {
      const auto& node = workers_[ref >> 32].table.node(static_cast<std::uint32_t>(ref & 0xFFFFFFFFu));
      if (node.parent == StateTable::kNoParent) break;
      actions.push_back(node.action());
      ref = node.parent;
    }
    std::reverse(actions.begin(), actions.end());
    return actions;
  }

  const DecisionSuccessors& successors_;
  const StateCodec& codec_;
  const SearchHeuristic& heuristic_;
  const SearchSettings& settings_;
  const Termination& term_;
  std::vector<Worker> workers_;
  std::atomic<double> incumbent_;
  std::atomic<std::int64_t> busy_;  // busy workers + batches in flight
  std::atomic<bool> stop_{false};
  bool serialPhase_ = false;  // warmUp() is running: no thread but the caller's
  double eagerBelow_ = 0;     // refine when storing while the incumbent is at most this
  std::atomic<int> end_{-1};  // SearchOutcome::End; -1 while running
  std::atomic<std::size_t> bytes_{0}, peakBytes_{0};
  std::mutex goalMutex_;
  Goal goal_;
  double lost_ = std::numeric_limits<double>::infinity();  // guarded by goalMutex_
};

}  // namespace

SearchOutcome hdaStar(const DecisionSuccessors& successors, const StateCodec& codec, const SearchHeuristic& heuristic,
                      const DecisionState& root, const SearchSettings& settings, const Termination& termination) {
  SearchSettings s = settings;
  s.threads = std::max(1, s.threads);
  s.batchStates = std::max<std::size_t>(1, s.batchStates);
  Search search(successors, codec, heuristic, s, termination);
  return search.run(root);
}

}  // namespace mrcr
