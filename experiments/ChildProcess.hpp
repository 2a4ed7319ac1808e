// Starting one run's process ("each run in its own child process"): fork + exec
// into a fresh process group that the runner can signal as a whole, with output captured in a
// log file and a pidfd so the runner can wait on many children at once with poll().
#pragma once
#include <sys/types.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mrcr::runner {

struct SpawnedChild {
  pid_t pid = -1;  // also the process group id: the child leads its own group
  int pidfd = -1;  // readable once the child has exited
};

// Runs argv[0] (a path) with `argv`. The child leads a new process group, reads /dev/null,
// writes stdout and stderr to `log`, and is killed when the calling thread exits (so a runner
// killed with -9 leaves no solver behind). Throws InputError when argv[0] cannot be executed.
// `data_limit_bytes`, when given, becomes the child's RLIMIT_DATA (set between fork and exec):
// the kernel refuses its heap and anonymous mappings past it, so an allocation spike between
// two polls of the supervisor still ends in std::bad_alloc (exit code 3), not in a machine
// that swaps. Not applied in sanitizer builds (see kernelMemoryLimitsWork()).
SpawnedChild spawnInOwnGroup(const std::vector<std::string>& argv, const std::filesystem::path& log,
                             std::optional<std::int64_t> data_limit_bytes = std::nullopt);

// False in ASan/TSan builds: their shadow memory is terabytes of writable mappings, which any
// RLIMIT_DATA or RLIMIT_AS refuses, so there the supervisor's polling is the only limit.
bool kernelMemoryLimitsWork();

// Sends `signal` to every process of group `pgid`; a group that is already gone is not an error.
void signalGroup(pid_t pgid, int signal);

// The absolute path of the running executable (/proc/self/exe): sweeps run the very binary
// that the user started.
std::string currentExecutable();

}  // namespace mrcr::runner
