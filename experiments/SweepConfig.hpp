// SweepConfig: what `mrcr sweep CONFIG` runs. The file is JSON; its schema is
// documented in docs/experiments.md ("Config") and enforced in SweepConfig.cpp: unknown keys and wrong
// values are errors naming the key path.
#pragma once
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace mrcr::runner {

// Instances of one generator kind: every (room size, obstacles, exit count, exit width, n, seed)
// combination. Such an instance is read from the bundled directory when it is there, otherwise
// generated (InstanceSource.hpp). The room dimensions are `mrcr generate`'s options of the same
// meaning; their defaults are the generator's, so a config without them is the paper's room.
struct FamilySpec {
  std::string kind;          // "cluttered" | "scattered" (the paper's Fig. 7) | "pile" (earlier releases' cluttered)
  std::vector<int> objects;  // n values
  std::vector<int> seeds;
  std::vector<std::string>
      exits;  // key "exit": the exit WIDTH, "narrow" | "wide" (MODEL.md, defaults of the generator)
  std::vector<double> sizes = {10};    // key "size": side of the square room in m (`generate --size`)
  std::vector<int> obstacles = {0};    // key "obstacles": static obstacles M (`generate --obstacles`)
  std::vector<int> exit_counts = {1};  // key "exit_count": exits E on the walls (`generate --exits`)
};

struct PlannerSpec {
  std::string name;
  std::string label;                                  // how results, reports and plots call it; defaults to name
  std::vector<bool> lookahead;                        // paper Sec. IV "With Lookahead"; each value is a grid axis
  nlohmann::json options = nlohmann::json::object();  // `mrcr solve --option KEY=VALUE` each
};

struct SweepConfig {
  std::string source;       // the file as named on the command line, for messages
  nlohmann::json document;  // the file as read, kept in the sidecar
  std::string name;         // defaults to the file's stem
  std::vector<FamilySpec> families;
  std::vector<int> robots;  // k values
  std::vector<PlannerSpec> planners;
  // Grid axes of how plans are made and used (docs/experiments.md "Config"):
  // `separation`: "off" plans in the paper's model, "on" re-times each plan so that robots inside
  // stay 2 r apart (MODEL.md "Robot-robot separation"; mrcr solve --separation).
  std::vector<bool> separation = {false};
  // `execute`: "none" records the plan; "orca" also runs it as a robot team would (mrcr execute
  // --method orca: visibility-graph paths with reciprocal collision avoidance) and validates that.
  std::vector<std::string> execute = {"none"};
  std::optional<double> time_limit_s;
  std::optional<int> memory_limit_mb;
  int threads = 1;                                     // per run
  int repetitions = 1;                                 // planner seeds 1..repetitions
  double grace_s = 5;                                  // SIGTERM at limit + grace, SIGKILL one more grace later
  std::optional<std::filesystem::path> instances_dir;  // resolved against the config's folder
};

// `isKnownPlanner` decides which planner names are accepted (nullptr: any name, used when the
// solver is overridden by MRCR_SWEEP_SOLVER and defines its own names).
using PlannerCheck = std::function<bool(const std::string&)>;
// Checks a planner's options as `mrcr solve` would (checkPlannerOptions), throwing InputError;
// nullptr: not checked (the test double's planners).
using PlannerOptionsCheck = std::function<void(const std::string& planner, const nlohmann::json& options)>;

// The whole config is checked here, before a sweep creates anything: a value that would make
// every run fail (robots: [65], a planner option the planner refuses) is a config error.
SweepConfig parseSweepConfig(const nlohmann::json& document, const std::string& source,
                             const std::filesystem::path& base_dir, const PlannerCheck& isKnownPlanner,
                             const PlannerOptionsCheck& checkOptions = nullptr);
// Reads `path`; malformed JSON is reported with its line and column.
SweepConfig loadSweepConfig(const std::string& path, const PlannerCheck& isKnownPlanner,
                            const PlannerOptionsCheck& checkOptions = nullptr);

}  // namespace mrcr::runner
