// MotionOracle: exact, uncached motion costs (paper Sec. II-B grasp planner + Sec. V visibility
// graph; MODEL.md "Motion" and "Reachable").
//  - every object and every static obstacle is inflated by the robot radius into a conservative
//    convex polygon that contains the true rounded rectangle, so any path it returns keeps
//    clearance >= r; obstacles are polygons that are always present (MODEL.md "Static
//    obstacles"), so d(o, S) is the shortest path in the free space of S and the obstacles;
//  - grasp points lie where dist(centre, rectangle) is in [r, r + g];
//  - the shortest path from a home to a grasp point runs on the visibility graph of the present
//    inflated polygons inside the free box [r, W-r] x [r, H-r]; one graph serves every exit, each
//    exit's home being a vertex of it (MODEL.md "Home");
//  - a return (MODEL.md "A trip", step 3) is the shortest path from a grasp point to a chosen home
//    in the free space after the lift (ReturnSearch.hpp).
// compute() is const and thread-safe. Callers use MotionCostCache, not this, in search loops.
#pragma once
#include <memory>
#include <vector>

#include "engine/motion/MotionResult.hpp"

namespace mrcr {

struct OracleOptions {
  int arc_segments = 6;            // polygon edges per 90 degrees of a rounded corner
  double clearance_margin = 1e-5;  // extra inflation (m) so rounding never lets clearance dip below r
  int grasp_samples_per_side = 5;  // fixed grasp candidates per rectangle side (plus corners)
  // Point and segment tests through an R-tree of the polygons (PolygonIndex.hpp); false tests
  // every polygon, the exhaustive computation the tests compare the indexed one against.
  bool spatial_index = true;
};

class MotionOracle {
 public:
  explicit MotionOracle(const Instance& instance, OracleOptions options = {});
  ~MotionOracle();
  MotionOracle(const MotionOracle&) = delete;
  MotionOracle& operator=(const MotionOracle&) = delete;

  const Instance& instance() const;
  const OracleOptions& options() const;

  int exitCount() const;

  // d(o, S) from the home of `exit`: reachability, length, grasp point and path for object `o`
  // when the objects in `present` stand (and every static obstacle). `o` itself is always an
  // obstacle to its own approach (its bit is ignored). The answer's care mask names objects only:
  // obstacles stand in every S, so no answer depends on them.
  MotionResult compute(int o, const ObjectSet& present, int exit = 0) const;

  // The return of a trip that lifted `o` at `grasp`: the shortest path grasp -> the home of
  // `exit` when the objects in `present` (and every static obstacle) stand (o's bit is ignored:
  // it is carried). `path` runs grasp, ..., home; `care` is the mask the answer depends on
  // (CareMask.hpp, pathCare), objects only.
  MotionResult computeReturn(int o, const Vec2& grasp, const ObjectSet& present, int exit) const;

  // Per exit e, the objects of among[e] (all of them in `present`) for which compute(o, present, e)
  // is unreachable, all from one breadth-first component per home, shared by exits whose homes
  // it joins, and no distances (HomeComponent.hpp). For callers that ask many objects of one
  // set, where each unreachable answer of compute() is a search of the whole component (and the
  // cache adds a certificate).
  std::vector<ObjectSet> unreachableAmong(const ObjectSet& present, const std::vector<ObjectSet>& among) const;

  // Objects of `present` proven reachable from the home of `exit` given `present`, all at once
  // (ReachabilityProof.hpp): each has compute(o, present, exit).reachable; one left out may be
  // reachable too (ask compute()). For feasibility checks, which need no distances.
  ObjectSet provablyReachable(const ObjectSet& present, int exit = 0) const;

  // d(o, {o}) from the home of `exit`: the shortest approach with no other object present (the
  // obstacles still stand); a lower bound on d(o, S) from that home.
  double minimalLength(int o, int exit = 0) const;

  // The inflated polygon of object o (counter-clockwise vertices).
  const std::vector<Vec2>& inflatedPolygon(int o) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mrcr
