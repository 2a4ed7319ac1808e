// HdaSearch (see HdaSearch.hpp): the search itself; HdaExchange.cpp moves states between workers.
#include "parallel/HdaSearch.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <thread>

namespace mrcr::hda {

Search::Search(const DecisionSuccessors& successors, const StateCodec& codec, const SearchHeuristic& heuristic,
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

SearchOutcome Search::run(const DecisionState& root) {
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
    // Worker 0 is the calling thread: the memos of the timing model, the bounds and the
    // motion-cost cache are per thread, and this one's are warm (the seeds before the search
    // and the warm-up filled them); a new thread would start them cold.
    const auto timed = [this](std::size_t i) {
      const double cpu0 = threadCpuSeconds();
      work(int(i));
      workers_[i].cpu = threadCpuSeconds() - cpu0;
    };
    std::vector<std::thread> threads;
    for (std::size_t i = 1; i < workers_.size(); ++i) threads.emplace_back(timed, i);
    std::exception_ptr failed;
    try {
      timed(0);
    } catch (...) {
      // The others must stop and be joined before it leaves (the end is moot: it is rethrown).
      failed = std::current_exception();
      stop(SearchOutcome::End::Timeout);
    }
    for (auto& t : threads) t.join();
    if (failed) std::rethrow_exception(failed);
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

void Search::stop(SearchOutcome::End why) {
  int expected = -1;
  end_.compare_exchange_strong(expected, static_cast<int>(why));
  stop_.store(true);
  for (auto& w : workers_) w.box.wake.notify_all();
}

void Search::recordGoal(std::uint64_t parent, int action, double makespan) {
  std::lock_guard lock(goalMutex_);
  if (makespan >= goal_.makespan || makespan >= incumbent_.load()) return;
  goal_ = {makespan, parent, action};
  lowerIncumbent(makespan);
}

// The incumbent only falls (a goal and SearchSettings::sharedIncumbent may lower it at once).
void Search::lowerIncumbent(double makespan) {
  double now = incumbent_.load();
  while (makespan < now && !incumbent_.compare_exchange_weak(now, makespan)) {}
}

bool Search::overBudget(const Worker& w) const {
  return settings_.expansionBudget > 0 && w.expanded >= settings_.expansionBudget;
}

void Search::pullSharedIncumbent() {
  if (settings_.sharedIncumbent) lowerIncumbent(settings_.sharedIncumbent->load(std::memory_order_relaxed));
}

// Expands the decoded state `s` of entry `e`, whose node is `parent` (see HdaSearch.hpp).
void Search::expand(int me, const OpenEntry& e, std::uint64_t parent, const DecisionState& s, DecisionState& child,
                    std::vector<std::uint64_t>& enc) {
  Worker& w = workers_[me];
  ++w.expanded;
  // The estimate of the next child, when screen() computed it before the child was built; NaN
  // otherwise (an idle action, or a heuristic without afterTrip).
  double screened = std::numeric_limits<double>::quiet_NaN();
  const auto screen = [&](const TripPlan& trip) {
    if (!heuristic_.afterTrip) return true;
    screened = heuristic_.afterTrip(s, trip.robot, trip.object, trip.drop_end);
    if (std::max(e.f, screened) < incumbent_.load(std::memory_order_relaxed)) return true;
    // The child's own test below, done before the child is built: pruned (a goal too, since
    // the estimate of a goal is its makespan).
    ++w.generated;
    ++w.pruned;
    return false;
  };
  const auto emit = [&](int action, const DecisionState& c) {
    const double estimate = std::isnan(screened) ? heuristic_.estimate(c) : screened;
    screened = std::numeric_limits<double>::quiet_NaN();
    ++w.generated;
    if (c.done()) {
      if (c.makespan < incumbent_.load()) recordGoal(parent, action, c.makespan);
      return;
    }
    const double f = std::max(e.f, estimate);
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
      workers_[to].prunedCache.prefetch(h);
      appendRecord(w.kids, enc.data(), length, action, f, parent, h);
      return;
    }
    appendRecord(w.out[to], enc.data(), length, action, f, parent, h);
    if (++w.outStates[to] >= settings_.batchStates) flush(me, to);
  };
  successors_.expand(s, child, emit, screen);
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
bool Search::warmUp() {
  serialPhase_ = true;
  DecisionState s, child;
  std::vector<std::uint64_t> enc;
  const auto start = std::chrono::steady_clock::now();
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
      if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > settings_.warmupSeconds)
        break;
    }
    if (stop_.load()) break;
  }
  serialPhase_ = false;
  for (auto& w : workers_) reportBytes(w);
  return !stop_.load();
}

// Takes worker `me`'s best open state and refines or expands it.
void Search::step(int me, DecisionState& s, DecisionState& child, std::vector<std::uint64_t>& enc) {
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
  expand(me, e, nodeRef(me, e.id), s, child, enc);
}

void Search::stepDonated(int me, DecisionState& s, DecisionState& child, std::vector<std::uint64_t>& enc) {
  Worker& w = workers_[me];
  const Record r = recordAt(w.donated, w.donatedAt);
  const std::uint64_t node = r.parent;
  OpenEntry e{r.f, 0, static_cast<std::uint16_t>(r.action == kDonatedRefined), 0};
  codec_.decode(r.words, s);
  w.donatedAt = r.next;
  if (w.donatedAt == w.donated.size()) {
    w.donated.clear();
    w.donatedAt = 0;
  }
  if (e.f >= incumbent_.load(std::memory_order_relaxed)) {
    ++w.pruned;
    return;
  }
  if (!e.refined && heuristic_.refine) {
    // Expanded here whatever its refined f below the incumbent: the search's result does not
    // depend on the order of expansions (HdaStar.hpp), and the state has no open list here.
    ++w.refined;
    e.f = heuristic_.refine(s, e.f);
    if (e.f >= incumbent_.load(std::memory_order_relaxed)) {
      ++w.pruned;
      return;
    }
  }
  expand(me, e, node, s, child, enc);
}

void Search::work(int me) {
  Worker& w = workers_[me];
  DecisionState s, child;
  std::vector<std::uint64_t> enc;
  std::uint64_t sinceCheck = 0, steps = 0;
  while (!stop_.load(std::memory_order_relaxed)) {
    drain(w);
    const bool own = !w.open.empty() && w.open.top().f < incumbent_.load(std::memory_order_relaxed);
    if (own || !w.donated.empty()) {
      if (!w.donated.empty())
        stepDonated(me, s, child, enc);
      else
        step(me, s, child, enc);
      // Keep the others fed even while this worker has work of its own, but in batches that have
      // had time to fill: flushing every 16 steps sent batches of about 16 states whatever their
      // size; every 64 (with SearchSettings::batchStates 128) scattered-n22-s3 and -n24-s1 took
      // 7 % less time on two threads.
      if (++steps % 64 == 0) flushAll(me);
      if (++sinceCheck >= 16) {  // refinements count: one can cost as much as an expansion
        sinceCheck = 0;
        reportBytes(w);
        pullSharedIncumbent();
        if (term_.expired()) stop(SearchOutcome::End::Timeout);
        if (overBudget(w)) stop(SearchOutcome::End::Budget);
        donate(me);
      }
      continue;
    }
    // Nothing here can beat the incumbent (which only falls): drop it, hand off, go idle.
    w.open.clear();
    flushAll(me);
    reportBytes(w);
    w.hungry.store(true, std::memory_order_relaxed);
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
        w.hungry.store(false, std::memory_order_relaxed);
        break;
      }
      w.box.wake.wait_for(lock, std::chrono::milliseconds(1));
    }
  }
}

// The least f of any state that was generated, not pruned, and not expanded: open, in a
// mailbox, in an outgoing buffer, or lost to the memory budget.
double Search::unexploredBound() const {
  double b = lost_;
  for (const auto& w : workers_) {
    for (const auto& e : w.open) b = std::min(b, e.f);
    for (const auto& batch : w.box.batches) b = leastF(batch, b);
    for (const auto& batch : w.out) b = leastF(batch, b);
    b = leastF(w.donated, b, w.donatedAt);
    b = leastF(w.kids, b);
  }
  return b;
}

std::vector<int> Search::recover(const Goal& g) const {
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

}  // namespace mrcr::hda
