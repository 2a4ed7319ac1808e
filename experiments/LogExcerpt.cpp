// Last non-empty line of a log (see LogExcerpt.hpp).
#include "experiments/LogExcerpt.hpp"

#include <fstream>

namespace mrcr::runner {

std::string logExcerpt(const std::filesystem::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line)) {
    // A progress line rewritten with carriage returns: keep its final state.
    if (const auto cr = line.rfind('\r'); cr != std::string::npos) line = line.substr(cr + 1);
    if (line.find_first_not_of(" \t") != std::string::npos) last = line;
  }
  constexpr std::size_t kMax = 300;
  if (last.size() > kMax) last = last.substr(0, kMax - 3) + "...";
  return last;
}

}  // namespace mrcr::runner
