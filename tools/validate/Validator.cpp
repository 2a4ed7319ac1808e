// validatePlan: runs every rule group of the validator over a plan (MODEL.md, all parts) and
// the plan-level rules: header, status, makespan and the claimed bounds.
#include "tools/validate/Validator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tools/validate/Checks.hpp"

namespace mrcr {
namespace validate {

CheckContext::CheckContext(const Instance& in, const Plan& p, const Tolerances& t)
    : instance(in), plan(p), tol(t), lift_time(in.size(), std::numeric_limits<double>::infinity()) {
  for (const Trip& trip : plan.trips) {
    const int obj = instance.indexOfId(trip.object);
    object_index.push_back(obj);
    if (obj >= 0) lift_time[obj] = std::min(lift_time[obj], trip.lift);
  }
}

bool CheckContext::robotValid(int trip) const {
  const int robot = plan.trips[trip].robot;
  return robot >= 0 && robot < plan.robots;
}

bool CheckContext::exitValid(int trip) const {
  const int exit = plan.trips[trip].exit;
  return exit >= 0 && exit < static_cast<int>(instance.exits.size());
}

bool CheckContext::legsPresent(int trip) const {
  return !plan.trips[trip].path.empty() && !plan.trips[trip].ret.empty();
}

Violation& CheckContext::report(ViolationKind kind, int trip, double time, double measured, double limit,
                                std::string detail) {
  const bool of_trip = trip >= 0;
  Violation v{.kind = kind,
              .trip = trip,
              .robot = of_trip ? plan.trips[trip].robot : -1,
              .object = of_trip ? plan.trips[trip].object : -1,
              .obstacle = -1,
              .time = time,
              .measured = measured,
              .limit = limit,
              .detail = std::move(detail)};
  violations_.push_back(std::move(v));
  return violations_.back();
}

}  // namespace validate

ValidationReport validatePlan(const Instance& instance, const Plan& plan, const ValidatorOptions& options) {
  using validate::cat;
  validate::CheckContext ctx(instance, plan, options.tolerances);
  const Tolerances& tol = options.tolerances;
  ValidationReport report;

  if (plan.instance != instance.name)
    ctx.report(ViolationKind::InstanceName, -1, Violation::kNone, Violation::kNone, Violation::kNone,
               cat("plan is for instance '", plan.instance, "', not '", instance.name, "'"));
  if (plan.robots < 1)
    ctx.report(ViolationKind::RobotCount, -1, Violation::kNone, plan.robots, 1, cat("robots ", plan.robots, " < 1"));

  // MODEL.md "Plan file": only solved plans, and timeout plans with trips, carry a schedule to
  // check; a solved plan must remove every object even when it has no trips. A status that
  // says there is no plan (infeasible, out_of_memory) must not carry one.
  if ((plan.status == PlanStatus::Infeasible || plan.status == PlanStatus::OutOfMemory) && !plan.trips.empty())
    ctx.report(ViolationKind::StatusCarriesTrips, -1, Violation::kNone, static_cast<double>(plan.trips.size()), 0,
               cat("status ", toString(plan.status), " says there is no plan, but the plan has ", plan.trips.size(),
                   " trips"));
  report.trips_checked =
      plan.status == PlanStatus::Solved || (plan.status == PlanStatus::Timeout && !plan.trips.empty());
  for (const Trip& t : plan.trips) report.makespan = std::max(report.makespan, t.drop_end);

  if (report.trips_checked) {
    for (int i = 0; i < static_cast<int>(plan.trips.size()); ++i) validate::checkTrip(ctx, i);
    validate::checkObjectsLiftedOnce(ctx);
    validate::checkRobotSequences(ctx);
    validate::checkExitCapacity(ctx);
    validate::checkCollisions(ctx);
    report.closest_robots = validate::checkSeparation(ctx);

    if (!(std::abs(plan.makespan - report.makespan) <= tol.time))
      ctx.report(ViolationKind::Makespan, -1, Violation::kNone, plan.makespan, report.makespan,
                 cat("makespan ", plan.makespan, " != largest drop_end ", report.makespan));
    // A valid plan's makespan is an upper bound of the optimum, so a claimed lower bound above
    // it is false: MODEL.md "Reachable" requires lower_bound to hold for every plan of the model.
    if (!(plan.lower_bound <= report.makespan + tol.time))
      ctx.report(ViolationKind::LowerBound, -1, Violation::kNone, plan.lower_bound, report.makespan,
                 cat("lower_bound ", plan.lower_bound, " > makespan ", report.makespan));
    // T1 / k (the paper's Prop. III.1) bounds only plans with one exit whose returns retrace
    // their paths (MODEL.md "Reachable"); a return by a shorter way, or to a nearer exit, can
    // legitimately beat it, so other plans are not held to it.
    const bool retracing =
        instance.exitCount() == 1 && std::all_of(plan.trips.begin(), plan.trips.end(),
                                                 [&](const Trip& t) { return validate::retracesPath(t, tol.length); });
    if (retracing && plan.single_robot_optimum && plan.robots >= 1) {
      const double bound = *plan.single_robot_optimum / plan.robots;
      if (!(bound <= report.makespan + tol.time))
        ctx.report(ViolationKind::LowerBound, -1, Violation::kNone, bound, report.makespan,
                   cat("single_robot_optimum / robots = ", bound, " > makespan ", report.makespan));
    }
  }
  report.violations = ctx.take();
  return report;
}

std::string describeSeparation(const ValidationReport& report, const Plan& plan) {
  if (!report.closest_robots) return "no two robots inside at once";
  const RobotApproach& a = *report.closest_robots;
  return validate::cat("smallest robot distance ", a.distance, " m (",
                       plan.separated ? "separated" : "separation not claimed", "; robots ", a.robot_a, " and ",
                       a.robot_b, " at t=", a.time, ")");
}

}  // namespace mrcr
