#include "engine/execution/Executor.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <set>

#include "engine/execution/SeparatedFallback.hpp"
#include "engine/execution/Simulation.hpp"
#include "engine/model/InputError.hpp"

namespace mrcr {
namespace {

void checkExecutable(const Instance& in, const Plan& plan, const ExecutionOptions& options, const std::string& src) {
  if (options.method != "orca") throw InputError("--method: unknown method '" + options.method + "' (known: orca)");
  if (!(options.time_step > 0) || !(options.time_step <= 1))
    throw InputError("--time-step: must be in (0, 1] s, got " + std::to_string(options.time_step));
  if (plan.instance != in.name)
    throw InputError(src + ": plan is for instance '" + plan.instance + "', not '" + in.name + "'");
  if (plan.status != PlanStatus::Solved && plan.status != PlanStatus::Timeout)
    throw InputError(src + ": status '" + std::string(toString(plan.status)) + "' has no plan to execute");
  if (plan.trips.empty()) throw InputError(src + ": trips: no trips to execute");
  if (plan.robots < 1) throw InputError(src + ": robots: must be >= 1");
  std::set<int> seen;
  const double r = in.robot.radius;
  for (std::size_t i = 0; i < plan.trips.size(); ++i) {
    const Trip& t = plan.trips[i];
    const std::string at = src + ": trips[" + std::to_string(i) + "]";
    if (t.robot < 0 || t.robot >= plan.robots)
      throw InputError(at + ": robot " + std::to_string(t.robot) + " out of range");
    const int o = in.indexOfId(t.object);
    if (o < 0) throw InputError(at + ": object " + std::to_string(t.object) + " is not in the instance");
    if (!seen.insert(t.object).second)
      throw InputError(at + ": object " + std::to_string(t.object) + " is lifted twice");
    if (t.exit < 0 || t.exit >= in.exitCount())
      throw InputError(at + ": exit " + std::to_string(t.exit) + " out of range");
    if (t.path.empty() || t.ret.empty()) throw InputError(at + ": path and return need waypoints");
    const double reach = in.objects[o].distanceTo(t.grasp);
    if (!(reach >= r - 1e-6 && reach <= r + in.robot.reach + 1e-6))
      throw InputError(at + ": grasp point is " + std::to_string(reach) + " m from object " + std::to_string(t.object) +
                       ", not within reach [r, r + g]");
  }
}

}  // namespace

ExecutionOutcome executePlan(const Instance& instance, const Plan& plan, const ExecutionOptions& options,
                             const std::string& plan_source) {
  checkExecutable(instance, plan, options, plan_source);
  const auto start = std::chrono::steady_clock::now();
  const SimulationResult sim = Simulation(instance, plan, options).run();

  ExecutionOutcome out;
  std::optional<SeparatedPlan> retimed;
  if (!sim.completed && sim.abandoned) {
    // The last resort (SeparatedFallback.hpp): the stall persisted; follow the separated timing.
    std::string why;
    retimed = retimeSeparated(instance, plan, why);
    if (!retimed) {
      out.failure = sim.failure + "; separated re-timing failed: " + why;
      return out;
    }
  } else if (!sim.completed) {
    out.failure = sim.failure;
    return out;
  }
  out.completed = true;
  Plan& e = out.plan;
  e.instance = plan.instance;
  e.robots = plan.robots;
  e.planner = plan.planner;  // the decisions are the planner's; the motion is the execution's
  e.status = plan.status;
  e.separated = true;
  e.lower_bound = plan.lower_bound;  // a bound of the model holds for every plan, executed ones too
  e.single_robot_optimum = plan.single_robot_optimum;
  e.trips = retimed ? retimed->trips : sim.trips;
  for (const Trip& t : e.trips) e.makespan = std::max(e.makespan, t.drop_end);
  double min_separation = sim.min_separation;
  if (retimed) {
    const nlohmann::json& m = retimed->stats["min_separation"];
    min_separation = m.is_number() ? m.get<double>() : std::numeric_limits<double>::infinity();
  }
  nlohmann::json stalls = nlohmann::json::array();
  for (const StallRecord& s : sim.stalls) stalls.push_back(s.toJson());
  nlohmann::json exec = {
      {"method", options.method},
      {"source_planner", plan.planner},
      {"planned_makespan", plan.makespan},
      {"executed_makespan", e.makespan},
      {"min_separation", std::isfinite(min_separation) ? nlohmann::json(min_separation) : nlohmann::json(nullptr)},
      {"steps", sim.steps},
      {"time_step", options.time_step},
      {"seed", options.seed},
      {"home_zone_order", options.home_zone_order},
      {"stalls", stalls}};
  exec["resolution"] = retimed ? "separated re-timing" : "reactive";
  if (retimed) {
    // What triggered the last resort, and the separated timing's own figures; its wall-time
    // figures only with the wall time, so that --no-wall-time output stays byte-identical.
    nlohmann::json separation = retimed->stats;
    if (!options.record_wall_time) {
      separation.erase("booking_us_per_trip");
      separation.erase("retime_wall_s");
    }
    const StallRecord& s = *sim.abandoned;
    exec["separated_retiming"] = {{"robots", s.robots},      {"place", {s.place.x(), s.place.y()}},
                                  {"stall_time", s.time},    {"abandoned_at", sim.abandoned_at},
                                  {"reason", s.resolution},  {"reactive_steps", sim.steps},
                                  {"separation", separation}};
  }
  // The reactive run and, after a last resort, the re-timing.
  if (options.record_wall_time)
    exec["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  e.stats = {{"execution", exec}, {"source_stats", plan.stats}};
  return out;
}

}  // namespace mrcr
