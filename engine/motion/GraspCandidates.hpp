// GraspCandidates: the grasp points a settled vertex of the visibility graph offers towards one
// object's grasp band (paper Sec. II-B grasp planner, Sec. V; GraspTarget.hpp lists the kinds).
// One template shared by the per-object A* (ApproachSearch.cpp), the reachability proofs and the
// approach lengths read off one shortest-path tree (ApproachTree.cpp), so that all of them test
// the same candidates in the same order with the same arithmetic: their answers agree bit for bit.
#pragma once
#include "engine/motion/GraspTarget.hpp"
#include "engine/motion/VisibilityGraph.hpp"

namespace mrcr {

// How far beyond an object's grasp band (m) ApproachTree and HomeComponent gather the polygons
// near the object once, to test the segments that end on the band against those first.
inline constexpr double kNearBand = 1.0;

// The grasp points a settled vertex u (at distance du) offers, in a fixed order: the closest
// point of the outer curve, the hits of the rays continuing u's own edges, the fixed samples
// (GraspTarget.hpp). `best` is read after each offer (a reference to the caller's current best
// length): a candidate not shorter is neither tested nor offered. The cheap tests come first,
// the segment test (the costly one) last. `pointFree(p)` and `segmentFree(a, b)` must answer
// graph.pointFree(p, present) and graph.segmentFree(a, b, present) (a caller may answer them
// faster, never otherwise); pointFree is asked only of points on the band's outer curve.
template <class PointFree, class SegmentFree, class Offer>
void offerGraspCandidatesWith(const VisibilityGraph& graph, const GraspTarget& target, const ObjectSet& present, int u,
                              double du, const double& best, PointFree&& pointFree, SegmentFree&& segmentFree,
                              Offer&& offer) {
  const Vec2& pu = graph.vertex(u).position;
  const Vec2 closest = target.closestOuterPoint(pu);
  const double to_closest = (closest - pu).norm();
  if (du + to_closest < best && graph.tangentAt(u, closest) && pointFree(closest) && segmentFree(pu, closest))
    offer(du + to_closest, closest);
  if (graph.vertex(u).owner >= 0) {
    // The closest point may be hidden behind u's own polygon: then the best point u sees lies
    // on the continuation of one of u's edges (see GraspTarget.hpp).
    for (int side : {graph.vertex(u).prev, graph.vertex(u).next}) {
      const auto hit = target.rayHit(pu, pu - graph.vertex(side).position);
      if (!hit) continue;
      const double l = du + (*hit - pu).norm();
      if (l < best && pointFree(*hit) && segmentFree(pu, *hit)) offer(l, *hit);
    }
  }
  for (const GraspTarget::Sample& s : target.samples()) {
    const double l = du + (s.position - pu).norm();
    if (l < best && GraspTarget::usable(s, present) && graph.tangentAt(u, s.position) && segmentFree(pu, s.position))
      offer(l, s.position);
  }
}

// The same with the graph's own point and segment tests.
template <class Offer>
void offerGraspCandidates(const VisibilityGraph& graph, const GraspTarget& target, const ObjectSet& present, int u,
                          double du, const double& best, Offer&& offer) {
  offerGraspCandidatesWith(
      graph, target, present, u, du, best, [&](const Vec2& p) { return graph.pointFree(p, present); },
      [&](const Vec2& a, const Vec2& b) { return graph.segmentFree(a, b, present); }, offer);
}

}  // namespace mrcr
