// ObstacleMap: present objects, static obstacles and the box, for ORCA and the exact step check.
#include "engine/execution/ObstacleMap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mrcr {
namespace bgi = boost::geometry::index;

ObstacleMap::ObstacleMap(const Instance& instance)
    : radius_(instance.robot.radius),
      box_lo_(instance.robot.radius, instance.robot.radius),
      box_hi_(instance.width - instance.robot.radius, instance.height - instance.robot.radius),
      objects_(instance.size()) {
  std::vector<Object> all = instance.objects;
  all.insert(all.end(), instance.obstacles.begin(), instance.obstacles.end());
  std::vector<Entry> entries;
  for (int i = 0; i < static_cast<int>(all.size()); ++i) {
    rects_.emplace_back(all[i]);
    corners_.push_back(all[i].corners());
    Vec2 lo = corners_[i][0], hi = corners_[i][0];
    for (const Vec2& c : corners_[i]) {
      lo = lo.cwiseMin(c);
      hi = hi.cwiseMax(c);
    }
    bounds_.emplace_back(Point(lo.x(), lo.y()), Point(hi.x(), hi.y()));
    entries.emplace_back(bounds_[i], i);
  }
  present_.assign(all.size(), true);
  tree_ = decltype(tree_)(entries.begin(), entries.end());  // packing construction: deterministic
}

void ObstacleMap::remove(int o) {
  if (!present_[o]) return;
  present_[o] = false;
  tree_.remove(Entry(bounds_[o], o));
}

void ObstacleMap::query(const Vec2& lo, const Vec2& hi, std::vector<int>& out) const {
  out.clear();
  const Box window(Point(lo.x(), lo.y()), Point(hi.x(), hi.y()));
  for (auto it = tree_.qbegin(bgi::intersects(window)); it != tree_.qend(); ++it) out.push_back(it->second);
  std::sort(out.begin(), out.end());  // independent of the tree's internal order
}

double ObstacleMap::boxFraction(const Vec2& a, const Vec2& b) const {
  // The box is convex: the move stays inside up to the first wall it reaches.
  double s = 1;
  const Vec2 d = b - a;
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] < 0 && a[axis] + d[axis] < box_lo_[axis])
      s = std::min(s, std::max(0.0, (box_lo_[axis] - a[axis]) / d[axis]));
    if (d[axis] > 0 && a[axis] + d[axis] > box_hi_[axis])
      s = std::min(s, std::max(0.0, (box_hi_[axis] - a[axis]) / d[axis]));
  }
  return s;
}

double ObstacleMap::safeFraction(const Vec2& a, const Vec2& b, int own, double own_clearance) const {
  double s = boxFraction(a, b);
  const Vec2 d = b - a;
  if (d.squaredNorm() == 0 || s == 0) return s;
  const double reach = radius_ + 1.0;
  thread_local std::vector<int> near;
  query(a.cwiseMin(b) - Vec2(reach, reach), a.cwiseMax(b) + Vec2(reach, reach), near);
  for (int o : near) {
    const double clearance = o == own ? own_clearance : radius_ + kExactMargin;
    double t0 = 0, t1 = 0;
    if (!rects_[o].lineInterval(a, d, clearance, t0, t1) || t1 <= 0 || t0 >= s) continue;
    if (t0 >= 0) {
      s = t0;  // stop where the clearance reaches its bound
      continue;
    }
    // Starts (by rounding) just inside the bound: allowed only while the clearance a tenth of
    // the margin lower is kept.
    const double looser = clearance - 0.9 * kExactMargin;
    if (!rects_[o].lineInterval(a, d, looser, t0, t1) || t1 <= 0) continue;
    s = t0 >= 0 ? std::min(s, t0) : 0;
  }
  return std::max(s, 0.0);
}

bool ObstacleMap::segmentClear(const Vec2& a, const Vec2& b, double clearance, int own, double own_clearance) const {
  const double reach = clearance + 1.0;
  thread_local std::vector<int> near;
  query(a.cwiseMin(b) - Vec2(reach, reach), a.cwiseMax(b) + Vec2(reach, reach), near);
  const Vec2 d = b - a;
  for (int o : near) {
    const double c = o == own ? std::min(clearance, own_clearance) : clearance;
    if (d.squaredNorm() == 0) {
      if (rects_[o].distanceTo(a) < c) return false;
      continue;
    }
    double t0 = 0, t1 = 0;
    if (rects_[o].lineInterval(a, d, c, t0, t1) && t0 < 1 && t1 > 0) return false;
  }
  return true;
}

void ObstacleMap::blockers(const Vec2& a, const Vec2& b, double clearance, std::vector<int>& out) const {
  const double reach = clearance + 1.0;
  std::vector<int> near;
  query(a.cwiseMin(b) - Vec2(reach, reach), a.cwiseMax(b) + Vec2(reach, reach), near);
  out.clear();
  const Vec2 d = b - a;
  for (int o : near) {
    if (o >= objects_) continue;
    double t0 = 0, t1 = 0;
    const bool hit = d.squaredNorm() == 0 ? rects_[o].distanceTo(a) < clearance
                                          : rects_[o].lineInterval(a, d, clearance, t0, t1) && t0 < 1 && t1 > 0;
    if (hit) out.push_back(o);
  }
}

void ObstacleMap::edgesNear(const Vec2& p, double range, double radius, int own, double own_radius,
                            std::vector<ObstacleEdge>& out) const {
  out.clear();
  thread_local std::vector<int> near;
  query(p - Vec2(range, range), p + Vec2(range, range), near);
  thread_local std::vector<std::pair<double, std::size_t>> order;
  order.clear();
  thread_local std::vector<ObstacleEdge> found;
  found.clear();
  for (int o : near) {
    const auto& c = corners_[o];
    for (int e = 0; e < 4; ++e) {
      const Vec2& a = c[e];
      const Vec2& b = c[(e + 1) % 4];
      const Vec2 ab = b - a;
      if (det(ab, p - a) >= 0) continue;  // p on the inner side: the edge cannot be seen
      const double s = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      const double dist = (a + s * ab - p).norm();
      if (dist >= range) continue;
      ObstacleEdge edge;
      edge.point = a;
      edge.next_point = b;
      edge.direction = ab.normalized();
      edge.prev_direction = (a - c[(e + 3) % 4]).normalized();
      edge.next_direction = (c[(e + 2) % 4] - b).normalized();
      edge.radius = o == own ? own_radius : radius;
      order.emplace_back(dist, found.size());
      found.push_back(edge);
    }
  }
  std::stable_sort(order.begin(), order.end(), [](auto& x, auto& y) { return x.first < y.first; });
  for (const auto& [dist, i] : order) out.push_back(found[i]);
}

void ObstacleMap::addBoxLines(const Vec2& p, double dt, double reach, std::vector<OrcaLine>& lines) const {
  // The new centre p + u dt stays in the box: u.x >= (lo.x - p.x) / dt, and so on. Added only for
  // walls a robot could reach within `reach`.
  if (p.x() - box_lo_.x() < reach) lines.push_back({Vec2((box_lo_.x() - p.x()) / dt, 0), Vec2(0, -1)});
  if (box_hi_.x() - p.x() < reach) lines.push_back({Vec2((box_hi_.x() - p.x()) / dt, 0), Vec2(0, 1)});
  if (p.y() - box_lo_.y() < reach) lines.push_back({Vec2(0, (box_lo_.y() - p.y()) / dt), Vec2(1, 0)});
  if (box_hi_.y() - p.y() < reach) lines.push_back({Vec2(0, (box_hi_.y() - p.y()) / dt), Vec2(-1, 0)});
}

}  // namespace mrcr
