// HomeZoneOrder: see HomeZoneOrder.hpp (MODEL.md "Inside and outside"). A small hand-written
// queue per exit: the order is a handful of robots, kept sorted on insertion.
#include "engine/execution/HomeZoneOrder.hpp"

#include <algorithm>

namespace mrcr {

HomeZoneOrder::HomeZoneOrder(const Instance& instance, const ExecutionOptions& options)
    : enabled_(options.home_zone_order), radius_(options.home_zone_radius), hold_(options.home_zone_hold) {
  for (std::size_t e = 0; e < instance.exits.size(); ++e)
    zones_.push_back(Zone{instance.home(static_cast<int>(e)), {}, -1, {}, false});
}

void HomeZoneOrder::ask(int exit, const RobotAgent& a, double t) {
  Zone& z = zones_[exit];
  if (z.head == a.id) return;
  if (std::any_of(z.line.begin(), z.line.end(), [&](const Request& q) { return q.robot == a.id; })) return;
  const Request q{t, a.planned_event, a.id, a.phase == Phase::Outside ? Kind::Depart : Kind::Return, a.current};
  const auto before = [](const Request& x, const Request& y) {
    if (x.time != y.time) return x.time < y.time;
    if (x.planned_event != y.planned_event) return x.planned_event < y.planned_event;
    return x.robot < y.robot;
  };
  z.line.insert(std::upper_bound(z.line.begin(), z.line.end(), q, before), q);
}

bool HomeZoneOrder::stillAsks(const Zone& z, const Request& q, const RobotAgent& a) const {
  if (a.current != q.trip) return false;
  if (q.kind == Kind::Depart) return a.phase == Phase::Outside;
  return a.phase == Phase::Return && (a.follower.goal() - z.home).norm() <= 1e-9;
}

bool HomeZoneOrder::released(Zone& z, const RobotAgent& a) const {
  if (z.head_request.kind == Kind::Return) return !stillAsks(z, z.head_request, a);
  // A departing head: until it enters it still waits outside; once in, it holds the zone while
  // it is moving within it.
  if (a.inside()) z.entered = true;
  if (!z.entered) return !stillAsks(z, z.head_request, a);
  return !a.inside() || a.phase == Phase::Pick || (a.p - z.home).norm() > radius_;
}

void HomeZoneOrder::update(const std::vector<RobotAgent>& robots) {
  for (Zone& z : zones_) {
    if (z.head >= 0 && released(z, robots[z.head])) z.head = -1;
    std::erase_if(z.line, [&](const Request& q) { return !stillAsks(z, q, robots[q.robot]); });
    if (z.head < 0 && !z.line.empty()) {
      z.head_request = z.line.front();
      z.head = z.head_request.robot;
      z.entered = false;
      z.line.erase(z.line.begin());
    }
  }
}

}  // namespace mrcr
