// Robot-object collision (MODEL.md "Motion: collision with objects" and "Lookahead"): at every
// instant the robot's centre keeps distance >= r from every object still present, i.e. before
// its lift (never lifted: present forever). Each robot's whole timeline is checked: path and
// return segments, the wait at the grasp point until lift, the wait at home until drop_end and
// the time at home between and after its trips. A robot moves linearly between waypoints, so
// the check is exact per segment: the part of the segment traversed while the object is present
// (cut at its lift time) against the rectangle, by RectDistance's closed form.
#include <algorithm>
#include <limits>
#include <map>
#include <tuple>

#include "tools/validate/Checks.hpp"
#include "tools/validate/RectDistance.hpp"

namespace mrcr::validate {
namespace {

constexpr double kForever = std::numeric_limits<double>::infinity();

enum class Leg { Path, Pick, Return, Drop, AtHome };

const char* toString(Leg leg) {
  switch (leg) {
    case Leg::Path: return "on the path";
    case Leg::Pick: return "while picking";
    case Leg::Return: return "on the return";
    case Leg::Drop: return "while dropping";
    case Leg::AtHome: return "waiting at home";
  }
  return "";
}

// The robot moves linearly from a at time ta to b at time tb (a == b: it stands still).
struct Motion {
  int trip;
  Leg leg;
  Vec2 a;
  double ta;
  Vec2 b;
  double tb;
};

void addLeg(std::vector<Motion>& out, int trip, Leg leg, const std::vector<Waypoint>& w) {
  for (std::size_t i = 1; i < w.size(); ++i)
    if (w[i].t >= w[i - 1].t) out.push_back({trip, leg, w[i - 1].p, w[i - 1].t, w[i].p, w[i].t});
}

void addStill(std::vector<Motion>& out, int trip, Leg leg, const Vec2& p, double from, double to) {
  if (to > from) out.push_back({trip, leg, p, from, p, to});
}

std::vector<Motion> timelines(const CheckContext& ctx) {
  const Plan& plan = ctx.plan;
  std::vector<Motion> motions;
  std::vector<std::vector<int>> by_robot(std::max(plan.robots, 0));
  for (int i = 0; i < static_cast<int>(plan.trips.size()); ++i) {
    if (!ctx.legsPresent(i)) continue;
    const Trip& t = plan.trips[i];
    addLeg(motions, i, Leg::Path, t.path);
    addStill(motions, i, Leg::Pick, t.path.back().p, t.path.back().t, t.lift);
    addLeg(motions, i, Leg::Return, t.ret);
    addStill(motions, i, Leg::Drop, t.ret.back().p, t.ret.back().t, t.drop_end);
    if (ctx.robotValid(i)) by_robot[t.robot].push_back(i);
  }
  // Between trips the robot stands where its last return ended (at home); before its first
  // trip, at the home of exit 0 from time 0.
  for (std::vector<int>& trips : by_robot) {
    std::stable_sort(trips.begin(), trips.end(), [&](int a, int b) {
      return plan.trips[a].path.front().t < plan.trips[b].path.front().t;
    });
    Vec2 at = ctx.instance.home(0);
    double since = 0;
    for (int i : trips) {
      addStill(motions, i, Leg::AtHome, at, since, plan.trips[i].path.front().t);
      at = plan.trips[i].ret.back().p;
      since = plan.trips[i].drop_end;
    }
    if (!trips.empty()) addStill(motions, trips.back(), Leg::AtHome, at, since, kForever);
  }
  return motions;
}

struct Contact {
  double clearance;
  double time;
};

}  // namespace

void checkCollisions(CheckContext& ctx) {
  const Instance& in = ctx.instance;
  const double r = in.robot.radius;
  const double allowed = r - ctx.tol.length;
  std::vector<Rectangle> rects;
  for (const Object& o : in.objects) rects.emplace_back(o);

  // The deepest contact per (trip, leg, object): one line per offence, not one per segment.
  std::map<std::tuple<int, Leg, int>, Contact> worst;
  for (const Motion& m : timelines(ctx)) {
    for (int o = 0; o < in.size(); ++o) {
      const double gone = ctx.lift_time[o];
      if (!(m.ta < gone)) continue;
      const Rectangle& rect = rects[o];
      if (pointToSegment(rect.center(), m.a, m.b).distance > rect.circumradius() + r) continue;
      // The part of the motion while the object is present: [ta, min(tb, gone)].
      Vec2 b = m.b;
      double tb = m.tb;
      if (m.tb > gone) {
        b = m.a + (gone - m.ta) / (m.tb - m.ta) * (m.b - m.a);
        tb = gone;
      }
      const Rectangle::Approach near = rect.closestApproach(m.a, b);
      if (!(near.distance < allowed)) continue;
      const double when = tb == kForever ? m.ta : m.ta + near.s * (tb - m.ta);
      auto [it, fresh] = worst.try_emplace({m.trip, m.leg, o}, Contact{near.distance, when});
      if (!fresh && near.distance < it->second.clearance) it->second = {near.distance, when};
    }
  }
  for (const auto& [key, contact] : worst) {
    const auto& [trip, leg, o] = key;
    const double gone = ctx.lift_time[o];
    const std::string presence =
        gone == kForever ? "never lifted" : cat("present until its lift at t=", gone);
    ctx.report(ViolationKind::Collision, trip, contact.time, contact.clearance, r,
               cat("clearance ", contact.clearance, " < r ", r, " to object ", in.objects[o].id,
                   " (", presence, ") ", toString(leg)))
        .obstacle = in.objects[o].id;
  }
}

}  // namespace mrcr::validate
