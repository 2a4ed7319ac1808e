// mrcr execute INSTANCE PLAN -o EXECUTED: what a team of real robots would do with a plan (paper
// Sec. V: visibility-graph paths, collisions among robots resolved by reciprocal collision
// avoidance; MODEL.md "Robot-robot separation"). Each robot keeps its objects, their order and
// their exits; the motion is replaced by the executed one. Writes a separated mrcr-plan/1 whose
// stats.execution holds the method, source planner, planned and executed makespans, smallest
// separation, steps, stalls, resolution and wall time. A stall that outlives the stall resolver
// and the completion fallback ends the reactive run; the plan is then re-timed with separation
// and followed (engine/execution/SeparatedFallback.hpp), so every executable plan completes.
// Exit codes: 0 executed, 1 not even the separated re-timing could replay the plan (one line on
// stderr naming the robots and places; nothing written), 2 bad input.
#include <cstdio>
#include <iostream>
#include <memory>

#include "engine/execution/Executor.hpp"
#include "engine/plan/PlanJson.hpp"
#include "instances/io/InstanceIO.hpp"
#include "tools/cli/Command.hpp"

namespace {

struct ExecuteArgs {
  std::string instance, plan, output;
  mrcr::ExecutionOptions options;
  bool no_wall_time = false;
  bool no_home_zone_order = false;
};

int runExecute(ExecuteArgs& a) {
  const mrcr::Instance instance = mrcr::loadInstance(a.instance);
  const mrcr::Plan plan = mrcr::loadPlan(a.plan);
  a.options.record_wall_time = !a.no_wall_time;
  a.options.home_zone_order = !a.no_home_zone_order;
  const mrcr::ExecutionOutcome out = mrcr::executePlan(instance, plan, a.options, a.plan);
  if (!out.completed) {
    std::cerr << "mrcr execute: " << out.failure << "\n";
    return 1;
  }
  mrcr::savePlan(out.plan, a.output);
  const auto& x = out.plan.stats["execution"];
  if (x["resolution"] != "reactive")
    std::printf("stall persisted (%s); re-timed with separation\n",
                x["separated_retiming"]["reason"].get<std::string>().c_str());
  std::printf("executed (%s) makespan %.6g (planned %.6g), min separation %s, %zu stall(s), %ld steps%s\n",
              x["resolution"] == "reactive" ? a.options.method.c_str() : "separated re-timing", out.plan.makespan,
              plan.makespan,
              x["min_separation"].is_null() ? "-" : std::to_string(x["min_separation"].get<double>()).c_str(),
              x["stalls"].size(), x["steps"].get<long>(),
              x.contains("wall_s") ? (", " + std::to_string(x["wall_s"].get<double>()) + " s").c_str() : "");
  return 0;
}

mrcr::cli::RegisterCommand executeCommand{
    "execute", "Execute a plan with reactive collision avoidance among robots (writes a separated plan)",
    [](CLI::App& sub) {
      auto a = std::make_shared<ExecuteArgs>();
      sub.add_option("instance", a->instance, "Instance file (mrcr-instance/1)")->required();
      sub.add_option("plan", a->plan, "Plan file to execute (mrcr-plan/1)")->required();
      sub.add_option("-o,--output", a->output, "Executed plan file to write")->required();
      sub.add_option("--method", a->options.method, "Collision avoidance among robots: orca")
          ->check(CLI::IsMember({"orca"}))
          ->capture_default_str();
      sub.add_option("--time-step", a->options.time_step, "Simulation step in seconds, in (0, 1]")
          ->capture_default_str();
      sub.add_option("--seed", a->options.seed, "Seed of the symmetry-breaking perturbation")->capture_default_str();
      sub.add_flag("--no-home-zone-order", a->no_home_zone_order,
                   "Let robots use each exit's home area without taking turns (ExecutionOptions::home_zone_order)");
      sub.add_flag("--no-wall-time", a->no_wall_time,
                   "Leave wall_s out of stats, so equal inputs write identical files");
      return [a] { return runExecute(*a); };
    }};

}  // namespace
