// `mrcr sweep-validate INSTANCE PLAN` (hidden): the validation step of one sweep run, in its own
// process (a run's status is `invalid` when the validator rejects its plan).
// It runs the same independent checker as `mrcr validate` (tools/validate/Validator.hpp); the
// runner keeps its own entry point so that its contract -- exit 0 valid, 1 invalid with the first
// violation as the last line, 2 unreadable input -- does not depend on another command's output.
#include <boost/range/adaptor/reversed.hpp>
#include <iostream>
#include <memory>

#include "engine/plan/PlanJson.hpp"
#include "instances/io/InstanceIO.hpp"
#include "tools/cli/Command.hpp"
#include "tools/validate/Validator.hpp"

namespace {

int runSweepValidate(const std::string& instance_file, const std::string& plan_file) {
  const mrcr::Instance instance = mrcr::loadInstance(instance_file);
  const mrcr::Plan plan = mrcr::loadPlan(plan_file);
  const mrcr::ValidationReport report = mrcr::validatePlan(instance, plan);
  if (report.valid()) {
    std::cout << "valid makespan " << report.makespan << ", " << mrcr::describeSeparation(report, plan) << "\n";
    return 0;
  }
  // The runner quotes the last line of this log as the run's error: the first violation.
  std::cout << report.violations.size() << " violation(s)\n";
  for (const mrcr::Violation& v : boost::adaptors::reverse(report.violations)) std::cout << mrcr::describe(v) << "\n";
  return 1;
}

mrcr::cli::RegisterCommand sweepValidateCommand{
    "sweep-validate", "(internal) validate one sweep run's plan: exit 0 valid, 1 invalid", [](CLI::App& sub) {
      sub.group("");  // hidden from `mrcr --help`: only the sweep runner calls it
      auto files = std::make_shared<std::pair<std::string, std::string>>();
      sub.add_option("instance", files->first, "instance file")->required();
      sub.add_option("plan", files->second, "plan file")->required();
      return [files] { return runSweepValidate(files->first, files->second); };
    }};

}  // namespace
