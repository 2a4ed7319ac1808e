// ReturnSearch: the shortest path from a grasp point back to a chosen home in the free space
// after the lift (MODEL.md "A trip", step 3: the return runs grasp point -> the home of the trip's
// exit, any exit, and need not retrace the path; paper Sec. V visibility graph).
// A point-to-point A* on the same visibility graph as the approach (ApproachSearch.hpp), searched
// from the home towards the grasp point (the graph is undirected, so the path is the same) and
// returned in travel order, grasp point first. Kept apart from the approach search because its
// goal is one point, not a band, which makes it much simpler.
#pragma once
#include <vector>

#include "engine/motion/VisibilityGraph.hpp"

namespace mrcr {

struct ReturnPath {
  bool reachable = false;
  double length = 0;
  std::vector<Vec2> path;    // grasp, ..., home
  std::vector<int> settled;  // unreachable: every vertex reachable from the home (the search was
                             // exhaustive), for the answer's certificate (CareMask.hpp)
};

// `present`: the objects standing after the lift (the lifted object not among them); `grasp` must
// be a free point of that set; `home`: the graph vertex of the home (VisibilityGraph::homeVertex).
ReturnPath searchReturn(const VisibilityGraph& graph, const Vec2& grasp, const ObjectSet& present, int home);

}  // namespace mrcr
