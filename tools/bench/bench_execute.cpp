// bench_execute: `mrcr execute` (paper Sec. V: visibility-graph paths, reciprocal collision
// avoidance among robots) on generated rooms planned by greedy: per (n, k), ORCA steps per second
// (robot-steps: one ORCA velocity of one robot inside), wall time per execution, the ratio of
// executed to planned makespan, stalls, how many executions completed and passed the
// independent validator as separated plans (`valid`), and how many of them needed the separated
// re-timing (`re-timed`: stats.execution.resolution, SeparatedFallback.hpp).
//   bench_execute --n 25,200 --robots 2,5,10,20 --seeds 1-3 --exit wide
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>

#include "engine/execution/Executor.hpp"
#include "engine/planner/Solve.hpp"
#include "instances/generator/InstanceGenerator.hpp"
#include "tools/bench/BenchArgs.hpp"
#include "tools/bench/BenchMain.hpp"
#include "tools/validate/Validator.hpp"

namespace mrcr::bench::bench_execute {

using mrcr::bench::ints;

static int benchMain(int argc, char** argv) {
  CLI::App app{"Benchmark mrcr execute (ORCA) on generated rooms planned by greedy"};
  std::string ns = "25,200", robots = "2,5,10,20", seeds = "1-3", exit = "wide", kind = "cluttered";
  double size_small = 10, size_large = 30, step = 0.1;
  bool home_zone_order = true;
  double home_zone_radius = mrcr::ExecutionOptions{}.home_zone_radius;
  int large_from = 100;
  app.add_option("--n", ns, "Object counts")->capture_default_str();
  app.add_option("--robots", robots, "Robot counts k")->capture_default_str();
  app.add_option("--seeds", seeds, "Instance seeds")->capture_default_str();
  app.add_option("--exit", exit, "narrow|wide")->capture_default_str();
  app.add_option("--kind", kind, "cluttered|scattered")->capture_default_str();
  app.add_option("--size", size_small, "Room side (m) for n below --large-from")->capture_default_str();
  app.add_option("--large-size", size_large, "Room side (m) for n >= --large-from")->capture_default_str();
  app.add_option("--large-from", large_from, "Object count from which the large room is used")->capture_default_str();
  app.add_option("--time-step", step, "Simulation step (s)")->capture_default_str();
  app.add_option("--home-zone-order", home_zone_order, "Ordered use of each exit's home area (ExecutionOptions)")
      ->capture_default_str();
  app.add_option("--home-zone-radius", home_zone_radius, "Radius (m) of the home zone (ExecutionOptions)")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  std::printf(
      "| n | size m | k | runs | completed | valid | re-timed | wall s (mean) | wall s (max) | robot-steps/s | "
      "executed / planned makespan | stalls (mean) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (int n : ints(ns))
    for (int k : ints(robots)) {
      int runs = 0, completed = 0, valid = 0, retimed = 0;
      double wall = 0, wall_max = 0, robot_steps = 0, ratio = 0, stalls = 0;
      const double size = n >= large_from ? size_large : size_small;
      for (int seed : ints(seeds)) {
        mrcr::GeneratorOptions g;
        g.kind = mrcr::layoutKindFromString(kind);
        g.objects = n;
        g.seed = static_cast<std::uint64_t>(seed);
        g.exit = mrcr::exitWidthFromString(exit);
        g.size = size;
        const mrcr::Instance in = mrcr::generateInstance(g).instance;
        mrcr::SolveSettings st;
        st.request.robots = k;
        st.t1_time_share = 0;
        const mrcr::Plan plan = mrcr::solveInstance(in, st).plan;
        mrcr::ExecutionOptions options;
        options.time_step = step;
        options.home_zone_order = home_zone_order;
        options.home_zone_radius = home_zone_radius;
        const auto start = std::chrono::steady_clock::now();
        const mrcr::ExecutionOutcome out = mrcr::executePlan(in, plan, options);
        const double w = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        ++runs;
        wall += w;
        wall_max = std::max(wall_max, w);
        if (!out.completed) {
          std::fprintf(stderr, "n=%d k=%d seed=%d: %s\n", n, k, seed, out.failure.c_str());
          continue;
        }
        ++completed;
        if (mrcr::validatePlan(in, out.plan).valid()) ++valid;
        const auto& x = out.plan.stats["execution"];
        if (x["resolution"] == "separated re-timing") ++retimed;
        // Robot-steps: each robot inside chooses one velocity per step; approximated by the
        // time the robots spent inside (sum over trips of path + return durations) / step.
        double inside = 0;
        for (const mrcr::Trip& t : out.plan.trips)
          inside += t.path.back().t - t.path.front().t + t.ret.back().t - t.ret.front().t;
        robot_steps += inside / step / w;
        ratio += out.plan.makespan / plan.makespan;
        stalls += static_cast<double>(x["stalls"].size());
      }
      std::printf("| %d | %.0f | %d | %d | %d | %d | %d | %.3f | %.3f | %.3g | %.3f | %.1f |\n", n, size, k, runs,
                  completed, valid, retimed, wall / runs, wall_max, completed ? robot_steps / completed : 0.0,
                  completed ? ratio / completed : 0.0, completed ? stalls / completed : 0.0);
      std::fflush(stdout);
    }
  return 0;
}

}  // namespace mrcr::bench::bench_execute

MRCR_BENCH_PROGRAM(bench_execute, mrcr::bench::bench_execute::benchMain)
