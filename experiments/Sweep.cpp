// The local sweep loop (see Sweep.hpp): pending runs -> supervised solve -> validate ->
// (execute -> validate the executed plan) -> record.
#include "experiments/Sweep.hpp"

#include <signal.h>  // NOLINT(modernize-deprecated-headers): POSIX sigaction, not in <csignal>

#include <array>
#include <csignal>
#include <cstdlib>

#include "experiments/ChildProcess.hpp"
#include "experiments/Environment.hpp"
#include "experiments/InstanceSource.hpp"
#include "experiments/ProgressLine.hpp"
#include "experiments/ResultStore.hpp"
#include "experiments/RunOutcome.hpp"
#include "experiments/Supervisor.hpp"

namespace mrcr::runner {
namespace fs = std::filesystem;
namespace {

volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" void onStopSignal(int signal) { g_stop_signal = signal; }

// Catches SIGINT, SIGTERM and SIGHUP for the sweep's lifetime, so that stopping a sweep (Ctrl-C,
// scancel, a closed terminal) kills its runs instead of orphaning them; restores the previous
// handlers afterwards. No SA_RESTART: the signal must interrupt the supervisor's poll().
class StopSignals {
 public:
  StopSignals() {
    g_stop_signal = 0;
    struct sigaction action {};
    action.sa_handler = onStopSignal;
    sigemptyset(&action.sa_mask);
    for (std::size_t i = 0; i < kSignals.size(); ++i) ::sigaction(kSignals[i], &action, &previous_[i]);
  }
  ~StopSignals() {
    for (std::size_t i = 0; i < kSignals.size(); ++i) ::sigaction(kSignals[i], &previous_[i], nullptr);
  }
  int received() const { return g_stop_signal; }

 private:
  static constexpr std::array<int, 3> kSignals = {SIGINT, SIGTERM, SIGHUP};
  std::array<struct sigaction, 3> previous_{};
};

// A run between its start and its result line.
struct ActiveRun {
  RunSpec run;
  fs::path instance;
  RunFiles files;
  // solve -> validate -> (execute != "none") execute -> validate the executed plan
  enum class Stage { Solve, Validate, Execute, ValidateExecuted } stage = Stage::Solve;
  ChildResult solve;
  RunVerdict verdict;
};

}  // namespace

SweepLayout sweepLayout(const fs::path& out_dir, const Shard& shard) {
  const std::string stem = shard.whole() ? "results" : "results." + shard.label();
  return {out_dir / (stem + ".jsonl"), out_dir / (stem + ".sweep.json"), out_dir / "instances", out_dir / "runs"};
}

std::string sweepSolver() {
  if (const char* solver = std::getenv("MRCR_SWEEP_SOLVER"); solver && *solver) return solver;
  return currentExecutable();
}

SweepSummary runSweep(const SweepConfig& config, const SweepOptions& options) {
  const std::vector<RunSpec> grid = expandGrid(config);
  const std::vector<RunSpec> slice = shardSlice(grid, options.shard);
  const SweepLayout layout = sweepLayout(options.out_dir, options.shard);

  SweepSummary summary;
  summary.sweep_id = sweepId(grid);
  summary.results = layout.results;
  summary.runs = slice.size();
  // Instances first: a generation that fails (too many objects for the room) stops the sweep
  // before it has written a results file or a sidecar. Existing instances are not regenerated.
  const InstanceSource source{config.instances_dir, layout.instances_dir, options.solver};
  prepareInstances(slice, source);
  const bool fresh = !fs::exists(layout.results);
  ResultStore store(layout.results, summary.sweep_id);
  summary.torn_bytes_cut = store.cutTornBytes();
  try {
    recordSidecar(layout.sidecar, config,
                  {summary.sweep_id, options.shard.whole() ? "" : options.shard.label(), grid.size(), slice.size()});
  } catch (...) {
    // A sidecar that is not this sweep's (or not a sidecar): leave no empty results file beside it.
    std::error_code ignored;
    if (fresh) fs::remove(layout.results, ignored);
    throw;
  }
  std::vector<RunSpec> pending;
  for (const RunSpec& run : slice)
    if (!store.recorded(run.id)) pending.push_back(run);
  summary.recorded_before = slice.size() - pending.size();

  StopSignals stop;
  Supervisor supervisor;
  std::map<Supervisor::Ticket, ActiveRun> active;
  std::size_t next = 0, failures = 0;
  bool stopping = false;
  ProgressLine progress(config.name, slice.size(), summary.recorded_before);

  auto record = [&](const ActiveRun& a) {
    store.append(resultLine(summary.sweep_id, a.run, a.instance, a.verdict, a.solve));
    ++summary.ran;
    ++summary.statuses[toString(a.verdict.status)];
    if (isFailure(a.verdict.status)) ++failures;
  };

  while (next < pending.size() || !active.empty()) {
    if (stop.received() && !stopping) {
      supervisor.stopAll();
      stopping = true;
    }
    while (!stopping && active.size() < static_cast<std::size_t>(options.jobs) && next < pending.size()) {
      ActiveRun a;
      a.run = pending[next++];
      a.instance = instancePath(a.run, source);
      a.files = runFiles(layout.runs_dir, a.run);
      fs::remove_all(a.files.dir);  // what an interrupted earlier attempt left
      fs::create_directories(a.files.dir);
      const auto ticket = supervisor.start(solveCommand(options.solver, a.run, a.instance, a.files), a.files.solve_log,
                                           solveLimits(a.run, config.grace_s));
      active.emplace(ticket, std::move(a));
    }
    if (active.empty()) break;
    for (auto& [ticket, result] : supervisor.wait(std::chrono::milliseconds(1000))) {
      auto node = active.extract(ticket);
      ActiveRun& a = node.mapped();
      if (result.stopped_by == StopReason::Shutdown) continue;  // not recorded: the resume reruns it
      // Each stage either starts the next process of the run (and goes on waiting) or falls
      // through to recording the run.
      auto next_stage = [&](ActiveRun::Stage stage, const std::vector<std::string>& argv, const fs::path& log,
                            const ChildLimits& limits) {
        a.stage = stage;
        const auto ticket = supervisor.start(argv, log, limits);
        active.emplace(ticket, std::move(a));
      };
      switch (a.stage) {
        case ActiveRun::Stage::Solve:
          a.solve = result;
          a.verdict = judgeSolve(result, a.files, solveLimits(a.run, config.grace_s).memory_bytes);
          if (a.verdict.needs_validation) {
            if (stopping) continue;
            next_stage(ActiveRun::Stage::Validate, validateCommand(options.solver, a.instance, a.files),
                       a.files.validate_log, validateLimits(a.run));
            continue;
          }
          break;
        case ActiveRun::Stage::Validate:
          applyValidation(a.verdict, result, a.files);
          planExecution(a.verdict, a.run);
          if (a.verdict.needs_execution) {
            if (stopping) continue;
            next_stage(ActiveRun::Stage::Execute, executeCommand(options.solver, a.run, a.instance, a.files),
                       a.files.execute_log, executeLimits(a.run, config.grace_s));
            continue;
          }
          break;
        case ActiveRun::Stage::Execute:
          applyExecution(a.verdict, result, a.files);
          if (a.verdict.needs_executed_validation) {
            if (stopping) continue;
            next_stage(ActiveRun::Stage::ValidateExecuted, validateExecutedCommand(options.solver, a.instance, a.files),
                       a.files.validate_executed_log, validateLimits(a.run));
            continue;
          }
          break;
        case ActiveRun::Stage::ValidateExecuted: applyExecutedValidation(a.verdict, result, a.files); break;
      }
      record(a);
    }
    progress.update(summary.recorded_before + summary.ran, failures, active.size());
  }
  progress.finish();
  if (summary.recorded_before + summary.ran < slice.size()) summary.interrupted_by = stop.received();
  return summary;
}

}  // namespace mrcr::runner
