#include "engine/planner/Solve.hpp"

#include <tbb/global_control.h>

#include <algorithm>
#include <cstdio>
#include <optional>
#include <sstream>

#include "engine/model/InputError.hpp"
#include "engine/planner/Feasibility.hpp"
#include "engine/timing/SeparatedReplay.hpp"
#include "heuristics/LowerBounds.hpp"
#include "heuristics/SingleRobotOptimum.hpp"

namespace mrcr {
namespace {

std::string fmt(double x, int digits = 2) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

void checkRequest(const Instance& in, const SolveSettings& st, const PlannerCapabilities& can) {
  const auto& r = st.request;
  if (r.robots < 1 || r.robots > kMaxRobots)
    throw InputError("--robots: must be between 1 and " + std::to_string(kMaxRobots) + ", got " +
                     std::to_string(r.robots));
  if (r.limits.threads < 1) throw InputError("--threads: must be at least 1");
  if (!(r.limits.time_s > 0)) throw InputError("--time-limit: must be positive");
  if (!(r.limits.memory_mb >= 0)) throw InputError("--memory-limit: must not be negative");
  if (in.exits.empty()) throw InputError(in.name + ": exits: the instance has none");
  if (can.max_exits > 0 && in.exitCount() > can.max_exits) {
    std::string supported;
    for (const PlannerInfo& p : plannerRegistry())
      if (p.capabilities.max_exits == 0 || p.capabilities.max_exits >= in.exitCount())
        supported += (supported.empty() ? "" : ", ") + p.name;
    throw InputError(
        in.name + ": exits: planner " + st.planner + " supports " +
        (can.max_exits == 1 ? std::string("exactly one exit") : "at most " + std::to_string(can.max_exits) + " exits") +
        ", this instance has " + std::to_string(in.exitCount()) +
        (supported.empty() ? std::string() : "; planners that take them: " + supported));
  }
  if (can.max_objects > 0 && in.size() > can.max_objects)
    throw InputError(in.name + ": planner " + st.planner + " handles at most " + std::to_string(can.max_objects) +
                     " objects (an exact search over fixed-width sets), this instance has " +
                     std::to_string(in.size()) + "; use greedy or mcts");
  if (st.separation && !can.separation)
    throw InputError("--separation: planner " + st.planner + " does not support separated re-timing");
}

}  // namespace

SolveOutcome solveInstance(const Instance& instance, const SolveSettings& st) {
  const PlannerInfo& info = plannerInfo(st.planner);
  checkRequest(instance, st, info.capabilities);
  checkPlannerOptions(st.planner, st.request.options);  // before T1, which may take minutes
  const SolveRequest& req = st.request;
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, req.limits.threads);
  const Termination total(req.limits, st.stop);

  MotionOracle oracle(instance);
  MotionCostCache cache(oracle);
  SolveOutcome out;
  Plan& plan = out.plan;
  plan.instance = instance.name;
  plan.robots = req.robots;
  plan.planner = st.planner;
  plan.stats["threads"] = req.limits.threads;
  plan.stats["lookahead"] = req.lookahead;
  plan.stats["seed"] = req.seed;

  if (const auto stuck = neverReachable(cache); !stuck.empty()) {
    plan.status = PlanStatus::Infeasible;
    std::ostringstream msg;
    msg << instance.name << ": infeasible: objects that can never be reached:";
    nlohmann::json ids = nlohmann::json::array();
    for (int o : stuck) {
      ids.push_back(instance.objects[o].id);
      msg << " " << instance.objects[o].id;
    }
    plan.stats["unreachable"] = ids;
    msg << describeHomeCovers(instance);
    plan.stats["wall_s"] = total.elapsed();
    out.message = msg.str();
    out.summary = st.planner + ": infeasible (" + std::to_string(stuck.size()) + " objects never reachable)";
    return out;
  }

  const TripTimeBounds bounds(cache);
  double t1 = st.t1_given;
  std::optional<SingleRobotSolution> t1_solution;
  // T1 is crp-dp's exact single-robot DP, whose memo keeps ObjectSet's inline words: on a wider
  // instance it is skipped as crp-dp refuses it (its max_objects), and the plan's lower
  // bound comes from the trip-time bounds alone.
  const bool t1_too_wide = instance.size() > ObjectSet::kInlineBits;
  if (t1 <= 0 && st.t1_time_share > 0 && t1_too_wide) plan.stats["t1_status"] = "too_many_objects";
  if (t1 <= 0 && st.t1_time_share > 0 && !t1_too_wide) {
    // crp-dp's plan is T1's order: a T1 cut short by the share would be computed again by the
    // planner from the start (a several-exit DP of minutes), so for crp-dp it has the whole limit.
    const double t1_limit =
        st.planner == "crp-dp" ? req.limits.time_s : std::min(req.limits.time_s * st.t1_time_share, st.t1_max_s);
    const Termination t1term = total.child(t1_limit);
    const T1Outcome r = solveSingleRobot(cache, t1term);
    plan.stats["t1_wall_s"] = t1term.elapsed();
    if (r.solution) {
      t1 = r.solution->t1;
      plan.stats["t1_states"] = r.solution->states;
      t1_solution = r.solution;
    } else {
      plan.stats["t1_status"] = r.status == T1Status::Timeout      ? "timeout"
                                : r.status == T1Status::TooLarge   ? "too_many_objects"
                                : r.status == T1Status::Infeasible ? "infeasible"
                                                                   : "out_of_memory";
    }
  }

  const Termination term = total.child(std::max(1e-3, req.limits.time_s - total.elapsed()));
  const Problem problem{instance, cache, t1_solution ? &*t1_solution : nullptr};
  SolveResult r;
  try {
    r = runPlanner(st.planner, problem, req, term);
  } catch (const std::bad_alloc&) {
    r = SolveResult{};
    r.status = PlanStatus::OutOfMemory;
    r.message = "memory exhausted";
  }
  const double wall = term.elapsed();
  plan.status = r.status;
  plan.trips = std::move(r.trips);
  plan.makespan = plan.trips.empty() ? 0 : r.makespan;
  const bool checkable = r.status == PlanStatus::Solved || r.status == PlanStatus::Timeout;
  if (st.separation && checkable && !plan.trips.empty()) {
    std::string why;
    if (auto sep = separateTrips(cache, req.lookahead, req.robots, plan.trips, why)) {
      sep->stats["planner_makespan"] = plan.makespan;
      plan.trips = std::move(sep->trips);
      plan.makespan = sep->makespan;
      plan.separated = true;
      plan.stats["separation"] = std::move(sep->stats);
    } else {
      // A planner bug, not bad input: keep its plan, without the claim, and say why.
      plan.stats["separation"] = {{"error", why}};
      r.message += (r.message.empty() ? "" : "; ") + ("separation: " + why);
    }
  }
  // With several exits T1 / k is no bound (LowerBounds.hpp, instanceLowerBound); T1 is still
  // reported, as the several-exit single-robot optimum the ratio refers to.
  const double t1_bound = instance.exitCount() == 1 ? t1 : 0.0;
  plan.lower_bound = std::max(instanceLowerBound(bounds, req.robots, instance.size(), t1_bound), r.lower_bound);
  if (t1 > 0) plan.single_robot_optimum = t1;
  for (auto& [key, value] : r.stats.items()) plan.stats[key] = value;
  plan.stats["wall_s"] = wall;
  plan.stats["total_wall_s"] = total.elapsed();
  const auto cs = cache.stats();
  plan.stats["motion_cache"] = {
      {"hits", cs.hits}, {"misses", cs.misses}, {"miss_s", cs.miss_seconds}, {"entries", cs.entries}};
  if (t1 > 0 && !plan.trips.empty()) plan.stats["ratio"] = plan.makespan / t1;
  out.message = r.message;

  std::ostringstream s;
  s << st.planner << ": " << toString(plan.status) << (plan.separated ? " (separated)" : "");
  if (!plan.trips.empty()) {
    s << ", makespan " << fmt(plan.makespan);
    if (t1 > 0) s << ", ratio " << fmt(plan.makespan / t1, 3) << " to T1 " << fmt(t1);
  } else if (t1 > 0) {
    s << ", T1 " << fmt(t1);
  }
  s << ", lower bound " << fmt(plan.lower_bound) << ", wall " << fmt(wall, 3) << " s";
  out.summary = s.str();
  return out;
}

}  // namespace mrcr
