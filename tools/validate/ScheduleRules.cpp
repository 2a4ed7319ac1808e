// The rules between trips (MODEL.md "A trip" and "Instance: robots"): every object lifted
// exactly once; each robot's trips in sequence, the first departing from the home of its start
// exit (robot mod E), each later one from the home of the exit its previous trip dropped at;
// and each exit's capacity during drops.
#include <algorithm>
#include <set>
#include <tuple>

#include "tools/validate/Checks.hpp"

namespace mrcr::validate {

void checkObjectsLiftedOnce(CheckContext& ctx) {
  const Plan& plan = ctx.plan;
  std::vector<std::vector<int>> lifted_by(ctx.instance.size());
  for (int i = 0; i < static_cast<int>(plan.trips.size()); ++i) {
    const int obj = ctx.object_index[i];
    if (obj < 0)
      ctx.report(ViolationKind::UnknownObject, i, Violation::kNone, plan.trips[i].object, Violation::kNone,
                 cat("object id ", plan.trips[i].object, " is not in the instance"));
    else
      lifted_by[obj].push_back(i);
  }
  for (int obj = 0; obj < ctx.instance.size(); ++obj) {
    std::vector<int>& trips = lifted_by[obj];
    if (trips.empty()) {
      ctx.report(ViolationKind::ObjectNever, -1, Violation::kNone, 0, 1, "never lifted").object =
          ctx.instance.objects[obj].id;
      continue;
    }
    std::stable_sort(trips.begin(), trips.end(), [&](int a, int b) { return plan.trips[a].lift < plan.trips[b].lift; });
    for (std::size_t k = 1; k < trips.size(); ++k)
      ctx.report(ViolationKind::ObjectTwice, trips[k], plan.trips[trips[k]].lift, static_cast<double>(trips.size()), 1,
                 cat("object already lifted by trip ", trips[0], " at t=", plan.trips[trips[0]].lift));
  }
}

void checkRobotSequences(CheckContext& ctx) {
  const Plan& plan = ctx.plan;
  const Tolerances& tol = ctx.tol;
  std::vector<std::vector<int>> by_robot(std::max(plan.robots, 0));
  for (int i = 0; i < static_cast<int>(plan.trips.size()); ++i)
    if (ctx.robotValid(i) && ctx.legsPresent(i)) by_robot[plan.trips[i].robot].push_back(i);

  for (std::vector<int>& trips : by_robot) {
    auto departure = [&](int i) { return plan.trips[i].path.front().t; };
    std::stable_sort(trips.begin(), trips.end(), [&](int a, int b) { return departure(a) < departure(b); });
    if (trips.empty()) continue;
    const int robot = plan.trips[trips[0]].robot;
    // The exit the robot is at; -1 once a trip with an invalid exit leaves it unknown (reported
    // as an exit-index violation).
    int at_exit = ctx.instance.startExit(robot);
    for (std::size_t k = 0; k < trips.size(); ++k) {
      const int i = trips[k];
      const Trip& t = plan.trips[i];
      if (k == 0 && !(departure(i) >= -tol.time))
        ctx.report(ViolationKind::NegativeTime, i, departure(i), departure(i), 0.0,
                   cat("first trip of the robot departs at t=", departure(i), " < 0"));
      if (k > 0) {
        const Trip& prev = plan.trips[trips[k - 1]];
        if (!(departure(i) >= prev.drop_end - tol.time))
          ctx.report(ViolationKind::TripOverlap, i, departure(i), departure(i), prev.drop_end,
                     cat("departs at t=", departure(i), " before the robot's trip ", trips[k - 1],
                         " ends its drop at t=", prev.drop_end));
      }
      if (at_exit >= 0) {
        const Vec2 home = ctx.instance.home(at_exit);
        const double off = (t.path.front().p - home).norm();
        if (off > tol.length)
          ctx.report(
              ViolationKind::PathStart, i, departure(i), off, tol.length,
              cat("path starts at ", point(t.path.front().p), ", not at home ", point(home), " of exit ", at_exit,
                  " where the robot is (",
                  k == 0 ? std::string("its start exit, robot mod E") : cat("the exit of its trip ", trips[k - 1]),
                  ")"));
      }
      at_exit = ctx.exitValid(i) ? t.exit : -1;
    }
  }
}

void checkExitCapacity(CheckContext& ctx) {
  const Plan& plan = ctx.plan;
  const double overlap = ctx.tol.drop_overlap;
  for (int e = 0; e < static_cast<int>(ctx.instance.exits.size()); ++e) {
    // Events (time, is_start, trip) of half-open intervals [start, end - overlap); at equal
    // times ends sort before starts, so back-to-back drops do not conflict.
    std::vector<std::tuple<double, bool, int>> events;
    for (int i = 0; i < static_cast<int>(plan.trips.size()); ++i) {
      const Trip& t = plan.trips[i];
      if (!ctx.exitValid(i) || t.exit != e || !(t.drop_end - overlap > t.drop_start)) continue;
      events.emplace_back(t.drop_start, true, i);
      events.emplace_back(t.drop_end - overlap, false, i);
    }
    std::sort(events.begin(), events.end());
    const int capacity = ctx.instance.exits[e].capacity;
    std::set<int> dropping;
    for (const auto& [time, is_start, trip] : events) {
      if (!is_start) {
        dropping.erase(trip);
        continue;
      }
      dropping.insert(trip);
      if (static_cast<int>(dropping.size()) <= capacity) continue;
      std::string others;
      for (int o : dropping)
        if (o != trip) others += cat(others.empty() ? "" : ", ", o);
      ctx.report(
          ViolationKind::ExitCapacity, trip, time, static_cast<double>(dropping.size()), capacity,
          cat(dropping.size(), " robots dropping at exit ", e, " (capacity ", capacity, "): also trips ", others));
    }
  }
}

}  // namespace mrcr::validate
