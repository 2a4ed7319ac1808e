// The separated re-timing of a plan whose reactive execution cannot complete (see
// SeparatedFallback.hpp).
#include "engine/execution/SeparatedFallback.hpp"

#include "engine/motion/MotionCostCache.hpp"
#include "engine/motion/MotionOracle.hpp"

namespace mrcr {

std::optional<SeparatedPlan> retimeSeparated(const Instance& instance, const Plan& plan, std::string& why) {
  MotionOracle oracle(instance);
  MotionCostCache cache(oracle);
  const bool lookahead =
      plan.stats.is_object() && plan.stats.contains("lookahead") && plan.stats["lookahead"].is_boolean()
          ? plan.stats["lookahead"].get<bool>()
          : true;
  for (const bool option : {lookahead, !lookahead}) {
    if (auto sep = separateTrips(cache, option, plan.robots, plan.trips, why)) {
      sep->stats["lookahead"] = option;
      return sep;
    }
  }
  return std::nullopt;
}

}  // namespace mrcr
