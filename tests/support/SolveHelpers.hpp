// Helpers for planner tests: solve an instance through solveInstance (the `mrcr solve` path) and
// require that the plan passes the independent validator (COMMON.md: every test that makes a plan
// validates it).
#pragma once
#include <catch2/catch.hpp>

#include <string>

#include "engine/planner/Solve.hpp"
#include "tools/validate/Validator.hpp"

namespace mrcr::test {

// a <= b up to a relative 1e-6: "never beaten" for makespans computed along different paths.
inline bool noWorse(double a, double b) { return a <= b * (1 + 1e-6); }

struct SolveCall {
  std::string planner = "greedy";
  int robots = 2;
  bool lookahead = true;
  bool separation = false;  // MODEL.md "Robot-robot separation" (SolveSettings::separation)
  int threads = 1;
  double time_s = 600;
  double memory_mb = 0;
  nlohmann::json options = nlohmann::json::object();
};

inline Plan solveValidated(const Instance& in, const SolveCall& c) {
  SolveSettings st;
  st.planner = c.planner;
  st.request.robots = c.robots;
  st.request.lookahead = c.lookahead;
  st.separation = c.separation;
  st.request.limits = {c.time_s, c.memory_mb, c.threads};
  st.request.options = c.options;
  st.t1_time_share = 0;  // T1 is not what these tests look at
  const SolveOutcome out = solveInstance(in, st);
  const ValidationReport report = validatePlan(in, out.plan);
  INFO(c.planner << " on " << in.name << ": " << out.summary);
  if (!report.valid()) FAIL_CHECK("invalid plan: " << describe(report.violations.front()));
  if (report.trips_checked) CHECK(report.makespan == Approx(out.plan.makespan).epsilon(1e-12));
  return out.plan;
}

}  // namespace mrcr::test
