// `mrcr sweep CONFIG --emit-slurm DIR`: an sbatch array script whose task I
// runs shard I of the sweep, a merge job that depends on the array (afterok), and submit.sh that
// submits both. Runs are grouped into at most `max_array` tasks (Slurm's MaxArraySize), and since
// each task is a resumable shard, a requeued or resubmitted task never reruns a finished run.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "experiments/SweepConfig.hpp"

namespace mrcr::runner {

struct SlurmOptions {
  std::filesystem::path script_dir;
  std::filesystem::path config;   // absolute
  std::filesystem::path out_dir;  // absolute; on a file system the nodes share
  std::string mrcr;               // absolute path of the mrcr executable
  int max_array = 1000;
  int jobs_per_task = 1;
  std::vector<std::string> sbatch_args;  // extra "#SBATCH" options, e.g. --partition=short
};

struct SlurmScripts {
  int tasks = 0;
  std::size_t runs_per_task = 0;
  std::filesystem::path array_script, merge_script, submit_script;
};

SlurmScripts emitSlurm(const SweepConfig& config, std::size_t runs, const SlurmOptions& options);

// Wall time Slurm should allow one task, "D-HH:MM:SS"; "" when runs have no time limit.
std::string slurmTaskTime(const SweepConfig& config, std::size_t runs_per_task, int jobs_per_task);

}  // namespace mrcr::runner
