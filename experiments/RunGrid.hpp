// The run grid of a sweep: the config expanded into runs in a fixed
// order, each with an id that hashes its parameters, the sweep's id, and deterministic shards.
#pragma once
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "experiments/SweepConfig.hpp"

namespace mrcr::runner {

// One run: one `mrcr solve` of one instance with one planner setting.
struct RunSpec {
  std::string kind;
  int objects = 0;
  int seed = 0;
  std::string exit;    // exit width, "narrow" | "wide"
  double size = 10;    // room side in m (FamilySpec::sizes)
  int obstacles = 0;   // FamilySpec::obstacles
  int exit_count = 1;  // FamilySpec::exit_counts
  int robots = 1;
  std::string planner;
  std::string label;  // PlannerSpec::label
  nlohmann::json options = nlohmann::json::object();
  bool lookahead = true;
  bool separation = false;       // SweepConfig::separation
  std::string execute = "none";  // SweepConfig::execute
  std::optional<double> time_limit_s;
  std::optional<int> memory_limit_mb;
  int threads = 1;
  int rep = 1;            // repetition, also the planner's --seed
  std::size_t index = 0;  // position in the grid
  std::string id;         // canonicalId(runParameters(*this))
};

// The parameters that define a run, as they appear in every result line. Their canonical text
// is what the run id hashes, so nothing machine-specific (paths, hosts) belongs here.
nlohmann::json runParameters(const RunSpec& run);

// The parameters and the room dimensions (size, obstacles, exit_count) even where they are the
// defaults, which runParameters leaves out: the columns of every result line and of `--list`.
nlohmann::json runColumns(const RunSpec& run);

// Expands families x sizes x obstacles x exit counts x exits x n x k x planners x lookahead x separation x execute x
// seeds x repetitions, in that nesting order. Throws InputError when two grid points are the same run.
std::vector<RunSpec> expandGrid(const SweepConfig& config);

// Hash of the grid's run ids: two configs that expand to the same runs are the same sweep.
std::string sweepId(const std::vector<RunSpec>& grid);

// "cluttered-n10-s3" or "scattered-n25-s1-wide": the bundled instances' naming. A room that is
// not the generator's default adds "-w<size>" (as instances/large names its rooms),
// "-m<obstacles>" and "-e<exits>" ("scattered-n1000-s1-w63.2-m8"): rooms never share a file.
std::string instanceStem(const RunSpec& run);
// A room side as file names and `generate --size` show it: the shortest round-trip text ("20", "12.5").
std::string roomSideText(double side);

// A deterministic slice of the grid: shard `index` of `count` (0 <= index < count) holds the
// runs whose grid index is index modulo count. Round robin, because the grid is ordered by n and
// contiguous slices would give one shard all the hard runs.
struct Shard {
  int index = 0;
  int count = 1;
  bool whole() const { return count == 1; }
  std::string label() const;  // "shard-2-of-8"
};
Shard parseShard(const std::string& text);  // "I/N"; throws InputError
std::vector<RunSpec> shardSlice(const std::vector<RunSpec>& grid, const Shard& shard);

}  // namespace mrcr::runner
