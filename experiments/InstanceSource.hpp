// Where a run's instance file comes from: the bundled set
// (instances/paper/<kind>-n<N>-s<S>[-wide].json) when it holds the file, otherwise a file made
// by `mrcr generate` in the sweep's output folder, once, before the runs that need it.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "experiments/RunGrid.hpp"

namespace mrcr::runner {

struct InstanceSource {
  std::optional<std::filesystem::path> bundled_dir;
  std::filesystem::path generated_dir;
  std::string solver;  // the mrcr executable that runs `generate`
};

// The file `run` reads: bundled if present, else its place in generated_dir.
std::filesystem::path instancePath(const RunSpec& run, const InstanceSource& source);

// Generates each missing instance of `runs` once. The file is written under a name private to
// this process and renamed into place, so shards generating the same file at once are safe.
// Throws InputError quoting the generator's message when it fails.
void prepareInstances(const std::vector<RunSpec>& runs, const InstanceSource& source);

}  // namespace mrcr::runner
