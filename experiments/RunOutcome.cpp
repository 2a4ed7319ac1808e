// Status classification and result lines of runs (see RunOutcome.hpp).
#include "experiments/RunOutcome.hpp"

#include <cstring>
#include <fstream>

#include "experiments/Environment.hpp"
#include "experiments/LogExcerpt.hpp"
#include "instances/io/JsonFile.hpp"

namespace mrcr::runner {
namespace fs = std::filesystem;
namespace {

constexpr int kExitOutOfMemory = 3;      // tools/cli/main.cpp: std::bad_alloc
constexpr double kValidateLimitS = 600;  // the validator is polynomial; this only catches a hang

std::string describeEnd(const ChildResult& r, const std::string& what, const fs::path& log) {
  std::string text = r.signal
                         ? what + " killed by signal " + std::to_string(r.signal) + " (" + ::strsignal(r.signal) + ")"
                         : what + " exited with code " + std::to_string(r.exit_code);
  if (const std::string line = logExcerpt(log); !line.empty()) text += ": " + line;
  return text;
}

// The summary fields of a plan file. Read with nlohmann directly, not the full plan parser:
// the runner needs only these few fields, and judging the rest is the validator's job.
std::optional<nlohmann::json> readPlanSummary(const fs::path& plan, std::string& why) {
  if (!fs::exists(plan)) {
    why = "solver exited 0 but wrote no plan";
    return std::nullopt;
  }
  try {
    const nlohmann::json j = loadJsonFile(plan.string());
    nlohmann::json summary = {{"status", j.at("status").get<std::string>()},
                              {"makespan", j.value("makespan", nlohmann::json())},
                              {"lower_bound", j.value("lower_bound", nlohmann::json())},
                              {"single_robot_optimum", j.value("single_robot_optimum", nlohmann::json())},
                              {"stats", j.value("stats", nlohmann::json::object())},
                              {"trips", j.contains("trips") ? j["trips"].size() : 0}};
    return summary;
  } catch (const std::exception& e) {  // InputError from the loader, nlohmann's from at()
    why = std::string("plan unreadable: ") + e.what();
    return std::nullopt;
  }
}

}  // namespace

const char* toString(RunStatus status) {
  switch (status) {
    case RunStatus::Solved: return "solved";
    case RunStatus::Timeout: return "timeout";
    case RunStatus::OutOfMemory: return "out_of_memory";
    case RunStatus::Crash: return "crash";
    case RunStatus::Infeasible: return "infeasible";
    case RunStatus::Invalid: return "invalid";
  }
  return "crash";
}

bool isFailure(RunStatus status) { return status == RunStatus::Crash || status == RunStatus::Invalid; }

RunFiles runFiles(const fs::path& runs_dir, const RunSpec& run) {
  const fs::path dir = runs_dir / run.id;
  return {dir,
          dir / "plan.json",
          dir / "solve.log",
          dir / "validate.log",
          dir / "executed.json",
          dir / "execute.log",
          dir / "validate-executed.log"};
}

std::vector<std::string> solveCommand(const std::string& solver, const RunSpec& run, const fs::path& instance,
                                      const RunFiles& files) {
  std::vector<std::string> argv = {solver,
                                   "solve",
                                   instance.string(),
                                   "--robots",
                                   std::to_string(run.robots),
                                   "--planner",
                                   run.planner,
                                   "--lookahead",
                                   run.lookahead ? "on" : "off",
                                   "--threads",
                                   std::to_string(run.threads),
                                   "--seed",
                                   std::to_string(run.rep)};
  // Only when on, so that a solver without the option still runs the paper's model.
  if (run.separation) argv.insert(argv.end(), {"--separation", "on"});
  if (run.time_limit_s) {
    char limit[32];
    std::snprintf(limit, sizeof limit, "%.17g", *run.time_limit_s);
    argv.insert(argv.end(), {"--time-limit", limit});
  }
  if (run.memory_limit_mb) argv.insert(argv.end(), {"--memory-limit", std::to_string(*run.memory_limit_mb)});
  for (const auto& [key, value] : run.options.items())
    argv.insert(argv.end(), {"--option", key + "=" + (value.is_string() ? value.get<std::string>() : value.dump())});
  argv.insert(argv.end(), {"-o", files.plan.string()});
  return argv;
}

ChildLimits solveLimits(const RunSpec& run, double grace_s) {
  ChildLimits limits;
  if (run.time_limit_s) limits.wall_s = *run.time_limit_s + grace_s;
  limits.grace_s = grace_s;
  if (run.memory_limit_mb) limits.memory_bytes = std::int64_t{*run.memory_limit_mb} << 20;
  return limits;
}

std::vector<std::string> validateCommand(const std::string& solver, const fs::path& instance, const RunFiles& files) {
  return {solver, "sweep-validate", instance.string(), files.plan.string()};
}

ChildLimits validateLimits(const RunSpec& run) {
  ChildLimits limits{kValidateLimitS, 1, std::nullopt};
  if (run.memory_limit_mb) limits.memory_bytes = std::int64_t{*run.memory_limit_mb} << 20;
  return limits;
}

std::vector<std::string> executeCommand(const std::string& solver, const RunSpec& run, const fs::path& instance,
                                        const RunFiles& files) {
  return {solver,     "execute",  instance.string(), files.plan.string(), "-o", files.executed.string(),
          "--method", run.execute};
}

std::vector<std::string> validateExecutedCommand(const std::string& solver, const fs::path& instance,
                                                 const RunFiles& files) {
  return {solver, "sweep-validate", instance.string(), files.executed.string()};
}

// An execution simulates the robots: give it the planner's limits.
ChildLimits executeLimits(const RunSpec& run, double grace_s) { return solveLimits(run, grace_s); }

RunVerdict judgeSolve(const ChildResult& solve, const RunFiles& files, std::optional<std::int64_t> memory_bytes) {
  RunVerdict verdict;
  // The kernel's peak resident size (wait4) sees what 50 ms polls can miss: a run that went over
  // its budget is out_of_memory even when it finished before the next poll.
  if (memory_bytes && solve.peak_rss_bytes > *memory_bytes && solve.stopped_by != StopReason::WallTime) {
    verdict.status = RunStatus::OutOfMemory;
    verdict.error = "peak resident size " + std::to_string(solve.peak_rss_bytes >> 20) + " MiB over the budget of " +
                    std::to_string(*memory_bytes >> 20) + " MiB";
    return verdict;
  }
  if (solve.stopped_by == StopReason::WallTime) {
    verdict.status = RunStatus::Timeout;
    return verdict;
  }
  if (solve.stopped_by == StopReason::Memory || solve.exit_code == kExitOutOfMemory) {
    verdict.status = RunStatus::OutOfMemory;
    return verdict;
  }
  if (solve.signal != 0 || solve.exit_code != 0) {
    verdict.error = describeEnd(solve, "solver", files.solve_log);
    return verdict;
  }
  std::string why;
  const auto plan = readPlanSummary(files.plan, why);
  if (!plan) {
    verdict.error = why;
    return verdict;
  }
  verdict.plan = *plan;
  const std::string status = (*plan)["status"];
  if (status == "infeasible")
    verdict.status = RunStatus::Infeasible;
  else if (status == "out_of_memory")
    verdict.status = RunStatus::OutOfMemory;
  else if (status == "solved" || status == "timeout") {
    verdict.status = status == "solved" ? RunStatus::Solved : RunStatus::Timeout;
    verdict.needs_validation = true;
  } else {
    verdict.error = "plan has unknown status \"" + status + "\"";
  }
  return verdict;
}

void applyValidation(RunVerdict& verdict, const ChildResult& validate, const RunFiles& files) {
  verdict.needs_validation = false;
  if (validate.exit_code == 0 && validate.stopped_by == StopReason::None) return;
  // 1: rules broken; 2: the plan file itself is malformed (the instance was read fine by solve).
  if (validate.stopped_by == StopReason::None && (validate.exit_code == 1 || validate.exit_code == 2)) {
    verdict.status = RunStatus::Invalid;
    verdict.error = logExcerpt(files.validate_log);
    return;
  }
  verdict.status = RunStatus::Crash;
  verdict.error = validate.stopped_by == StopReason::None ? describeEnd(validate, "validator", files.validate_log)
                                                          : std::string("validator stopped at its limits");
}

void planExecution(RunVerdict& verdict, const RunSpec& run) {
  const bool checked = verdict.status == RunStatus::Solved || verdict.status == RunStatus::Timeout;
  verdict.needs_execution =
      run.execute != "none" && checked && verdict.plan.is_object() && verdict.plan["trips"].get<std::size_t>() > 0;
}

void applyExecution(RunVerdict& verdict, const ChildResult& execute, const RunFiles& files) {
  verdict.needs_execution = false;
  if (execute.stopped_by != StopReason::None || execute.signal != 0 || execute.exit_code != 0) {
    verdict.status = RunStatus::Crash;
    verdict.error = execute.stopped_by != StopReason::None ? std::string("execute stopped at its limits")
                                                           : describeEnd(execute, "execute", files.execute_log);
    return;
  }
  std::string why;
  const auto executed = readPlanSummary(files.executed, why);
  if (!executed) {
    verdict.status = RunStatus::Crash;
    verdict.error = "execute: " + why;
    return;
  }
  verdict.executed = *executed;
  verdict.needs_executed_validation = true;
}

void applyExecutedValidation(RunVerdict& verdict, const ChildResult& validate, const RunFiles& files) {
  verdict.needs_executed_validation = false;
  if (validate.exit_code == 0 && validate.stopped_by == StopReason::None) return;
  if (validate.stopped_by == StopReason::None && (validate.exit_code == 1 || validate.exit_code == 2)) {
    verdict.status = RunStatus::Invalid;
    verdict.error = "executed plan: " + logExcerpt(files.validate_executed_log);
    return;
  }
  verdict.status = RunStatus::Crash;
  verdict.error = validate.stopped_by == StopReason::None
                      ? describeEnd(validate, "validator of the executed plan", files.validate_executed_log)
                      : std::string("validator of the executed plan stopped at its limits");
}

nlohmann::json resultLine(const std::string& sweep_id, const RunSpec& run, const fs::path& instance,
                          const RunVerdict& verdict, const ChildResult& solve) {
  nlohmann::json line = {{"sweep", sweep_id}, {"run", run.id}};
  line.update(runColumns(run));
  line["instance"] = instance.string();
  line["status"] = toString(verdict.status);
  const nlohmann::json& plan = verdict.plan;
  const bool has_plan = plan.is_object();
  // A makespan is only meaningful for a checked plan that removes objects.
  const bool has_makespan = has_plan && plan["trips"].get<std::size_t>() > 0 &&
                            (verdict.status == RunStatus::Solved || verdict.status == RunStatus::Timeout);
  line["planner_status"] = has_plan ? plan["status"] : nlohmann::json();
  line["trips"] = has_plan ? plan["trips"] : nlohmann::json();
  line["makespan"] = has_makespan ? plan["makespan"] : nlohmann::json();
  line["lower_bound"] = has_plan ? plan["lower_bound"] : nlohmann::json();
  line["T1"] = has_plan ? plan["single_robot_optimum"] : nlohmann::json();
  line["ratio"] = nlohmann::json();
  if (has_makespan && line["T1"].is_number() && line["T1"].get<double>() > 0 && line["makespan"].is_number())
    line["ratio"] = line["makespan"].get<double>() / line["T1"].get<double>();
  // Planned beside executed (docs/experiments.md "Results"): the plan's makespan, the executed
  // plan's, the smallest centre distance of two robots inside (the execution's when there is
  // one, else the separated plan's), the execution's stalls and how it completed.
  const auto field = [](const nlohmann::json& summary, const char* group, const char* key) {
    if (!summary.is_object()) return nlohmann::json();
    const nlohmann::json& stats = summary["stats"];
    if (!stats.is_object() || !stats.contains(group) || !stats[group].is_object()) return nlohmann::json();
    return stats[group].value(key, nlohmann::json());
  };
  const bool executed = has_makespan && verdict.executed.is_object();
  line["planned_makespan"] = line["makespan"];
  line["executed_makespan"] = executed ? verdict.executed["makespan"] : nlohmann::json();
  line["min_separation"] = executed       ? field(verdict.executed, "execution", "min_separation")
                           : has_makespan ? field(plan, "separation", "min_separation")
                                          : nlohmann::json();
  line["stalls"] = executed ? field(verdict.executed, "execution", "stalls") : nlohmann::json();
  line["execution_resolution"] = executed ? field(verdict.executed, "execution", "resolution") : nlohmann::json();
  line["wall_s"] = solve.wall_s;
  line["peak_rss_mb"] = static_cast<double>(solve.peak_rss_bytes) / (1024.0 * 1024.0);
  line["exit_code"] = solve.signal ? nlohmann::json() : nlohmann::json(solve.exit_code);
  line["signal"] = solve.signal ? nlohmann::json(solve.signal) : nlohmann::json();
  line["stats"] = has_plan ? plan["stats"] : nlohmann::json::object();
  line["error"] = verdict.error ? nlohmann::json(*verdict.error) : nlohmann::json();
  line["host"] = hostName();
  line["finished"] = utcTimestamp();
  return line;
}

}  // namespace mrcr::runner
