// MotionResult: the answer to one motion-cost query d(o, S) (paper Sec. II-B, V: grasp planner
// plus visibility-graph shortest path; MODEL.md "Reachable").
#pragma once
#include <limits>
#include <vector>

#include "engine/model/Instance.hpp"
#include "engine/model/ObjectSet.hpp"

namespace mrcr {

struct MotionResult {
  bool reachable = false;
  double length = std::numeric_limits<double>::infinity();  // d(o, S) in metres, home -> grasp
  Vec2 grasp{0, 0};
  std::vector<Vec2> path;  // home, ..., grasp; empty when unreachable
  // Cache key: this answer holds for every present set S' with (S' & care) == (S & care).
  ObjectSet care;
};

}  // namespace mrcr
