// ApproachSearch: the shortest path from home to an object's grasp band for one present set
// (paper Sec. V shortest path on the visibility graph).
#pragma once
#include <vector>

#include "engine/motion/GraspTarget.hpp"
#include "engine/motion/VisibilityGraph.hpp"

namespace mrcr {

struct Approach {
  bool reachable = false;
  double length = 0;
  Vec2 grasp{0, 0};
  std::vector<Vec2> path;   // home, ..., grasp
  std::vector<int> settled; // every vertex the search settled (all reachable ones when unreachable)
};

// `present` must contain the target object itself: it is an obstacle to its own approach.
Approach searchApproach(const VisibilityGraph& graph, const GraspTarget& target, const ObjectSet& present);

}  // namespace mrcr
