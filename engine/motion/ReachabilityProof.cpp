// ReachabilityProof: one shared component of home, local best-first proofs per object
// (ReachabilityProof.hpp; MODEL.md "Reachable").
#include "engine/motion/ReachabilityProof.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "engine/motion/ApproachSearch.hpp"

namespace mrcr {

namespace {

// The vertices known to lie in home's component, bucketed in square cells so that a search can
// start from those nearest its target. A uniform grid rather than an R-tree: vertices are only
// ever added, one at a time, and a query wants whole cells around a point.
class KnownComponent {
 public:
  explicit KnownComponent(const VisibilityGraph& graph)
      : graph_(graph),
        lo_(graph.freeBoxLow()),
        columns_(cellsAlong(graph.freeBoxHigh().x() - lo_.x())),
        rows_(cellsAlong(graph.freeBoxHigh().y() - lo_.y())),
        cells_(static_cast<std::size_t>(columns_) * rows_),
        known_(graph.vertexCount(), 0) {}

  bool contains(int v) const { return known_[v] != 0; }
  void add(int v) {
    if (known_[v]) return;
    known_[v] = 1;
    const Vec2& p = graph_.vertex(v).position;
    cells_[static_cast<std::size_t>(row(p.y())) * columns_ + column(p.x())].push_back(v);
  }
  // Calls f(v) for the known vertices in the cells meeting the square of half side `radius`
  // around c; false when that square already covers the whole grid.
  template <class F>
  bool forEachNear(const Vec2& c, double radius, F&& f) const {
    const int c0 = column(c.x() - radius), c1 = column(c.x() + radius);
    const int r0 = row(c.y() - radius), r1 = row(c.y() + radius);
    for (int r = r0; r <= r1; ++r)
      for (int q = c0; q <= c1; ++q)
        for (int v : cells_[static_cast<std::size_t>(r) * columns_ + q]) f(v);
    return !(c0 == 0 && r0 == 0 && c1 == columns_ - 1 && r1 == rows_ - 1);
  }

 private:
  static constexpr double kCell = 2.0;  // m: a few objects of the paper's densest rooms per cell
  static int cellsAlong(double extent) { return std::max(1, static_cast<int>(std::ceil(extent / kCell))); }
  int column(double x) const {
    return std::clamp(static_cast<int>(std::floor((x - lo_.x()) / kCell)), 0, columns_ - 1);
  }
  int row(double y) const { return std::clamp(static_cast<int>(std::floor((y - lo_.y()) / kCell)), 0, rows_ - 1); }

  const VisibilityGraph& graph_;
  Vec2 lo_;
  int columns_, rows_;
  std::vector<std::vector<int>> cells_;
  std::vector<char> known_;
};

struct ProofOpen {
  double key;  // straight-line bound from the vertex to the target's band
  int vertex;
  int parent;  // -1 for a vertex of K the search starts from; else the edge parent -> vertex is tested when popped
  bool operator>(const ProofOpen& o) const {
    return key != o.key ? key > o.key : vertex != o.vertex ? vertex > o.vertex : parent > o.parent;
  }
};

}  // namespace

ObjectSet proveReachable(const VisibilityGraph& graph, const std::vector<GraspTarget>& targets,
                         const ObjectSet& standing, const ObjectSet& candidates, int home) {
  ObjectSet proven;
  if (!graph.usable(home, standing)) return proven;
  KnownComponent known(graph);
  known.add(home);
  const Vec2& origin = graph.vertex(home).position;
  // Nearest the home first, so that K grows outwards and each search starts close to its target.
  std::vector<std::pair<double, int>> order;
  candidates.forEach([&](int o) { order.emplace_back((targets[o].rect().center() - origin).norm(), o); });
  std::sort(order.begin(), order.end());

  std::vector<std::uint32_t> stamp(graph.vertexCount(), 0);
  std::uint32_t search = 0;
  std::vector<ProofOpen> open;
  const auto push = [&](const ProofOpen& entry) {
    open.push_back(entry);
    std::push_heap(open.begin(), open.end(), std::greater<>{});
  };
  for (const auto& [distance, o] : order) {
    const GraspTarget& target = targets[o];
    ++search;
    open.clear();
    const auto seed = [&](int v) { push({target.remainingLowerBound(graph.vertex(v).position), v, -1}); };
    for (double radius = 4.0; known.forEachNear(target.rect().center(), radius, seed) && open.empty();) radius *= 2;
    for (int pops = 0; !open.empty() && pops < kProofBudget; ++pops) {
      std::pop_heap(open.begin(), open.end(), std::greater<>{});
      const ProofOpen top = open.back();
      open.pop_back();
      const int u = top.vertex;
      if (stamp[u] == search) continue;
      const Vec2& pu = graph.vertex(u).position;
      if (top.parent >= 0 && !known.contains(u) && !graph.segmentFree(graph.vertex(top.parent).position, pu, standing))
        continue;
      stamp[u] = search;
      known.add(u);
      if (target.inBand(pu) || offersGraspCandidate(graph, target, standing, u)) {
        proven.set(o);
        break;
      }
      for (const VisibilityGraph::Edge& e : graph.edgesFrom(u))
        if (stamp[e.to] != search && graph.usable(e.to, standing))
          push({target.remainingLowerBound(graph.vertex(e.to).position), e.to, u});
    }
  }
  return proven;
}

}  // namespace mrcr
