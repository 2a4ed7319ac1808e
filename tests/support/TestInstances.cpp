// TestInstances.cpp: the Boost.Geometry half of tests/support/TestInstances.hpp (MODEL.md
// "Instance": objects are rectangles), kept out of the header that most tests include.
#include "tests/support/TestInstances.hpp"

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>

namespace mrcr::test {

bool overlaps(const Object& a, const Object& b) {
  namespace bg = boost::geometry;
  using Point = bg::model::d2::point_xy<double>;
  using Polygon = bg::model::polygon<Point, false>;  // counter-clockwise
  const auto toPolygon = [](const Object& o) {
    Polygon p;
    for (const Vec2& c : o.corners()) bg::append(p.outer(), Point(c.x(), c.y()));
    bg::append(p.outer(), p.outer().front());
    return p;
  };
  return bg::intersects(toPolygon(a), toPolygon(b));
}

}  // namespace mrcr::test
