// `mrcr validate INSTANCE PLAN`: checks a plan against every rule of MODEL.md with the
// independent validator (tools/validate), which shares no geometry with the planners.
// Prints `valid makespan X, smallest robot distance D m (...)` (scripts and tests parse the
// `valid makespan X` prefix; MODEL.md "Motion": checkers always report the smallest distance)
// or one line per violation (at most 100) and a count; exit 0 when valid, 1 when not.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>

#include "engine/plan/PlanJson.hpp"
#include "instances/io/InstanceIO.hpp"
#include "tools/cli/Command.hpp"
#include "tools/validate/Validator.hpp"

namespace {

struct ValidateArgs {
  std::string instance, plan;
  bool quiet = false;
};

int runValidate(const ValidateArgs& a) {
  const mrcr::Instance instance = mrcr::loadInstance(a.instance);
  const mrcr::Plan plan = mrcr::loadPlan(a.plan);
  const mrcr::ValidationReport report = mrcr::validatePlan(instance, plan);
  if (report.valid()) {
    if (!a.quiet) {
      if (report.trips_checked)
        std::printf("valid makespan %.9g, %s\n", report.makespan, mrcr::describeSeparation(report, plan).c_str());
      else
        std::printf("valid %s plan (no trips to check)\n", mrcr::toString(plan.status));
    }
    return 0;
  }
  // A hostile plan (thousands of copies of one trip) can break a rule millions of times; the
  // first violations say what is wrong, the count says how much.
  constexpr std::size_t kShown = 100;
  const std::size_t shown = std::min(report.violations.size(), kShown);
  for (std::size_t i = 0; i < shown; ++i) std::cout << mrcr::describe(report.violations[i]) << '\n';
  std::cout << "invalid: " << report.violations.size() << " violation(s)";
  if (shown < report.violations.size()) std::cout << ", the first " << shown << " shown";
  std::cout << '\n';
  return 1;
}

mrcr::cli::RegisterCommand validateCommand{
    "validate", "Check a plan against every rule of the model (independent validator)", [](CLI::App& sub) {
      auto a = std::make_shared<ValidateArgs>();
      sub.add_option("instance", a->instance, "instance file (mrcr-instance/1)")->required();
      sub.add_option("plan", a->plan, "plan file (mrcr-plan/1)")->required();
      sub.add_flag("-q,--quiet", a->quiet, "print nothing when the plan is valid");
      return [a] { return runValidate(*a); };
    }};

}  // namespace
