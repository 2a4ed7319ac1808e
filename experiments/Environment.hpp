// The sidecar of a sweep: the environment the results came from (git
// revision, compiler, build type, CPU model, core count, date, host) and the config. One file
// per results file, <results>.json beside <results>.jsonl; each invocation (a first run or a
// resume, perhaps on another machine) adds its environment to "sessions".
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "experiments/SweepConfig.hpp"

namespace mrcr::runner {

// The machine and build this process runs on.
nlohmann::json currentEnvironment();

std::string hostName();
std::string utcTimestamp();  // "2024-05-01T12:00:00Z"

// The CPUs this process may run on (sched_getaffinity: respects taskset and Slurm's binding).
int usableCores();

struct SidecarInfo {
  std::string sweep_id;
  std::string shard;              // "" for a whole sweep, else e.g. "shard-0-of-4"
  std::size_t runs_total = 0;     // runs of the whole grid
  std::size_t runs_in_slice = 0;  // runs of this shard
};

// Writes (atomically) or updates `path`. Throws InputError if it belongs to another sweep.
void recordSidecar(const std::filesystem::path& path, const SweepConfig& config, const SidecarInfo& info);

}  // namespace mrcr::runner
