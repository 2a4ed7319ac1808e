#include "engine/execution/StallResolver.hpp"

#include <cstdio>

namespace mrcr {

nlohmann::json StallRecord::toJson() const {
  return {{"robots", robots}, {"time", time}, {"place", {place.x(), place.y()}}, {"yielder", yielder},
          {"resolution", resolution}};
}

void StallResolver::check(std::vector<RobotAgent>& robots, int i, double now) {
  RobotAgent& a = robots[i];
  if (a.waiting_for_object) a.progress_at = now;  // waiting for a lift is not a stall
  const double remaining = a.follower.remaining(a.p);
  if (remaining < a.best_remaining - options_.stall_progress) {
    a.best_remaining = remaining;
    a.progress_at = now;
  }
  if (now - a.progress_at < options_.stall_seconds) return;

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
    const bool b_may_yield = b.moving() && b.yield == YieldMode::None;
    if (b_may_yield && (b.planned_event > a.planned_event || (b.planned_event == a.planned_event && b.id > a.id)))
      yielder = b.id;
    std::snprintf(text, sizeof text, "robot %d (planned event later) yields to robot %d: backs off up to %.3g m along its trajectory, then holds %.3g s",
                  yielder, yielder == a.id ? b.id : a.id, options_.backoff_distance, options_.hold_seconds);
    b.resetProgress(now);
  } else {
    std::snprintf(text, sizeof text, "no robot in its way: robot %d backs off up to %.3g m along its trajectory, then holds %.3g s",
                  a.id, options_.backoff_distance, options_.hold_seconds);
  }
  a.resetProgress(now);
  record.yielder = yielder;
  record.resolution = text;
  RobotAgent& y = robots[yielder];
  y.yield = YieldMode::BackOff;
  y.backed = 0;
  y.stall_record = static_cast<int>(records_.size());
  records_.push_back(record);
}

void StallResolver::leftRoom(const RobotAgent& robot) {
  if (robot.stall_record >= 0)
    records_[robot.stall_record].resolution += "; it reached its home, left the room and departed again later";
}

}  // namespace mrcr
