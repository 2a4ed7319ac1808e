// bench_exact: the exact frontier of the exact planners (paper Sec. IV-A A*, Sec. IV-B subset DP
// and its Pareto variant): per room and planner, the time to prove, the peak memory, the states
// expanded, states per second, and 1 against 2 threads in the same run. Prints a markdown table.
//   bench_exact                                       n = 20-26, both kinds, seeds 1-3 (hours)
//   bench_exact --n 20,22 --seeds 1 --time-limit 30   a short run for a loaded machine
// Each solve is a separate `mrcr solve` process (the rooms come from `mrcr generate`, the same
// bytes as instances/paper/ for the bundled n), so that its peak resident memory (wait4's
// ru_maxrss) and CPU time are its own: one process running them all would report only the
// largest peak of the whole run.
// Columns:
//   status      the plan's status: `solved` only when the search finished (for astar: the optimum
//               of the decision graph is proved; for dp / dp-pareto: the DP completed, an
//               approximation per Sec. IV-B). A run cut by its limit says `timeout` or
//               `out_of_memory`, and its time to prove is `-`: it proved nothing.
//   prove s     wall seconds of the solve when solved, `-` otherwise;
//   cpu s       user + system CPU seconds of the process (on a shared machine, what it needed);
//   peak MB     the process's peak resident memory; table MB: the planner's own count of its
//               tables (astar: peak_state_bytes, dp: memory_bytes); B/state: table bytes per
//               stored state (astar only);
//   states      astar: states expanded; dp: subset states evaluated; states/s their rate over
//               the search (astar) or DP (dp) time;
//   vs 1 thread wall-time speedup over the one-thread run of the same room and planner when
//               both proved; otherwise the ratio of their states per second (marked `rate`).
// --repeat N: each room and planner runs every thread count N times, the counts taking turns
// (1, 2, 1, 2, ...), and a row shows the run of median wall time among its N (a run that did not
// prove, if any did not). Why: on a shared machine one slow spell of a core moves a two-thread
// run by 5-20 %; taking turns puts such a spell on both counts, and the median drops it.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tools/bench/BenchArgs.hpp"
#include "tools/bench/BenchMain.hpp"
#include "tools/bench/MeasuredProcess.hpp"

namespace mrcr::bench::bench_exact {

namespace {

namespace fs = std::filesystem;
using mrcr::bench::ints;
using mrcr::bench::split;

using mrcr::bench::ProcessResult;
using mrcr::bench::runMeasured;

double num(const nlohmann::json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : 0.0;
}

struct Row {
  std::string status = "error";
  double wall = 0, cpu = 0, peakMb = 0, tableMb = 0, bytesPerState = 0, states = 0, rate = 0, makespan = 0;
  bool proved() const { return status == "solved"; }
};

// The row of --repeat's runs that the table shows: the first that did not prove, else the one of
// median wall time (the lower median for an even count).
Row representative(std::vector<Row> runs) {
  for (const Row& r : runs)
    if (!r.proved()) return r;
  std::sort(runs.begin(), runs.end(), [](const Row& a, const Row& b) { return a.wall < b.wall; });
  return runs[(runs.size() - 1) / 2];
}

Row solve(const std::string& mrcr, const fs::path& room, const std::string& planner, int threads, int robots,
          double limit, double memoryMb, const fs::path& work) {
  const fs::path plan = work / "plan.json", log = work / "solve.log";
  fs::remove(plan);
  std::vector<std::string> args{mrcr,
                                "solve",
                                room.string(),
                                "-o",
                                plan.string(),
                                "-p",
                                planner,
                                "--robots",
                                std::to_string(robots),
                                "--t1",
                                "off",
                                "--threads",
                                std::to_string(threads),
                                "--time-limit",
                                std::to_string(limit)};
  if (memoryMb > 0) args.insert(args.end(), {"--memory-limit", std::to_string(memoryMb)});
  Row row;
  const auto start = std::chrono::steady_clock::now();
  const auto proc = runMeasured(args, log);
  row.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!proc) return row;
  row.cpu = proc->cpu;
  row.peakMb = proc->peakMb;
  std::ifstream in(plan);
  if (!in) {
    row.status = "exit " + std::to_string(proc->exitCode);
    return row;
  }
  const nlohmann::json p = nlohmann::json::parse(in, nullptr, false);
  if (p.is_discarded() || !p.contains("stats")) return row;
  const auto& s = p["stats"];
  row.status = p.value("status", "?");
  row.makespan = num(p, "makespan");
  if (planner == "astar") {
    row.wall = num(s, "wall_s") > 0 ? num(s, "wall_s") : row.wall;
    row.tableMb = num(s, "peak_state_bytes") / 1048576.0;
    row.bytesPerState = num(s, "stored") > 0 ? num(s, "peak_state_bytes") / num(s, "stored") : 0;
    row.states = num(s, "expanded");
    row.rate = num(s, "expansions_per_s");
  } else {
    row.wall = num(s, "wall_s") > 0 ? num(s, "wall_s") : row.wall;
    row.tableMb = num(s, "memory_bytes") / 1048576.0;
    row.states = num(s, "states");
    row.rate = num(s, "states_per_s");
  }
  return row;
}

std::string selfDirectory() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(".") : exe.parent_path().string();
}

}  // namespace

static int benchMain(int argc, char** argv) {
  CLI::App app{"Exact planners' frontier: time to prove, peak memory, states/s, 1 vs 2 threads"};
  std::string ns = "20-26", kinds = "scattered,cluttered", seeds = "1-3", planners = "astar,dp,dp-pareto",
              threads = "1,2", exit = "narrow", mrcr = selfDirectory() + "/mrcr";
  int robots = 2, repeat = 1;
  double limit = 120, memoryMb = 0;
  app.add_option("--n", ns, "Object counts (list or ranges a-b)")->capture_default_str();
  app.add_option("--kinds", kinds, "scattered,cluttered")->capture_default_str();
  app.add_option("--seeds", seeds, "Generator seeds")->capture_default_str();
  app.add_option("--planners", planners, "astar,dp,dp-pareto")->capture_default_str();
  app.add_option("--threads", threads, "Thread counts; the first is the speedup's base")->capture_default_str();
  app.add_option("--robots", robots, "k")->capture_default_str();
  app.add_option("--exit", exit, "narrow|wide")->capture_default_str();
  app.add_option("--time-limit", limit, "Seconds per solve; a run it cuts is reported as such")->capture_default_str();
  app.add_option("--memory-limit", memoryMb, "MB per solve (mrcr solve --memory-limit; 0: none)")
      ->capture_default_str();
  app.add_option("--repeat", repeat, "Runs per thread count, taking turns; a row is their median run")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_option("--mrcr", mrcr, "The mrcr binary")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  if (access(mrcr.c_str(), X_OK) != 0) {
    std::fprintf(stderr, "bench_exact: %s is not an executable mrcr binary (--mrcr)\n", mrcr.c_str());
    return 2;
  }
  const std::vector<int> threadCounts = ints(threads);
  const fs::path work = fs::temp_directory_path() / ("bench_exact." + std::to_string(getpid()));
  fs::create_directories(work);

  std::printf(
      "| room | planner | threads | status | prove s | cpu s | peak MB | table MB | B/state | states | "
      "states/s | vs %d thread | makespan |\n",
      threadCounts.empty() ? 1 : threadCounts.front());
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& kind : split(kinds))
    for (int n : ints(ns))
      for (int seed : ints(seeds)) {
        const std::string name = kind + "-n" + std::to_string(n) + "-s" + std::to_string(seed);
        const fs::path room = work / (name + ".json");
        const auto gen = runMeasured({mrcr, "generate", "--kind", kind, "-n", std::to_string(n), "-s",
                                      std::to_string(seed), "--exit", exit, "-o", room.string()},
                                     work / "generate.log");
        if (!gen || gen->exitCode != 0) {
          std::fprintf(stderr, "bench_exact: mrcr generate failed for %s (see %s)\n", name.c_str(),
                       (work / "generate.log").c_str());
          return 2;
        }
        for (const auto& planner : split(planners)) {
          std::map<int, std::vector<Row>> runs;
          for (int round = 0; round < repeat; ++round)
            for (int t : threadCounts) runs[t].push_back(solve(mrcr, room, planner, t, robots, limit, memoryMb, work));
          std::map<int, Row> rows;
          for (int t : threadCounts) {
            const Row r = rows[t] = representative(runs[t]);
            const Row& base = rows[threadCounts.front()];
            std::string vs = "-";
            char buf[64];
            if (t != threadCounts.front()) {
              if (r.proved() && base.proved() && r.wall > 0) {
                std::snprintf(buf, sizeof buf, "%.2fx", base.wall / r.wall);
                vs = buf;
              } else if (base.rate > 0) {
                std::snprintf(buf, sizeof buf, "%.2fx rate", r.rate / base.rate);
                vs = buf;
              }
            }
            std::string prove = "-";
            if (r.proved()) {
              std::snprintf(buf, sizeof buf, "%.2f", r.wall);
              prove = buf;
            }
            std::string bps = "-";
            if (r.bytesPerState > 0) bps = std::to_string(std::llround(r.bytesPerState));
            std::printf("| %s | %s | %d | %s | %s | %.2f | %.0f | %.1f | %s | %.0f | %.0f | %s | %.3f |\n",
                        name.c_str(), planner.c_str(), t, r.status.c_str(), prove.c_str(), r.cpu, r.peakMb, r.tableMb,
                        bps.c_str(), r.states, r.rate, vs.c_str(), r.makespan);
            std::fflush(stdout);
          }
        }
      }
  std::error_code ec;
  fs::remove_all(work, ec);
  return 0;
}

}  // namespace mrcr::bench::bench_exact

MRCR_BENCH_PROGRAM(bench_exact, mrcr::bench::bench_exact::benchMain)
