// bench_large: the engine on large rooms (MODEL.md "Instance" puts no cap on n; several exits
// and static obstacles): per room, `mrcr generate` and `mrcr inspect` times, and per robot count
// and planner the planner's time, its process's peak memory and the makespan over the plan's
// lower bound. Prints a markdown table.
//   bench_large                                         n = 100, 500, 1000, 2000; k = 5, 10, 20;
//                                                       1, 2, 4 exits; greedy, mcts, lns
//   bench_large --n 100,1000 --robots 20 --exits 1,4 --planners greedy --time-limit 30
// Rooms are `mrcr generate --kind KIND --objects n --size S --seed SEED --exits E --obstacles M`
// with S = 2 sqrt(n) m (rounded to 0.1 m), the density of the paper's densest rooms (25 objects in
// 10 x 10 m, Sec. V), as instances/large/. Every step is its own `mrcr` process (as bench_exact),
// so that its CPU time and peak resident memory (wait4's rusage) are its own.
// Columns:
//   gen s, inspect s   CPU seconds (user + system) of `mrcr generate` and `mrcr inspect --json`;
//   status             the plan's status; `unknown planner` when this mrcr has no planner of that
//                      name (`mrcr planners` lists them), `exit N` when the solve failed;
//   planner s          the planner's own wall seconds (plan stats `wall_s`: after the feasibility
//                      check and the bounds);
//   cpu s, peak MB     the solve process's CPU seconds and peak resident memory;
//   makespan, / LB     the plan's makespan and its ratio to the plan's `lower_bound`.
// A time limit (`--time-limit`, per solve) cuts a planner as `mrcr solve --time-limit` does.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "tools/bench/BenchArgs.hpp"
#include "tools/bench/BenchMain.hpp"
#include "tools/bench/MeasuredProcess.hpp"

namespace mrcr::bench::bench_large {

namespace {

namespace fs = std::filesystem;
using mrcr::bench::ints;
using mrcr::bench::split;

using mrcr::bench::ProcessResult;
using mrcr::bench::runMeasured;

std::string fileText(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The room side for n objects at the paper's densest density: 2 sqrt(n) m, to 0.1 m.
std::string roomSide(int n) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", std::round(20.0 * std::sqrt(n)) / 10.0);
  return buf;
}

std::string selfDirectory() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(".") : exe.parent_path().string();
}

struct SolveRow {
  std::string status = "error";
  double plannerWall = 0, cpu = 0, peakMb = 0, makespan = 0, lowerBound = 0;
};

SolveRow solveRoom(const std::string& mrcr, const fs::path& room, const std::string& planner, int robots, double limit,
                   const fs::path& work) {
  const fs::path plan = work / "plan.json", log = work / "solve.log";
  fs::remove(plan);
  SolveRow row;
  const auto proc = runMeasured({mrcr, "solve", room.string(), "-o", plan.string(), "--planner", planner, "--robots",
                                 std::to_string(robots), "--time-limit", std::to_string(limit)},
                                log);
  if (!proc) return row;
  row.cpu = proc->cpu;
  row.peakMb = proc->peakMb;
  std::ifstream in(plan);
  if (!in) {
    // The registry's refusal names the planner (PlannerRegistry.cpp): a planner of another branch.
    row.status = fileText(log).find("unknown planner") != std::string::npos ? "unknown planner"
                                                                            : "exit " + std::to_string(proc->exitCode);
    return row;
  }
  const nlohmann::json p = nlohmann::json::parse(in, nullptr, false);
  if (p.is_discarded() || !p.contains("stats")) return row;
  row.status = p.value("status", "?");
  row.makespan = p.value("makespan", 0.0);
  row.lowerBound = p.value("lower_bound", 0.0);
  row.plannerWall = p["stats"].value("wall_s", 0.0);
  return row;
}

}  // namespace

static int benchMain(int argc, char** argv) {
  CLI::App app{"Large rooms: generate, inspect and planner times, peak memory, makespan over the lower bound"};
  std::string ns = "100,500,1000,2000", robots = "5,10,20", exits = "1,2,4", planners = "greedy,mcts,lns",
              kind = "scattered", mrcr = selfDirectory() + "/mrcr";
  int obstacles = 10, seed = 1;
  double limit = 120;
  app.add_option("--n", ns, "Object counts (list or ranges a-b)")->capture_default_str();
  app.add_option("--robots", robots, "Robot counts k")->capture_default_str();
  app.add_option("--exits", exits, "Exit counts (mrcr generate --exits)")->capture_default_str();
  app.add_option("--planners", planners, "Planner names (any registered one)")->capture_default_str();
  app.add_option("--kind", kind, "scattered|cluttered|pile")->capture_default_str();
  app.add_option("--obstacles", obstacles, "Static obstacles per room (mrcr generate --obstacles)")
      ->capture_default_str();
  app.add_option("--seed", seed, "Generator seed")->capture_default_str();
  app.add_option("--time-limit", limit, "Seconds per solve (mrcr solve --time-limit)")->capture_default_str();
  app.add_option("--mrcr", mrcr, "The mrcr binary")->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  if (access(mrcr.c_str(), X_OK) != 0) {
    std::fprintf(stderr, "bench_large: %s is not an executable mrcr binary (--mrcr)\n", mrcr.c_str());
    return 2;
  }
  const fs::path work = fs::temp_directory_path() / ("bench_large." + std::to_string(getpid()));
  fs::create_directories(work);
  std::printf(
      "| n | side m | exits | obstacles | gen s | inspect s | k | planner | status | planner s | cpu s | "
      "peak MB | makespan | / LB |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (int n : ints(ns))
    for (int e : ints(exits)) {
      const fs::path room = work / "room.json";
      const auto gen = runMeasured({mrcr, "generate", "--kind", kind, "--objects", std::to_string(n), "--size",
                                    roomSide(n), "--seed", std::to_string(seed), "--exits", std::to_string(e),
                                    "--obstacles", std::to_string(obstacles), "-o", room.string()},
                                   work / "generate.log");
      if (!gen || gen->exitCode != 0) {
        const std::string why = fileText(work / "generate.log");
        std::printf("| %d | %s | %d | %d | generate failed: %s | | | | | | | | | |\n", n, roomSide(n).c_str(), e,
                    obstacles, why.substr(0, why.find('\n')).c_str());
        continue;
      }
      const auto inspect = runMeasured({mrcr, "inspect", room.string(), "--json"}, work / "inspect.log");
      const std::string inspectCpu =
          inspect && inspect->exitCode == 0 ? std::to_string(inspect->cpu).substr(0, 6) : std::string("failed");
      for (int k : ints(robots))
        for (const auto& planner : split(planners)) {
          const SolveRow r = solveRoom(mrcr, room, planner, k, limit, work);
          const bool planned = r.status == "solved" || r.status == "timeout";
          std::printf(
              "| %d | %s | %d | %d | %.2f | %s | %d | %s | %s | %.2f | %.2f | %.0f | %.1f | %s |\n", n,
              roomSide(n).c_str(), e, obstacles, gen->cpu, inspectCpu.c_str(), k, planner.c_str(), r.status.c_str(),
              r.plannerWall, r.cpu, r.peakMb, r.makespan,
              planned && r.lowerBound > 0 ? std::to_string(r.makespan / r.lowerBound).substr(0, 5).c_str() : "-");
          std::fflush(stdout);
        }
    }
  std::error_code ec;
  fs::remove_all(work, ec);
  return 0;
}

}  // namespace mrcr::bench::bench_large

MRCR_BENCH_PROGRAM(bench_large, mrcr::bench::bench_large::benchMain)
