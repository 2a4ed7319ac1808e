// ApproachSearch: the shortest path from a home to an object's grasp band for one present set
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
  std::vector<Vec2> path;    // home, ..., grasp
  std::vector<int> settled;  // every vertex the search settled (all reachable ones when unreachable)
};

// `present` must contain the target object itself: it is an obstacle to its own approach.
// `home`: the graph vertex the path starts from (VisibilityGraph::homeVertex(exit)).
Approach searchApproach(const VisibilityGraph& graph, const GraspTarget& target, const ObjectSet& present, int home);

// Whether the graph vertex u, once settled, offers some grasp point of `target` that searchApproach
// would accept (the same tests in the same code): a free point of the band that u sees. With u
// connected to a home in `present`, true proves the target reachable from that home.
bool offersGraspCandidate(const VisibilityGraph& graph, const GraspTarget& target, const ObjectSet& present, int u);

}  // namespace mrcr
