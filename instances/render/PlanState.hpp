// PlanState: a plan frozen at one instant t (MODEL.md "Motion", "A trip", "Inside and outside"):
// where every robot is, what it does, which objects are still present and which one each robot
// carries. The viewer page computes the same in instances/viewer/timeline.js; `mrcr render
// --time` uses this one.
#pragma once
#include <vector>

#include "engine/model/Instance.hpp"
#include "engine/plan/Plan.hpp"

namespace mrcr {

enum class RobotPhase { Out, Pick, Back, Wait, Drop, Idle };  // Out..Back inside, the rest outside
const char* toString(RobotPhase phase);

struct RobotAt {
  bool inside = false;
  Vec2 position{0, 0};  // meaningful when inside
  RobotPhase phase = RobotPhase::Idle;
  int exit = 0;      // the exit it is at (outside) or heading for (inside)
  int carried = -1;  // object index it holds (from lift to drop end), or -1
};

struct PlanState {
  double time = 0;
  std::vector<RobotAt> robots;  // index = robot id
  std::vector<bool> present;    // index = object index: not lifted yet at `time`
};

// Every trip's object, robot and exit must fit `instance` (requirePlanOfInstance).
PlanState planStateAt(const Instance& instance, const Plan& plan, double time);

}  // namespace mrcr
