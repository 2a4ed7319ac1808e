// LnsWindows: the parts of a plan the lns planner re-optimises (engine/planners/Lns.cpp), and
// the seeded rule that picks them. A window is one or two robots' consecutive visits; the rest
// of the plan stays as it is while LnsWindowSolve.hpp re-plans the window exactly. Kinds:
//  - robot:  `size` consecutive visits of one robot, anywhere in its sequence (half the time the
//            robot that finishes last, else any robot): a better order and better exits for
//            them, ending the robot's segment earlier;
//  - pair:   the robot that finishes last (it sets the makespan) and, half the time, the one
//            that finishes first (else any other): the last visits of both, `size` together,
//            taken backwards by departure so that both windows cover the same final stretch of
//            time; their objects may change robots, which moves work from the critical robot to
//            an idle one;
//  - region: as pair, but the second robot is the one whose last `size` visits come nearest
//            (object centre to object centre) to the critical robot's last object: the robots
//            working the same part of the room, whose trips contend for the same paths and exits.
// Where a pair or a region cannot be drawn (one robot left unused) a robot window is drawn.
// The windows of one batch touch disjoint robots, so they can be solved concurrently. A window
// already tried on the current plan is not drawn again (its answer would be the same) until a
// move changes the plan; when no untried window can be drawn the search has converged.
// Determinism: the rule is a function of the plan and the seed (std::mt19937_64, whose output is
// fixed by the standard; no library distribution is used), never of the thread count.
#pragma once
#include <cstdint>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "engine/planners/LnsSchedule.hpp"

namespace mrcr {

enum class LnsWindowKind { Robot, Pair, Region };
const char* toString(LnsWindowKind kind);
// "robot,pair,region" -> kinds; an unknown or repeated name, or none: the one-line problem in
// `problem` and an empty result.
std::vector<LnsWindowKind> parseLnsWindowKinds(const std::string& names, std::string& problem);

struct LnsSegment {
  int robot = 0;
  int begin = 0, end = 0;  // visits [begin, end) of the robot's sequence
  bool operator==(const LnsSegment&) const = default;
};

struct LnsWindow {
  LnsWindowKind kind = LnsWindowKind::Robot;
  std::vector<LnsSegment> segments;  // one per robot, by robot index; pair and region: suffixes
  int objects() const;
};

class LnsWindowPicker {
 public:
  // `size`: the most visits of a window (>= 1); `kinds` non-empty.
  LnsWindowPicker(const Instance& instance, int size, std::vector<LnsWindowKind> kinds, std::uint64_t seed);

  // Up to `count` windows on pairwise disjoint robots of `schedule`, none tried since the last
  // planChanged(); fewer (maybe none) when the draws keep meeting tried windows.
  std::vector<LnsWindow> pick(const LnsSchedule& schedule, int count);
  // The plan changed: every window may have a new answer.
  void planChanged() { tried_.clear(); }

 private:
  std::optional<LnsWindow> draw(LnsWindowKind kind, const LnsSchedule& schedule, const std::vector<bool>& used);
  std::optional<LnsWindow> robotWindow(const LnsSchedule& schedule, const std::vector<bool>& used);
  std::optional<LnsWindow> suffixWindow(LnsWindowKind kind, const LnsSchedule& schedule, const std::vector<bool>& used);
  // The last visits of robots a and b, `size_` together, taken backwards by departure.
  LnsWindow suffixes(LnsWindowKind kind, const LnsSchedule& schedule, int a, int b) const;
  std::uint64_t below(std::uint64_t n) { return rng_() % n; }  // uniform enough: n is small

  const Instance& instance_;
  int size_;
  std::vector<LnsWindowKind> kinds_;
  std::mt19937_64 rng_;
  std::set<std::vector<int>> tried_;  // windows as (robot, begin, end) triples
};

}  // namespace mrcr
