// Running a sweep locally: the grid (or one shard of it) minus the runs
// already recorded, `jobs` runs at a time, each in its own supervised process group, every
// finished run appended to the results file. SIGINT/SIGTERM/SIGHUP stop it cleanly: the runs
// in flight are killed and not recorded, so the same command resumes where it stopped.
#pragma once
#include <filesystem>
#include <map>
#include <string>

#include "experiments/RunGrid.hpp"
#include "experiments/SweepConfig.hpp"

namespace mrcr::runner {

struct SweepOptions {
  std::filesystem::path out_dir;
  Shard shard;
  int jobs = 1;
  std::string solver;  // the mrcr executable that runs solve/validate/generate
};

// Where a sweep (or one shard) keeps its results, sidecar, generated instances and run files.
struct SweepLayout {
  std::filesystem::path results, sidecar, instances_dir, runs_dir;
};
SweepLayout sweepLayout(const std::filesystem::path& out_dir, const Shard& shard);

struct SweepSummary {
  std::string sweep_id;
  std::filesystem::path results;
  std::size_t runs = 0;             // in this shard
  std::size_t recorded_before = 0;  // skipped: recorded by an earlier session
  std::size_t ran = 0;              // recorded by this session
  std::size_t torn_bytes_cut = 0;
  std::map<std::string, std::size_t> statuses;  // this session's runs
  int interrupted_by = 0;                       // the signal that stopped the sweep, 0 if it finished
};

SweepSummary runSweep(const SweepConfig& config, const SweepOptions& options);

// The solver a sweep drives: $MRCR_SWEEP_SOLVER when set (a test double, see
// docs/experiments.md), else this very executable.
std::string sweepSolver();

}  // namespace mrcr::runner
