// Pairwise geometry of objects with Boost.Geometry (ObjectGeometry.hpp).
#include "instances/io/ObjectGeometry.hpp"

// Under -fsanitize=thread GCC 12 reports the `factor` that Boost.Geometry's rescaling policy
// (policies/robustness/rescale_policy.hpp) copies as maybe uninitialized; Boost computes it before
// the policy is built, so this is a false positive of the kind GCC's meta-bug 24639 tracks.
// The pragma covers the Boost headers' lines, so these must be the unit's first Boost includes.
// Clang has no such warning and would reject the unknown group under -Werror (the fuzz build).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
#include <vector>

namespace mrcr {

namespace {

namespace bg = boost::geometry;
using Point = bg::model::d2::point_xy<double>;
using Polygon = bg::model::polygon<Point, /*clockwise=*/false, /*closed=*/true>;

Polygon toPolygon(const Object& o) {
  Polygon poly;
  for (const Vec2& c : o.corners()) bg::append(poly.outer(), Point(c.x(), c.y()));
  const Vec2 first = o.corners()[0];
  bg::append(poly.outer(), Point(first.x(), first.y()));
  return poly;
}

}  // namespace

bool objectsOverlap(const Object& a, const Object& b) {
  const Polygon pa = toPolygon(a), pb = toPolygon(b);
  if (!bg::intersects(pa, pb) || bg::touches(pa, pb)) return false;
  std::vector<Polygon> common;
  bg::intersection(pa, pb, common);
  double area = 0;
  for (const Polygon& p : common) area += bg::area(p);
  return area > kOverlapAreaTolerance;
}

double objectClearance(const Object& a, const Object& b) { return bg::distance(toPolygon(a), toPolygon(b)); }

bool insideWorkspace(const Object& o, double width, double height) {
  for (const Vec2& c : o.corners())
    if (c.x() < -kBoundsTolerance || c.x() > width + kBoundsTolerance || c.y() < -kBoundsTolerance ||
        c.y() > height + kBoundsTolerance)
      return false;
  return true;
}

}  // namespace mrcr
