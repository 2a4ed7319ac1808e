// Hand-made instances and plans for the plan-file and validator tests (MODEL.md "Instance",
// "A trip"). Trips are timed at full speed from polylines, so a test states only the geometry
// and the departure, and breaks one rule at a time on top of a valid plan.
#pragma once
#include <algorithm>
#include <map>
#include <numeric>
#include <vector>

#include "engine/model/Instance.hpp"
#include "engine/plan/Plan.hpp"
#include "tests/support/TestInstances.hpp"

namespace mrcr::test {

inline Object box(int id, const Vec2& center, double length, double width, double yaw = 0) {
  return makeObject(id, center, length, width, yaw);
}

// 10 x 10, r 0.3, v 1, reach 0.1, pick and drop 2 s, one south exit at 5 of capacity 1.
inline Instance smallInstance(std::vector<Object> objects) {
  Instance in;
  in.name = "hand-made";
  in.exits = {Exit{Side::South, 5.0, 1.0, 1}};
  in.robot.pick_time = 2.0;
  in.robot.drop_time = 2.0;
  in.objects = std::move(objects);
  return in;
}

// The polyline at speed v from time `start`; waits[i] seconds are spent at points[i].
inline std::vector<Waypoint> timed(const std::vector<Vec2>& points, double start, double v,
                                   const std::map<int, double>& waits = {}) {
  std::vector<Waypoint> leg;
  double t = start;
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    if (i > 0) t += (points[i] - points[i - 1]).norm() / v;
    leg.push_back({points[i], t});
    if (auto w = waits.find(i); w != waits.end()) leg.push_back({points[i], t += w->second});
  }
  return leg;
}

// A trip along `points` (home ... grasp) departing at `depart`, lifting after pick_time,
// returning along `back` (default: `points` reversed) to the home of `exit` and dropping on
// arrival.
inline Trip makeTrip(const Instance& in, int robot, int object, const std::vector<Vec2>& points, double depart,
                     const std::map<int, double>& waits = {}, std::vector<Vec2> back = {}, int exit = 0) {
  const double v = in.robot.max_speed;
  Trip t;
  t.robot = robot;
  t.object = object;
  t.exit = exit;
  t.grasp = points.back();
  t.path = timed(points, depart, v, waits);
  t.lift = t.path.back().t + in.robot.pick_time;
  if (back.empty()) back.assign(points.rbegin(), points.rend());
  t.ret = timed(back, t.lift, v);
  t.drop_start = t.ret.back().t;
  t.drop_end = t.drop_start + in.robot.drop_time;
  return t;
}

// A capacity-1 queue at each exit: drops in order of arrival home, each after the previous one
// at the same exit ends.
inline void queueDrops(std::vector<Trip>& trips, double drop_time) {
  std::vector<int> order(trips.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return trips[a].ret.back().t < trips[b].ret.back().t; });
  std::map<int, double> free_at;  // per exit
  for (int i : order) {
    double& free = free_at[trips[i].exit];
    trips[i].drop_start = std::max(trips[i].ret.back().t, free);
    trips[i].drop_end = free = trips[i].drop_start + drop_time;
  }
}

inline void setMakespan(Plan& plan) {
  plan.makespan = 0;
  for (const Trip& t : plan.trips) plan.makespan = std::max(plan.makespan, t.drop_end);
}

inline Plan makePlan(const Instance& in, int robots, std::vector<Trip> trips) {
  Plan p;
  p.instance = in.name;
  p.robots = robots;
  p.planner = "hand";
  p.trips = std::move(trips);
  setMakespan(p);
  return p;
}

// 200 objects of 0.2 x 0.2 in 10 columns (x = 0.5 .. 9.5) of 20 rows: each robot clears its own
// columns bottom-up, running along the south wall and straight up the column, so every trip is
// valid without lookahead; the exit serves drops one at a time in the order they are planned.
inline Instance gridInstance() {
  std::vector<Object> objects;
  for (int col = 0; col < 10; ++col)
    for (int row = 0; row < 20; ++row)
      objects.push_back(box(col * 20 + row, Vec2(0.5 + col, 1.0 + 0.42 * row), 0.2, 0.2));
  Instance in = smallInstance(std::move(objects));
  in.name = "grid-200";
  in.robot.pick_time = in.robot.drop_time = 1.0;
  return in;
}

inline Plan gridPlan(const Instance& in, int robots) {
  const Vec2 home = in.home(0);
  std::vector<double> robot_free(robots, 0.0);
  std::vector<std::vector<int>> queue(robots);  // object ids per robot, in removal order
  for (int col = 0; col < 10; ++col)
    for (int row = 0; row < 20; ++row) queue[col % robots].push_back(col * 20 + row);
  std::vector<std::size_t> next(robots, 0);
  std::vector<Trip> trips;
  double exit_free = 0;
  for (;;) {
    int robot = -1;
    for (int k = 0; k < robots; ++k)
      if (next[k] < queue[k].size() && (robot < 0 || robot_free[k] < robot_free[robot])) robot = k;
    if (robot < 0) break;
    const Object& o = in.objects[queue[robot][next[robot]++]];
    const Vec2 grasp(o.center.x(), o.center.y() - o.width / 2 - in.robot.radius - 0.05);
    Trip t = makeTrip(in, robot, o.id, {home, Vec2(grasp.x(), home.y()), grasp}, robot_free[robot]);
    t.drop_start = std::max(t.drop_start, exit_free);
    t.drop_end = exit_free = robot_free[robot] = t.drop_start + in.robot.drop_time;
    trips.push_back(t);
  }
  return makePlan(in, robots, std::move(trips));
}

}  // namespace mrcr::test
