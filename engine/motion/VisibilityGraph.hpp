// VisibilityGraph: the reduced visibility graph among all inflated objects and static obstacles
// (paper Sec. V; MODEL.md "Static obstacles"), built once per instance and shared by every query
// d(o, S).
// Polygons 0..n-1 are the objects, n..n+m-1 the static obstacles, all in one PolygonIndex. An
// obstacle is a permanent polygon: a present set handed to the graph has the bits n..n+m-1 always
// set (MotionOracle::compute adds them), so every test below treats obstacles exactly as objects
// that are never lifted, with no second code path (paths avoid them, grasp points and vertices
// inside them are not free, their corners are vertices of the graph).
// Vertices are the inflated-polygon vertices of every polygon plus one home per exit (MODEL.md
// "Home"; the homes are the last vertices, in exit order). Whether a vertex or an
// edge exists in a present set S:
//  - a vertex is usable iff its object is present, it lies in the free box and no present polygon
//    strictly contains it (`covered_by`, a fixed list found once through the PolygonIndex);
//  - an edge is usable iff no present polygon's interior is entered by it. This is evaluated
//    lazily, by the search, for the edges it actually pops (segmentFree: an R-tree query plus
//    exact tests of the present polygons near the segment). Storing each edge's blockers as a
//    mask, as before, cost O(n) per edge to build and O(n) bits per edge to keep, which at
//    n = 1000 was most of a cold query and gigabytes of masks.
// Edges are only the bitangent ones (the segment supports the polygon at both ends): a shortest
// path among convex obstacles bends only where it wraps a polygon, so other edges can never be on
// it. Edge lists are built per vertex on first use (thread-safe) because a query touches only the
// few vertices it settles.
#pragma once
#include <atomic>
#include <memory>
#include <vector>

#include "engine/geometry/ConvexPolygon.hpp"
#include "engine/model/Instance.hpp"
#include "engine/model/ObjectSet.hpp"
#include "engine/motion/PolygonIndex.hpp"

namespace mrcr {

class VisibilityGraph {
 public:
  // Depth (m) a segment or point must reach inside a polygon to count as inside it.
  static constexpr double kTolerance = 1e-9;

  struct Vertex {
    // First what buildEdges reads of every vertex it visits (millions per graph): together,
    // in one or two cache lines.
    Vec2 position{0, 0};
    // Fixed for the tangent tests, which building an edge list makes for thousands of pairs.
    Vec2 to_prev{0, 0}, to_next{0, 0};  // neighbours minus position
    double edge_scale = 0;              // max(|to_prev|, |to_next|)
    int owner = -1;                     // polygon index (object, or obstacle from objectCount() on); -1 for a home
    bool in_free_box = false;
    int prev = -1, next = -1;  // neighbouring vertices on the owner's polygon
    // The same as unit vectors, and the longer over the shorter (cannotBeTangentToDisc).
    Vec2 unit_prev{0, 0}, unit_next{0, 0};
    double edge_ratio = 0;
    std::vector<int> covered_by;  // polygons that strictly contain this vertex (few)
  };
  struct Edge {
    int to = 0;
    double length = 0;
  };

  // `exhaustive`: no spatial index (PolygonIndex.hpp), every test visits every polygon.
  VisibilityGraph(const Instance& instance, double inflation_radius, int arc_segments, bool exhaustive = false);
  ~VisibilityGraph();
  VisibilityGraph(const VisibilityGraph&) = delete;
  VisibilityGraph& operator=(const VisibilityGraph&) = delete;

  // Objects n; polygons n + m (the obstacles follow the objects).
  int objectCount() const { return object_count_; }
  int polygonCount() const { return static_cast<int>(polygons_.size()); }
  const ConvexPolygon& polygon(int j) const { return polygons_[j]; }
  int vertexCount() const { return static_cast<int>(vertices_.size()); }
  const Vertex& vertex(int v) const { return vertices_[v]; }
  int homeCount() const { return vertexCount() - first_home_; }
  int homeVertex(int exit = 0) const { return first_home_ + exit; }

  // The box [r, W-r] x [r, H-r] the robot centre must stay in.
  const Vec2& freeBoxLow() const { return box_lo_; }
  const Vec2& freeBoxHigh() const { return box_hi_; }
  bool inFreeBox(const Vec2& p) const;
  // Polygons that strictly contain p (deeper than `tolerance`), ascending: a fixed list, for
  // points reused across queries.
  std::vector<int> coveringObjects(const Vec2& p, double tolerance = kTolerance) const;
  static bool anyPresent(const std::vector<int>& objects, const ObjectSet& present) {
    for (int j : objects)
      if (present.test(j)) return true;
    return false;
  }
  bool usable(int v, const ObjectSet& present) const {
    const Vertex& x = vertices_[v];
    return x.in_free_box && (x.owner < 0 || present.test(x.owner)) && !anyPresent(x.covered_by, present);
  }
  // Point in the free box and outside every present polygon.
  bool pointFree(const Vec2& p, const ObjectSet& present) const;
  // The segment enters no present polygon (deeper than `tolerance`).
  bool segmentFree(const Vec2& a, const Vec2& b, const ObjectSet& present, double tolerance = kTolerance) const;
  // Polygons whose bounding box meets the box [lo, hi], ascending, into `out` (a superset of
  // those that reach into the box).
  void polygonsNear(const Vec2& lo, const Vec2& hi, std::vector<int>& out) const;
  // The line from vertex v towards p supports v's polygon at v (always true for a home).
  bool tangentAt(int v, const Vec2& p) const;
  // A sufficient test, with a margin far above rounding, that tangentAt(v, p) fails for every
  // point p of the disc (centre, radius) and that neither line continuing one of v's own edges
  // meets the disc: the disc lies inside v's interior angle or its opposite. Never true for a
  // home. Cheap (two cross products), for skipping whole polygons or grasp bands at once.
  bool cannotBeTangentToDisc(int v, const Vec2& center, double radius) const;
  // The bitangent edges leaving v (never towards a home) that enter neither end's own polygon;
  // whether one is free in S is a segmentFree test the search makes lazily.
  const std::vector<Edge>& edgesFrom(int v) const;

 private:
  std::vector<Edge> buildEdges(int v) const;

  Vec2 box_lo_, box_hi_;
  int object_count_ = 0;
  std::vector<ConvexPolygon> polygons_;
  struct Circle {
    Vec2 center{0, 0};
    double radius = 0;
  };
  std::vector<Circle> circles_;  // the polygons' bounding circles, compact for buildEdges' skip
  std::unique_ptr<PolygonIndex> index_;
  std::vector<Vertex> vertices_;
  std::vector<int> first_vertex_;  // per polygon: the index of its first vertex
  int first_home_ = 0;             // the home of exit e is vertex first_home_ + e
  // Published once per vertex by compare-and-swap; a lost race only wastes the loser's work.
  mutable std::unique_ptr<std::atomic<const std::vector<Edge>*>[]> edges_;
};

}  // namespace mrcr
