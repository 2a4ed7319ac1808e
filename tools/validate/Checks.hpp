// Internal to the validator: the state shared by its rule groups (TripRules, ScheduleRules,
// CollisionRules), each of which checks one part of MODEL.md and appends what it finds.
#pragma once
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "engine/model/Instance.hpp"
#include "engine/plan/Plan.hpp"
#include "tools/validate/Separation.hpp"
#include "tools/validate/Validator.hpp"

namespace mrcr::validate {

// Concatenates values into a string, for the `detail` of a violation.
template <class... Parts>
std::string cat(const Parts&... parts) {
  std::ostringstream out;
  (out << ... << parts);
  return out.str();
}

inline std::string point(const Vec2& p) { return cat("(", p.x(), ", ", p.y(), ")"); }

class CheckContext {
 public:
  CheckContext(const Instance& instance, const Plan& plan, const Tolerances& tolerances);

  const Instance& instance;
  const Plan& plan;
  const Tolerances& tol;
  // Per trip: the instance index of its object, or -1 when the id is not in the instance.
  std::vector<int> object_index;
  // Per object index: when it disappears (its earliest lift); +infinity if never lifted.
  std::vector<double> lift_time;

  bool robotValid(int trip) const;
  bool exitValid(int trip) const;
  // Both legs have waypoints: the trip has a departure, an arrival and a return.
  bool legsPresent(int trip) const;

  // Appends a violation of `trip` (-1: of the whole plan), filling in its robot and object.
  Violation& report(ViolationKind kind, int trip, double time, double measured, double limit, std::string detail);
  std::vector<Violation> take() { return std::move(violations_); }

 private:
  std::vector<Violation> violations_;
};

void checkTrip(CheckContext& ctx, int trip);
// Whether the return visits the path's points in reverse order (waits aside), within `same` m:
// MODEL.md "Reachable" defines T1 over such plans.
bool retracesPath(const Trip& trip, double same);
void checkObjectsLiftedOnce(CheckContext& ctx);
void checkRobotSequences(CheckContext& ctx);
void checkExitCapacity(CheckContext& ctx);
void checkCollisions(CheckContext& ctx);
// Reports pairs closer than 2r when the plan claims separation; returns the closest approach.
std::optional<RobotApproach> checkSeparation(CheckContext& ctx);

}  // namespace mrcr::validate
