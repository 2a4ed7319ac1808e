// Continuous-time robot-robot separation (see Separation.hpp) and its rule in the validator
// (MODEL.md "Motion: robot-robot separation"). Written by hand: no library computes the closest
// approach of two timed polylines, and the validator shares no motion code with the engine.
#include "tools/validate/Separation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tools/validate/Checks.hpp"

namespace mrcr {
namespace {

// One trip while the robot is inside: path then return, as one timed polyline. The wait at the
// grasp point is the segment from the path's last waypoint to the return's first.
struct Track {
  int trip;
  int robot;
  std::vector<Waypoint> w;
  double from() const { return w.front().t; }
  double to() const { return w.back().t; }
};

std::vector<Track> tracks(const Plan& plan) {
  std::vector<Track> out;
  for (int i = 0; i < static_cast<int>(plan.trips.size()); ++i) {
    const Trip& t = plan.trips[i];
    if (t.path.empty() || t.ret.empty()) continue;
    Track track{i, t.robot, {}};
    track.w.reserve(t.path.size() + t.ret.size());
    for (const auto* leg : {&t.path, &t.ret})
      for (const Waypoint& p : *leg)
        if (std::isfinite(p.t) && (track.w.empty() || p.t >= track.w.back().t)) track.w.push_back(p);
    if (!track.w.empty()) out.push_back(std::move(track));
  }
  return out;
}

// The segment holding instant t: the last i with w[i].t <= t, at most the last segment.
std::size_t segmentAt(const std::vector<Waypoint>& w, double t) {
  const auto after = std::upper_bound(w.begin(), w.end(), t, [](double x, const Waypoint& p) { return x < p.t; });
  const std::size_t i = after == w.begin() ? 0 : static_cast<std::size_t>(after - w.begin()) - 1;
  return w.size() < 2 ? 0 : std::min(i, w.size() - 2);
}

// Position at instant t on segment i (w[i].t <= t <= w[i + 1].t).
Vec2 positionAt(const std::vector<Waypoint>& w, std::size_t i, double t) {
  if (i + 1 >= w.size()) return w[i].p;
  const double dt = w[i + 1].t - w[i].t;
  if (!(dt > 0)) return w[i + 1].p;
  return w[i].p + std::clamp((t - w[i].t) / dt, 0.0, 1.0) * (w[i + 1].p - w[i].p);
}

struct Closest {
  double distance = std::numeric_limits<double>::infinity();
  double time = 0;
};

// The closest approach of two tracks on their common interval [lo, hi]: on each piece where
// both move linearly, the difference of positions is d0 + s (d1 - d0), s in [0, 1], and its
// norm is least at the clamped root of the derivative of the quadratic |d0 + s w|^2.
Closest closestOnCommonInterval(const Track& a, const Track& b, double lo, double hi) {
  Closest best;
  std::size_t ia = segmentAt(a.w, lo), ib = segmentAt(b.w, lo);
  for (double t = lo;;) {
    double end = hi;
    if (ia + 1 < a.w.size()) end = std::min(end, a.w[ia + 1].t);
    if (ib + 1 < b.w.size()) end = std::min(end, b.w[ib + 1].t);
    end = std::max(end, t);
    const Vec2 d0 = positionAt(a.w, ia, t) - positionAt(b.w, ib, t);
    const Vec2 d1 = positionAt(a.w, ia, end) - positionAt(b.w, ib, end);
    const Vec2 step = d1 - d0;
    const double len2 = step.squaredNorm();
    const double s = len2 > 0 ? std::clamp(-d0.dot(step) / len2, 0.0, 1.0) : 0.0;
    const double dist = (d0 + s * step).norm();
    if (dist < best.distance) best = {dist, t + s * (end - t)};
    if (end >= hi) break;
    t = end;
    while (ia + 2 < a.w.size() && a.w[ia + 1].t <= t) ++ia;
    while (ib + 2 < b.w.size() && b.w[ib + 1].t <= t) ++ib;
  }
  return best;
}

}  // namespace

SeparationMeasure measureSeparation(const Plan& plan, double limit) {
  std::vector<Track> all = tracks(plan);
  std::sort(all.begin(), all.end(), [](const Track& x, const Track& y) { return x.from() < y.from(); });
  SeparationMeasure out;
  std::vector<const Track*> inside;  // trips whose interval may still meet later departures
  for (const Track& next : all) {
    std::erase_if(inside, [&](const Track* t) { return t->to() < next.from(); });
    for (const Track* other : inside) {
      if (other->robot == next.robot) continue;
      const Closest c = closestOnCommonInterval(*other, next, next.from(), std::min(other->to(), next.to()));
      const bool first_lower = other->robot < next.robot;
      const Track& a = first_lower ? *other : next;
      const Track& b = first_lower ? next : *other;
      const RobotApproach approach{c.distance, c.time, a.robot, b.robot, a.trip, b.trip};
      if (!out.closest || c.distance < out.closest->distance) out.closest = approach;
      if (c.distance < limit) out.below_limit.push_back(approach);
    }
    inside.push_back(&next);
  }
  std::stable_sort(out.below_limit.begin(), out.below_limit.end(),
                   [](const RobotApproach& x, const RobotApproach& y) { return x.time < y.time; });
  return out;
}

namespace validate {

std::optional<RobotApproach> checkSeparation(CheckContext& ctx) {
  const double two_r = 2 * ctx.instance.robot.radius;
  const SeparationMeasure m = measureSeparation(ctx.plan, two_r - ctx.tol.length);
  if (ctx.plan.separated)
    for (const RobotApproach& a : m.below_limit)
      ctx.report(ViolationKind::Separation, a.trip_a, a.time, a.distance, two_r,
                 cat("robots ", a.robot_a, " and ", a.robot_b, " (trips ", a.trip_a, " and ", a.trip_b, ") are ",
                     a.distance, " apart < 2r ", two_r, " while both inside, in a plan that claims separation"));
  return m.closest;
}

}  // namespace validate
}  // namespace mrcr
