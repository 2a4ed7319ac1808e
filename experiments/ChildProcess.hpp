// Starting one run's process (issue #5, item 1: "each run in its own child process"): fork + exec
// into a fresh process group that the runner can signal as a whole, with output captured in a
// log file and a pidfd so the runner can wait on many children at once with poll().
#pragma once
#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace mrcr::runner {

struct SpawnedChild {
  pid_t pid = -1;     // also the process group id: the child leads its own group
  int pidfd = -1;     // readable once the child has exited
};

// Runs argv[0] (a path) with `argv`. The child leads a new process group, reads /dev/null,
// writes stdout and stderr to `log`, and is killed when the calling thread exits (so a runner
// killed with -9 leaves no solver behind). Throws InputError when argv[0] cannot be executed.
SpawnedChild spawnInOwnGroup(const std::vector<std::string>& argv, const std::filesystem::path& log);

// Sends `signal` to every process of group `pgid`; a group that is already gone is not an error.
void signalGroup(pid_t pgid, int signal);

// The absolute path of the running executable (/proc/self/exe): sweeps run the very binary
// that the user started.
std::string currentExecutable();

}  // namespace mrcr::runner
