// TripFollower: pure pursuit of the plan's waypoints with string pulling, exact landing on
// waypoints, and waiting before early lookahead crossings.
#include "engine/execution/TripFollower.hpp"

#include <algorithm>
#include <cmath>

namespace mrcr {
namespace {

// A robot stops this far (m, along its straight line) before an object standing on its route:
// beyond ORCA's obstacle horizon at top speed, so ORCA does not slide it round the object.
constexpr double kWaitDistance = 0.6;

Vec2 closestOnSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len = ab.squaredNorm();
  if (len == 0) return a;
  return a + std::clamp((p - a).dot(ab) / len, 0.0, 1.0) * ab;
}

}  // namespace

Preference towards(const Vec2& p, const Vec2& target, double dt, double speed) {
  Preference pref;
  const Vec2 d = target - p;
  const double dist = d.norm();
  pref.landing = target;
  pref.lands = dist <= speed * dt;
  pref.velocity = pref.lands ? Vec2(d / dt) : Vec2(d * (speed / dist));
  return pref;
}

TripFollower::TripFollower(std::vector<Vec2> route, int own, double own_clearance)
    : own_(own), own_clearance_(own_clearance) {
  for (const Vec2& q : route)
    if (route_.empty() || (q - route_.back()).norm() > 1e-12) route_.push_back(q);
  if (!route.empty()) route_.back() = route.back();  // the leg ends exactly at its planned end
  if (route_.size() == 1) route_.push_back(route_.back());
  suffix_.assign(route_.size(), 0);
  for (int i = static_cast<int>(route_.size()) - 2; i >= 0; --i)
    suffix_[i] = suffix_[i + 1] + (route_[i + 1] - route_[i]).norm();
}

double TripFollower::remaining(const Vec2& p) const { return (route_[next_] - p).norm() + suffix_[next_]; }

Preference TripFollower::prefer(const Vec2& p, const ObstacleMap& map, double dt, double speed, double clearance) {
  const int last = static_cast<int>(route_.size()) - 1;
  // Reached the waypoint, or the one after it is in plain sight: aim further (string pulling).
  for (int skips = 0; next_ < last && skips < 4; ++skips) {
    if ((route_[next_] - p).norm() <= 1e-9 || map.segmentClear(p, route_[next_ + 1], clearance, own_, own_clearance_))
      ++next_;
    else
      break;
  }
  const Vec2& target = route_[next_];
  if ((target - p).norm() <= 1e-12) {  // at the leg's end
    Preference pref;
    pref.final_approach = next_ == last;
    return pref;
  }
  if (map.segmentClear(p, target, clearance, own_, own_clearance_)) {
    Preference pref = towards(p, target, dt, speed);
    pref.final_approach = next_ == last;
    return pref;
  }
  const Vec2& from = route_[next_ - 1];
  if (!map.segmentClear(from, target, clearance, own_, own_clearance_)) {
    // The planned segment itself is blocked: a lookahead crossing reached before the object's
    // lift. Approach, then wait kWaitDistance before the object.
    const double blocked_at = map.safeFraction(p, target, own_, own_clearance_) * (target - p).norm();
    Preference pref;
    if (blocked_at <= kWaitDistance) {
      pref.waiting_for_object = true;
      return pref;
    }
    pref.velocity = (target - p).normalized() * std::min(speed, (blocked_at - kWaitDistance) / dt);
    return pref;
  }
  // Pushed off the route (by other robots) behind a corner: back to the route first.
  const Vec2 back = closestOnSegment(p, from, target);
  if ((back - p).norm() > 1e-9 && map.segmentClear(p, back, clearance, own_, own_clearance_))
    return towards(p, back, dt, speed);
  Preference pref = towards(p, target, dt, speed);  // ORCA's obstacle lines slide it round
  pref.lands = false;                               // the landing would go through the corner
  pref.final_approach = next_ == last;
  return pref;
}

}  // namespace mrcr
