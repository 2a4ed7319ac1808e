// PolygonIndex: a Boost.Geometry R-tree over the bounding boxes of the inflated objects and static
// obstacles (one tree for both: obstacles are polygons that are always present), so that
// the motion oracle's point and segment tests against a present set S visit only the polygons
// near the point or the segment, not every object of S (paper Sec. V visibility graph; MODEL.md
// "Motion"). With thousands of objects (MODEL.md "Instance" puts no cap on n) the exhaustive
// loops made one query d(o, S) cost O(n) per segment and the graph's masks O(n^2) to build.
// A polygon's interior, shrunk by any tolerance, lies inside its bounding box, so the candidates
// are a superset of the polygons a point or segment can enter: callers still run the exact test.
// `exhaustive` turns the index off (every polygon is a candidate): the reference the tests
// compare the indexed oracle against.
#pragma once
#include <memory>
#include <vector>

#include "engine/geometry/ConvexPolygon.hpp"

namespace mrcr {

class PolygonIndex {
 public:
  PolygonIndex(const std::vector<ConvexPolygon>& polygons, bool exhaustive);
  ~PolygonIndex();
  PolygonIndex(const PolygonIndex&) = delete;
  PolygonIndex& operator=(const PolygonIndex&) = delete;

  // Indices of the polygons whose bounding box meets the point / segment / box, appended to
  // `out` (cleared first), in no particular order. Thread-safe.
  void nearPoint(const Vec2& p, std::vector<int>& out) const;
  void nearSegment(const Vec2& a, const Vec2& b, std::vector<int>& out) const;
  void nearBox(const Vec2& lo, const Vec2& hi, std::vector<int>& out) const;
  // Whether `hit(j)` holds for some polygon j whose box meets the segment; stops at the first.
  // The segment tests of a search mostly meet a blocking polygon early, so stopping there
  // (rather than collecting every candidate) is most of their cost.
  template <class Hit>
  bool anyNearSegment(const Vec2& a, const Vec2& b, Hit&& hit) const {
    return anyNearSegmentImpl(
        a, b, [](void* f, int j) { return (*static_cast<Hit*>(f))(j); }, &hit);
  }

 private:
  bool anyNearSegmentImpl(const Vec2& a, const Vec2& b, bool (*call)(void*, int), void* hit) const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mrcr
