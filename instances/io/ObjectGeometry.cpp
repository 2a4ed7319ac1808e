// Pairwise geometry of objects (ObjectGeometry.hpp): the clearance with Boost.Geometry, the
// overlap area by clipping one rectangle against the other.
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
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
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

double cross(const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); }

// The part of the convex polygon `subject` on the inner (left) side of every edge of the
// counter-clockwise rectangle `clip` (Sutherland-Hodgman clipping). Written here rather than
// taken from Boost.Geometry, whose general overlay (intersection, touches) costs 17 CPU s of
// compile in every build for what two convex quadrilaterals need (measured at -O3: this file took
// 34 CPU s with bg::intersection, 17 without; twice that under ASan + UBSan).
std::vector<Vec2> clipByRectangle(std::vector<Vec2> subject, const std::array<Vec2, 4>& clip) {
  for (std::size_t i = 0; i < clip.size() && !subject.empty(); ++i) {
    const Vec2& from = clip[i];
    const Vec2 edge = clip[(i + 1) % clip.size()] - from;
    std::vector<Vec2> kept;
    for (std::size_t j = 0; j < subject.size(); ++j) {
      const Vec2& p = subject[j];
      const Vec2& q = subject[(j + 1) % subject.size()];
      const double sp = cross(edge, p - from), sq = cross(edge, q - from);
      if (sp >= 0) kept.push_back(p);
      if ((sp >= 0) != (sq >= 0)) kept.emplace_back(p + (q - p) * (sp / (sp - sq)));  // sp != sq here
    }
    subject = std::move(kept);
  }
  return subject;
}

// The distance between two convex counter-clockwise quadrilaterals: 0 unless an edge normal of one
// of them separates them strictly (the separating-axis theorem: for convex polygons the edge
// normals are the only axes to try); then the least vertex-to-edge distance, both ways.
double quadDistance(const std::array<Vec2, 4>& ca, const std::array<Vec2, 4>& cb) {
  const auto separated_by_edges_of = [](const std::array<Vec2, 4>& p, const std::array<Vec2, 4>& q) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec2& from = p[i];
      const Vec2 edge = p[(i + 1) % p.size()] - from;
      // p lies on the left of its own edge; q is separated when every corner is strictly right.
      bool all_right = true;
      for (const Vec2& c : q) all_right = all_right && cross(edge, c - from) < 0;
      if (all_right) return true;
    }
    return false;
  };
  if (!separated_by_edges_of(ca, cb) && !separated_by_edges_of(cb, ca)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < 4; ++i) {
    for (std::size_t j = 0; j < 4; ++j) {
      best = std::min(best, distanceToSegment(ca[i], cb[j], cb[(j + 1) % 4]));
      best = std::min(best, distanceToSegment(cb[i], ca[j], ca[(j + 1) % 4]));
    }
  }
  return best;
}

// Shoelace formula: the area of a simple polygon.
double polygonArea(const std::vector<Vec2>& ring) {
  double twice = 0;
  for (std::size_t i = 0; i < ring.size(); ++i) twice += cross(ring[i], ring[(i + 1) % ring.size()]);
  return std::abs(twice) / 2;
}

}  // namespace

bool objectsOverlap(const Object& a, const Object& b) {
  // Both corner lists are counter-clockwise (Object::corners); touching rectangles share at most
  // an edge, whose clipped area is 0 up to rounding.
  const std::array<Vec2, 4> ca = a.corners(), cb = b.corners();
  return polygonArea(clipByRectangle({ca.begin(), ca.end()}, cb)) > kOverlapAreaTolerance;
}

double objectClearance(const Object& a, const Object& b) { return bg::distance(toPolygon(a), toPolygon(b)); }

bool clearanceBelow(const Object& a, const Object& b, double threshold) {
  const double d = quadDistance(a.corners(), b.corners());
  if (std::abs(d - threshold) > 1e-9) return d < threshold;
  return objectClearance(a, b) < threshold;
}

bool insideWorkspace(const Object& o, double width, double height) {
  for (const Vec2& c : o.corners())
    if (c.x() < -kBoundsTolerance || c.x() > width + kBoundsTolerance || c.y() < -kBoundsTolerance ||
        c.y() > height + kBoundsTolerance)
      return false;
  return true;
}

}  // namespace mrcr
