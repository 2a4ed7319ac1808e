// PlanState: see PlanState.hpp.
#include "instances/render/PlanState.hpp"

#include <algorithm>

namespace mrcr {
namespace {

// Position on the polyline path + return at t (clamped to its ends); linear between waypoints.
Vec2 positionOnTrip(const Trip& trip, double t) {
  std::vector<Waypoint> points = trip.path;
  points.insert(points.end(), trip.ret.begin(), trip.ret.end());
  const auto later =
      std::upper_bound(points.begin(), points.end(), t, [](double time, const Waypoint& w) { return time < w.t; });
  if (later == points.begin()) return points.front().p;
  if (later == points.end()) return points.back().p;
  const Waypoint& a = *(later - 1);
  const Waypoint& b = *later;
  const double s = b.t > a.t ? (t - a.t) / (b.t - a.t) : 1.0;
  return a.p + s * (b.p - a.p);
}

}  // namespace

const char* toString(RobotPhase phase) {
  switch (phase) {
    case RobotPhase::Out: return "travelling out";
    case RobotPhase::Pick: return "picking";
    case RobotPhase::Back: return "travelling back";
    case RobotPhase::Wait: return "waiting";
    case RobotPhase::Drop: return "dropping";
    case RobotPhase::Idle: return "idle";
  }
  return "?";
}

PlanState planStateAt(const Instance& instance, const Plan& plan, double time) {
  PlanState state;
  state.time = time;
  state.present.assign(instance.size(), true);
  state.robots.resize(static_cast<std::size_t>(plan.robots));
  for (int r = 0; r < plan.robots; ++r) state.robots[r].exit = instance.startExit(r);
  // The trip each robot departed last at or before `time`.
  std::vector<const Trip*> current(static_cast<std::size_t>(plan.robots), nullptr);
  for (const Trip& trip : plan.trips) {
    const int object = instance.indexOfId(trip.object);
    if (object >= 0 && trip.lift <= time) state.present[object] = false;
    const Trip*& last = current[static_cast<std::size_t>(trip.robot)];
    if (trip.path.front().t <= time && (!last || trip.path.front().t > last->path.front().t)) last = &trip;
  }
  for (int r = 0; r < plan.robots; ++r) {
    const Trip* trip = current[r];
    if (!trip) continue;
    RobotAt& at = state.robots[r];
    at.exit = trip->exit;
    const double home = trip->ret.back().t;
    if (time <= home) {
      at.inside = true;
      at.position = positionOnTrip(*trip, time);
      at.phase = time < trip->path.back().t ? RobotPhase::Out : time < trip->lift ? RobotPhase::Pick : RobotPhase::Back;
    } else {
      at.phase = time < trip->drop_start ? RobotPhase::Wait
                 : time < trip->drop_end ? RobotPhase::Drop
                                         : RobotPhase::Idle;
    }
    if (trip->lift <= time && time < trip->drop_end) at.carried = instance.indexOfId(trip->object);
  }
  return state;
}

}  // namespace mrcr
