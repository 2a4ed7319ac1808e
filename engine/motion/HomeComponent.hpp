// HomeComponent: which objects of one present set S no home can reach, for all of them and every
// exit at once, without distances (MODEL.md "Reachable"; paper Sec. V visibility graph), for the
// several-exit T1, which asks it per set for the objects buried there.
//
// Why it is exact. The A* of ApproachSearch.cpp finds o unreachable exactly when it exhausts
// home's component without a grasp candidate: with no candidate its bound never cuts, so it
// settles every vertex joined to home by free edges (the component) and tests, at each, the
// candidates of offerGraspCandidates with an infinite best (or finds the vertex inside o's band,
// which is itself a grasp point). Both depend on S and the vertex only, not on the distance. So
// o is unreachable iff no vertex of the component is in o's band or offers a candidate, which
// is what this tests, with the same code; the component itself is found by a breadth-first
// search with the A*'s edge test. Two exits whose homes lie in one component share it and hence
// every answer: in a cluttered room the open floor holds both homes, and the per-exit trees
// (ApproachTree.hpp) did the same search twice.
#pragma once
#include <vector>

#include "engine/motion/GraspTarget.hpp"
#include "engine/motion/VisibilityGraph.hpp"

namespace mrcr {

// For each exit e, the objects of among[e] (all standing in `standing`, which holds the static
// obstacles too) that searchApproach(graph, targets[o], standing, homeVertex(e)) finds
// unreachable.
std::vector<ObjectSet> unreachableFromHomes(const VisibilityGraph& graph, const std::vector<GraspTarget>& targets,
                                            const ObjectSet& standing, const std::vector<ObjectSet>& among);

}  // namespace mrcr
