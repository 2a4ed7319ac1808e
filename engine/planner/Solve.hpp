// Solve: one complete `mrcr solve` run as a library call (used by the CLI, the tests and the
// benchmarks): feasibility check, the single-robot optimum T1 when affordable, the planner under
// its limits, the best lower bound, the separated re-timing when asked, and the resulting
// mrcr-plan/1.
#pragma once
#include <string>

#include "engine/plan/Plan.hpp"
#include "engine/planner/Planner.hpp"

namespace mrcr {

// The most robots a solve takes (`--robots`, a sweep config's `robots`): the limit the
// engine has always enforced, one place for both.
inline constexpr int kMaxRobots = 64;

struct SolveSettings {
  std::string planner = "greedy";
  SolveRequest request;
  // T1 is computed with at most this share of the time limit (and never more than t1_max_s);
  // 0 disables it. A T1 given here (> 0) is used as is.
  double t1_time_share = 0.25;
  double t1_max_s = 60;
  double t1_given = 0;
  // MODEL.md "Robot-robot separation": the planner searches the paper's model as always, then
  // its trip sequence is re-timed so that robots inside stay 2 r apart (SeparatedReplay.hpp);
  // the plan says "separated": true and stats.separation what it cost.
  bool separation = false;
  // A stop from outside (another thread, a signal handler's flag): requestStop() on it ends
  // every phase of the solve (T1, the planner and its sub-phases) as their time limits would.
  // Not owned; nullptr: none.
  const Termination* stop = nullptr;
};

struct SolveOutcome {
  Plan plan;
  std::string summary;  // the one-line summary `mrcr solve` prints
  std::string message;  // why infeasible / timeout / out of memory, empty when solved
};

SolveOutcome solveInstance(const Instance& instance, const SolveSettings& settings);

}  // namespace mrcr
