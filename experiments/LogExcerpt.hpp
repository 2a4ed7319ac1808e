// The line of a child's log worth quoting in a result or an error message: its last non-empty
// line (where `mrcr` prints "mrcr: error: ..."), cut to a readable length.
#pragma once
#include <filesystem>
#include <string>

namespace mrcr::runner {

std::string logExcerpt(const std::filesystem::path& log);

}  // namespace mrcr::runner
