// Re-timing a plan's trip sequence with separation (see SeparatedReplay.hpp).
#include "engine/timing/SeparatedReplay.hpp"

#include <chrono>
#include <cmath>

namespace mrcr {

std::optional<SeparatedPlan> separateTrips(MotionCostCache& motion, bool lookahead, int robots,
                                           const std::vector<Trip>& trips, std::string& why) {
  const auto t0 = std::chrono::steady_clock::now();
  const Instance& instance = motion.instance();
  std::vector<Assignment> order;
  std::vector<bool> seen(instance.size(), false);
  for (const Trip& trip : trips) {
    const int object = instance.indexOfId(trip.object);
    if (object < 0 || seen[object] || trip.robot < 0 || trip.robot >= robots || trip.exit < 0 ||
        trip.exit >= instance.exitCount()) {
      why = "trip of object " + std::to_string(trip.object) + " cannot be replayed";
      return std::nullopt;
    }
    seen[object] = true;
    order.push_back({object, trip.robot, trip.exit});
  }
  const auto plain = replay(TimingModel(motion, lookahead), robots, order);
  SeparationBooking booking(instance.robot);
  const auto separated = replay(TimingModel(motion, lookahead, &booking), robots, order);
  if (!plain || !separated) {
    why = "the trip sequence is not a removal order of the timing model";
    return std::nullopt;
  }
  SeparatedPlan out{separated->trips, separated->makespan, nlohmann::json::object()};
  const SeparationStats& s = booking.stats();
  out.stats = {{"unseparated_makespan", plain->makespan},
               {"separated_makespan", separated->makespan},
               {"added_s", separated->makespan - plain->makespan},
               {"margin_m", SeparationBooking::kMargin},
               {"waits", s.waits},
               {"fallbacks", s.fallbacks},
               {"booking_us_per_trip", s.trips > 0 ? s.wall_s * 1e6 / s.trips : 0.0},
               {"retime_wall_s", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()}};
  // +infinity (no two robots ever inside together) has no JSON number: leave it out.
  out.stats["min_separation"] = std::isfinite(s.min_separation) ? nlohmann::json(s.min_separation) : nlohmann::json();
  return out;
}

}  // namespace mrcr
