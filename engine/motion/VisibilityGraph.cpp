// VisibilityGraph: static vertices, masks and lazily built bitangent edges (paper Sec. V).
#include "engine/motion/VisibilityGraph.hpp"

#include "engine/geometry/Inflation.hpp"

namespace mrcr {

namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

VisibilityGraph::VisibilityGraph(const Instance& instance, double inflation_radius, int arc_segments)
    : box_lo_(instance.robot.radius, instance.robot.radius),
      box_hi_(instance.width - instance.robot.radius, instance.height - instance.robot.radius) {
  for (const Object& object : instance.objects)
    polygons_.emplace_back(inflatedRectangle(object, inflation_radius, arc_segments));
  for (int o = 0; o < objectCount(); ++o) {
    const int first = vertexCount(), k = polygons_[o].size();
    for (int i = 0; i < k; ++i) {
      Vertex v;
      v.position = polygons_[o].vertices()[i];
      v.owner = o;
      v.prev = first + (i + k - 1) % k;
      v.next = first + (i + 1) % k;
      vertices_.push_back(v);
    }
  }
  Vertex home;
  home.position = instance.home();
  vertices_.push_back(home);
  for (Vertex& v : vertices_) {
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

ObjectSet VisibilityGraph::coveringObjects(const Vec2& p) const {
  ObjectSet covering;
  for (int j = 0; j < objectCount(); ++j)
    if (polygons_[j].containsStrictly(p, kTolerance)) covering.set(j);
  return covering;
}

bool VisibilityGraph::pointFree(const Vec2& p, const ObjectSet& present) const {
  if (!inFreeBox(p)) return false;
  bool free = true;
  present.forEach([&](int j) { free = free && !polygons_[j].containsStrictly(p, kTolerance); });
  return free;
}

bool VisibilityGraph::segmentFree(const Vec2& a, const Vec2& b, const ObjectSet& present,
                                  double tolerance) const {
  bool free = true;
  present.forEach([&](int j) { free = free && !polygons_[j].segmentEntersInterior(a, b, tolerance); });
  return free;
}

bool VisibilityGraph::tangentAt(int v, const Vec2& p) const {
  const Vertex& x = vertices_[v];
  if (x.owner < 0) return true;
  const Vec2 d = p - x.position;
  const Vec2 to_prev = vertices_[x.prev].position - x.position;
  const Vec2 to_next = vertices_[x.next].position - x.position;
  // Relative tolerance so that a segment running along an edge counts as tangent.
  const double eps = 1e-12 * d.norm() * std::max(to_prev.norm(), to_next.norm());
  const double side_prev = cross(d, to_prev), side_next = cross(d, to_next);
  return !((side_prev > eps && side_next < -eps) || (side_prev < -eps && side_next > eps));
}

ObjectSet VisibilityGraph::blockersOf(const Vec2& a, const Vec2& b) const {
  ObjectSet blockers;
  for (int j = 0; j < objectCount(); ++j)
    if (polygons_[j].segmentEntersInterior(a, b, kTolerance)) blockers.set(j);
  return blockers;
}

std::vector<VisibilityGraph::Edge> VisibilityGraph::buildEdges(int v) const {
  const Vertex& from = vertices_[v];
  std::vector<Edge> edges;
  if (!from.in_free_box) return edges;
  for (int w = 0; w < homeVertex(); ++w) {
    const Vertex& to = vertices_[w];
    if (w == v || !to.in_free_box) continue;
    // Two vertices of one polygon see each other only along an edge of it.
    if (to.owner == from.owner && w != from.prev && w != from.next) continue;
    if (!tangentAt(v, to.position) || !tangentAt(w, from.position)) continue;
    const ObjectSet blockers = blockersOf(from.position, to.position);
    if (blockers.test(to.owner) || (from.owner >= 0 && blockers.test(from.owner))) continue;
    edges.push_back({w, (to.position - from.position).norm(), blockers});
  }
  return edges;
}

const std::vector<VisibilityGraph::Edge>& VisibilityGraph::edgesFrom(int v) const {
  const std::vector<Edge>* edges = edges_[v].load(std::memory_order_acquire);
  if (edges) return *edges;
  auto built = std::make_unique<const std::vector<Edge>>(buildEdges(v));
  const std::vector<Edge>* expected = nullptr;
  if (edges_[v].compare_exchange_strong(expected, built.get(), std::memory_order_acq_rel))
    return *built.release();
  return *expected;
}

}  // namespace mrcr
