// ReachabilityProof: which objects of a present set S are reachable from one home, for all of S
// at once (MODEL.md "Reachable"), as feasibility checks ask it: the generator's "cleared from
// every home alone", `mrcr solve`'s never-reachable test, the generator's unreachable share.
// Asking d(o, S) for every o costs one A* per object whose region (the ellipse of the exactness
// argument in CareMask.hpp) grows with the room: O(n) settled vertices each, O(n^2) in all, which
// at n = 1000 with long wall segments was minutes. Reachability needs no distances, so here one
// component of home is grown once and shared by all objects:
//  - K, the vertices known to lie in home's component of the visibility graph in S (home first),
//    grows as searches settle vertices through free edges;
//  - objects are taken nearest the home first; for each, a greedy best-first search (key: the
//    straight-line bound to its band) starts from the vertices of K nearest to it and stops at
//    the first vertex that offers a grasp point searchApproach would accept (the same code,
//    offersGraspCandidate), or after `kProofBudget` pops.
// A proof is exact: the vertex lies in home's component and offers an acceptable grasp point, so
// MotionOracle::compute finds o reachable (its A* reaches that vertex unless it found a grasp
// point first). An object not proven may still be reachable (the budget ran out, or every path
// to it runs through a vertex the search did not try); callers decide those with compute(),
// which is only needed where a round of greedy removal proves nothing (InstanceGenerator,
// Feasibility).
#pragma once
#include <vector>

#include "engine/motion/GraspTarget.hpp"
#include "engine/motion/VisibilityGraph.hpp"

namespace mrcr {

// Pops one object's search may make before it gives up (a proof in a scattered room of n = 1000
// takes a few dozen).
inline constexpr int kProofBudget = 4000;

// Objects of `candidates` proven reachable from graph vertex `home` in `standing` (every object
// of `candidates` stands, and so do the static obstacles' polygons). `targets[o]` is object o's
// grasp target.
ObjectSet proveReachable(const VisibilityGraph& graph, const std::vector<GraspTarget>& targets,
                         const ObjectSet& standing, const ObjectSet& candidates, int home);

}  // namespace mrcr
