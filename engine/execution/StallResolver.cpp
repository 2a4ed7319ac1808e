#include "engine/execution/StallResolver.hpp"

#include <cstdio>
#include <utility>

namespace mrcr {

nlohmann::json StallRecord::toJson() const {
  return {{"robots", robots},
          {"time", time},
          {"place", {place.x(), place.y()}},
          {"yielder", yielder},
          {"resolution", resolution}};
}

void StallResolver::check(std::vector<RobotAgent>& robots, int i, double now) {
  RobotAgent& a = robots[i];
  if (!a.stalledFor(now, options_.stall_seconds, options_.stall_progress)) return;

  // The nearest robot inside that can be in its way.
  int other = -1;
  double nearest = 2 * radius_ + 0.5;
  for (const RobotAgent& b : robots)
    if (b.id != a.id && b.inside() && (b.p - a.p).norm() < nearest) {
      nearest = (b.p - a.p).norm();
      other = b.id;
    }
  StallRecord record;
  record.time = now;
  record.place = a.p;
  record.robots = {a.id};
  int yielder = a.id;
  char text[200];
  if (other >= 0) {
    RobotAgent& b = robots[other];
    record.robots.push_back(b.id);
    // A robot can back off if it has moved on its leg (or, on its path, by leaving the room).
    const auto can_back_off = [](const RobotAgent& x) {
      return x.moving() && x.yield == YieldMode::None && !x.backoff_failed &&
             (x.crumbs.size() > 1 || x.phase == Phase::Path);
    };
    const auto blocks_goal = [&](const RobotAgent& x, const RobotAgent& y) {  // y stands on x's goal
      return (x.follower.goal() - y.p).norm() < 2 * radius_ + options_.home_margin;
    };
    const bool b_later = b.planned_event > a.planned_event || (b.planned_event == a.planned_event && b.id > a.id);
    // The one standing on the other's goal makes way; else one waiting for a lift; else the
    // one whose planned event comes later.
    if (!can_back_off(a) && can_back_off(b)) {
      yielder = b.id;
    } else if (!can_back_off(a) && !can_back_off(b)) {
      if (a.backoff_failed && b.moving() && b.yield == YieldMode::None) yielder = b.id;
    } else if (can_back_off(a) && can_back_off(b)) {
      const bool b_on_goal = blocks_goal(a, b), a_on_goal = blocks_goal(b, a);
      if (b_on_goal != a_on_goal)
        yielder = b_on_goal ? b.id : a.id;
      else if (b.waiting_for_object || b_later)
        yielder = b.id;
    }
    std::snprintf(text, sizeof text,
                  "robot %d yields to robot %d: backs off up to %.3g m along its trajectory, then holds %.3g s",
                  yielder, yielder == a.id ? b.id : a.id, options_.backoff_distance, options_.hold_seconds);
    b.resetProgress(now);
  } else {
    std::snprintf(text, sizeof text,
                  "no robot in its way: robot %d backs off up to %.3g m along its trajectory, then holds %.3g s", a.id,
                  options_.backoff_distance, options_.hold_seconds);
  }
  a.resetProgress(now);
  record.yielder = yielder;
  record.resolution = text;
  RobotAgent& y = robots[yielder];
  y.backoff_failed = false;
  y.yield = YieldMode::BackOff;
  y.backed = 0;
  y.backoff_since = now;
  y.backoff_until = now + options_.backoff_distance / speed_ + options_.stall_seconds;
  y.stall_record = static_cast<int>(records_.size());
  records_.push_back(record);
}

int StallResolver::add(StallRecord record) {
  records_.push_back(std::move(record));
  return static_cast<int>(records_.size()) - 1;
}

void StallResolver::leftRoom(const RobotAgent& robot) {
  if (robot.stall_record >= 0)
    records_[robot.stall_record].resolution += "; it reached its home, left the room and departed again later";
}

}  // namespace mrcr
