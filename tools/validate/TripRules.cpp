// The rules of one trip in isolation (MODEL.md "Motion" and "A trip" steps 1-4): where its legs
// end, their timing and speed, the box (path and return alike: a return need not retrace the
// path), the grasp reach, pick and drop durations. Where a path starts depends on the robot's
// previous trip, so that rule lives with the rules between trips in ScheduleRules.cpp.
#include <algorithm>
#include <cmath>
#include <limits>

#include "tools/validate/Checks.hpp"
#include "tools/validate/RectDistance.hpp"

namespace mrcr::validate {
namespace {

// The points a leg visits in order, a wait (a repeated point) counted once.
std::vector<Vec2> distinctPoints(const std::vector<Waypoint>& leg, double same) {
  std::vector<Vec2> points;
  for (const Waypoint& w : leg)
    if (points.empty() || (w.p - points.back()).norm() > same) points.push_back(w.p);
  return points;
}

// Time order, speed and box of one leg; each reported once per leg, at its worst offence.
void checkLeg(CheckContext& ctx, int trip, const std::vector<Waypoint>& leg, const char* name) {
  const Instance& in = ctx.instance;
  const Tolerances& tol = ctx.tol;
  const double r = in.robot.radius, v = in.robot.max_speed;

  for (std::size_t i = 1; i < leg.size(); ++i)
    if (!(leg[i].t >= leg[i - 1].t)) {
      ctx.report(
          ViolationKind::TimeOrder, trip, leg[i].t, leg[i].t, leg[i - 1].t,
          cat(name, " waypoint ", i, " at t=", leg[i].t, " comes before waypoint ", i - 1, " at t=", leg[i - 1].t));
      break;
    }

  int fastest = -1;
  double worst_excess = 0, worst_speed = 0;
  for (std::size_t i = 1; i < leg.size(); ++i) {
    const double dt = leg[i].t - leg[i - 1].t;
    if (!(dt >= 0)) continue;  // reported as a time-order violation
    const double dist = (leg[i].p - leg[i - 1].p).norm();
    const double excess = dist - (v * dt * (1 + tol.speed_relative) + tol.length);
    if (excess > worst_excess) {
      worst_excess = excess;
      fastest = static_cast<int>(i) - 1;
      worst_speed = dt > 0 ? dist / dt : std::numeric_limits<double>::infinity();
    }
  }
  if (fastest >= 0)
    ctx.report(ViolationKind::TooFast, trip, leg[fastest].t, worst_speed, v,
               cat(name, " segment ", fastest, " -> ", fastest + 1, ": speed ", worst_speed, " > v ", v));

  int outside = -1;
  double worst_out = tol.length;
  for (std::size_t i = 0; i < leg.size(); ++i) {
    const Vec2& p = leg[i].p;
    const double out = std::max({r - p.x(), p.x() - (in.width - r), r - p.y(), p.y() - (in.height - r)});
    if (out > worst_out) {
      worst_out = out;
      outside = static_cast<int>(i);
    }
  }
  if (outside >= 0)
    ctx.report(ViolationKind::OutsideBox, trip, leg[outside].t, worst_out, 0.0,
               cat(name, " waypoint ", outside, " ", point(leg[outside].p), " is ", worst_out,
                   " outside [r, W-r] x [r, H-r] = [", r, ", ", in.width - r, "] x [", r, ", ", in.height - r, "]"));
}

}  // namespace

bool retracesPath(const Trip& t, double same) {
  std::vector<Vec2> forward = distinctPoints(t.path, same);
  std::reverse(forward.begin(), forward.end());
  const std::vector<Vec2> back = distinctPoints(t.ret, same);
  if (forward.size() != back.size()) return false;
  for (std::size_t i = 0; i < back.size(); ++i)
    if ((back[i] - forward[i]).norm() > same) return false;
  return true;
}

void checkTrip(CheckContext& ctx, int trip) {
  const Instance& in = ctx.instance;
  const Trip& t = ctx.plan.trips[trip];
  const Tolerances& tol = ctx.tol;
  const double r = in.robot.radius;

  if (!ctx.robotValid(trip))
    ctx.report(ViolationKind::RobotIndex, trip, Violation::kNone, t.robot, ctx.plan.robots,
               cat("robot ", t.robot, " is not in [0, ", ctx.plan.robots, ")"));
  if (!ctx.exitValid(trip))
    ctx.report(ViolationKind::ExitIndex, trip, Violation::kNone, t.exit, static_cast<double>(in.exits.size()),
               cat("exit ", t.exit, " is not in [0, ", in.exits.size(), ")"));
  if (t.path.empty()) ctx.report(ViolationKind::EmptyLeg, trip, Violation::kNone, 0, 1, "path has no waypoints");
  if (t.ret.empty()) ctx.report(ViolationKind::EmptyLeg, trip, Violation::kNone, 0, 1, "return has no waypoints");

  const int obj = ctx.object_index[trip];
  if (obj >= 0) {
    const double d = Rectangle(in.objects[obj]).distanceTo(t.grasp);
    const double g = in.robot.reach;
    if (d < r - tol.length || d > r + g + tol.length)
      ctx.report(
          ViolationKind::GraspReach, trip, t.path.empty() ? t.lift : t.path.back().t, d, d < r ? r : r + g,
          cat("grasp ", point(t.grasp), " is ", d, " from the object, not in [r, r+g] = [", r, ", ", r + g, "]"));
  }
  if (!ctx.legsPresent(trip)) return;

  checkLeg(ctx, trip, t.path, "path");
  checkLeg(ctx, trip, t.ret, "return");

  if (ctx.exitValid(trip)) {
    // MODEL.md "A trip" 3: the return ends at the home of the trip's exit, whichever exit.
    const Vec2 home = in.home(t.exit);
    const double end_off = (t.ret.back().p - home).norm();
    if (end_off > tol.length)
      ctx.report(ViolationKind::ReturnEnd, trip, t.ret.back().t, end_off, tol.length,
                 cat("return ends at ", point(t.ret.back().p), ", not at home ", point(home), " of exit ", t.exit));
  }
  const double arrive_off = (t.path.back().p - t.grasp).norm();
  if (arrive_off > tol.length)
    ctx.report(ViolationKind::PathEnd, trip, t.path.back().t, arrive_off, tol.length,
               cat("path ends at ", point(t.path.back().p), ", not at the grasp ", point(t.grasp)));

  const double t_arrive = t.path.back().t, pick = in.robot.pick_time;
  if (!(t.lift >= t_arrive + pick - tol.time))
    ctx.report(
        ViolationKind::PickTooShort, trip, t.lift, t.lift - t_arrive, pick,
        cat("lift at ", t.lift, " is ", t.lift - t_arrive, " after arrival at ", t_arrive, " < pick_time ", pick));

  const Waypoint& ret0 = t.ret.front();
  const double ret_off = (ret0.p - t.grasp).norm();
  if (ret_off > tol.length || !(std::abs(ret0.t - t.lift) <= tol.time))
    ctx.report(ViolationKind::ReturnStart, trip, ret0.t, ret0.t, t.lift,
               cat("return starts at ", point(ret0.p), " at t=", ret0.t, ", not at the grasp ", point(t.grasp),
                   " at lift t=", t.lift));

  const double t_home = t.ret.back().t, drop = in.robot.drop_time;
  if (!(t.drop_start >= t_home - tol.time))
    ctx.report(ViolationKind::DropBeforeArrival, trip, t.drop_start, t.drop_start, t_home,
               cat("drop starts at ", t.drop_start, " before arrival home at ", t_home));
  if (!(t.drop_end >= t.drop_start + drop - tol.time))
    ctx.report(
        ViolationKind::DropTooShort, trip, t.drop_start, t.drop_end - t.drop_start, drop,
        cat("drop [", t.drop_start, ", ", t.drop_end, "] lasts ", t.drop_end - t.drop_start, " < drop_time ", drop));
}

}  // namespace mrcr::validate
