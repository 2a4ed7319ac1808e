// Atomic file output (COMMON rule "never leave a half-written output file"): the text goes to a
// temporary file in the target's directory, which is then renamed over the target. rename() within
// one directory is atomic on POSIX, so a reader sees either the old file or the complete new one,
// and a failure at any step leaves no file behind.
#pragma once
#include <string>

namespace mrcr {

// Throws InputError naming `path` when the directory is missing or not writable.
void writeFileAtomically(const std::string& path, const std::string& contents);

}  // namespace mrcr
