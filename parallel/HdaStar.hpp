// HdaStar: hash-distributed A* (Kishimoto, Fukunaga, Botea, "Evaluation of a simple, scalable,
// parallel best-first search strategy", AIJ 2013) over the model's decision epochs, with an
// incumbent. With one thread it is plain A* in the calling thread.
//  - Each worker thread owns the states whose hash of an abstraction (three in four of
//    the unassigned objects; SearchWorker.hpp says why) maps to it: its own open list (OpenList.hpp) and
//    its own StateTable. A generated state is sent to its owner in batches through that owner's
//    mailbox (Mailbox.hpp), so the threads share no search structure and synchronise once per
//    batch.
//  - Costs: a state holds its whole future (the makespan objective is a max, so there is no
//    path cost to improve): a state reached twice is dropped, and no state is re-opened.
//    f = max(f(parent), h(child)) (pathmax), still a bound on every completion of the child.
//  - Incumbent: a goal's makespan is exact, so a goal generated with makespan C becomes the
//    incumbent at once; states with f >= incumbent are pruned. Expansion order across threads is
//    relaxed, so the search stops only when no worker has an open state with f < incumbent and
//    no batch is in flight (one atomic counts busy workers plus batches in flight; once it is
//    zero nothing can make it positive again): then the incumbent is optimal in the graph,
//    whatever the thread count.
//  - Warm-up: with several threads the search first runs serially, best first over all
//    workers' open lists, storing each state in its owner's table; the threads start only if
//    it has not ended after SearchSettings::warmupExpansions steps (or warmupSeconds), so easy
//    instances pay nothing for threads and hard ones start with every worker's open list filled.
//  - Heuristics are evaluated lazily in two stages (SearchHeuristic: `estimate` on generation,
//    `refine` once, when a state first reaches the top of an open list).
#pragma once
#include <atomic>
#include <cstdint>
#include <limits>
#include <vector>

#include "engine/model/Termination.hpp"
#include "heuristics/SearchHeuristic.hpp"
#include "parallel/DecisionSuccessors.hpp"
#include "parallel/StateCodec.hpp"

namespace mrcr {

struct SearchOutcome {
  enum class End { Exhausted, Timeout, OutOfMemory, Budget };  // Budget: SearchSettings::expansionBudget
  End end = End::Exhausted;
  // The best goal found, if it beats the incumbent the search started with: its makespan and
  // its decisions from the root (objects, or DecisionSuccessors::kIdle).
  double best = std::numeric_limits<double>::infinity();
  std::vector<int> actions;
  // A bound on the optimum of the graph when the search stopped early: the least f still open or
  // in flight (infinity when exhausted; then the incumbent is optimal).
  double openBound = std::numeric_limits<double>::infinity();
  double rootBound = 0;  // h(root)
  std::uint64_t expanded = 0, generated = 0, duplicates = 0, pruned = 0, stored = 0, batches = 0;
  std::uint64_t refined = 0;  // states whose f SearchHeuristic::refine recomputed
  std::uint64_t donated = 0;  // open states handed by a worker to an idle one (HdaExchange.cpp)
  std::vector<std::uint64_t> expandedPerThread;
  // CPU seconds each worker thread ran (threads > 1, after the warm-up): on a machine shared with
  // other jobs, the largest of them is what the search would take on free cores.
  std::vector<double> cpuPerThread;
  std::size_t peakBytes = 0;  // most bytes held by tables, open lists and mailboxes at once
  double seconds = 0;
};

struct SearchSettings {
  int threads = 1;
  double incumbent = std::numeric_limits<double>::infinity();  // makespan of a known plan
  std::size_t batchStates = 128;                               // states per message batch (HDA*: one lock per batch)
  // With threads > 1: states expanded serially (best first over all workers' lists) before the
  // threads start; a search that ends sooner never starts them. 0: parallel from the root.
  std::uint64_t warmupExpansions = 2000;
  // ... or for at most this long. The first expansions of a room fill the motion-cost cache and
  // each costs up to a hundred later ones: on cluttered-n26-s3, 2,000 of them took 0.2 s, on one
  // core, while the rest of a search stays fast enough to end within 10 ms.
  double warmupSeconds = 0.01;
  // A makespan of a known plan that may fall while the search runs (a seed planner running beside
  // it, engine/planners/AStar.cpp): the workers read it every few steps and prune with the lower
  // of it and their own incumbent. Not owned; nullptr: none.
  const std::atomic<double>* sharedIncumbent = nullptr;
  // The search stops (End::Budget) once a worker has expanded this many states (with one thread:
  // the search has); checked every 16 steps. 0: no budget.
  std::uint64_t expansionBudget = 0;
  // SearchHeuristic::refine when a state is stored, not when it first reaches the top of the open
  // list, while the incumbent is within this share of the root's bound (0: never; infinity:
  // always). Lazily, a state is refined when popped, so states never popped cost no refinement;
  // but with an incumbent that close to the optimum nearly every stored state is popped, and
  // eagerly a state the refined bound prunes costs no push, pop and decode. On scattered-n23-s1
  // (k = 2): with the optimum as incumbent 3.12 M states are stored, all of them popped, and the
  // search takes 7-15 % less time eagerly; with dp's plan, 0.6 % above it, 5.14 M are stored,
  // 3.12 M popped, and it takes 12-14 % more.
  double eagerRefineGap = 0;
};

// Runs the search from `root` (not a goal) until exhausted, expired or out of memory budget.
SearchOutcome hdaStar(const DecisionSuccessors& successors, const StateCodec& codec, const SearchHeuristic& heuristic,
                      const DecisionState& root, const SearchSettings& settings, const Termination& termination);

}  // namespace mrcr
