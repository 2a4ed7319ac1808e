// The planner registry: filled by the RegisterPlanner object in each planner's file (Planner.hpp).
#include <algorithm>
#include <stdexcept>

#include "engine/model/InputError.hpp"
#include "engine/planner/Planner.hpp"
#include "instances/io/JsonFile.hpp"

namespace mrcr {
namespace {

// A function-local static: registrations run during static initialisation, in any order of
// translation units, and this is built on the first of them.
std::vector<PlannerInfo>& registry() {
  static std::vector<PlannerInfo> planners;
  return planners;
}

}  // namespace

RegisterPlanner::RegisterPlanner(PlannerInfo info) {
  auto& all = registry();
  const auto at = std::lower_bound(all.begin(), all.end(), info.name,
                                   [](const PlannerInfo& p, const std::string& name) { return p.name < name; });
  if (at != all.end() && at->name == info.name) throw std::logic_error("planner '" + info.name + "' registered twice");
  all.insert(at, std::move(info));
}

const std::vector<PlannerInfo>& plannerRegistry() { return registry(); }

std::string knownPlanners() {
  std::string known;
  for (const auto& p : plannerRegistry()) known += (known.empty() ? "" : ", ") + p.name;
  return known;
}

const PlannerInfo& plannerInfo(const std::string& name) {
  for (const auto& p : plannerRegistry())
    if (p.name == name) return p;
  throw InputError("--planner: unknown planner '" + shownText(name, 60) + "' (known: " + knownPlanners() + ")");
}

void checkPlannerOptions(const std::string& name, const nlohmann::json& options) {
  const PlannerInfo& info = plannerInfo(name);
  parsePlannerOptions(info.name, info.options, options);
}

SolveResult runPlanner(const std::string& name, const Problem& problem, const SolveRequest& request,
                       const Termination& termination) {
  const PlannerInfo& info = plannerInfo(name);
  const PlannerOptions options = parsePlannerOptions(info.name, info.options, request.options);
  return info.make()->solve(problem, request, options, termination);
}

}  // namespace mrcr
