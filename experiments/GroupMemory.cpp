// Summing /proc/<pid>/stat rss per process group (see GroupMemory.hpp; proc(5) for the fields).
#include "experiments/GroupMemory.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace mrcr::runner {

std::map<pid_t, std::int64_t> groupResidentBytes(const std::set<pid_t>& groups) {
  std::map<pid_t, std::int64_t> resident;
  if (groups.empty()) return resident;
  static const std::int64_t page = ::sysconf(_SC_PAGESIZE);
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator("/proc", ec)) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(entry.path() / "stat");
    std::string stat;
    if (!std::getline(in, stat)) continue;  // the process exited meanwhile
    // The command name (field 2) is in parentheses and may contain spaces: parse after the last ')'.
    const auto close = stat.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream fields(stat.substr(close + 2));
    std::string field;
    pid_t pgrp = 0;
    std::int64_t rss_pages = 0;
    // Fields 3.. : state ppid pgrp session tty_nr tpgid flags minflt cminflt majflt cmajflt
    // utime stime cutime cstime priority nice num_threads itrealvalue starttime vsize rss
    for (int i = 3; i <= 24 && fields >> field; ++i) {
      if (i == 5) pgrp = static_cast<pid_t>(std::atol(field.c_str()));
      if (i == 24) rss_pages = std::atoll(field.c_str());
    }
    if (groups.count(pgrp)) resident[pgrp] += rss_pages * page;
  }
  return resident;
}

}  // namespace mrcr::runner
