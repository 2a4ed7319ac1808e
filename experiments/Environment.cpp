// The environment of a sweep and its sidecar file (see Environment.hpp).
#include "experiments/Environment.hpp"

#include <sched.h>
#include <sys/utsname.h>
#include <unistd.h>

#include <cstdio>
#include <ctime>
#include <fstream>
#include <thread>

#include "engine/model/InputError.hpp"
#include "instances/io/AtomicFile.hpp"
#include "instances/io/JsonFile.hpp"

#ifndef MRCR_BUILD_TYPE
#define MRCR_BUILD_TYPE "unknown"
#endif
#ifndef MRCR_GIT_DIR
#define MRCR_GIT_DIR ""
#endif

namespace mrcr::runner {
namespace fs = std::filesystem;
namespace {

// First line printed by a shell command, "" on failure. Used only for `git`, once per sweep.
std::string commandOutput(const std::string& command) {
  FILE* pipe = ::popen((command + " 2>/dev/null").c_str(), "r");
  if (!pipe) return "";
  char buffer[512] = {};
  std::string out = std::fgets(buffer, sizeof buffer, pipe) ? buffer : "";
  ::pclose(pipe);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

// The revision the binary was built from: the source tree it was configured in, asked at run
// time (a revision captured at configure time goes stale with every commit).
nlohmann::json gitRevision() {
  const std::string dir = MRCR_GIT_DIR;
  if (dir.empty()) return nullptr;
  const std::string git = "git -C '" + dir + "' ";
  const std::string head = commandOutput(git + "rev-parse HEAD");
  if (head.empty()) return nullptr;
  const bool dirty = !commandOutput(git + "status --porcelain --untracked-files=no").empty();
  return head + (dirty ? "-dirty" : "");
}

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      return colon == std::string::npos ? line : line.substr(line.find_first_not_of(" \t", colon + 1));
    }
  return "unknown";
}

}  // namespace

std::string hostName() {
  char name[256] = {};
  ::gethostname(name, sizeof name - 1);
  return name;
}

std::string utcTimestamp() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  ::gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

int usableCores() {
  cpu_set_t set;
  if (::sched_getaffinity(0, sizeof set, &set) == 0) return CPU_COUNT(&set);
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

nlohmann::json currentEnvironment() {
  struct utsname uts {};
  ::uname(&uts);
  return {{"git_revision", gitRevision()},
          {"compiler", std::string("GCC ") + __VERSION__},
          {"build_type", MRCR_BUILD_TYPE},
          {"cpu_model", cpuModel()},
          {"cores", static_cast<int>(std::thread::hardware_concurrency())},
          {"usable_cores", usableCores()},
          {"kernel", std::string(uts.sysname) + " " + uts.release},
          {"host", hostName()},
          {"date", utcTimestamp()}};
}

void recordSidecar(const fs::path& path, const SweepConfig& config, const SidecarInfo& info) {
  nlohmann::json sidecar;
  if (fs::exists(path)) {
    sidecar = loadJsonFile(path.string());
    if (!sidecar.is_object() || !sidecar.contains("sweep") || !sidecar["sweep"].is_string() ||
        !sidecar.contains("sessions") || !sidecar["sessions"].is_array())
      throw InputError(path.string() + ": not a sweep sidecar (no \"sweep\" id or \"sessions\")");
    if (sidecar.value("sweep", "") != info.sweep_id)
      throw InputError(path.string() + ": belongs to sweep " + sidecar.value("sweep", "?") +
                       ", not to this config's sweep " + info.sweep_id);
  } else {
    sidecar = {{"format", "mrcr-sweep/1"}, {"sweep", info.sweep_id}, {"sessions", nlohmann::json::array()}};
  }
  sidecar["name"] = config.name;
  sidecar["config_file"] = fs::absolute(config.source).string();
  sidecar["config"] = config.document;
  sidecar["shard"] = info.shard.empty() ? nlohmann::json() : nlohmann::json(info.shard);
  sidecar["runs_total"] = info.runs_total;
  sidecar["runs_in_slice"] = info.runs_in_slice;
  sidecar["sessions"].push_back(currentEnvironment());
  writeFileAtomically(path.string(), sidecar.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

}  // namespace mrcr::runner
