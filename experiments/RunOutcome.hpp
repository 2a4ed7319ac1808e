// How one run's processes become its recorded status and result line.
// A run is `mrcr solve` and then, for a plan with trips to check, `mrcr sweep-validate` (the
// independent validator, tools/validate):
//   runner stopped it at the wall-time limit            -> timeout
//   runner stopped it at the memory limit, or exit 3    -> out_of_memory  (3: main's bad_alloc)
//   any other signal, exit code or unreadable plan      -> crash
//   plan status infeasible / out_of_memory              -> that status
//   plan status solved / timeout                        -> that status if valid, else invalid
// With `execute` (not "none"), a valid plan with trips is then run by `mrcr execute` and the
// executed plan validated the same way: an execution that fails is a crash, an executed plan
// the validator rejects is invalid.
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "experiments/RunGrid.hpp"
#include "experiments/Supervisor.hpp"

namespace mrcr::runner {

enum class RunStatus { Solved, Timeout, OutOfMemory, Crash, Infeasible, Invalid };
const char* toString(RunStatus status);
// crash and invalid are the runs that say something is wrong with the solver.
bool isFailure(RunStatus status);

// The files of one run, in <output>/runs/<run id>/.
struct RunFiles {
  std::filesystem::path dir, plan, solve_log, validate_log;
  std::filesystem::path executed, execute_log, validate_executed_log;  // execute != "none"
};
RunFiles runFiles(const std::filesystem::path& runs_dir, const RunSpec& run);

std::vector<std::string> solveCommand(const std::string& solver, const RunSpec& run,
                                      const std::filesystem::path& instance, const RunFiles& files);
// The planner is told the limits and should stop by itself; the runner's SIGTERM comes one
// grace after the time limit, for a planner that does not.
ChildLimits solveLimits(const RunSpec& run, double grace_s);
std::vector<std::string> validateCommand(const std::string& solver, const std::filesystem::path& instance,
                                         const RunFiles& files);
ChildLimits validateLimits(const RunSpec& run);
// `mrcr execute INSTANCE PLAN -o EXECUTED --method METHOD`, then the executed plan's validation.
std::vector<std::string> executeCommand(const std::string& solver, const RunSpec& run,
                                        const std::filesystem::path& instance, const RunFiles& files);
std::vector<std::string> validateExecutedCommand(const std::string& solver, const std::filesystem::path& instance,
                                                 const RunFiles& files);
ChildLimits executeLimits(const RunSpec& run, double grace_s);

// What is known about a run once its solve process has ended.
// clang-tidy 14 finds that an implicit member function of this struct may throw: nlohmann::json's
// special members may allocate, and a bad_alloc ends the sweep either way; nothing to fix here.
// NOLINTNEXTLINE(bugprone-exception-escape)
struct RunVerdict {
  RunStatus status = RunStatus::Crash;
  bool needs_validation = false;     // status is provisional until the validator has spoken
  std::optional<std::string> error;  // why it crashed / is invalid
  nlohmann::json plan;               // the plan's summary fields (no trips); null if none
  bool needs_execution = false;      // valid, with trips, and the run executes its plans
  bool needs_executed_validation = false;
  nlohmann::json executed;  // the executed plan's summary fields; null if none
};
// `memory_bytes`: the run's budget; a solve whose peak resident size passed it is out_of_memory.
RunVerdict judgeSolve(const ChildResult& solve, const RunFiles& files,
                      std::optional<std::int64_t> memory_bytes = std::nullopt);
void applyValidation(RunVerdict& verdict, const ChildResult& validate, const RunFiles& files);
// After applyValidation: whether the run goes on to `mrcr execute` (sets needs_execution).
void planExecution(RunVerdict& verdict, const RunSpec& run);
void applyExecution(RunVerdict& verdict, const ChildResult& execute, const RunFiles& files);
void applyExecutedValidation(RunVerdict& verdict, const ChildResult& validate, const RunFiles& files);

// The JSON Lines record of a finished run (docs/experiments.md "Results").
nlohmann::json resultLine(const std::string& sweep_id, const RunSpec& run, const std::filesystem::path& instance,
                          const RunVerdict& verdict, const ChildResult& solve);

}  // namespace mrcr::runner
