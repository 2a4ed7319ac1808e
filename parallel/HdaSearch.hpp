// HdaSearch: one hash-distributed A* search (parallel/HdaStar.hpp says what it does): its
// workers (parallel/SearchWorker.hpp), the incumbent, and the termination rule. Its members are
// defined in two files: HdaSearch.cpp runs the search (the serial warm-up, each worker's loop,
// refinement and expansion, plan recovery); HdaExchange.cpp moves states between the workers
// (batches, mailboxes, storing a state in its owner's table, the memory count).
#pragma once
#include <atomic>
#include <chrono>
#include <cstdint>
#include <limits>
#include <mutex>
#include <vector>

#include "parallel/HdaStar.hpp"
#include "parallel/SearchWorker.hpp"

namespace mrcr::hda {

struct Goal {
  double makespan = std::numeric_limits<double>::infinity();
  std::uint64_t parent = StateTable::kNoParent;
  int action = 0;
};

class Search {
 public:
  Search(const DecisionSuccessors& successors, const StateCodec& codec, const SearchHeuristic& heuristic,
         const SearchSettings& settings, const Termination& termination);

  SearchOutcome run(const DecisionState& root);

 private:
  // The worker that owns a state (hda::ownerOf says how it is picked).
  int owner(const std::uint64_t* words) const { return hda::ownerOf(words, codec_.setWords(), workers_.size()); }

  void pushOpen(Worker& w, OpenEntry e) { w.open.push(e); }

  std::size_t bytesOf(const Worker& w) const;
  void reportBytes(Worker& w);

  void stop(SearchOutcome::End why);

  // Stores a state this worker owns, unless it is a duplicate, pruned, or over the budget.
  void receive(Worker& w, const std::uint64_t* words, std::uint32_t length, double f, std::uint64_t parent,
               std::uint64_t hash, int action);

  void lostBound(double f);

  void flush(int me, int to);
  void flushAll(int me);

  // Stores every batch in the mailbox; returns whether there was any.
  bool drain(Worker& w);

  void recordGoal(std::uint64_t parent, int action, double makespan);
  // The incumbent only falls (a goal and SearchSettings::sharedIncumbent may lower it at once).
  void lowerIncumbent(double makespan);
  bool overBudget(const Worker& w) const;
  void pullSharedIncumbent();

  // Expands the decoded state `s` of entry `e`, whose node is `parent` (nodeRef: in this worker's
  // table, or in its donor's), the parent of the children it generates.
  void expand(int me, const OpenEntry& e, std::uint64_t parent, const DecisionState& s, DecisionState& child,
              std::vector<std::uint64_t>& enc);

  // Hands up to kDonate of worker `me`'s best open states to each idle worker.
  void donate(int me);
  // Refines or expands the next donated state of worker `me`.
  void stepDonated(int me, DecisionState& s, DecisionState& child, std::vector<std::uint64_t>& enc);

  // Serial A* over the workers' tables until settings_.warmupExpansions states are expanded:
  // each step expands the best open state of any worker, as that worker, and stores children
  // straight into their owners' tables. Easy instances end here without starting a thread (whose
  // start and hand-offs would cost more than the search), and the threads then start with full
  // open lists. Returns whether the search goes on in parallel.
  bool warmUp();

  // Takes worker `me`'s best open state and refines or expands it.
  void step(int me, DecisionState& s, DecisionState& child, std::vector<std::uint64_t>& enc);

  void work(int me);

  // The least f of any state that was generated, not pruned, and not expanded: open, in a
  // mailbox, in an outgoing buffer, or lost to the memory budget.
  double unexploredBound() const;

  std::vector<int> recover(const Goal& g) const;

  const DecisionSuccessors& successors_;
  const StateCodec& codec_;
  const SearchHeuristic& heuristic_;
  const SearchSettings& settings_;
  const Termination& term_;
  std::vector<Worker> workers_;
  // Read by every worker at every child and every step, written rarely (a goal, the end): a cache
  // line apart from the counters below, which every worker writes at every batch and report, so
  // that those writes do not take this line from the other core each time.
  alignas(64) std::atomic<double> incumbent_;
  std::atomic<bool> stop_{false};
  bool serialPhase_ = false;  // warmUp() is running: no thread but the caller's
  double eagerBelow_ = 0;     // refine when storing while the incumbent is at most this
  std::atomic<int> end_{-1};  // SearchOutcome::End; -1 while running
  // Busy workers + batches in flight.
  alignas(64) std::atomic<std::int64_t> busy_;
  std::atomic<std::size_t> bytes_{0}, peakBytes_{0};
  alignas(64) std::mutex goalMutex_;
  Goal goal_;
  double lost_ = std::numeric_limits<double>::infinity();  // guarded by goalMutex_
};

}  // namespace mrcr::hda
