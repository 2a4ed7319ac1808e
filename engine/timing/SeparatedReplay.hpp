// SeparatedReplay: makes a planner's plan separated (MODEL.md "Robot-robot separation") by
// re-timing its sequence of trips (dispatch order; object, robot and exit kept) through the
// timing model with a SeparationBooking. The planner optimised the paper's model, where robots
// ignore each other; the re-timed plan is separated and its makespan is what separation costs
// for that sequence, not the best separated makespan.
#pragma once
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "engine/timing/TimingModel.hpp"

namespace mrcr {

struct SeparatedPlan {
  std::vector<Trip> trips;  // same order, objects, robots and exits as the input
  double makespan = 0;
  // unseparated_makespan (the same sequence replayed without separation), separated_makespan,
  // added_s, waits, fallbacks, min_separation, booking_us_per_trip, retime_wall_s
  nlohmann::json stats;
};

// nullopt (with `why` set) if the trips are not a sequence the timing model can replay (an
// object lifted twice, or not reachable once the objects before it are gone).
std::optional<SeparatedPlan> separateTrips(MotionCostCache& motion, bool lookahead, int robots,
                                           const std::vector<Trip>& trips, std::string& why);

}  // namespace mrcr
