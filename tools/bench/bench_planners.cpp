// bench_planners: runs planners on the bundled paper instances and prints one
// markdown table row per (planner, kind, n, threads): solved count, mean wall time, mean makespan,
// mean optimality ratio (makespan / T1, paper Fig. 8) and the planner's own throughput figure
// (DP states/s, A* expansions/s) when it reports one. Thread counts are measured in the same run
// so that their ratio is meaningful on a shared, noisy machine; so are lookahead on and off
// (paper Fig. 10). Every plan goes through the independent validator: the `valid` column counts
// the plans it accepts, so a fast planner that writes broken plans shows up here.
//   bench_planners --planners dp,astar --n 10,12,14 --kinds cluttered,scattered --seeds 1-5 --threads 1,2
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <map>
#include <sstream>

#include "engine/planner/Solve.hpp"
#include "instances/io/InstanceIO.hpp"
#include "tools/bench/BenchArgs.hpp"
#include "tools/bench/BenchMain.hpp"
#include "tools/validate/Validator.hpp"

namespace mrcr::bench::bench_planners {

namespace {

using mrcr::bench::ints;
using mrcr::bench::split;

// The first throughput figure a planner reports, with its unit.
std::string throughput(const nlohmann::json& stats) {
  for (const char* key : {"states_per_s", "expansions_per_s", "iterations_per_s"})
    if (stats.contains(key)) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.3g %s", stats[key].get<double>(), key);
      return buf;
    }
  return "";
}

}  // namespace

static int benchMain(int argc, char** argv) {
  CLI::App app{"Benchmark planners on instances/paper"};
  std::string planners = "greedy,dp,astar,mcts", ns = "5,10,15", kinds = "cluttered,scattered", seeds = "1-5",
              threads = "1,2", dir = std::string(MRCR_BENCH_SOURCE_DIR) + "/instances/paper", exit = "narrow",
              lookaheads = "on";
  int robots = 2;
  double limit = 120;
  app.add_option("--planners", planners, "Comma-separated planner names")->capture_default_str();
  app.add_option("--n", ns, "Object counts (list or ranges a-b)")->capture_default_str();
  app.add_option("--kinds", kinds, "cluttered,scattered")->capture_default_str();
  app.add_option("--seeds", seeds, "Instance seeds")->capture_default_str();
  app.add_option("--threads", threads, "Thread counts to compare")->capture_default_str();
  app.add_option("--robots", robots, "k")->capture_default_str();
  app.add_option("--exit", exit, "narrow|wide")->capture_default_str();
  app.add_option("--lookahead", lookaheads, "on, off or on,off")->capture_default_str();
  app.add_option("--time-limit", limit, "Per-run limit (s)")->capture_default_str();
  app.add_option("--dir", dir, "Instance folder")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  std::printf(
      "| planner | kind | n | k | lookahead | threads | solved | valid | wall s (mean) | wall s (max) | makespan "
      "(mean) | ratio to T1 (mean) | throughput |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& planner : split(planners))
    for (const auto& kind : split(kinds))
      for (int n : ints(ns))
        for (const auto& lookahead : split(lookaheads))
          for (int t : ints(threads)) {
            int solved = 0, runs = 0, valid = 0;
            double wall = 0, wallMax = 0, makespan = 0, ratio = 0;
            int ratios = 0;
            std::string tp;
            for (int seed : ints(seeds)) {
              // NOLINTNEXTLINE(performance-inefficient-string-concatenation): once per file loaded
              const std::string path = dir + "/" + kind + "-n" + std::to_string(n) + "-s" + std::to_string(seed) +
                                       (exit == "wide" ? "-wide" : "") + ".json";
              const mrcr::Instance in = mrcr::loadInstance(path);
              mrcr::SolveSettings st;
              st.planner = planner;
              st.request.robots = robots;
              st.request.lookahead = lookahead != "off";
              st.request.limits = {limit, 0, t};
              st.request.seed = static_cast<std::uint64_t>(seed);
              const auto out = mrcr::solveInstance(in, st);
              const auto& p = out.plan;
              ++runs;
              if (mrcr::validatePlan(in, p).valid()) ++valid;
              const double w = p.stats.value("wall_s", 0.0);
              wall += w;
              wallMax = std::max(wallMax, w);
              if (p.status == mrcr::PlanStatus::Solved) {
                ++solved;
                makespan += p.makespan;
                if (p.single_robot_optimum) {
                  ratio += p.makespan / *p.single_robot_optimum;
                  ++ratios;
                }
              }
              if (tp.empty()) tp = throughput(p.stats);
            }
            std::printf("| %s | %s | %d | %d | %s | %d | %d/%d | %d/%d | %.3f | %.3f | %.2f | %s | %s |\n",
                        planner.c_str(), kind.c_str(), n, robots, lookahead.c_str(), t, solved, runs, valid, runs,
                        wall / runs, wallMax, solved ? makespan / solved : 0.0,
                        ratios ? std::to_string(ratio / ratios).substr(0, 5).c_str() : "-", tp.c_str());
            std::fflush(stdout);
          }
  return 0;
}

}  // namespace mrcr::bench::bench_planners

MRCR_BENCH_PROGRAM(bench_planners, mrcr::bench::bench_planners::benchMain)
