// bench_dp: the subset DP's figures: DP states per second, 1 versus 2 threads in
// the same run, and what dp-pareto costs and gains over dp, on generated instances (the
// generator's deterministic instances, so nothing has to be on disk). Prints a markdown table.
// Short by default (n = 12, 14, 16: a few seconds); the figures need e.g.
//   bench_dp --n 20,25 --threads 2 --planners dp
// Seen on 2026-12-13 (2 shared cores, heavily loaded by other builds), dp, k = 2, cluttered seed 1:
// about 1.1-1.4 million states/s; n = 20 in 0.7-1.0 s, n = 25 in 24 s, n = 28 in 200 s wall
// (73 s CPU) with a 1.2 GB table (`mrcr solve`). 1 versus 2 threads could not be told apart
// under that load (n = 22: 3.9 s both); measure again on a quiet machine.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <sstream>

#include "engine/planner/Solve.hpp"
#include "instances/generator/InstanceGenerator.hpp"
#include "tools/bench/BenchArgs.hpp"
#include "tools/bench/BenchMain.hpp"

namespace mrcr::bench::bench_dp {

namespace {

using mrcr::bench::ints;
using mrcr::bench::split;

double num(const nlohmann::json& stats, const char* key) {
  return stats.contains(key) && stats[key].is_number() ? stats[key].get<double>() : 0.0;
}

}  // namespace

static int benchMain(int argc, char** argv) {
  CLI::App app{"Subset DP throughput and dp-pareto's gain over dp"};
  std::string ns = "12,14,16", kinds = "cluttered", planners = "dp,dp-pareto", threads = "1,2", seeds = "1",
              exit = "narrow", lookahead = "on";
  int robots = 2;
  double limit = 180;
  app.add_option("--n", ns, "Object counts")->capture_default_str();
  app.add_option("--kinds", kinds, "cluttered,scattered")->capture_default_str();
  app.add_option("--seeds", seeds, "Generator seeds")->capture_default_str();
  app.add_option("--exit", exit, "narrow|wide")->capture_default_str();
  app.add_option("--planners", planners, "dp,dp-pareto")->capture_default_str();
  app.add_option("--threads", threads, "Thread counts, measured in the same run")->capture_default_str();
  app.add_option("--robots", robots, "k")->capture_default_str();
  app.add_option("--lookahead", lookahead, "on|off")->capture_default_str();
  app.add_option("--time-limit", limit, "Seconds per solve")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  std::printf(
      "| planner | kind | n | seed | threads | status | wall s | states | states/s | sub-plans/state | table MB | DP "
      "estimate | makespan |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& kind : split(kinds))
    for (const auto& nText : split(ns))
      for (const auto& seedText : split(seeds)) {
        const mrcr::Instance in = mrcr::generateInstance({mrcr::layoutKindFromString(kind), std::stoi(nText),
                                                          std::stoull(seedText), mrcr::exitWidthFromString(exit)})
                                      .instance;
        for (const auto& planner : split(planners))
          for (const auto& t : split(threads)) {
            mrcr::SolveSettings st;
            st.planner = planner;
            st.request.robots = robots;
            st.request.lookahead = lookahead == "on";
            st.request.limits.time_s = limit;
            st.request.limits.threads = std::stoi(t);
            st.t1_time_share = 0;
            const mrcr::SolveOutcome out = mrcr::solveInstance(in, st);
            const auto& s = out.plan.stats;
            const double states = num(s, "states");
            std::printf("| %s | %s | %d | %s | %s | %s | %.2f | %.0f | %.3g | %.2f | %.0f | %.2f | %.2f |\n",
                        planner.c_str(), kind.c_str(), in.size(), seedText.c_str(), t.c_str(),
                        mrcr::toString(out.plan.status), num(s, "wall_s"), states, num(s, "states_per_s"),
                        states > 0 ? num(s, "sub_plans") / states : 0.0, num(s, "memory_bytes") / 1048576.0,
                        num(s, "dp_estimate"), out.plan.makespan);
            std::fflush(stdout);
          }
      }
  return 0;
}

}  // namespace mrcr::bench::bench_dp

MRCR_BENCH_PROGRAM(bench_dp, mrcr::bench::bench_dp::benchMain)
