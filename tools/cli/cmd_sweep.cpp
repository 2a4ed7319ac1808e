// `mrcr sweep CONFIG`: runs an experiment sweep locally, one shard of it, or writes Slurm
// scripts for it (docs/experiments.md). stdout gets one JSON summary line;
// the progress line goes to stderr, and only on a terminal.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>

#include "engine/planner/Planner.hpp"
#include "experiments/ChildProcess.hpp"
#include "experiments/Environment.hpp"
#include "experiments/InstanceSource.hpp"
#include "experiments/ProgressLine.hpp"
#include "experiments/RunGrid.hpp"
#include "experiments/SlurmScript.hpp"
#include "experiments/Sweep.hpp"
#include "tools/cli/Command.hpp"
#include "tools/cli/NumberOption.hpp"

namespace {

using namespace mrcr::runner;
namespace fs = std::filesystem;

struct SweepArgs {
  std::string config;
  std::string out;
  int jobs = 0;
  std::string shard;
  std::string emit_slurm;
  int max_array = 1000;
  std::vector<std::string> sbatch_args;
  bool list = false;
};

// The real solver knows its planners; a test double (MRCR_SWEEP_SOLVER) defines its own.
PlannerCheck plannerCheck() {
  if (const char* solver = std::getenv("MRCR_SWEEP_SOLVER"); solver && *solver) return nullptr;
  return [](const std::string& name) {
    const auto& registry = mrcr::plannerRegistry();
    return std::any_of(registry.begin(), registry.end(), [&](const auto& p) { return p.name == name; });
  };
}

int listRuns(const std::vector<RunSpec>& runs) {
  for (const RunSpec& run : runs) {
    nlohmann::json line = {{"run", run.id}, {"index", run.index}};
    line.update(runColumns(run));
    std::cout << line.dump() << "\n";
  }
  return 0;
}

int emitSlurmScripts(const SweepConfig& config, const std::vector<RunSpec>& grid, const SweepArgs& args,
                     const fs::path& out_dir) {
  // Instances are generated here, once, so that array tasks only read them.
  prepareInstances(grid, {config.instances_dir, sweepLayout(out_dir, Shard{}).instances_dir, sweepSolver()});
  SlurmOptions options;
  options.script_dir = args.emit_slurm;
  options.config = fs::absolute(args.config);
  options.out_dir = out_dir;
  options.mrcr = currentExecutable();
  options.max_array = args.max_array;
  options.jobs_per_task = std::max(1, args.jobs);
  options.sbatch_args = args.sbatch_args;
  const SlurmScripts scripts = emitSlurm(config, grid.size(), options);
  std::cout << nlohmann::json{{"sweep", sweepId(grid)},
                              {"runs", grid.size()},
                              {"tasks", scripts.tasks},
                              {"runs_per_task", scripts.runs_per_task},
                              {"array_script", scripts.array_script.string()},
                              {"merge_script", scripts.merge_script.string()},
                              {"submit", scripts.submit_script.string()},
                              {"results", sweepLayout(out_dir, Shard{}).results.string()}}
                   .dump()
            << "\n";
  return 0;
}

int runSweepCommand(const SweepArgs& args) {
  const bool real = plannerCheck() != nullptr;
  const SweepConfig config =
      loadSweepConfig(args.config, plannerCheck(), real ? PlannerOptionsCheck(mrcr::checkPlannerOptions) : nullptr);
  const std::vector<RunSpec> grid = expandGrid(config);
  const Shard shard = args.shard.empty() ? Shard{} : parseShard(args.shard);
  if (args.list) return listRuns(shardSlice(grid, shard));
  const fs::path out_dir = fs::absolute(args.out.empty() ? fs::path("results") / config.name : fs::path(args.out));
  if (!args.emit_slurm.empty()) return emitSlurmScripts(config, grid, args, out_dir);

  SweepOptions options;
  options.out_dir = out_dir;
  options.shard = shard;
  options.jobs = args.jobs > 0 ? args.jobs : std::max(1, usableCores() / config.threads);
  options.solver = sweepSolver();
  const SweepSummary summary = runSweep(config, options);

  std::cout << nlohmann::json{{"sweep", summary.sweep_id},
                              {"results", summary.results.string()},
                              {"runs", summary.runs},
                              {"recorded_before", summary.recorded_before},
                              {"ran", summary.ran},
                              {"statuses", summary.statuses},
                              {"torn_bytes_cut", summary.torn_bytes_cut},
                              {"complete", summary.recorded_before + summary.ran == summary.runs}}
                   .dump()
            << "\n";
  if (summary.interrupted_by) {
    std::cerr << "mrcr sweep: stopped by signal " << summary.interrupted_by << " after "
              << summary.recorded_before + summary.ran << " of " << summary.runs
              << " runs; run the same command again to resume\n";
    return 128 + summary.interrupted_by;
  }
  return 0;
}

mrcr::cli::RegisterCommand sweepCommand{
    "sweep", "run an experiment sweep (locally, one shard, or as Slurm scripts)", [](CLI::App& sub) {
      auto args = std::make_shared<SweepArgs>();
      sub.add_option("config", args->config, "sweep config (JSON, docs/experiments.md)")->required();
      sub.add_option("-o,--output", args->out, "output folder (default: results/<config name>)");
      sub.add_option("-j,--jobs", args->jobs, "runs at once (default: cores / threads per run)")
          ->check(mrcr::cli::integerIn(1, 4096));
      sub.add_option("--shard", args->shard, "run only shard I of N (0 <= I < N)");
      sub.add_option("--emit-slurm", args->emit_slurm, "write sbatch array + merge scripts to DIR, run nothing");
      sub.add_option("--max-array", args->max_array, "largest Slurm array (runs are grouped per task)")
          ->check(mrcr::cli::integerIn(1, 1'000'000));
      sub.add_option("--sbatch-arg", args->sbatch_args, "extra #SBATCH line for the scripts (repeatable)");
      sub.add_flag("--list", args->list, "print the runs (JSON Lines) instead of running them");
      return [args] { return runSweepCommand(*args); };
    }};

}  // namespace
