// The one way the engine writes an output file (COMMON rule "bad input never loses data"):
// instances, plans, merged results, sidecars and Slurm scripts all go through here.
//
//  - A regular file (or a path that does not exist yet) is replaced atomically: the text goes to
//    a temporary file in the target's directory, is flushed to disk, takes the old file's
//    permissions (new files: 0666 less the umask, or `mode` when given), and is renamed over the
//    target. A reader sees the old file or the complete new one; a failure leaves no file behind.
//  - A symbolic link is followed: its final target is replaced atomically, the link stays.
//  - A character device (/dev/null, a terminal) and a pipe or FIFO that has a reader
//    (`-o /dev/stdout | jq`) are written through, never replaced.
//  - A directory, a FIFO without a reader, a socket or a block device is refused with a message
//    saying what it is.
// Every failure is an InputError "<path>: cannot write: <step>: <strerror>".
//
// Temporary files are named ".<name>.tmp-<pid>-<n>". One left by a killed writer is removed by
// the next write into the same directory (its process is gone: kill(pid, 0) fails with ESRCH),
// or by removeStaleTemporaries().
#pragma once
#include <sys/types.h>
#include <filesystem>
#include <optional>
#include <string>

namespace mrcr {

void writeFileAtomically(const std::string& path, const std::string& contents,
                         std::optional<mode_t> mode = std::nullopt);

// Removes the temporaries of writers that no longer run from `dir` (no error if it is missing).
void removeStaleTemporaries(const std::filesystem::path& dir);

}  // namespace mrcr
