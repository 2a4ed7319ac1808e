// ConvexPolygon: half-plane tests for the visibility graph (paper Sec. V).
#include "engine/geometry/ConvexPolygon.hpp"

#include <algorithm>
#include <cmath>

namespace mrcr {

ConvexPolygon::ConvexPolygon(std::vector<Vec2> ccw) : vertices_(std::move(ccw)) {
  const int n = size();
  for (const Vec2& v : vertices_) center_ += v;
  center_ /= n;
  for (int i = 0; i < n; ++i) {
    const Vec2 e = vertices_[(i + 1) % n] - vertices_[i];
    const Vec2 normal = Vec2(e.y(), -e.x()).normalized();
    normals_.push_back(normal);
    offsets_.push_back(normal.dot(vertices_[i]));
    radius_ = std::max(radius_, (vertices_[i] - center_).norm());
  }
}

bool ConvexPolygon::containsStrictly(const Vec2& p, double tol) const {
  if ((p - center_).squaredNorm() >= radius_ * radius_) return false;
  for (std::size_t i = 0; i < normals_.size(); ++i)
    if (normals_[i].dot(p) >= offsets_[i] - tol) return false;
  return true;
}

bool ConvexPolygon::segmentEntersInterior(const Vec2& a, const Vec2& b, double tol) const {
  return segmentEntersInterior(a, b, tol, 0);
}

bool ConvexPolygon::segmentEntersInterior(const Vec2& a, const Vec2& b, double tol, int first_edge) const {
  if (distanceToSegment(center_, a, b) >= radius_) return false;
  // Points a + t (b - a) inside every shrunk half-plane form an open interval (t_lo, t_hi); the
  // edges are taken from first_edge on (the interval, and so the answer, is the same in any order).
  const Vec2 d = b - a;
  double t_lo = 0, t_hi = 1;
  const int n = size();
  for (int k = 0, i = first_edge; k < n; ++k, i = i + 1 == n ? 0 : i + 1) {
    const double slack = offsets_[i] - tol - normals_[i].dot(a);  // need t * rate < slack
    const double rate = normals_[i].dot(d);
    if (rate > 0) {
      t_hi = std::min(t_hi, slack / rate);
    } else if (rate < 0) {
      t_lo = std::max(t_lo, slack / rate);
    } else if (slack <= 0) {
      return false;  // parallel to this edge and outside (or on) it
    }
    if (t_lo >= t_hi) return false;
  }
  return true;
}

}  // namespace mrcr
