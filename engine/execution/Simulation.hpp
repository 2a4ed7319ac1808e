// Simulation: the time-stepped execution of a plan by k robots (paper Sec. V: each robot follows
// its visibility-graph path, ORCA resolves collisions among robots). Each robot keeps its plan's
// objects, their order and their exits; what changes is the motion and hence the times.
// One step of `time_step`:
//   1. picks that are over lift their objects (lift >= arrival + pick_time), departures whose
//      home is clear of robots inside, and whose turn it is in the home zone's order
//      (HomeZoneOrder), enter the room;
//   2. every moving robot gets a preferred velocity (TripFollower, or backing off, or holding
//      outside a home zone for its turn) and ORCA's velocity from it (OrcaLines + LinearProgram);
//   3. the exact checks turn velocities into motions that keep every guarantee of MODEL.md:
//      clearance to present objects and obstacles and the box (ObstacleMap: the step is cut
//      where it would break), then centres >= 2 r apart over the whole step (PairSeparation:
//      robots in priority order, each against the motions already fixed and the others
//      standing, so standing still is always safe);
//   4. arrivals: at the grasp point the pick starts, at home the robot leaves the room and
//      queues for a drop slot (ExitQueue); stalls are detected and settled (StallResolver).
// Nothing reads the clock or depends on thread order: the same input and seed give the same
// execution.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "engine/execution/ExecutionOptions.hpp"
#include "engine/execution/ExitQueue.hpp"
#include "engine/execution/HomeZoneOrder.hpp"
#include "engine/execution/ObstacleMap.hpp"
#include "engine/execution/RobotAgent.hpp"
#include "engine/execution/StallResolver.hpp"

namespace mrcr {

struct SimulationResult {
  bool completed = false;
  std::string failure;        // why not, naming robots and places
  std::vector<Trip> trips;    // executed, in the plan's trip order
  double min_separation = 0;  // smallest centre distance of two robots inside (inf if never)
  long steps = 0;
  std::vector<StallRecord> stalls;
  // When the reactive run was abandoned (ExecutionOptions::retime_seconds or the time bound): the
  // persistent stall, naming the robots inside, the place and the time it began.
  std::optional<StallRecord> abandoned;
  double abandoned_at = 0;  // simulated time of abandoning
};

class Simulation {
 public:
  Simulation(const Instance& instance, const Plan& plan, const ExecutionOptions& options);
  SimulationResult run();

 private:
  void liftFinishedPicks(double t);
  void departures(double t);
  bool homeClear(int exit, double t, int self) const;
  bool pathOpen(const RobotAgent& a) const;
  // The home zone's order (HomeZoneOrder.hpp, SimulationWaits.cpp): whether `a` may use the zone
  // of `exit` now (asking if it has not), and a returning robot's hold outside the zone.
  bool zoneTurn(const RobotAgent& a, int exit, double t);
  void holdForZone(RobotAgent& a, double t, Preference& pref);
  void enterRoom(RobotAgent& a, double t);
  void chooseMotions(long step, double t);
  Preference backOff(RobotAgent& a, double t);
  bool goalTaken(const RobotAgent& a) const;
  bool goalBeingFreed(const RobotAgent& a, double t) const;
  const Vec2* goalOfOtherUnder(const RobotAgent& a) const;
  void fixMotions();
  void advance(double t_end);
  void arrive(RobotAgent& a, double t_end);
  std::string unfinished() const;
  // The completion fallback (SimulationFallback.cpp).
  void startFallback(double t);
  Preference retreat(RobotAgent& a, double t);
  void priorityProgress(RobotAgent& a, double t);
  void endFallback(const RobotAgent& robot, double t, const char* what);
  // The last resort's trigger (ExecutionOptions::retime_seconds, the time bound).
  std::optional<StallRecord> persistentStall(double t, double t_max);

  const Instance& in_;
  const Plan& plan_;
  const ExecutionOptions& opt_;
  double r_, speed_, dt_;
  ObstacleMap map_;
  std::vector<ExitQueue> queues_;
  std::vector<RobotAgent> robots_;
  std::vector<Trip> out_;
  StallResolver stalls_;
  HomeZoneOrder zone_;

  // Per robot, for the step being made.
  std::vector<Vec2> move_;
  std::vector<Preference> pref_;
  std::vector<bool> exact_;  // lands exactly on pref_.landing
  double min_separation_;

  // Completion fallback: the robot with priority (-1: none), its record, the last arrival and
  // how many stall records existed then.
  int priority_ = -1;
  int fallback_record_ = -1;
  double last_arrival_ = 0;
  double last_event_ = 0;  // last arrival, or last instant the room was empty (the last resort)
  std::size_t stalls_at_arrival_ = 0;
};

}  // namespace mrcr
