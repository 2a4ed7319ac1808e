// bench_validate: the independent validator (tools/validate) on executed-size plans: k robots,
// n trips, a waypoint every 0.05 s as an executed plan has (MODEL.md "Motion: robot-robot
// separation"). The plan is valid by construction: robot i owns lane i of a 10 x 10 room with one
// narrow exit per lane on the south wall (r = 0.2, so k = 20 lanes fit) and clears its lane's
// objects bottom-up, straight up and straight back. Prints one markdown row per (k, n): waypoints,
// the CPU time of measureSeparation alone and of the whole validatePlan, and the smallest robot
// distance found.
//   bench_validate [--robots 20] [--trips 2000] [--step 0.05]
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>

#include "tools/bench/BenchArgs.hpp"
#include "tools/bench/BenchMain.hpp"
#include "tools/validate/Validator.hpp"

namespace mrcr::bench::bench_validate {

namespace {

using namespace mrcr;

double cpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

constexpr double kLaneGap = 0.48;

struct Bench {
  Instance instance;
  Plan plan;
};

// Straight from a to b at speed 1 with a waypoint every `step` seconds, from time t.
void addStraight(std::vector<Waypoint>& leg, const Vec2& a, const Vec2& b, double t, double step) {
  const double length = (b - a).norm();
  const int pieces = std::max(1, static_cast<int>(std::ceil(length / step)));
  for (int i = leg.empty() ? 0 : 1; i <= pieces; ++i)
    leg.push_back({a + (b - a) * (double(i) / pieces), t + length * i / pieces});
}

Bench build(int robots, int trips, double step) {
  Bench b;
  Instance& in = b.instance;
  in.name = "bench-lanes";
  in.robot.radius = 0.2;
  in.robot.pick_time = in.robot.drop_time = 1.0;
  const int per_robot = (trips + robots - 1) / robots;
  const double pitch = 8.5 / per_robot;  // objects of a lane between y = 1 and 9.5
  for (int i = 0; i < robots; ++i) in.exits.push_back(Exit{Side::South, 0.4 + kLaneGap * i, 0.45, 1});
  for (int k = 0; k < trips; ++k) {
    const int lane = k % robots, row = k / robots;
    in.objects.push_back(Object{k, Vec2(0.4 + kLaneGap * lane, 1.0 + pitch * row), 0.4 * pitch, 0.04, 0});
  }
  Plan& p = b.plan;
  p.instance = in.name;
  p.robots = robots;
  p.planner = "bench";
  p.separated = true;
  std::vector<double> free(robots, 0.0);
  for (int k = 0; k < trips; ++k) {
    const int robot = k % robots;
    const Object& o = in.objects[k];
    const Vec2 home = in.home(robot);
    const Vec2 grasp(o.center.x(), o.center.y() - o.width / 2 - in.robot.radius - 0.05);
    Trip t;
    t.robot = robot;
    t.object = o.id;
    t.exit = robot;
    t.grasp = grasp;
    addStraight(t.path, home, grasp, free[robot], step);
    t.lift = t.path.back().t + in.robot.pick_time;
    addStraight(t.ret, grasp, home, t.lift, step);
    t.drop_start = t.ret.back().t;
    t.drop_end = free[robot] = t.drop_start + in.robot.drop_time;
    p.makespan = std::max(p.makespan, t.drop_end);
    p.trips.push_back(std::move(t));
  }
  return b;
}

}  // namespace

static int benchMain(int argc, char** argv) {
  CLI::App app{"Validator CPU time on dense executed-size plans"};
  std::string robots = "5,20", trips = "500,2000";
  double step = 0.05;
  app.add_option("--robots", robots, "robot counts, e.g. 5,20 (at most 20 lanes fit)");
  app.add_option("--trips", trips, "trip counts, e.g. 500,2000");
  app.add_option("--step", step, "seconds between waypoints");
  CLI11_PARSE(app, argc, argv);

  std::printf("| k | trips | waypoints | separation s | validatePlan s | smallest distance m | valid |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (int k : bench::ints(robots))
    for (int n : bench::ints(trips)) {
      if (k < 1 || k > 20 || n < k) continue;
      const Bench b = build(k, n, step);
      std::size_t waypoints = 0;
      for (const Trip& t : b.plan.trips) waypoints += t.path.size() + t.ret.size();
      double t0 = cpuSeconds();
      const SeparationMeasure m = measureSeparation(b.plan, 2 * b.instance.robot.radius);
      const double separation = cpuSeconds() - t0;
      t0 = cpuSeconds();
      const ValidationReport r = validatePlan(b.instance, b.plan);
      const double whole = cpuSeconds() - t0;
      std::printf("| %d | %d | %zu | %.3f | %.3f | %.3f | %s |\n", k, n, waypoints, separation, whole,
                  m.closest ? m.closest->distance : -1.0, r.valid() ? "yes" : describe(r.violations.front()).c_str());
    }
  return 0;
}

}  // namespace mrcr::bench::bench_validate

MRCR_BENCH_PROGRAM(bench_validate, mrcr::bench::bench_validate::benchMain)
