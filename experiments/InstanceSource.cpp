// Resolving and generating the instances of a sweep (see InstanceSource.hpp).
#include "experiments/InstanceSource.hpp"

#include <set>

#include "engine/model/InputError.hpp"
#include "experiments/LogExcerpt.hpp"
#include "experiments/Supervisor.hpp"
#include "instances/io/AtomicFile.hpp"

namespace mrcr::runner {
namespace fs = std::filesystem;

fs::path instancePath(const RunSpec& run, const InstanceSource& source) {
  const std::string file = instanceStem(run) + ".json";
  if (source.bundled_dir && fs::exists(*source.bundled_dir / file)) return *source.bundled_dir / file;
  return source.generated_dir / file;
}

void prepareInstances(const std::vector<RunSpec>& runs, const InstanceSource& source) {
  // Generous: rooms of the paper's sizes take well under a second, but a room of n = 2000
  // objects takes minutes (the generator's feasibility checks grow with n).
  constexpr double kGenerateLimitS = 3600;
  std::set<fs::path> done;
  Supervisor supervisor;
  // `generate` writes its instance atomically (AtomicFile.hpp): a run killed meanwhile leaves at
  // most a temporary of a dead process, removed here, and a log that the next attempt truncates.
  removeStaleTemporaries(source.generated_dir);
  // The folders this call creates, innermost first: removed again if generation fails, so that a
  // config whose instances cannot be generated leaves no output folder behind.
  std::vector<fs::path> created;
  for (fs::path dir = source.generated_dir; !dir.empty() && !fs::exists(dir); dir = dir.parent_path()) {
    created.push_back(dir);
    if (dir == dir.parent_path()) break;
  }
  for (const RunSpec& run : runs) {
    const fs::path target = instancePath(run, source);
    if (fs::exists(target) || !done.insert(target).second) continue;
    fs::create_directories(source.generated_dir);
    const std::string stem = instanceStem(run);
    const fs::path log = source.generated_dir / (stem + ".generate.log");
    std::vector<std::string> command = {source.solver, "generate",
                                        "--kind",      run.kind,
                                        "--objects",   std::to_string(run.objects),
                                        "--seed",      std::to_string(run.seed),
                                        "--exit",      run.exit,
                                        "-o",          target.string()};
    // Room dimensions only when not the generator's defaults: a generator without one of these
    // options still makes the plain rooms, and the file of a plain room stays the same bytes.
    if (run.size != 10) command.insert(command.end(), {"--size", roomSideText(run.size)});
    if (run.obstacles != 0) command.insert(command.end(), {"--obstacles", std::to_string(run.obstacles)});
    if (run.exit_count != 1) command.insert(command.end(), {"--exits", std::to_string(run.exit_count)});
    supervisor.start(command, log, ChildLimits{kGenerateLimitS, 1, std::nullopt});
    std::vector<std::pair<Supervisor::Ticket, ChildResult>> ended;
    while (ended.empty()) ended = supervisor.wait(std::chrono::milliseconds(1000));
    const ChildResult& result = ended.front().second;
    if (result.exit_code != 0 || !fs::exists(target)) {
      const std::string why = logExcerpt(log);
      std::error_code ignored;
      fs::remove(log, ignored);
      for (const fs::path& dir : created) fs::remove(dir, ignored);  // only if empty
      throw InputError("generating " + stem + ": " + source.solver + " generate failed" +
                       (why.empty() ? "" : ": " + why));
    }
    fs::remove(log);
  }
}

}  // namespace mrcr::runner
