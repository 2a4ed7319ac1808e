// Simulation: see Simulation.hpp for the step. MODEL.md sections cited where each rule is kept.
#include "engine/execution/Simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "engine/execution/PairSeparation.hpp"
#include "engine/execution/SimulationDetail.hpp"
#include "engine/execution/WaypointMerge.hpp"

namespace mrcr {

using detail::hashUniform;
using detail::kTimeSlack;

namespace {

// Centres are kept 2 r + kPairMargin apart, so rounding never takes them below 2 r.
constexpr double kPairMargin = 1e-7;

std::vector<Vec2> positions(const std::vector<Waypoint>& w) {
  std::vector<Vec2> out;
  out.reserve(w.size());
  for (const Waypoint& x : w) out.push_back(x.p);
  return out;
}

}  // namespace

Simulation::Simulation(const Instance& instance, const Plan& plan, const ExecutionOptions& options)
    : in_(instance),
      plan_(plan),
      opt_(options),
      r_(instance.robot.radius),
      // A relative margin below v so that no segment is ever measured faster than v.
      speed_(instance.robot.max_speed * (1 - 1e-9)),
      dt_(options.time_step),
      map_(instance),
      stalls_(options, instance.robot.radius, instance.robot.max_speed),
      zone_(instance, options),
      min_separation_(std::numeric_limits<double>::infinity()) {
  for (const Exit& e : in_.exits) queues_.emplace_back(e.capacity);
  robots_.resize(plan.robots);
  out_ = plan.trips;
  for (int i = 0; i < plan.robots; ++i) {
    robots_[i].id = i;
    robots_[i].exit = in_.startExit(i);
  }
  for (int t = 0; t < static_cast<int>(plan.trips.size()); ++t) robots_[plan.trips[t].robot].trips.push_back(t);
  for (RobotAgent& a : robots_) {
    std::stable_sort(a.trips.begin(), a.trips.end(),
                     [&](int x, int y) { return plan.trips[x].path.front().t < plan.trips[y].path.front().t; });
    if (a.trips.empty())
      a.phase = Phase::Done;
    else
      a.ready_at = plan.trips[a.trips.front()].path.front().t;
  }
  move_.assign(robots_.size(), Vec2(0, 0));
  pref_.assign(robots_.size(), Preference{});
  exact_.assign(robots_.size(), false);
}

void Simulation::liftFinishedPicks(double t) {
  // MODEL.md "A trip" 2: lift >= arrival + pick_time; the object disappears at the lift.
  for (RobotAgent& a : robots_) {
    if (a.phase != Phase::Pick || t < a.pick_until - kTimeSlack) continue;
    Trip& trip = out_[a.trips[a.current]];
    trip.lift = std::max(t, a.pick_until);
    map_.remove(in_.indexOfId(trip.object));
    a.phase = Phase::Return;
    a.leg = {{a.p, trip.lift}};
    // The plan's return runs grasp point -> home of the trip's exit; it ends exactly there.
    std::vector<Vec2> route = positions(plan_.trips[a.trips[a.current]].ret);
    route.front() = a.p;
    route.back() = in_.home(trip.exit);
    a.follower = TripFollower(route, -1, 0);
    a.crumbs = {{a.p, 1}};
    a.planned_event = plan_.trips[a.trips[a.current]].ret.back().t;
    a.yield = YieldMode::None;
    if (priority_ >= 0) {  // the completion fallback: it holds until the priority robot arrives
      a.yield = YieldMode::Hold;
      a.hold_until = t + opt_.hold_seconds;
    }
    a.resetProgress(t);
  }
}

void Simulation::enterRoom(RobotAgent& a, double t) {
  const Trip& planned = plan_.trips[a.trips[a.current]];
  Trip& trip = out_[a.trips[a.current]];
  const double departure = std::max(t, a.ready_at);
  a.phase = Phase::Path;
  a.p = in_.home(a.exit);
  a.velocity = Vec2(0, 0);
  a.leg = {{a.p, departure}};
  std::vector<Vec2> route = positions(planned.path);
  route.front() = a.p;
  route.back() = trip.grasp;
  const int own = in_.indexOfId(trip.object);
  // Against its own object the robot may come as close as its planned grasp point.
  const double grasp_clearance = map_.clearanceTo(own, trip.grasp);
  a.follower = TripFollower(route, own, std::min(r_ + ObstacleMap::kExactMargin, grasp_clearance - 1e-9));
  a.crumbs = {{a.p, 1}};
  a.planned_event = planned.path.back().t;
  a.yield = YieldMode::None;
  a.resetProgress(departure);
}

void Simulation::departures(double t) {
  zone_.update(robots_);
  // The completion fallback empties the room first, unless the priority robot waits before a
  // lookahead crossing whose object a robot still outside is to lift.
  if (priority_ >= 0 && !robots_[priority_].waiting_for_object) return;
  for (RobotAgent& a : robots_) {
    if (a.phase != Phase::Outside || t < a.ready_at - kTimeSlack) continue;
    if (!pathOpen(a) || !zoneTurn(a, a.exit, t)) continue;
    if (homeClear(a.exit, t, a.id)) enterRoom(a, t);
  }
}

void Simulation::chooseMotions(long step, double t) {
  std::vector<OrcaLine> lines;
  std::vector<ObstacleEdge> edges;
  std::vector<std::pair<double, int>> near;
  const double orca_radius = r_ + opt_.robot_margin;
  const double obstacle_radius = r_ + opt_.obstacle_margin;
  for (RobotAgent& a : robots_) {
    move_[a.id] = Vec2(0, 0);
    exact_[a.id] = false;
    pref_[a.id] = Preference{};
    if (!a.moving()) continue;
    if (a.yield == YieldMode::Retreat) {  // the completion fallback: exactly along its trajectory
      pref_[a.id] = retreat(a, t);
      if (!a.moving()) continue;
      move_[a.id] = pref_[a.id].velocity * dt_;
      exact_[a.id] = pref_[a.id].lands;
      continue;
    }
    if (a.yield == YieldMode::Hold && t >= a.hold_until - kTimeSlack && priority_ < 0) {
      a.yield = YieldMode::None;
      a.resetProgress(t);
    }
    Preference pref;  // holding: stand, but still make way (ORCA with no preferred velocity)
    if (a.yield == YieldMode::BackOff) pref = backOff(a, t);
    if (!a.moving()) continue;  // backed off to its home and left
    a.waiting_for_goal = false;
    a.waiting_for_zone = false;
    if (a.yield == YieldMode::None) {
      pref = a.follower.prefer(a.p, map_, dt_, speed_, obstacle_radius);
      const double to_goal = (a.follower.goal() - a.p).norm();
      if (a.phase == Phase::Return) holdForZone(a, t, pref);
      if (!a.waiting_for_zone && to_goal < 2 * r_ + opt_.goal_standoff && goalTaken(a)) {
        // Its grasp point or home is taken: wait clear of it, moving straight away while within
        // 2 r of it or of the goal of a robot that does not wait.
        a.waiting_for_goal = true;
        a.goal_freeing = goalBeingFreed(a, t);
        const auto away = [&](const Vec2& g) {
          return towards(a.p, g + (a.p - g).normalized() * (2 * r_ + opt_.goal_standoff), dt_, speed_);
        };
        const Vec2* other_goal = goalOfOtherUnder(a);
        if (to_goal < 2 * r_ + opt_.home_margin)
          pref = away(a.follower.goal());
        else if (other_goal)
          pref = away(*other_goal);
        else
          pref = Preference{};
        pref.lands = false;
      }
    }
    a.waiting_for_object = pref.waiting_for_object;

    near.clear();
    for (const RobotAgent& b : robots_)
      if (b.id != a.id && b.inside() && (b.p - a.p).norm() < opt_.neighbour_distance)
        near.emplace_back((b.p - a.p).norm(), b.id);
    std::sort(near.begin(), near.end());
    if (near.size() > static_cast<std::size_t>(opt_.max_neighbours)) near.resize(opt_.max_neighbours);

    // Symmetric encounters (two robots exactly head-on) are ORCA's blind spot; a tiny seeded
    // perturbation breaks them. Never on the approach to a landing, which must be exact.
    if (!near.empty() && !pref.lands && pref.velocity.squaredNorm() > 0) {
      const double angle = 2 * M_PI * hashUniform(opt_.seed, a.id, step, 1);
      const double size = opt_.perturbation * in_.robot.max_speed * hashUniform(opt_.seed, a.id, step, 2);
      pref.velocity += size * Vec2(std::cos(angle), std::sin(angle));
    }

    lines.clear();
    const OrcaAgent self{a.p, a.velocity, orca_radius};
    const double own_radius =
        std::min(obstacle_radius, a.follower.own() >= 0 ? a.follower.ownClearance() - 1e-9 : obstacle_radius);
    map_.edgesNear(a.p, opt_.time_horizon_obstacles * in_.robot.max_speed + obstacle_radius, obstacle_radius,
                   a.phase == Phase::Path ? a.follower.own() : -1, own_radius, edges);
    addObstacleLines(self, edges, opt_.time_horizon_obstacles, lines);
    map_.addBoxLines(a.p, dt_, 2 * in_.robot.max_speed * dt_, lines);
    const std::size_t hard = lines.size();
    for (const auto& [dist, j] : near) {
      const RobotAgent& b = robots_[j];
      // A picking or retreating robot does not avoid: it leaves all the avoidance to this one.
      const bool avoids = b.moving() && b.yield != YieldMode::Retreat;
      addRobotLine(self, {b.p, b.velocity, orca_radius, avoids ? 0.5 : 1.0}, opt_.time_horizon, dt_, lines);
    }
    // The obstacle lines only stand in for the exact check, conservatively (their horizon slows
    // every approach to an object, and grasp points and waypoints lie next to objects): a
    // preferred velocity that every robot line admits and whose step is exactly clear is taken
    // as it is.
    bool admissible = std::clamp(pref.velocity.norm(), 0.0, speed_) == pref.velocity.norm();
    for (std::size_t l = hard; admissible && l < lines.size(); ++l)
      admissible = det(lines[l].direction, lines[l].point - pref.velocity) <= 0;
    const int own = a.phase == Phase::Path ? a.follower.own() : -1;
    if (admissible && map_.safeFraction(a.p, a.p + pref.velocity * dt_, own, a.follower.ownClearance()) == 1) {
      move_[a.id] = pref.velocity * dt_;
      exact_[a.id] = pref.lands;
      pref_[a.id] = pref;
      continue;
    }
    const Vec2 u = solveOrca(lines, hard, speed_, pref.velocity);
    move_[a.id] = u * dt_;
    exact_[a.id] = pref.lands && (u - pref.velocity).norm() <= 1e-12;
    pref_[a.id] = pref;
  }
}

void Simulation::fixMotions() {
  // Objects, obstacles and the box: cut each step where its clearance would fall below r.
  for (RobotAgent& a : robots_) {
    if (!a.moving() || move_[a.id].squaredNorm() == 0) continue;
    const int own = a.phase == Phase::Path ? a.follower.own() : -1;
    const double s = map_.safeFraction(a.p, a.p + move_[a.id], own, a.follower.ownClearance());
    if (s < 1) {
      move_[a.id] *= s;
      exact_[a.id] = false;
    }
  }
  // Robots: in priority order, each against the motions fixed before it and the others standing.
  std::vector<int> order;
  for (const RobotAgent& a : robots_)
    if (a.moving() && move_[a.id].squaredNorm() > 0) order.push_back(a.id);
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) {
    const RobotAgent &a = robots_[x], &b = robots_[y];
    // Retreating robots first, the one with least left to retrace first (the completion fallback).
    const bool ra = a.yield == YieldMode::Retreat, rb = b.yield == YieldMode::Retreat;
    if (ra != rb) return ra;
    if (ra) return a.retreat_to < b.retreat_to;
    const bool ya = a.yield != YieldMode::None, yb = b.yield != YieldMode::None;
    if (ya != yb) return !ya;
    return a.planned_event < b.planned_event;
  });
  std::vector<bool> fixed(robots_.size(), false);
  const double separation = 2 * r_ + kPairMargin;
  for (int i : order) {
    RobotAgent& a = robots_[i];
    double f = 1;
    for (int pass = 0; pass < 4; ++pass) {
      bool changed = false;
      for (const RobotAgent& b : robots_) {
        if (b.id == i || !b.inside()) continue;
        const Vec2 b1 = fixed[b.id] ? Vec2(b.p + move_[b.id]) : b.p;
        if ((a.p - b.p).norm() > separation + move_[i].norm() + (b1 - b.p).norm()) continue;
        const double g = allowedFraction(a.p, f * move_[i], b.p, b1, separation);
        if (g < 1) {
          f *= g;
          changed = true;
        }
      }
      if (!changed) break;
      if (pass == 3) f = 0;  // no fraction found that suits every neighbour: stand still
    }
    if (f < 1) {
      move_[i] *= f;
      exact_[i] = false;
    }
    fixed[i] = true;
  }
  // The smallest distance of two robots inside over this step.
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    if (!robots_[i].inside()) continue;
    for (std::size_t j = i + 1; j < robots_.size(); ++j) {
      if (!robots_[j].inside()) continue;
      const Vec2 d0 = robots_[i].p - robots_[j].p;
      if (d0.norm() > min_separation_ + move_[i].norm() + move_[j].norm()) continue;
      min_separation_ = std::min(min_separation_, closestApproach(d0, d0 + move_[i] - move_[j]));
    }
  }
}

void Simulation::arrive(RobotAgent& a, double t_end) {
  if (a.id == priority_) endFallback(a, t_end, "arrived");
  last_arrival_ = t_end;
  last_event_ = t_end;
  stalls_at_arrival_ = stalls_.records().size();
  Trip& trip = out_[a.trips[a.current]];
  if (a.phase == Phase::Path) {
    trip.path = mergeCollinear(a.leg);
    a.phase = Phase::Pick;
    a.pick_until = t_end + in_.robot.pick_time;
    a.velocity = Vec2(0, 0);
    return;
  }
  // Home: the robot leaves the room and drops outside (MODEL.md "Inside and outside").
  trip.ret = mergeCollinear(a.leg);
  const ExitQueue::Slot slot = queues_[trip.exit].drop(t_end, in_.robot.drop_time);
  trip.drop_start = slot.start;
  trip.drop_end = slot.end;
  a.left_at = t_end;
  a.exit = trip.exit;
  a.velocity = Vec2(0, 0);
  a.leg.clear();
  a.crumbs.clear();
  ++a.current;
  if (a.current == a.trips.size()) {
    a.phase = Phase::Done;
    return;
  }
  a.phase = Phase::Outside;
  a.ready_at = std::max(slot.end, plan_.trips[a.trips[a.current]].path.front().t);
}

void Simulation::advance(double t_end) {
  for (RobotAgent& a : robots_) {
    if (!a.moving()) continue;
    const Vec2 before = a.p;
    a.p = exact_[a.id] ? pref_[a.id].landing : Vec2(a.p + move_[a.id]);
    a.velocity = (a.p - before) / dt_;
    a.leg.push_back({a.p, t_end});
    const double moved = (a.p - before).norm();
    if (a.yield == YieldMode::Retreat && moved > 1e-9) a.progress_at = t_end;
    if (a.yield == YieldMode::BackOff)
      a.backed += moved;
    else if (moved > 1e-9 && !a.waiting_for_goal && a.yield != YieldMode::Retreat)
      a.crumbs.push_back({a.p, a.follower.next()});
    if (a.yield == YieldMode::None && a.p == a.follower.goal()) {
      arrive(a, t_end);
      continue;
    }
    if (a.yield == YieldMode::None && priority_ < 0) stalls_.check(robots_, a.id, t_end);
    if (a.id == priority_ && a.yield == YieldMode::None) priorityProgress(a, t_end);
  }
}

std::string Simulation::unfinished() const {
  std::string s;
  char buf[160];
  for (const RobotAgent& a : robots_) {
    if (a.phase == Phase::Done) continue;
    const char* doing = a.phase == Phase::Path     ? "on its path to object"
                        : a.phase == Phase::Return ? "returning object"
                        : a.phase == Phase::Pick   ? "picking object"
                                                   : "waiting to depart for object";
    const Vec2 at = a.phase == Phase::Outside ? in_.home(a.exit) : a.p;
    std::snprintf(buf, sizeof buf, "%srobot %d at (%.3f, %.3f) %s %d", s.empty() ? "" : ", ", a.id, at.x(), at.y(),
                  doing, plan_.trips[a.trips[a.current]].object);
    s += buf;
  }
  return s;
}

SimulationResult Simulation::run() {
  SimulationResult result;
  // Bounded simulated time (ExecutionOptions::max_time_factor, max_time_extra).
  const double t_max = opt_.max_time_factor * plan_.makespan + opt_.max_time_extra;
  long step = 0;
  for (;; ++step) {
    const double t = static_cast<double>(step) * dt_;
    liftFinishedPicks(t);
    departures(t);
    // The completion fallback (SimulationFallback.cpp): a stall that yielding has not settled.
    if (priority_ < 0 && stalls_.records().size() > stalls_at_arrival_ &&
        t - stalls_.records()[stalls_at_arrival_].time >= opt_.fallback_seconds - kTimeSlack)
      startFallback(t);
    if (std::all_of(robots_.begin(), robots_.end(), [](const RobotAgent& a) { return a.phase == Phase::Done; })) break;
    if (auto stall = persistentStall(t, t_max)) {
      result.failure = stall->resolution;
      result.abandoned = std::move(stall);
      result.abandoned_at = t;
      result.steps = step;
      result.stalls = stalls_.records();
      return result;
    }
    chooseMotions(step, t);
    fixMotions();
    advance(static_cast<double>(step + 1) * dt_);
  }
  result.completed = true;
  result.trips = out_;
  result.min_separation = min_separation_;
  result.steps = step;
  result.stalls = stalls_.records();
  return result;
}

}  // namespace mrcr
