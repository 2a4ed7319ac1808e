// LnsWindowSolve: the exact re-optimisation of one lns window (LnsWindows.hpp) with the rest of
// the plan fixed, by the engine's A* (parallel/HdaStar.hpp, one thread per window) over the
// model's decision epochs (parallel/DecisionSuccessors.hpp; paper Sec. IV-A), the same search
// the astar planner runs on a whole instance.
//
// The window's sub-problem: its robots start where and when the plan has them before their
// segments (release = the drop end of the visit before, at that visit's exit; a robot's start
// exit at time 0) and remove exactly the window's objects, every order, robot and return exit
// allowed; everything else stays as the current schedule times it. The other trips' lifts are
// pending lifts and their drops are bookings at their exits (MODEL.md "A trip", step 4); the
// window robots' own later objects stand throughout. A window trip knows another trip's lift as
// re-timing the whole plan would (TimingModel's FixedTrips::knownFrom): once that trip departs
// no later than the window trip's robot is released; before, its object is an obstacle for the
// whole trip (no lookahead crossing). That keeps each plan() at about k lookahead options, as in
// re-timing, instead of one per lift in the window's span.
// The objective is the later end of the window's robots (their release after the window; a robot
// left without window trips ends at its release): the A* makespan of that sub-state.
// Exact: the search starts with the current window's end H as its incumbent and returns a
// sub-plan only when it beats H. Any such sub-plan lifts and drops before H, so objects that
// other trips lift after H stand throughout it and drops booked after H cannot meet its drops:
// those are left out of the state (the former as the timing model's standing objects, the
// latter dropped) without changing its answer. So when the search is exhausted, no schedule of
// the window's decision epochs ends the window earlier with the rest fixed. What the rest would
// do in reaction (other robots' lifts and drops moving) is not part of the sub-problem: the
// planner re-times the whole plan with the window's new visits (LnsSchedule.hpp) and accepts it
// only if that plan is better. A window that covers every robot from its first visit is the
// whole instance: then the sub-problem is astar's, from its own root.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "engine/model/Termination.hpp"
#include "engine/planners/LnsSchedule.hpp"
#include "engine/planners/LnsWindows.hpp"
#include "heuristics/LowerBounds.hpp"
#include "heuristics/SearchHeuristic.hpp"

namespace mrcr {

struct LnsWindowResult {
  // The plan's sequences with the window's segments re-planned, when the search found a sub-plan
  // that ends the window earlier than the current one.
  std::optional<LnsSequences> sequences;
  double windowEnd = 0;    // the current window's end H
  double bestEnd = 0;      // the sub-plan's end, when there is one
  bool exhausted = false;  // the search ended by itself (not by its time limit or memory budget)
  bool whole = false;      // the window is the whole instance (every robot from its first visit)
  std::uint64_t expanded = 0;
};

class LnsWindowSolver {
 public:
  // `heuristic`: a name of heuristicRegistry() (SearchHeuristic.hpp). `allExits`: with several
  // exits, a window's trips may return to any exit (exact over exits); false: each returns to
  // the exit where its drop ends earliest (DecisionSuccessors.hpp), a search a quarter the size
  // with four exits, exact over orders and robots only.
  LnsWindowSolver(MotionCostCache& motion, bool lookahead, const std::string& heuristic, bool allExits);
  LnsWindowSolver(const LnsWindowSolver&) = delete;
  LnsWindowSolver& operator=(const LnsWindowSolver&) = delete;

  // Thread-safe: windows on disjoint robots are solved concurrently, each under its own child
  // Termination (its time limit and the planner's).
  LnsWindowResult solve(const LnsSchedule& schedule, const LnsWindow& window, const Termination& term) const;

 private:
  MotionCostCache& motion_;
  bool lookahead_;
  bool allExits_;
  TripTimeBounds bounds_;
  SearchHeuristic heuristic_;  // bound to bounds_
};

}  // namespace mrcr
