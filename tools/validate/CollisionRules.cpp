// Robot-object collision (MODEL.md "Motion: collision with objects" and "Lookahead"): at every
// instant the robot's centre keeps distance >= r from every object still present, i.e. before
// its lift (never lifted: present forever), and from every static obstacle (present always).
// What is checked is the robot's time inside the room: path and return segments and the wait
// at the grasp point until lift; drops and the waits between trips happen outside (MODEL.md
// "Inside and outside"). A return is checked like a path: it need not retrace it. A robot moves
// linearly between waypoints, so the check is exact per segment: the part of the segment
// traversed while the object is present (cut at its lift time) against the rectangle, by
// RectDistance's closed form.
#include <algorithm>
#include <limits>
#include <map>
#include <tuple>
#include <utility>

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>

#include "tools/validate/Checks.hpp"
#include "tools/validate/RectDistance.hpp"

namespace mrcr::validate {
namespace {

constexpr double kForever = std::numeric_limits<double>::infinity();

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using IndexPoint = bg::model::point<double, 2, bg::cs::cartesian>;
using IndexBox = bg::model::box<IndexPoint>;
using IndexEntry = std::pair<IndexBox, int>;

enum class Leg { Path, Pick, Return };

const char* toString(Leg leg) {
  switch (leg) {
    case Leg::Path: return "on the path";
    case Leg::Pick: return "while picking";
    case Leg::Return: return "on the return";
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
  std::vector<Motion> motions;
  for (int i = 0; i < static_cast<int>(ctx.plan.trips.size()); ++i) {
    if (!ctx.legsPresent(i)) continue;
    const Trip& t = ctx.plan.trips[i];
    addLeg(motions, i, Leg::Path, t.path);
    addStill(motions, i, Leg::Pick, t.path.back().p, t.path.back().t, t.lift);
    addLeg(motions, i, Leg::Return, t.ret);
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
  // Objects first (index o < n), then static obstacles (index n + s), present forever.
  std::vector<Rectangle> rects;
  for (const Object& o : in.objects) rects.emplace_back(o);
  for (const Object& o : in.obstacles) rects.emplace_back(o);
  const int n = in.size();
  auto gone = [&](int o) { return o < n ? ctx.lift_time[o] : kForever; };
  // Only a candidate filter: Boost's R-tree of each rectangle's circumscribed disc grown by r,
  // so a segment is tested (exactly, by RectDistance) only against rectangles near it. An
  // executed plan has hundreds of thousands of segments.
  std::vector<IndexEntry> entries;
  for (int o = 0; o < static_cast<int>(rects.size()); ++o) {
    const Vec2 c = rects[o].center();
    const double reach = rects[o].circumradius() + r;
    entries.emplace_back(IndexBox({c.x() - reach, c.y() - reach}, {c.x() + reach, c.y() + reach}), o);
  }
  const bgi::rtree<IndexEntry, bgi::quadratic<16>> index(entries.begin(), entries.end());
  std::vector<IndexEntry> near_segment;

  // The deepest contact per (trip, leg, object): one line per offence, not one per segment.
  std::map<std::tuple<int, Leg, int>, Contact> worst;
  for (const Motion& m : timelines(ctx)) {
    const IndexBox span({std::min(m.a.x(), m.b.x()), std::min(m.a.y(), m.b.y())},
                        {std::max(m.a.x(), m.b.x()), std::max(m.a.y(), m.b.y())});
    near_segment.clear();
    index.query(bgi::intersects(span), std::back_inserter(near_segment));
    for (const auto& [box, o] : near_segment) {
      const double until = gone(o);
      if (!(m.ta < until)) continue;
      const Rectangle& rect = rects[o];
      if (pointToSegment(rect.center(), m.a, m.b).distance > rect.circumradius() + r) continue;
      // The part of the motion while the object is present: [ta, min(tb, gone)].
      Vec2 b = m.b;
      double tb = m.tb;
      if (m.tb > until) {
        b = m.a + (until - m.ta) / (m.tb - m.ta) * (m.b - m.a);
        tb = until;
      }
      const Rectangle::Approach near = rect.closestApproach(m.a, b);
      if (!(near.distance < allowed)) continue;
      const double when = m.ta + near.s * (tb - m.ta);
      auto [it, fresh] = worst.try_emplace({m.trip, m.leg, o}, Contact{near.distance, when});
      if (!fresh && near.distance < it->second.clearance) it->second = {near.distance, when};
    }
  }
  for (const auto& [key, contact] : worst) {
    const auto& [trip, leg, o] = key;
    if (o >= n) {
      ctx.report(ViolationKind::Collision, trip, contact.time, contact.clearance, r,
                 cat("clearance ", contact.clearance, " < r ", r, " to static obstacle ", o - n, " ", toString(leg)))
          .static_obstacle = o - n;
      continue;
    }
    const double until = gone(o);
    const std::string presence = until == kForever ? "never lifted" : cat("present until its lift at t=", until);
    ctx.report(ViolationKind::Collision, trip, contact.time, contact.clearance, r,
               cat("clearance ", contact.clearance, " < r ", r, " to object ", in.objects[o].id, " (", presence, ") ",
                   toString(leg)))
        .obstacle = in.objects[o].id;
  }
}

}  // namespace mrcr::validate
