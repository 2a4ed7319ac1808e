// bench_astar: the A* figures ("astar, k = 2: n = 14 within 60 s; two
// threads at least 1.6 times faster than one on the same instances"). Generates instances with
// the generator (`mrcr generate --kind K --objects N --seed S`), solves each with astar under
// each thread count, alternating the thread counts run by run so that a shared machine's noise
// hits them alike, and prints one markdown row per (instance, threads) plus the speedups.
//   bench_astar                                  short default: n = 12, both kinds, seeds 1-2
//   bench_astar --n 14 --seeds 1-5 --reps 2      the figure
// Columns: wall and search time; CPU time of the process; the free-core estimate (serial CPU
// time plus the longest worker thread's CPU time: what the run takes when its threads each get
// a core, which a machine shared with other jobs does not give them); expansions and their rate.
#include <time.h>  // NOLINT(modernize-deprecated-headers): POSIX clock_gettime, not in <ctime>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>

#include "engine/planner/Solve.hpp"
#include "instances/generator/InstanceGenerator.hpp"
#include "tools/bench/BenchArgs.hpp"
#include "tools/bench/BenchMain.hpp"
#include "tools/validate/Validator.hpp"

namespace mrcr::bench::bench_astar {

namespace {

using mrcr::bench::ints;
using mrcr::bench::split;

// CPU seconds of the whole process (all threads): on a machine shared with other jobs, wall
// time says what the threads were given, CPU time what they needed.
double processCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Run {
  double wall = 0, search = 0, cpu = 0, freeCores = 0, expansionsPerS = 0, makespan = 0;
  std::uint64_t expanded = 0;
  std::string status;
  bool valid = false;
};

}  // namespace

static int benchMain(int argc, char** argv) {
  CLI::App app{"A* wall time and expansions/s, one thread count against another, same run"};
  std::string ns = "12", kinds = "cluttered,scattered", seeds = "1-2", threads = "1,2", lookahead = "on",
              heuristic = "bounds", exit = "narrow";
  int robots = 2, reps = 1;
  double limit = 60;
  app.add_option("--n", ns, "Object counts (list or ranges a-b)")->capture_default_str();
  app.add_option("--kinds", kinds, "cluttered,scattered")->capture_default_str();
  app.add_option("--seeds", seeds, "Generator seeds")->capture_default_str();
  app.add_option("--threads", threads, "Thread counts, alternated run by run")->capture_default_str();
  app.add_option("--reps", reps, "Runs per (instance, threads); the fastest counts")->capture_default_str();
  app.add_option("--robots", robots, "k")->capture_default_str();
  app.add_option("--lookahead", lookahead, "on|off")->capture_default_str();
  app.add_option("--heuristic", heuristic, "astar heuristic: bounds|paper|blind")->capture_default_str();
  app.add_option("--exit", exit, "narrow|wide")->capture_default_str();
  app.add_option("--time-limit", limit, "Per-run limit (s)")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  const std::vector<int> threadCounts = ints(threads);
  std::map<int, double> total, totalSearch, totalCpu,
      totalFree;  // threads -> summed best times over instances all counts solved
  std::printf(
      "| instance | threads | status | valid | wall s | search s | cpu s | free-core s | expanded | expansions/s | "
      "makespan |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& kind : split(kinds))
    for (int n : ints(ns))
      for (int seed : ints(seeds)) {
        const mrcr::GeneratorOptions g{mrcr::layoutKindFromString(kind), n, static_cast<std::uint64_t>(seed),
                                       mrcr::exitWidthFromString(exit)};
        const mrcr::Instance in = mrcr::generateInstance(g).instance;
        std::map<int, Run> best;
        for (int r = 0; r < reps; ++r)
          for (int t : threadCounts) {
            mrcr::SolveSettings st;
            st.planner = "astar";
            st.request.robots = robots;
            st.request.lookahead = lookahead == "on";
            st.request.limits = {limit, 0, t};
            st.request.options = {{"heuristic", heuristic}};
            st.t1_time_share = 0;
            const double cpu0 = processCpuSeconds();
            const auto out = mrcr::solveInstance(in, st);
            const double cpu = processCpuSeconds() - cpu0;
            const auto& s = out.plan.stats;
            Run run{s.value("wall_s", 0.0),
                    s.value("search_s", 0.0),
                    cpu,
                    cpu,
                    s.value("expansions_per_s", 0.0),
                    out.plan.makespan,
                    s.value("expanded", std::uint64_t{0}),
                    mrcr::toString(out.plan.status),
                    mrcr::validatePlan(in, out.plan).valid()};
            // What the run would take on free cores: its serial CPU time (process CPU minus the
            // worker threads') plus its longest worker thread.
            run.freeCores = cpu;
            if (s.contains("cpu_s_per_thread")) {
              double sum = 0, most = 0;
              for (double c : s["cpu_s_per_thread"]) sum += c, most = std::max(most, c);
              run.freeCores = cpu - sum + most;
            }
            if (!best.count(t) || run.wall < best[t].wall) best[t] = run;
          }
        bool allSolved = true;
        for (int t : threadCounts) {
          const Run& b = best[t];
          allSolved = allSolved && b.status == "solved";
          std::printf("| %s | %d | %s | %s | %.3f | %.3f | %.3f | %.3f | %llu | %.0f | %.6f |\n", in.name.c_str(), t,
                      b.status.c_str(), b.valid ? "yes" : "NO", b.wall, b.search, b.cpu, b.freeCores,
                      static_cast<unsigned long long>(b.expanded), b.expansionsPerS, b.makespan);
        }
        if (allSolved)
          for (int t : threadCounts) {
            total[t] += best[t].wall;
            totalSearch[t] += best[t].search;
            totalCpu[t] += best[t].cpu;
            totalFree[t] += best[t].freeCores;
          }
        std::fflush(stdout);
      }
  if (!total.empty()) {
    const double base = total.begin()->second;
    std::printf("\nsummed wall time over instances every thread count solved:\n");
    const double baseSearch = totalSearch.begin()->second, baseFree = totalFree.begin()->second;
    for (const auto& [t, w] : total)
      std::printf(
          "  threads %d: wall %.3f s (speedup %.2fx), search %.3f s (speedup %.2fx), cpu %.3f s, "
          "free-core estimate %.3f s (speedup %.2fx), over %d thread(s)\n",
          t, w, w > 0 ? base / w : 0.0, totalSearch[t], totalSearch[t] > 0 ? baseSearch / totalSearch[t] : 0.0,
          totalCpu[t], totalFree[t], totalFree[t] > 0 ? baseFree / totalFree[t] : 0.0, total.begin()->first);
  }
  return 0;
}

}  // namespace mrcr::bench::bench_astar

MRCR_BENCH_PROGRAM(bench_astar, mrcr::bench::bench_astar::benchMain)
