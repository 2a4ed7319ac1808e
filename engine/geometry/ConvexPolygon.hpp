// ConvexPolygon: a convex obstacle of the motion planner as half-planes plus a bounding circle
// (paper Sec. V: the visibility graph runs among the robot-inflated objects).
// "Interior" always means the open interior shrunk by a tolerance `tol`, so that a segment
// sliding along an edge or touching a vertex is free while one that really cuts the polygon is
// blocked.
#pragma once
#include <vector>

#include "engine/model/Instance.hpp"

namespace mrcr {

class ConvexPolygon {
 public:
  // `ccw`: at least three vertices in counter-clockwise order, strictly convex.
  explicit ConvexPolygon(std::vector<Vec2> ccw);

  const std::vector<Vec2>& vertices() const { return vertices_; }
  int size() const { return static_cast<int>(vertices_.size()); }
  const Vec2& boundingCenter() const { return center_; }
  double boundingRadius() const { return radius_; }

  // p lies in the open interior shrunk by tol.
  bool containsStrictly(const Vec2& p, double tol) const;
  // Some point of the segment a-b (ends excluded) lies in the open interior shrunk by tol
  // (Cyrus-Beck clipping against the edge half-planes).
  bool segmentEntersInterior(const Vec2& a, const Vec2& b, double tol) const;
  // The same answer, with the edges clipped against from `first_edge` on (cyclically): the
  // clipping interval is a max and a min over the edges, so the order changes only how soon an
  // empty interval is seen. From a segment's end at a vertex, its two edges first (edge i runs
  // from vertex i to i + 1): a segment leaving or reaching the polygon there is told at once.
  bool segmentEntersInterior(const Vec2& a, const Vec2& b, double tol, int first_edge) const;

 private:
  std::vector<Vec2> vertices_;
  std::vector<Vec2> normals_;    // outward unit normal of edge i = vertices_[i] -> vertices_[i+1]
  std::vector<double> offsets_;  // the polygon is {x : normals_[i].dot(x) <= offsets_[i] for all i}
  Vec2 center_{0, 0};
  double radius_ = 0;
};

}  // namespace mrcr
