// CareMask: the objects an answer d(o, S) depends on (MotionResult::care), which lets one cached
// answer serve every present set that agrees with S on them.
//
// Reachable answers (length L). Every path of length <= L from home to a grasp point x stays in
// the ellipse E = {y : |y - home| + |y - c_o| <= L + R_o}, c_o the centre of o and
// R_o = half-diagonal of o + r + g >= |x - c_o|. Let care = every object j != o (present or not)
// whose inflated polygon may meet E. If S' agrees with S on care, then (1) S's path lies in E and
// meets only polygons of care, so it is free in S' as well, and (2) a shorter path in S' would lie
// in E, hence be free in S too, contradicting optimality in S. The search itself only ever decides
// from vertices, edges and grasp points inside E (anything outside leads to longer candidates), so
// the oracle's discrete answer is equal too, bit for bit. Two roundings only enlarge care, which
// stays exact: a polygon is tested through its bounding circle, and L is rounded UP to a geometric
// ladder (1.02^k, plus a relative 1e-6 so no floating-point tie sits on the boundary) so that
// answers of similar length share one mask and hence one cache level.
//
// Unreachable answers. Let R be the free component of home in S. The certificate B is every
// present object whose polygon touches the closure of R. For any S' containing B the walls of R
// remain, so home's component in S' lies inside R, every grasp candidate of S' would be one of S,
// and S has none. The condition "S' contains B" is written as the same test as above,
// (S' & care) == (S & care), with care = B (B is a subset of S).
// Computing B: every polygon owning a settled vertex touches R. Any other polygon touches R only
// along a free piece of its boundary whose ends are "corners" (crossings with another polygon or
// the box edge); it is in B iff such a corner is seen from a settled vertex (the last bend of a
// shortest path to it). These tests use a tolerance 100x wider than the search's, so doubtful
// cases go into B, which is always safe.
// Static obstacles (MODEL.md "Static obstacles") are in every present set, so neither mask needs
// them: the ellipse keys list objects only, and a certificate's obstacle bits are dropped by the
// oracle (every S' contains them).
// Scale: the per-object key lists are built on first use (a query for o), and a mask is built from
// its sorted key list rather than kept as n prefix masks per object, which at n = 2000 were
// gigabytes. The certificate's neighbour and freedom tests go through the PolygonIndex.
#pragma once
#include <memory>
#include <mutex>
#include <vector>

#include "engine/motion/VisibilityGraph.hpp"

namespace mrcr {

class ReachableCare {
 public:
  // `grasp_reach`: r + g, the farthest a grasp point can be from its rectangle; `home`: where the
  // answers' paths start (one ReachableCare per exit).
  ReachableCare(const Instance& instance, const VisibilityGraph& graph, double grasp_reach, Vec2 home);
  // The care mask of a reachable answer of length `length` for object o. Thread-safe.
  ObjectSet careFor(int o, double length) const;

 private:
  struct PerObject {
    double focus_slack = 0;    // R_o
    std::vector<double> keys;  // sorted: |c_j - home| + |c_j - c_o| - 2 rho_j
    std::vector<int> objects;  // objects[k]: the j of keys[k]
  };
  void build(int o) const;

  const Instance& instance_;
  const VisibilityGraph& graph_;
  double grasp_reach_;
  Vec2 home_;
  mutable std::vector<PerObject> per_object_;
  mutable std::unique_ptr<std::once_flag[]> built_;
};

// B of an unreachable answer; `settled` are all vertices reachable from `home` (a graph vertex)
// in `present`.
ObjectSet unreachableCertificate(const VisibilityGraph& graph, const ObjectSet& present,
                                 const std::vector<int>& settled, int o, int home);

// The care mask of a point-to-point shortest path of length `length` between `a` and `b` (the
// return of a trip, grasp point -> home): every object whose polygon may meet the ellipse
// {y : |y - a| + |y - b| <= L}, L being `length` rounded up as for the approach masks, apart
// from `self` (the lifted object). The argument of the header comment applies with R_o = 0.
ObjectSet pathCare(const VisibilityGraph& graph, const Vec2& a, const Vec2& b, double length, int self);

}  // namespace mrcr
