// PlanOfInstance: see PlanOfInstance.hpp.
#include "instances/render/PlanOfInstance.hpp"

#include "engine/model/InputError.hpp"

namespace mrcr {

void requirePlanOfInstance(const Instance& instance, const std::string& instancePath, const Plan& plan,
                           const std::string& planPath, bool requireSameName) {
  if (requireSameName && plan.instance != instance.name)
    throw InputError(planPath + ": instance \"" + plan.instance + "\" is not \"" + instance.name + "\" of " +
                     instancePath);
  if (plan.robots < 1) throw InputError(planPath + ": robots must be at least 1");
  for (std::size_t t = 0; t < plan.trips.size(); ++t) {
    const Trip& trip = plan.trips[t];
    const std::string where = planPath + ": trips[" + std::to_string(t) + "].";
    if (instance.indexOfId(trip.object) < 0)
      // NOLINTNEXTLINE(performance-inefficient-string-concatenation): one message, built as it is thrown
      throw InputError(where + "object " + std::to_string(trip.object) + " is not an object of " + instancePath);
    if (trip.robot < 0 || trip.robot >= plan.robots)
      throw InputError(where + "robot " + std::to_string(trip.robot) + " is not in 0.." +
                       std::to_string(plan.robots - 1));
    if (trip.exit < 0 || trip.exit >= instance.exitCount())
      // NOLINTNEXTLINE(performance-inefficient-string-concatenation): one message, built as it is thrown
      throw InputError(where + "exit " + std::to_string(trip.exit) + " is not an exit of " + instancePath);
    if (trip.path.empty() || trip.ret.empty())
      throw InputError(where + (trip.path.empty() ? "path" : "return") + " has no waypoints");
  }
}

}  // namespace mrcr
