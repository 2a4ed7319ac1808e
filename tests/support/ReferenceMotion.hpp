// ReferenceMotion: an independent implementation of reachability and d(o, S) (MODEL.md
// "Reachable"), for checking the motion oracle: it shares no code with engine/geometry or
// engine/motion, and is built differently wherever that is cheap:
//  - obstacles are Boost.Geometry buffers of the rectangles (join_round with many points per
//    circle, radius r / cos(pi / N) so every chord stays >= r from the rectangle), not the
//    oracle's hand-made circumscribed polygons;
//  - segment tests are Boost.Geometry's intersects() against the obstacles shrunk by a relative
//    1e-9 (so sliding along an edge or touching a vertex is free), not the oracle's clipping;
//  - the goal is a dense polyline (points every `spacing` metres) along the curve at distance
//    r + g from the rectangle, cut by Boost.Geometry's difference() with every present obstacle
//    and clipped to the free box; its free pieces' points (their ends exactly on obstacle
//    boundaries, so narrow free windows are found) are the goal points. Not the oracle's
//    closest points, edge rays and analytic crossings;
//  - one plain Dijkstra from home over the whole visibility graph of S per set, then for each
//    target the best "last bend": min over settled vertices u that see a goal point x of
//    dist(u) + |u x|.
// Slow (a few ten milliseconds per set) and only for tests.
#pragma once
#include <algorithm>
// Boost.Geometry's round joins (buffer_join_round.hpp) read the corner point `ip` that the buffer
// code assigns only on the path that uses it; inlined at -O2, GCC 12 cannot follow that and
// reports ip as maybe uninitialized, a false positive of the kind GCC's meta-bug 24639 tracks.
// The pragma covers the Boost headers' lines (so this must be the unit's first Boost.Geometry
// include; the tests that use this header include no other).
// Clang has no such warning and would reject the unknown group under -Werror (the fuzz build).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/box.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/geometries/segment.hpp>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>
#include <vector>

#include "engine/model/Instance.hpp"
#include "engine/model/ObjectSet.hpp"

namespace mrcr::test {

class ReferenceMotion {
 public:
  using Point = boost::geometry::model::d2::point_xy<double>;
  using Polygon = boost::geometry::model::polygon<Point>;  // clockwise, closed
  using Box = boost::geometry::model::box<Point>;
  using Segment = boost::geometry::model::segment<Point>;
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();

  explicit ReferenceMotion(const Instance& in, int points_per_circle = 64, double spacing = 0.01)
      : in_(in), r_(in.robot.radius) {
    namespace bg = boost::geometry;
    const double inflated = r_ / std::cos(std::numbers::pi / points_per_circle);
    for (const Object& o : in.objects) {
      Polygon rect = rectangle(o);
      bg::model::multi_polygon<Polygon> grown;
      bg::buffer(rect, grown, bg::strategy::buffer::distance_symmetric<double>(inflated),
                 bg::strategy::buffer::side_straight(), bg::strategy::buffer::join_round(points_per_circle),
                 bg::strategy::buffer::end_flat(), bg::strategy::buffer::point_circle(points_per_circle));
      Obstacle ob;
      ob.rect = rect;
      ob.grown = grown.front();
      ob.ring.assign(ob.grown.outer().begin(), ob.grown.outer().end() - 1);  // drop the closing point
      ob.shrunk = ob.grown;
      for (Point& p : ob.shrunk.outer()) {
        p.x(o.center.x() + (p.x() - o.center.x()) * (1 - 1e-9));
        p.y(o.center.y() + (p.y() - o.center.y()) * (1 - 1e-9));
      }
      bg::envelope(ob.grown, ob.bounds);
      ob.curve = Obstacle::Curve{o, r_ + in.robot.reach - 1e-6};
      const int k = static_cast<int>(std::ceil(ob.curve.perimeter() / spacing));
      for (int i = 0; i <= k; ++i) ob.goal.push_back(curvePoint(ob.curve, ob.curve.perimeter() * i / k));
      bg::envelope(ob.goal, ob.goal_bounds);
      obstacles_.push_back(std::move(ob));
    }
    switch (in.exits[0].side) {
      case Side::South: home_ = Point(in.exits[0].offset, r_); break;
      case Side::North: home_ = Point(in.exits[0].offset, in.height - r_); break;
      case Side::West: home_ = Point(r_, in.exits[0].offset); break;
      case Side::East: home_ = Point(in.width - r_, in.exits[0].offset); break;
    }
  }

  // The smallest distance between any obstacle's boundary and its rectangle (must be >= r).
  double minimumClearance() const {
    double least = kInfinity;
    for (const Obstacle& ob : obstacles_)
      for (std::size_t i = 0; i < ob.ring.size(); ++i)
        least =
            std::min(least, boost::geometry::distance(Segment(ob.ring[i], ob.ring[(i + 1) % ob.ring.size()]), ob.rect));
    return least;
  }

  // d(o, S) for every o in S (every object of S is an obstacle); kInfinity when unreachable,
  // and for objects not in S. `paths`, when given, receives each shortest path (home first).
  std::vector<double> distances(const ObjectSet& present, std::vector<std::vector<Vec2>>* paths = nullptr) const {
    std::vector<double> result(in_.objects.size(), kInfinity);
    if (paths) paths->assign(in_.objects.size(), {});
    std::vector<int> ids;
    present.forEach([&](int j) { ids.push_back(j); });
    if (!pointFree(home_, ids)) return result;
    // Vertices: home, then every obstacle corner that is free.
    std::vector<Point> vertex{home_};
    std::vector<int> owner{-1}, prev{-1}, next{-1};
    for (int j : ids) {
      const std::vector<Point>& ring = obstacles_[j].ring;
      const int k = static_cast<int>(ring.size()), first = static_cast<int>(vertex.size());
      for (int i = 0; i < k; ++i) {
        vertex.push_back(ring[i]);
        owner.push_back(j);
        prev.push_back(first + (i + k - 1) % k);
        next.push_back(first + (i + 1) % k);
      }
    }
    const int count = static_cast<int>(vertex.size());
    std::vector<char> usable(count);
    for (int v = 0; v < count; ++v) usable[v] = pointFree(vertex[v], ids);
    // Only lines that support a polygon at a corner can carry a shortest path through it.
    const auto supports = [&](int v, const Point& towards) {
      if (owner[v] < 0) return true;
      const double dx = towards.x() - vertex[v].x(), dy = towards.y() - vertex[v].y();
      const auto side = [&](int w) {
        return dx * (vertex[w].y() - vertex[v].y()) - dy * (vertex[w].x() - vertex[v].x());
      };
      const double a = side(prev[v]), b = side(next[v]), eps = 1e-12 * std::hypot(dx, dy);
      return !((a > eps && b < -eps) || (a < -eps && b > eps));
    };
    // Dijkstra from home; edges are tested as they are relaxed.
    std::vector<double> dist(count, kInfinity);
    std::vector<int> parent(count, -1);
    std::vector<char> done(count, 0);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    dist[0] = 0;
    open.push({0.0, 0});
    std::vector<int> settled;
    while (!open.empty()) {
      const auto [d, u] = open.top();
      open.pop();
      if (done[u]) continue;
      done[u] = 1;
      settled.push_back(u);
      for (int w = 1; w < count; ++w) {
        if (done[w] || !usable[w]) continue;
        const double length = std::hypot(vertex[w].x() - vertex[u].x(), vertex[w].y() - vertex[u].y());
        if (d + length >= dist[w]) continue;
        if (owner[w] == owner[u] && w != prev[u] && w != next[u]) continue;  // through its own polygon
        if (!supports(u, vertex[w]) || !supports(w, vertex[u])) continue;
        if (!segmentFree(vertex[u], vertex[w], ids)) continue;
        dist[w] = d + length;
        parent[w] = u;
        open.push({dist[w], w});
      }
    }
    // The best last bend for each target's goal points.
    for (int o : ids) {
      double best = kInfinity;
      int last = -1;
      Point goal;
      std::vector<std::pair<double, int>> candidates;
      for (const Point& x : goalPoints(obstacles_[o], ids)) {
        candidates.clear();
        for (int u : settled) {
          const double l = dist[u] + std::hypot(x.x() - vertex[u].x(), x.y() - vertex[u].y());
          if (l < best) candidates.emplace_back(l, u);
        }
        std::sort(candidates.begin(), candidates.end());
        for (const auto& [l, u] : candidates)
          if (segmentFree(vertex[u], x, ids)) {
            best = l;
            last = u;
            goal = x;
            break;
          }
      }
      result[o] = best;
      if (paths && last >= 0) {
        std::vector<Vec2>& path = (*paths)[o];
        path.emplace_back(goal.x(), goal.y());
        for (int v = last; v >= 0; v = parent[v]) path.emplace_back(vertex[v].x(), vertex[v].y());
        std::reverse(path.begin(), path.end());
      }
    }
    return result;
  }

 private:
  struct Obstacle {
    Polygon rect, grown, shrunk;
    std::vector<Point> ring;  // grown's vertices, without the closing repeat
    Box bounds;
    struct Curve {
      Object object;
      double d;  // the distance of the curve from the rectangle
      double perimeter() const { return 2 * (object.length + object.width) + 2 * std::numbers::pi * d; }
    } curve;
    boost::geometry::model::linestring<Point> goal;  // the closed curve as a dense polyline
    Box goal_bounds;
  };

  // The point at arc length s of the curve at distance d around the rectangle, starting at the
  // left end of the bottom side and going counter-clockwise: side, corner arc, side, ...
  static Point curvePoint(const Obstacle::Curve& curve, double s) {
    const Object& o = curve.object;
    const double c = std::cos(o.yaw), sn = std::sin(o.yaw), a = o.length / 2, b = o.width / 2, d = curve.d;
    const double side[4] = {o.length, o.width, o.length, o.width};
    const double start_x[4] = {-a, a, a, -a}, start_y[4] = {-b, -b, b, b};  // the corner each side starts at
    const double dir_x[4] = {1, 0, -1, 0}, dir_y[4] = {0, 1, 0, -1};
    const double quarter = std::numbers::pi / 2 * d;
    double x = 0, y = 0;
    for (int q = 0; q < 4; ++q) {
      // The side q, pushed out by d along its outward normal (dir rotated clockwise).
      if (s <= side[q]) {
        x = start_x[q] + dir_x[q] * s + dir_y[q] * d;
        y = start_y[q] + dir_y[q] * s - dir_x[q] * d;
        break;
      }
      s -= side[q];
      if (s <= quarter || q == 3) {
        // The arc around the corner at the side's end, from the side's normal to the next one's.
        // (The last arc also takes what rounding leaves over at the end of the curve.)
        const double t = -std::numbers::pi / 2 + q * std::numbers::pi / 2 + std::min(s, quarter) / d;
        x = start_x[q] + dir_x[q] * side[q] + d * std::cos(t);
        y = start_y[q] + dir_y[q] * side[q] + d * std::sin(t);
        break;
      }
      s -= quarter;
    }
    return Point(o.center.x() + c * x - sn * y, o.center.y() + sn * x + c * y);
  }

  // The free goal points of a target in the set `ids`: the points of the pieces of its goal
  // polyline outside every present obstacle and inside the free box.
  std::vector<Point> goalPoints(const Obstacle& ob, const std::vector<int>& ids) const {
    namespace bg = boost::geometry;
    using Lines = bg::model::multi_linestring<bg::model::linestring<Point>>;
    Lines free;
    free.push_back(ob.goal);
    for (int j : ids) {
      if (&obstacles_[j] == &ob || !bg::intersects(ob.goal_bounds, obstacles_[j].bounds)) continue;
      Lines cut;
      bg::difference(free, obstacles_[j].grown, cut);
      free = std::move(cut);
    }
    const Box box(Point(r_, r_), Point(in_.width - r_, in_.height - r_));
    Lines inside;
    bg::intersection(free, box, inside);
    std::vector<Point> points;
    for (const auto& line : inside)
      for (const Point& p : line)
        if (pointFree(p, ids)) points.push_back(p);
    return points;
  }

  static Polygon rectangle(const Object& o) {
    const double c = std::cos(o.yaw), s = std::sin(o.yaw), a = o.length / 2, b = o.width / 2;
    Polygon p;
    // Clockwise: (-a, -b), (-a, b), (a, b), (a, -b) in the object's frame.
    for (const auto& [x, y] : {std::pair{-a, -b}, {-a, b}, {a, b}, {a, -b}, {-a, -b}})
      boost::geometry::append(p.outer(), Point(o.center.x() + c * x - s * y, o.center.y() + s * x + c * y));
    return p;
  }

  bool pointFree(const Point& p, const std::vector<int>& ids) const {
    if (p.x() < r_ || p.x() > in_.width - r_ || p.y() < r_ || p.y() > in_.height - r_) return false;
    for (int j : ids)
      if (boost::geometry::covered_by(p, obstacles_[j].bounds) && boost::geometry::within(p, obstacles_[j].shrunk))
        return false;
    return true;
  }

  bool segmentFree(const Point& a, const Point& b, const std::vector<int>& ids) const {
    namespace bg = boost::geometry;
    const Box box(Point(std::min(a.x(), b.x()), std::min(a.y(), b.y())),
                  Point(std::max(a.x(), b.x()), std::max(a.y(), b.y())));
    const Segment segment(a, b);
    for (int j : ids)
      if (bg::intersects(box, obstacles_[j].bounds) && bg::intersects(segment, obstacles_[j].shrunk)) return false;
    return true;
  }

  const Instance& in_;
  double r_;
  Point home_;
  std::vector<Obstacle> obstacles_;
};

}  // namespace mrcr::test
