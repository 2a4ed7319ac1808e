// VisibilityGraph: static vertices, covering lists and lazily built bitangent edges whose
// freedom is tested lazily through the PolygonIndex (paper Sec. V).
#include "engine/motion/VisibilityGraph.hpp"

#include <algorithm>
#include <cmath>

#include "engine/geometry/Inflation.hpp"

namespace mrcr {

namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// tangentAt for d = p - x.position with |d| = norm given (the same arithmetic, so the same answer).
bool tangentFor(const VisibilityGraph::Vertex& x, const Vec2& d, double norm) {
  if (x.owner < 0) return true;
  // Relative tolerance so that a segment running along an edge counts as tangent.
  const double eps = 1e-12 * norm * x.edge_scale;
  const double side_prev = cross(d, x.to_prev), side_next = cross(d, x.to_next);
  return !((side_prev > eps && side_next < -eps) || (side_prev < -eps && side_next > eps));
}

}  // namespace

VisibilityGraph::VisibilityGraph(const Instance& instance, double inflation_radius, int arc_segments, bool exhaustive)
    : box_lo_(instance.robot.radius, instance.robot.radius),
      box_hi_(instance.width - instance.robot.radius, instance.height - instance.robot.radius),
      object_count_(instance.size()) {
  for (const Object& object : instance.objects)
    polygons_.emplace_back(inflatedRectangle(object, inflation_radius, arc_segments));
  for (const Object& obstacle : instance.obstacles)
    polygons_.emplace_back(inflatedRectangle(obstacle, inflation_radius, arc_segments));
  index_ = std::make_unique<PolygonIndex>(polygons_, exhaustive);
  for (const ConvexPolygon& polygon : polygons_)
    circles_.push_back({polygon.boundingCenter(), polygon.boundingRadius()});
  for (int o = 0; o < polygonCount(); ++o) {
    const int first = vertexCount(), k = polygons_[o].size();
    first_vertex_.push_back(first);
    for (int i = 0; i < k; ++i) {
      Vertex v;
      v.position = polygons_[o].vertices()[i];
      v.owner = o;
      v.prev = first + (i + k - 1) % k;
      v.next = first + (i + 1) % k;
      vertices_.push_back(v);
    }
  }
  first_home_ = vertexCount();
  for (int e = 0; e < instance.exitCount(); ++e) {
    Vertex home;
    home.position = instance.home(e);
    vertices_.push_back(home);
  }
  for (Vertex& v : vertices_) {
    if (v.owner >= 0) {
      v.to_prev = vertices_[v.prev].position - v.position;
      v.to_next = vertices_[v.next].position - v.position;
      v.edge_scale = std::max(v.to_prev.norm(), v.to_next.norm());
      v.unit_prev = v.to_prev.normalized();
      v.unit_next = v.to_next.normalized();
      v.edge_ratio = v.edge_scale / std::min(v.to_prev.norm(), v.to_next.norm());
    }
    v.in_free_box = inFreeBox(v.position);
    v.covered_by = coveringObjects(v.position);
  }
  edges_ = std::make_unique<std::atomic<const std::vector<Edge>*>[]>(vertices_.size());
  for (std::size_t v = 0; v < vertices_.size(); ++v) edges_[v].store(nullptr, std::memory_order_relaxed);
}

VisibilityGraph::~VisibilityGraph() {
  for (std::size_t v = 0; v < vertices_.size(); ++v) delete edges_[v].load(std::memory_order_relaxed);
}

bool VisibilityGraph::inFreeBox(const Vec2& p) const {
  // Exact comparisons: the validator allows the centre on the box edge but not beyond it.
  return p.x() >= box_lo_.x() && p.x() <= box_hi_.x() && p.y() >= box_lo_.y() && p.y() <= box_hi_.y();
}

std::vector<int> VisibilityGraph::coveringObjects(const Vec2& p, double tolerance) const {
  std::vector<int> near;
  index_->nearPoint(p, near);
  std::vector<int> covering;
  for (int j : near)
    if (polygons_[j].containsStrictly(p, tolerance)) covering.push_back(j);
  std::sort(covering.begin(), covering.end());
  return covering;
}

bool VisibilityGraph::pointFree(const Vec2& p, const ObjectSet& present) const {
  if (!inFreeBox(p)) return false;
  thread_local std::vector<int> near;
  index_->nearPoint(p, near);
  for (int j : near)
    if (present.test(j) && polygons_[j].containsStrictly(p, kTolerance)) return false;
  return true;
}

bool VisibilityGraph::segmentFree(const Vec2& a, const Vec2& b, const ObjectSet& present, double tolerance) const {
  return !index_->anyNearSegment(
      a, b, [&](int j) { return present.test(j) && polygons_[j].segmentEntersInterior(a, b, tolerance); });
}

void VisibilityGraph::polygonsNear(const Vec2& lo, const Vec2& hi, std::vector<int>& out) const {
  index_->nearBox(lo, hi, out);
  std::sort(out.begin(), out.end());
}

bool VisibilityGraph::tangentAt(int v, const Vec2& p) const {
  const Vertex& x = vertices_[v];
  if (x.owner < 0) return true;
  const Vec2 d = p - x.position;
  return tangentFor(x, d, d.norm());
}

// The line from v to any point of the disc separates v's neighbours (it runs into the interior
// angle of v's polygon, or its opposite) by more than `margin`, so tangentAt(v, .) fails for every
// point of the disc, and both lines along v's edges pass the disc by more than the margin. The
// margin (1 mm, plus a share for long lines and very unequal edges) is far wider than tangentAt's
// relative tolerance and the rounding of points computed on the disc. As buildEdges' polygon skip
// (the disc: a polygon's bounding circle) it leaves ~7% of the polygons to test, where every
// vertex was tested before.
bool VisibilityGraph::cannotBeTangentToDisc(int v, const Vec2& center, double radius) const {
  const Vertex& x = vertices_[v];
  if (x.owner < 0) return false;
  constexpr double margin = 1e-3;
  const Vec2 c = center - x.position;
  // |c|_1 >= |c|: a wider margin still (no square root; buildEdges makes this test n times per vertex).
  const double reach = radius + (margin + 1e-11 * (std::abs(c.x()) + std::abs(c.y()) + radius) * x.edge_ratio);
  const double left_of_next = cross(x.unit_next, c), left_of_prev = cross(x.unit_prev, c);
  return (left_of_next > reach && -left_of_prev > reach) || (-left_of_next > reach && left_of_prev > reach);
}

std::vector<VisibilityGraph::Edge> VisibilityGraph::buildEdges(int v) const {
  const Vertex& from = vertices_[v];
  std::vector<Edge> edges;
  if (!from.in_free_box) return edges;
  // A static obstacle that cuts an edge drops it: obstacles stand in every present set (MODEL.md
  // "Static obstacles"), so such an edge is never free, the lazy test of every search would
  // reject it, and dropping it here spares those searches the push (a wall segment 30 m long
  // hides thousands of edges). Every edge from v runs in a direction tangent at v, so an obstacle
  // whose bounding circle lies in v's interior angle or its opposite (cannotBeTangentToDisc, by a
  // margin far above tangentFor's tolerance) meets none of them; the others are tried per edge,
  // after a box test that only rejects a segment more than a micrometre clear of the circle (so
  // segmentEntersInterior's circle test would reject it too).
  std::vector<int> obstacles;
  for (int j = object_count_; j < polygonCount(); ++j)
    if (!cannotBeTangentToDisc(v, circles_[j].center, circles_[j].radius)) obstacles.push_back(j);
  const auto obstacleCuts = [&](const Vec2& a, const Vec2& b) {
    const Vec2 lo = a.cwiseMin(b), hi = a.cwiseMax(b);
    for (int j : obstacles) {
      const Circle& circle = circles_[j];
      const double r = circle.radius + 1e-6;
      if (circle.center.x() + r < lo.x() || circle.center.x() - r > hi.x() || circle.center.y() + r < lo.y() ||
          circle.center.y() - r > hi.y())
        continue;
      if (polygons_[j].segmentEntersInterior(a, b, kTolerance)) return true;
    }
    return false;
  };
  // Polygon by polygon, vertices in order: the edges come in increasing `to`, as when every
  // vertex was visited. Whole polygons are skipped first on their bounding circles (kept apart
  // from the polygons, so this loop over all of them stays in cache).
  for (int j = 0; j < polygonCount(); ++j) {
    if (j != from.owner && cannotBeTangentToDisc(v, circles_[j].center, circles_[j].radius)) continue;
    const int end = first_vertex_[j] + polygons_[j].size();
    for (int w = first_vertex_[j]; w < end; ++w) {
      const Vertex& to = vertices_[w];
      if (w == v || !to.in_free_box) continue;
      // Two vertices of one polygon see each other only along an edge of it.
      if (to.owner == from.owner && w != from.prev && w != from.next) continue;
      const Vec2 out = to.position - from.position, back = from.position - to.position;
      // First with 2 |out|_1 >= |out| in place of the length: a wider tolerance, so a pair it
      // rejects tangentFor rejects too, and most pairs go without a square root.
      const double wide = 2 * (std::abs(out.x()) + std::abs(out.y()));
      if (!tangentFor(from, out, wide) || !tangentFor(to, back, wide)) continue;
      const double length = out.norm();
      if (!tangentFor(from, out, length) || !tangentFor(to, back, back.norm())) continue;
      // Each end's own polygon from the edges at that end (ConvexPolygon.hpp): a bitangent
      // segment is told free of it at its first or second edge.
      const int k = polygons_[j].size();
      if (polygons_[j].segmentEntersInterior(from.position, to.position, kTolerance,
                                             (w - first_vertex_[j] + k - 1) % k))
        continue;
      if (from.owner >= 0) {
        const int kf = polygons_[from.owner].size();
        if (polygons_[from.owner].segmentEntersInterior(from.position, to.position, kTolerance,
                                                        (v - first_vertex_[from.owner] + kf - 1) % kf))
          continue;
      }
      if (obstacleCuts(from.position, to.position)) continue;
      edges.push_back({w, length});
    }
  }
  return edges;
}

const std::vector<VisibilityGraph::Edge>& VisibilityGraph::edgesFrom(int v) const {
  const std::vector<Edge>* edges = edges_[v].load(std::memory_order_acquire);
  if (edges) return *edges;
  auto built = std::make_unique<const std::vector<Edge>>(buildEdges(v));
  const std::vector<Edge>* expected = nullptr;
  if (edges_[v].compare_exchange_strong(expected, built.get(), std::memory_order_acq_rel)) return *built.release();
  return *expected;
}

}  // namespace mrcr
