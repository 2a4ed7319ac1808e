// The completion fallback of the Simulation (MODEL.md "Robot-robot separation", "Inside and
// outside"; paper Sec. V executes plans with ORCA, whose reactive avoidance can livelock: two robots
// head-on by an exit home, or three crowding it, yield to each other forever). The yield and
// back-off of StallResolver settle most stalls; this rule settles the rest without relying on
// avoidance at all.
//
// Trigger: a stall was recorded and no robot has arrived anywhere (grasp point or home) for
// ExecutionOptions::fallback_seconds since that stall.
// Rule:
//   - priority: of the robots inside that are moving, a returning one (carrying an object) goes
//     before a departing one, then one not waiting before a lookahead crossing (MODEL.md
//     "Lookahead"), then the earlier planned event, then the lower id;
//   - every other robot inside that is moving retreats: it retraces its current leg exactly,
//     position by position, as recorded step by step (each recorded step passed the exact
//     clearance check, and objects only disappear, so the way back is free of objects and
//     obstacles); it skips ahead to the earliest recorded position in plain sight, so that it does
//     not retrace the wandering of the stall. A departing robot retraces its path to its home
//     and leaves the room (outside is not simulated; the trip restarts later). A returning robot
//     retraces its return to its grasp point and holds there. Retreating robots move in order of how little they have
//     left to retrace (the one nearest the end of its leg first), so one blocked by another waits for it;
//   - the priority robot follows its route with ORCA and takes all the avoidance on itself; if it
//     makes no progress for stall_seconds (pushed behind an object, where its route is out of
//     sight), it too retraces its leg, until a waypoint of its route is in sight again;
//   - a retreating robot blocked for stall_seconds (trajectories that cross) stops retreating and
//     holds (the priority robot: the fallback ends), so that the stall rules start afresh;
//   - no robot departs (unless the priority robot waits before a lookahead crossing: the robot
//     that lifts the object may have to come in), no stall is checked, and robots that lift an object hold, until the
//     priority robot arrives; then the rules of SimulationWaits.cpp apply again.
// Picking robots never move. Every motion still goes through the exact checks of fixMotions
// (clearance >= r, centres >= 2 r apart in continuous time), so safety does not depend on the rule;
// the rule only makes the room empty around the priority robot. Each fallback is one record in
// stats.execution.stalls.
//
// Last resort (SeparatedFallback.hpp): if even this leaves a stall in place, so that no robot
// arrives anywhere for ExecutionOptions::retime_seconds while a robot is inside, or the
// simulated-time bound is reached, persistentStall() ends the reactive run; the executor then
// re-times the whole plan with separation.
#include <algorithm>
#include <cstdio>

#include "engine/execution/Simulation.hpp"
#include "engine/execution/SimulationDetail.hpp"

namespace mrcr {

void Simulation::startFallback(double t) {
  int best = -1;
  const auto before = [&](const RobotAgent& a, const RobotAgent& b) {
    const bool ra = a.phase == Phase::Return, rb = b.phase == Phase::Return;
    if (ra != rb) return ra;
    if (a.waiting_for_object != b.waiting_for_object) return b.waiting_for_object;
    if (a.planned_event != b.planned_event) return a.planned_event < b.planned_event;
    return a.id < b.id;
  };
  for (const RobotAgent& a : robots_)
    if (a.moving() && (best < 0 || before(a, robots_[best]))) best = a.id;
  if (best < 0) return;  // nobody inside to give priority to: the stall is outside, at a queue

  RobotAgent& p = robots_[best];
  if (p.yield == YieldMode::BackOff) p.follower.setNext(p.crumbs.back().next);
  p.yield = YieldMode::None;
  p.backoff_failed = false;
  p.resetProgress(t);
  StallRecord record;
  record.time = t;
  record.place = p.p;
  record.robots = {p.id};
  std::string retreating;
  for (RobotAgent& a : robots_) {
    if (a.id == p.id || !a.moving()) continue;
    record.robots.push_back(a.id);
    if (record.yielder < 0) record.yielder = a.id;
    a.yield = YieldMode::Retreat;
    a.retreat_to = static_cast<int>(a.leg.size()) - 2;
    a.waiting_for_goal = false;
    a.progress_at = t;
    retreating += (retreating.empty() ? "" : ", ") + std::to_string(a.id) +
                  (a.phase == Phase::Path ? " (to its home, leaving the room)" : " (to its grasp point)");
  }
  char text[200];
  std::snprintf(text, sizeof text,
                "fallback after %.3g s without an arrival: robot %d (%s) has priority and proceeds alone",
                opt_.fallback_seconds, p.id, p.phase == Phase::Return ? "returning" : "departing");
  record.resolution = text;
  if (!retreating.empty()) record.resolution += "; robots " + retreating + " retrace their trajectories";
  priority_ = p.id;
  fallback_record_ = stalls_.add(record);
}

Preference Simulation::retreat(RobotAgent& a, double t) {
  while (a.retreat_to >= 0 && (a.leg[a.retreat_to].p - a.p).norm() <= 1e-12) --a.retreat_to;
  // Skip what the robot wandered while stalled: head for the earliest recorded position in plain
  // sight (a bounded number of checks per step keeps the cost of long legs down).
  const double clearance = r_ + opt_.obstacle_margin;
  if (t - a.progress_at >= opt_.stall_seconds) {
    // Blocked for stall_seconds (retreating robots whose trajectories cross): it stops
    // retreating, so that the stall rules, and the fallback itself, can start afresh.
    const std::vector<Vec2>& route = a.follower.route();
    for (int j = a.follower.next(); j >= 1; --j)
      if (map_.segmentClear(a.p, route[j], clearance, a.follower.own(), a.follower.ownClearance())) {
        a.follower.setNext(j);
        break;
      }
    a.crumbs = {{a.p, a.follower.next()}};
    if (a.id == priority_) {
      endFallback(a, t, "was blocked");
      a.yield = YieldMode::None;
      a.resetProgress(t);
    } else {
      a.yield = YieldMode::Hold;
      a.hold_until = t + opt_.hold_seconds;
    }
    return {};
  }
  if (a.id == priority_) {
    // The priority robot stuck behind an object (pushed off its route): it retraces its leg only
    // until a waypoint of its route up to the one it was heading for is in plain sight.
    const std::vector<Vec2>& route = a.follower.route();
    for (int j = a.follower.next(); j >= 1; --j)
      if (map_.segmentClear(a.p, route[j], clearance, a.follower.own(), a.follower.ownClearance())) {
        a.follower.setNext(j);
        a.yield = YieldMode::None;
        a.resetProgress(t);
        return a.follower.prefer(a.p, map_, dt_, speed_, clearance);
      }
  }
  for (int j = 63, tried = -1; a.retreat_to > 0 && j >= 0; --j) {
    const int earliest = std::max(0, a.retreat_to - 1 - j * j);
    if (earliest == tried) continue;
    tried = earliest;
    if (map_.segmentClear(a.p, a.leg[earliest].p, clearance, a.follower.own(), a.follower.ownClearance())) {
      a.retreat_to = earliest;
      break;
    }
  }
  if (a.retreat_to >= 0) return towards(a.p, a.leg[a.retreat_to].p, dt_, speed_);
  // Back at the start of its leg.
  if (a.phase == Phase::Path) {
    // At its home: it leaves the room; the trip restarts, so the partial path is not part of it.
    a.phase = Phase::Outside;
    a.ready_at = t + opt_.hold_seconds;
    a.left_at = t;
    a.leg.clear();
    a.yield = YieldMode::None;
    if (a.id == priority_) endFallback(a, t, "left the room");
    return {};
  }
  // At its grasp point, where its return begins.
  a.follower.setNext(1);
  a.crumbs = {{a.p, 1}};
  a.yield = YieldMode::Hold;
  a.hold_until = t + opt_.hold_seconds;
  return {};
}

void Simulation::endFallback(const RobotAgent& robot, double t, const char* what) {
  char text[80];
  std::snprintf(text, sizeof text, "; robot %d %s at t = %.1f s", robot.id, what, t);
  stalls_.note(fallback_record_, text);
  priority_ = -1;
  fallback_record_ = -1;
}

std::optional<StallRecord> Simulation::persistentStall(double t, double t_max) {
  std::vector<int> inside;
  Vec2 centre(0, 0);
  for (const RobotAgent& a : robots_)
    if (a.inside()) {
      inside.push_back(a.id);
      centre += a.p;
    }
  if (inside.empty()) last_event_ = t;  // robots waiting outside for their planned departures
  const bool timed_out = t > t_max;
  if (!timed_out && t - last_event_ < opt_.retime_seconds - detail::kTimeSlack) return std::nullopt;
  StallRecord record;
  record.robots = inside;
  // The stall is where the last stall of the robots was recorded (the robots' centre if none was).
  const bool recorded = stalls_.records().size() > stalls_at_arrival_;
  if (recorded) {
    record.place = stalls_.records().back().place;
    record.time = stalls_.records()[stalls_at_arrival_].time;
  } else {
    record.place = inside.empty() ? Vec2(0, 0) : Vec2(centre / static_cast<double>(inside.size()));
    record.time = last_event_;
  }
  char text[240];
  if (timed_out)
    std::snprintf(text, sizeof text,
                  "execution did not complete by t = %.1f s (bound: %.3g x planned makespan + %.3g s): ", t,
                  opt_.max_time_factor, opt_.max_time_extra);
  else
    std::snprintf(text, sizeof text,
                  "stall at (%.3f, %.3f) since t = %.1f s persisted (no arrival for %.3g s, to t = %.1f s): ",
                  record.place.x(), record.place.y(), record.time, opt_.retime_seconds, t);
  record.resolution = text + unfinished();
  return record;
}

void Simulation::priorityProgress(RobotAgent& a, double t) {
  if (!a.stalledFor(t, opt_.stall_seconds, opt_.stall_progress)) return;
  a.yield = YieldMode::Retreat;
  a.retreat_to = static_cast<int>(a.leg.size()) - 2;
  a.progress_at = t;
  // Said once per fallback: the priority robot may retrace several times.
  const char* text = "; the priority robot retraced its leg until its route was in sight";
  if (stalls_.records()[fallback_record_].resolution.find(text) == std::string::npos)
    stalls_.note(fallback_record_, text);
}

}  // namespace mrcr
