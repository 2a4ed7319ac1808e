// VisibilityGraph: the reduced visibility graph among all inflated objects (paper Sec. V),
// built once per instance and shared by every query d(o, S).
// Vertices are the inflated-polygon vertices of every object plus home. Whether a vertex or an
// edge exists in a present set S depends on S only through fixed masks computed once:
//  - a vertex is usable iff its object is present, it lies in the free box and no present polygon
//    strictly contains it (`covered_by`);
//  - an edge is usable iff no present polygon's interior is entered by it (`blockers`).
// So a query never repeats geometry: it intersects bitsets. Edges are only the bitangent ones
// (the segment supports the polygon at both ends): a shortest path among convex obstacles bends
// only where it wraps a polygon, so other edges can never be on it. Edge lists are built per
// vertex on first use (thread-safe) because a query touches only the few vertices it settles.
#pragma once
#include <atomic>
#include <memory>
#include <vector>

#include "engine/geometry/ConvexPolygon.hpp"
#include "engine/model/Instance.hpp"
#include "engine/model/ObjectSet.hpp"

namespace mrcr {

class VisibilityGraph {
 public:
  // Depth (m) a segment or point must reach inside a polygon to count as inside it.
  static constexpr double kTolerance = 1e-9;

  struct Vertex {
    Vec2 position{0, 0};
    int owner = -1;          // object index; -1 for home
    int prev = -1, next = -1;  // neighbouring vertices on the owner's polygon
    bool in_free_box = false;
    ObjectSet covered_by;    // objects whose polygon strictly contains this vertex
  };
  struct Edge {
    int to = 0;
    double length = 0;
    ObjectSet blockers;      // objects whose polygon interior the edge enters
  };

  VisibilityGraph(const Instance& instance, double inflation_radius, int arc_segments);
  ~VisibilityGraph();
  VisibilityGraph(const VisibilityGraph&) = delete;
  VisibilityGraph& operator=(const VisibilityGraph&) = delete;

  int objectCount() const { return static_cast<int>(polygons_.size()); }
  const ConvexPolygon& polygon(int o) const { return polygons_[o]; }
  int vertexCount() const { return static_cast<int>(vertices_.size()); }
  const Vertex& vertex(int v) const { return vertices_[v]; }
  int homeVertex() const { return vertexCount() - 1; }

  // The box [r, W-r] x [r, H-r] the robot centre must stay in.
  const Vec2& freeBoxLow() const { return box_lo_; }
  const Vec2& freeBoxHigh() const { return box_hi_; }
  bool inFreeBox(const Vec2& p) const;
  // Objects whose polygon strictly contains p (a fixed mask, for points reused across queries).
  ObjectSet coveringObjects(const Vec2& p) const;
  bool usable(int v, const ObjectSet& present) const {
    const Vertex& x = vertices_[v];
    return x.in_free_box && (x.owner < 0 || present.test(x.owner)) && !x.covered_by.intersects(present);
  }
  // Point in the free box and outside every present polygon.
  bool pointFree(const Vec2& p, const ObjectSet& present) const;
  // The segment enters no present polygon (deeper than `tolerance`).
  bool segmentFree(const Vec2& a, const Vec2& b, const ObjectSet& present,
                   double tolerance = kTolerance) const;
  // The line from vertex v towards p supports v's polygon at v (always true for home).
  bool tangentAt(int v, const Vec2& p) const;
  // The bitangent edges leaving v (never towards home).
  const std::vector<Edge>& edgesFrom(int v) const;

 private:
  std::vector<Edge> buildEdges(int v) const;
  ObjectSet blockersOf(const Vec2& a, const Vec2& b) const;

  Vec2 box_lo_, box_hi_;
  std::vector<ConvexPolygon> polygons_;
  std::vector<Vertex> vertices_;
  // Published once per vertex by compare-and-swap; a lost race only wastes the loser's work.
  mutable std::unique_ptr<std::atomic<const std::vector<Edge>*>[]> edges_;
};

}  // namespace mrcr
