// Plan: the mrcr-plan/1 file of ../shared/MODEL.md ("Plan file"), in memory.
// Object fields hold file ids (Object::id), not engine indices, so a Plan is exactly its file.
#pragma once
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "engine/model/Instance.hpp"

namespace mrcr {

struct Waypoint {
  Vec2 p{0, 0};
  double t = 0;
};

struct Trip {
  int robot = 0;
  int object = 0;  // file id
  int exit = 0;
  Vec2 grasp{0, 0};
  std::vector<Waypoint> path;  // home -> grasp, timed (waits are repeated points)
  double lift = 0;
  // grasp -> home of `exit` ("return" in the file); need not retrace `path` (MODEL.md "A trip").
  std::vector<Waypoint> ret;
  double drop_start = 0, drop_end = 0;
};

enum class PlanStatus { Solved, Timeout, Infeasible, OutOfMemory };
const char* toString(PlanStatus s);
PlanStatus planStatusFromString(const std::string& s);  // throws InputError

struct Plan {
  std::string instance;
  int robots = 1;
  std::string planner;
  PlanStatus status = PlanStatus::Solved;
  // MODEL.md "Robot-robot separation": true claims that two robots inside at the same instant
  // are always at least 2 r apart (an executed or separation-planned plan).
  bool separated = false;
  double makespan = 0;
  double lower_bound = 0;
  std::optional<double> single_robot_optimum;
  nlohmann::json stats = nlohmann::json::object();
  std::vector<Trip> trips;
};

}  // namespace mrcr
