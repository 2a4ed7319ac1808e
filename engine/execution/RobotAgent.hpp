// RobotAgent: one robot during execution (MODEL.md "A trip", "Inside and outside"). Outside it is
// not simulated: it drops, queues for a drop slot or waits to depart. Inside it follows a leg of
// its current trip (path or return) or picks; what it did is recorded step by step.
#pragma once
#include <limits>
#include <vector>

#include "engine/execution/TripFollower.hpp"
#include "engine/plan/Plan.hpp"

namespace mrcr {

enum class Phase { Outside, Path, Pick, Return, Done };

// A robot that yields (StallResolver) first backs off along its own trajectory, then holds still.
// Retreat is the completion fallback (SimulationFallback.cpp): it retraces its current leg exactly.
enum class YieldMode { None, BackOff, Hold, Retreat };

// A point the robot passed on its current leg, with the waypoint it was then heading for.
struct Breadcrumb {
  Vec2 p;
  int next;
};

struct RobotAgent {
  int id = 0;
  std::vector<int> trips;   // the plan's trip indices of this robot, in departure order
  std::size_t current = 0;  // the trip under way or next
  int exit = 0;             // the exit it is at (outside) or last departed from
  Phase phase = Phase::Outside;
  Vec2 p{0, 0};
  Vec2 velocity{0, 0};                                        // of the last step, for ORCA
  double ready_at = 0;                                        // outside: earliest departure
  double left_at = -std::numeric_limits<double>::infinity();  // last arrival home
  double pick_until = 0;
  double planned_event = 0;  // planned time of its next event: earlier goes first

  TripFollower follower;
  std::vector<Waypoint> leg;        // the current leg, one waypoint per step
  std::vector<Breadcrumb> crumbs;   // for backing off
  bool waiting_for_object = false;  // before a lookahead crossing whose object is present
  bool waiting_for_goal = false;    // its grasp point or home is taken by another robot
  // ...by a robot that is picking there or still advancing on its own route, so that the wait
  // ends by itself. Two robots that each stand by the other's goal wait for nothing: their
  // waits are no progress, and the stall resolver settles them.
  bool goal_freeing = false;
  // Returning, it holds outside its home's zone until it is at the head of the zone's order
  // (HomeZoneOrder.hpp): a wait that ends by itself, not a stall.
  bool waiting_for_zone = false;

  // Stall detection: the best remaining route length and when it was last improved.
  double best_remaining = 0;
  double progress_at = 0;
  double advanced_at = 0;  // when the route itself last got shorter (waits excluded)

  YieldMode yield = YieldMode::None;
  double backed = 0;            // distance backed off so far
  double backoff_since = 0;     // when backing off began
  double backoff_until = 0;     // backing off ends by then even when blocked
  bool backoff_failed = false;  // its last back-off was blocked: the other one yields next time
  double hold_until = 0;
  int stall_record = -1;  // the stall this robot is resolving (index into the records)
  int retreat_to = 0;     // retreating: the index in `leg` of the position it heads for

  bool inside() const { return phase == Phase::Path || phase == Phase::Pick || phase == Phase::Return; }
  bool moving() const { return phase == Phase::Path || phase == Phase::Return; }
  void resetProgress(double now) {
    best_remaining = follower.remaining(p);
    progress_at = now;
    advanced_at = now;
  }
  // Records progress at `now` (a shorter remaining route by `min_progress` metres, or waiting for
  // a lift or for a goal that is being freed, which is not a stall) and says whether the robot has made none for
  // `seconds` (ExecutionOptions::stall_progress, stall_seconds).
  bool stalledFor(double now, double seconds, double min_progress) {
    if (waiting_for_object || waiting_for_zone || (waiting_for_goal && goal_freeing)) progress_at = now;
    const double remaining = follower.remaining(p);
    if (remaining < best_remaining - min_progress) {
      best_remaining = remaining;
      progress_at = now;
      advanced_at = now;
    }
    return now - progress_at >= seconds;
  }
};

}  // namespace mrcr
