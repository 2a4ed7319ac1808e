// Helpers for the execution tests (MODEL.md "Robot-robot separation": an executed plan is a
// separated plan): execute a plan through the library and require that the result passes the
// independent validator, separation included, and keeps every robot's objects, order and exits.
#pragma once
#include <catch2/catch.hpp>

#include <map>
#include <vector>

#include "engine/execution/Executor.hpp"
#include "tools/validate/Validator.hpp"

namespace mrcr::test {

inline ExecutionOptions quietExecution(std::uint64_t seed = 1) {
  ExecutionOptions o;
  o.seed = seed;
  o.record_wall_time = false;
  return o;
}

inline std::vector<Violation> executedViolations(const Instance& in, const Plan& executed) {
  return validatePlan(in, executed).violations;
}

inline Plan executeValidated(const Instance& in, const Plan& plan, const ExecutionOptions& options = quietExecution()) {
  const ExecutionOutcome out = executePlan(in, plan, options);
  INFO(in.name << ": " << out.failure);
  REQUIRE(out.completed);
  const Plan& e = out.plan;
  CHECK(e.separated);
  const std::vector<Violation> violations = executedViolations(in, e);
  for (const Violation& v : violations) FAIL_CHECK(describe(v));
  const ValidationReport report = validatePlan(in, e);
  if (report.closest_robots) CHECK(report.closest_robots->distance >= 2 * in.robot.radius - 1e-6);
  const auto& x = e.stats.at("execution");
  if (!x.at("min_separation").is_null()) CHECK(x.at("min_separation").get<double>() >= 2 * in.robot.radius);
  CHECK(x.at("method") == "orca");
  CHECK(x.at("planned_makespan").get<double>() == plan.makespan);
  CHECK(x.at("executed_makespan").get<double>() == e.makespan);
  // Same objects, same robots, same exits, same order per robot.
  REQUIRE(e.trips.size() == plan.trips.size());
  std::map<int, std::vector<int>> planned_order, executed_order;
  for (std::size_t i = 0; i < plan.trips.size(); ++i) {
    CHECK(e.trips[i].object == plan.trips[i].object);
    CHECK(e.trips[i].robot == plan.trips[i].robot);
    CHECK(e.trips[i].exit == plan.trips[i].exit);
    // The reactive run finishes exactly at the planned grasp point; the separated re-timing of
    // the last resort (SeparatedFallback.hpp) replays the timing model, which may choose another
    // grasp point of the same object for the later state it meets.
    if (x.at("resolution") == "reactive") {
      CHECK(e.trips[i].grasp == plan.trips[i].grasp);
      CHECK(e.trips[i].path.back().p == plan.trips[i].grasp);
    } else {
      CHECK(e.trips[i].path.back().p == e.trips[i].grasp);
    }
  }
  const auto order = [](const Plan& p, std::map<int, std::vector<int>>& out) {
    std::vector<const Trip*> sorted;
    for (const Trip& t : p.trips) sorted.push_back(&t);
    std::stable_sort(sorted.begin(), sorted.end(),
                     [](auto a, auto b) { return a->path.front().t < b->path.front().t; });
    for (const Trip* t : sorted) out[t->robot].push_back(t->object);
  };
  order(plan, planned_order);
  order(e, executed_order);
  CHECK(planned_order == executed_order);
  return e;
}

}  // namespace mrcr::test
