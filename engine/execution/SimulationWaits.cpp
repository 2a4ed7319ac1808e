// The waiting rules of the Simulation (MODEL.md "Inside and outside", "Robot-robot separation",
// "Lookahead"): when a robot may enter the room, when the goal of its leg (grasp point or home)
// is taken by another robot, and how a robot that yields backs off. They are what turns ORCA,
// which only avoids collisions, into executions that complete: reactive avoidance alone
// deadlocks when two robots need the same spot.
#include <algorithm>
#include <cmath>

#include "engine/execution/Simulation.hpp"
#include "engine/execution/SimulationDetail.hpp"

namespace mrcr {

using detail::hashUniform;
using detail::kTimeSlack;

bool Simulation::homeClear(int exit, double t, int self) const {
  // MODEL.md "Robot-robot separation": a robot that arrives home at t is still inside at t.
  // Nor does it depart while robots queue to come home here: it would have to push out through
  // them, and they wait for the home it stands on.
  const Vec2 home = in_.home(exit);
  for (const RobotAgent& b : robots_) {
    if (b.id == self) continue;
    const bool present = b.inside() || b.left_at >= t - kTimeSlack;
    const double d = (b.p - home).norm();
    if (present && d < 2 * r_ + opt_.home_margin) return false;
    // One holding for its turn in the home zone's order waits for this departure.
    if (b.phase == Phase::Return && !b.waiting_for_zone && (b.follower.goal() - home).norm() <= 1e-9 &&
        d < 2 * r_ + opt_.goal_standoff + opt_.queue_margin)
      return false;
  }
  return true;
}

bool Simulation::zoneTurn(const RobotAgent& a, int exit, double t) {
  // Suspended during the completion fallback, whose priority robot must not wait for a turn.
  if (!zone_.enabled() || priority_ >= 0) return true;
  zone_.ask(exit, a, t);
  zone_.update(robots_);
  return zone_.isHead(exit, a.id);
}

void Simulation::holdForZone(RobotAgent& a, double t, Preference& pref) {
  const int exit = out_[a.trips[a.current]].exit;
  const Vec2 home = in_.home(exit);
  const double d = (a.p - home).norm();
  // A return that starts in the zone (it picked there) is in it already: holding would block it.
  if (!zone_.enabled() || d > zone_.holdDistance() || (a.leg.front().p - home).norm() <= zone_.holdDistance()) return;
  if (zoneTurn(a, exit, t)) return;
  a.waiting_for_zone = true;
  // Standing still, ORCA still makes way; pushed into the zone that way, it steps back out.
  const double edge = zone_.radius() + 0.5 * (zone_.holdDistance() - zone_.radius());
  pref = d < edge - 1e-9 && d > 1e-9 ? towards(a.p, home + (a.p - home) / d * edge, dt_, speed_) : Preference{};
  pref.lands = false;
}

bool Simulation::pathOpen(const RobotAgent& a) const {
  // MODEL.md "Lookahead": the planned path may cross objects that the plan lifts first. A robot
  // departs only when each of those is already being picked, so that it waits inside for at
  // most a pick and never stands in the way of the robot that has yet to come for the object.
  const std::vector<Waypoint>& path = plan_.trips[a.trips[a.current]].path;
  const int own = in_.indexOfId(plan_.trips[a.trips[a.current]].object);
  std::vector<int> blocking;
  for (std::size_t i = 1; i < path.size(); ++i) {
    map_.blockers(path[i - 1].p, path[i].p, r_, blocking);
    for (int o : blocking) {
      if (o == own) continue;
      const bool picked = std::any_of(robots_.begin(), robots_.end(), [&](const RobotAgent& b) {
        return b.phase == Phase::Pick && in_.indexOfId(plan_.trips[b.trips[b.current]].object) == o;
      });
      if (!picked) return false;
    }
  }
  return true;
}

bool Simulation::goalTaken(const RobotAgent& a) const {
  // Another robot inside stands within 2 r of a's goal. Two robots that wait for goals near each
  // other (two returns to one home) do not wait for each other: the one with the earlier
  // planned event goes first.
  const Vec2& goal = a.follower.goal();
  for (const RobotAgent& b : robots_) {
    if (b.id == a.id || !b.inside() || (b.p - goal).norm() >= 2 * r_ + opt_.home_margin) continue;
    // Same goal (two returns to one home): the nearer goes first, so no one has to pass the
    // others. Different goals: the earlier planned event.
    const bool same = (b.follower.goal() - goal).norm() <= 1e-9;
    const double ka = same ? (a.p - goal).norm() : a.planned_event;
    const double kb = same ? (b.p - goal).norm() : b.planned_event;
    const bool a_first = ka < kb || (ka == kb && a.id < b.id);
    if (b.waiting_for_goal && a_first) continue;
    return true;
  }
  return false;
}

bool Simulation::goalBeingFreed(const RobotAgent& a, double t) const {
  // Every robot on a's goal is picking (it leaves after the pick) or has shortened its own route
  // within stall_seconds (it is on its way). Otherwise the wait may be circular (each of two
  // robots by the other's goal, in a gap by the exit) and must count towards a stall.
  const Vec2& goal = a.follower.goal();
  for (const RobotAgent& b : robots_) {
    if (b.id == a.id || !b.inside() || (b.p - goal).norm() >= 2 * r_ + opt_.home_margin) continue;
    if (b.phase != Phase::Pick && t - b.advanced_at >= opt_.stall_seconds - kTimeSlack) return false;
  }
  return true;
}

const Vec2* Simulation::goalOfOtherUnder(const RobotAgent& a) const {
  // A waiting robot must not itself stand on the goal of a robot that is not waiting.
  for (const RobotAgent& b : robots_)
    if (b.id != a.id && b.moving() && !b.waiting_for_goal && b.yield == YieldMode::None &&
        (b.follower.goal() - a.p).norm() < 2 * r_ + opt_.home_margin)
      return &b.follower.goal();
  return nullptr;
}

Preference Simulation::backOff(RobotAgent& a, double t) {
  while (a.crumbs.size() > 1 && (a.crumbs.back().p - a.p).norm() <= 1e-9) a.crumbs.pop_back();
  const bool at_start = a.crumbs.size() == 1 && (a.crumbs.front().p - a.p).norm() <= 1e-9;
  // Backing off ends after backoff_distance, at the leg's start, or at its deadline (when it is
  // blocked itself).
  if (a.backed >= opt_.backoff_distance || at_start || t >= a.backoff_until) {
    a.follower.setNext(a.crumbs.back().next);
    a.backoff_failed = !at_start && a.backed < 0.2 * opt_.backoff_distance;
    if (at_start && a.phase == Phase::Path) {
      // Back at its home: it leaves the room and departs again once the hold is over. The trip
      // restarts, so the partial path is not part of the plan.
      stalls_.leftRoom(a);
      a.phase = Phase::Outside;
      a.ready_at = t + opt_.hold_seconds;
      a.left_at = t;
      a.leg.clear();
      a.yield = YieldMode::None;
      return {};
    }
    a.yield = YieldMode::Hold;
    a.hold_until = t + opt_.hold_seconds;
    return {};
  }
  if (t - a.backoff_since >= 1.0 && a.backed < 0.1 * opt_.backoff_distance) {
    // Its own trajectory is blocked (by the robot it yields to, typically): it escapes in a
    // seeded direction instead; ORCA and the exact checks keep that motion safe.
    const double angle = 2 * M_PI * hashUniform(opt_.seed, a.id, static_cast<std::uint64_t>(a.stall_record), 3);
    Preference pref;
    pref.velocity = speed_ * Vec2(std::cos(angle), std::sin(angle));
    return pref;
  }
  return towards(a.p, a.crumbs.back().p, dt_, speed_);
}

}  // namespace mrcr
