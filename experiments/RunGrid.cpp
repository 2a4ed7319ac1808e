// Grid expansion, run ids, sweep ids and shards (see RunGrid.hpp).
#include "experiments/RunGrid.hpp"

#include <algorithm>
#include <charconv>
#include <map>

#include "engine/model/InputError.hpp"
#include "experiments/RunId.hpp"

namespace mrcr::runner {

nlohmann::json runParameters(const RunSpec& run) {
  nlohmann::json p = {{"kind", run.kind},           {"objects", run.objects}, {"seed", run.seed},
                      {"exit", run.exit},           {"robots", run.robots},   {"planner", run.planner},
                      {"lookahead", run.lookahead}, {"threads", run.threads}, {"rep", run.rep}};
  p["time_limit_s"] = run.time_limit_s ? nlohmann::json(*run.time_limit_s) : nlohmann::json();
  p["memory_limit_mb"] = run.memory_limit_mb ? nlohmann::json(*run.memory_limit_mb) : nlohmann::json();
  // Only when used, so that adding these keys did not change the ids of plain runs (a resumed
  // sweep of an older config finds its results).
  if (!run.options.empty()) p["options"] = run.options;
  if (run.label != run.planner) p["label"] = run.label;
  if (run.separation) p["separation"] = "on";
  if (run.execute != "none") p["execute"] = run.execute;
  if (run.size != 10) p["size"] = run.size;
  if (run.obstacles != 0) p["obstacles"] = run.obstacles;
  if (run.exit_count != 1) p["exit_count"] = run.exit_count;
  return p;
}

nlohmann::json runColumns(const RunSpec& run) {
  nlohmann::json p = runParameters(run);
  p["size"] = run.size;
  p["obstacles"] = run.obstacles;
  p["exit_count"] = run.exit_count;
  return p;
}

std::vector<RunSpec> expandGrid(const SweepConfig& config) {
  std::vector<RunSpec> grid;
  std::map<std::string, std::size_t> seen;
  auto add = [&](RunSpec run) {
    run.time_limit_s = config.time_limit_s;
    run.memory_limit_mb = config.memory_limit_mb;
    run.threads = config.threads;
    run.index = grid.size();
    run.id = canonicalId(runParameters(run));
    if (!seen.emplace(run.id, run.index).second)
      throw InputError(config.source + ": the grid holds the same run twice (" + runParameters(run).dump() +
                       "): a family or planner is listed twice");
    grid.push_back(std::move(run));
  };
  for (const FamilySpec& family : config.families)
    for (double size : family.sizes)
      for (int obstacles : family.obstacles)
        for (int exit_count : family.exit_counts)
          for (const std::string& exit : family.exits)
            for (int n : family.objects)
              for (int k : config.robots)
                for (const PlannerSpec& planner : config.planners)
                  for (bool lookahead : planner.lookahead)
                    for (bool separation : config.separation)
                      for (const std::string& execute : config.execute)
                        for (int seed : family.seeds)
                          for (int rep = 1; rep <= config.repetitions; ++rep) {
                            RunSpec run;
                            run.kind = family.kind;
                            run.objects = n;
                            run.seed = seed;
                            run.exit = exit;
                            run.size = size;
                            run.obstacles = obstacles;
                            run.exit_count = exit_count;
                            run.robots = k;
                            run.planner = planner.name;
                            run.label = planner.label;
                            run.options = planner.options;
                            run.lookahead = lookahead;
                            run.separation = separation;
                            run.execute = execute;
                            run.rep = rep;
                            add(std::move(run));
                          }
  return grid;
}

std::string sweepId(const std::vector<RunSpec>& grid) {
  std::vector<std::string> ids;
  ids.reserve(grid.size());
  for (const RunSpec& run : grid) ids.push_back(run.id);
  std::sort(ids.begin(), ids.end());
  return canonicalId(ids);
}

std::string roomSideText(double side) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, side).ptr;
  return std::string(text, end);
}

std::string instanceStem(const RunSpec& run) {
  std::string stem = run.kind + "-n" + std::to_string(run.objects) + "-s" + std::to_string(run.seed) +
                     (run.exit == "wide" ? "-wide" : "");
  if (run.size != 10) stem += "-w" + roomSideText(run.size);
  if (run.obstacles != 0) stem += "-m" + std::to_string(run.obstacles);
  if (run.exit_count != 1) stem += "-e" + std::to_string(run.exit_count);
  return stem;
}

std::string Shard::label() const { return "shard-" + std::to_string(index) + "-of-" + std::to_string(count); }

Shard parseShard(const std::string& text) {
  const auto slash = text.find('/');
  Shard shard;
  try {
    std::size_t used_i = 0, used_n = 0;
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    shard.index = std::stoi(text.substr(0, slash), &used_i);
    shard.count = std::stoi(text.substr(slash + 1), &used_n);
    if (used_i != slash || used_n != text.size() - slash - 1) throw std::invalid_argument("junk");
  } catch (const std::logic_error&) {
    throw InputError("--shard: expected I/N with 0 <= I < N, got \"" + text + "\"");
  }
  if (shard.count < 1 || shard.index < 0 || shard.index >= shard.count)
    throw InputError("--shard: expected I/N with 0 <= I < N, got \"" + text + "\"");
  return shard;
}

std::vector<RunSpec> shardSlice(const std::vector<RunSpec>& grid, const Shard& shard) {
  std::vector<RunSpec> slice;
  for (const RunSpec& run : grid)
    if (run.index % static_cast<std::size_t>(shard.count) == static_cast<std::size_t>(shard.index))
      slice.push_back(run);
  return slice;
}

}  // namespace mrcr::runner
