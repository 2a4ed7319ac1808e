// DecisionState: the paper's search state {R, O_1..O_k, O_NA, S} (Sec. IV, "Problem State
// Discretization") reduced to what the rest of the plan can depend on:
//  - when each robot is next idle at home (its release time; R = robots whose release is now),
//  - which objects are still unassigned (O_NA),
//  - the lift times of assigned objects that may still be standing (the part of O_1..O_k that
//    lookahead needs: a path may cross an object's place only after its lift),
//  - the exits' booked drop intervals that may still delay a future drop,
//  - with several exits, the exit each robot is at (MODEL.md "A trip": its next trip departs
//    from that exit's home; robot i starts at exit i mod E),
//  - the makespan so far.
// Entries that no future trip can see (lifts and drops before every robot's release) are pruned,
// so two states that differ only in the past compare equal (A* duplicate detection).
#pragma once
#include <algorithm>
#include <vector>

#include "engine/model/ObjectSet.hpp"

namespace mrcr {

struct PendingLift {
  int object;
  double lift;
  bool operator==(const PendingLift&) const = default;
};

struct DropBooking {
  double start, end;
  int exit = 0;
  bool operator==(const DropBooking&) const = default;
};

struct DecisionState {
  std::vector<double> release;       // per robot
  ObjectSet unassigned;              // O_NA
  std::vector<PendingLift> pending;  // assigned, maybe still standing
  std::vector<DropBooking> drops;    // bookings (of every exit) that may still matter
  // Per robot, the exit it is at; empty with one exit (every robot at exit 0), so that one-exit
  // states are as small, and compare and encode, as they always did.
  std::vector<int> at_exit;
  double makespan = 0;

  // `exits`: the instance's exit count (MODEL.md "Robots": robot i starts at exit i mod E).
  static DecisionState initial(int robots, int objects, int exits = 1) {
    DecisionState s;
    s.release.assign(robots, 0.0);
    s.unassigned = ObjectSet::firstN(objects);
    if (exits > 1)
      for (int i = 0; i < robots; ++i) s.at_exit.push_back(i % exits);
    return s;
  }
  int robots() const { return static_cast<int>(release.size()); }
  int exitOf(int robot) const { return at_exit.empty() ? 0 : at_exit[robot]; }
  bool done() const { return unassigned.empty(); }
  // The robot that decides next: earliest release, lowest index on ties; with several exits
  // ties go to the lower exit first, so that robots equal in (release, exit), the only things
  // a future depends on, are the ones that may swap (A*'s state codec sorts robots by them).
  int nextRobot() const {
    if (at_exit.empty()) return static_cast<int>(std::min_element(release.begin(), release.end()) - release.begin());
    int best = 0;
    for (int i = 1; i < robots(); ++i)
      if (release[i] < release[best] || (release[i] == release[best] && at_exit[i] < at_exit[best])) best = i;
    return best;
  }
  double earliestRelease() const { return *std::min_element(release.begin(), release.end()); }
  // Objects standing at time t: the unassigned ones (lifted only by later decisions) and the
  // assigned ones whose lift is after t.
  ObjectSet presentAt(double t) const {
    ObjectSet s = unassigned;
    for (const auto& p : pending)
      if (p.lift > t) s.set(p.object);
    return s;
  }
  bool operator==(const DecisionState&) const = default;
};

}  // namespace mrcr
