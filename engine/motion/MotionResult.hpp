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
  // legs[i] = |path[i + 1] - path[i]|, the expression every walk of the path evaluates (so a
  // walk over these lengths is the walk over the points, to the last bit): the timing model
  // walks a cached path out and back for every trip it plans, and the square roots of those
  // walks were half of its time. Filled by measureLegs() for every reachable answer
  // (MotionOracle), which the timing model relies on; empty with the path.
  std::vector<double> legs;
  // Cache key: this answer holds for every present set S' with (S' & care) == (S & care).
  ObjectSet care;
};

inline void measureLegs(MotionResult& m) {
  m.legs.clear();
  for (std::size_t i = 1; i < m.path.size(); ++i) m.legs.push_back((m.path[i] - m.path[i - 1]).norm());
}

}  // namespace mrcr
