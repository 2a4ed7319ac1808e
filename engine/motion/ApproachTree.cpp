// ApproachTree: one lazy Dijkstra from a home, then per object the A*'s candidate tests over the
// vertices ordered by a cell bound (ApproachTree.hpp; paper Sec. V; MODEL.md "Reachable").
// The Dijkstra is written by hand for the reasons ApproachSearch.cpp gives (implicit graph, edges
// tested lazily when popped).
#include "engine/motion/ApproachTree.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/motion/GraspCandidates.hpp"

namespace mrcr {

namespace {

constexpr double kUnreached = std::numeric_limits<double>::infinity();

// The head of one settled vertex's remaining edges (sorted by length): the heap holds one per
// settled vertex, not one per edge pushed (millions at n = 1000, most of them to vertices
// settled by the time they are popped).
struct TreeHead {
  double dist;  // D(from) + length of its next edge, computed as the per-edge heap computed it
  int from;
  int next;  // index of that edge in `from`'s sorted list
  bool operator>(const TreeHead& o) const { return dist > o.dist; }
};

int cellIndex(double x, double lo, int count, double side) {
  return std::clamp(static_cast<int>(std::floor((x - lo) / side)), 0, count - 1);
}

// Distance from p to the box [lo, hi] (0 inside).
double boxDistance(const Vec2& p, const Vec2& lo, const Vec2& hi) {
  const Vec2 outside = (lo - p).cwiseMax(p - hi).cwiseMax(Vec2(0, 0));
  return outside.norm();
}

}  // namespace

ApproachTree::ApproachTree(const VisibilityGraph& graph, const ObjectSet& standing, int home)
    : graph_(graph), standing_(standing), distance_(graph.vertexCount(), kUnreached) {
  home_usable_ = graph.usable(home, standing);
  if (!home_usable_) return;
  // The lazy Dijkstra: as searchApproach without a target (no key bound, no stop), so each
  // vertex is settled by the shortest of its entries whose edge is free, as there. Entries are
  // produced in increasing length per settled vertex (its edges sorted once, those to vertices
  // already settled or unusable dropped), so the heap pops them in the same order of distance as
  // a heap of all of them would; ties between entries do not change any vertex's distance (the
  // least over its free entries), which is all the tree keeps.
  // closed: settled, or unusable in `standing` (never settled); one byte per vertex, where
  // usable() reads the vertex record (cache misses for every one of millions of edges).
  std::vector<char> closed(graph.vertexCount(), 0);
  for (int v = 0; v < graph.vertexCount(); ++v) closed[v] = !graph.usable(v, standing);
  std::vector<int> order;                              // settled vertices, nearest first
  std::vector<int> first(graph.vertexCount() + 1, 0);  // vertex u's sorted edges: [first[u], end[u])
  std::vector<int> end(graph.vertexCount(), 0);
  std::vector<VisibilityGraph::Edge> sorted;
  std::vector<TreeHead> open;
  // The next entry of u from index i on whose target is still open, if any.
  const auto pushNext = [&](int u, int i) {
    while (i < end[u] && closed[sorted[i].to]) ++i;
    if (i == end[u]) return;
    open.push_back({distance_[u] + sorted[i].length, u, i});
    std::push_heap(open.begin(), open.end(), std::greater<>{});
  };
  const auto settle = [&](int u, double d) {
    closed[u] = 1;
    distance_[u] = d;
    order.push_back(u);
    first[u] = static_cast<int>(sorted.size());
    for (const VisibilityGraph::Edge& e : graph.edgesFrom(u))
      if (!closed[e.to]) sorted.push_back(e);
    end[u] = static_cast<int>(sorted.size());
    std::sort(sorted.begin() + first[u], sorted.end(),
              [](const VisibilityGraph::Edge& a, const VisibilityGraph::Edge& b) { return a.length < b.length; });
    pushNext(u, first[u]);
  };
  settle(home, 0.0);
  while (!open.empty()) {
    std::pop_heap(open.begin(), open.end(), std::greater<>{});
    const TreeHead top = open.back();
    open.pop_back();
    const int v = sorted[top.next].to;
    if (!closed[v] && graph.segmentFree(graph.vertex(top.from).position, graph.vertex(v).position, standing))
      settle(v, top.dist);
    pushNext(top.from, top.next + 1);
  }

  const Vec2& lo = graph.freeBoxLow();
  const Vec2& hi = graph.freeBoxHigh();
  const int columns = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / kCell)));
  const int rows = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / kCell)));
  std::vector<int> slot(static_cast<std::size_t>(columns) * rows, -1);
  for (int u : order) {  // nearest first: a cell's first vertex is its least
    const Vec2& p = graph.vertex(u).position;
    const int column = cellIndex(p.x(), lo.x(), columns, kCell), row = cellIndex(p.y(), lo.y(), rows, kCell);
    int& s = slot[static_cast<std::size_t>(row) * columns + column];
    if (s < 0) {
      s = static_cast<int>(cells_.size());
      Cell cell;
      // The cell's box, widened to its vertices: clamping puts a vertex on the box edge into the
      // last cell.
      cell.lo = lo + kCell * Vec2(column, row);
      cell.hi = cell.lo + Vec2(kCell, kCell);
      cell.least = distance_[u];
      cells_.push_back(std::move(cell));
    }
    Cell& cell = cells_[s];
    cell.lo = cell.lo.cwiseMin(p);
    cell.hi = cell.hi.cwiseMax(p);
    cell.vertices.push_back(u);
  }
}

ApproachTree::Band::Band(const VisibilityGraph& graph, const ObjectSet& standing, const GraspTarget& target)
    : graph_(graph), standing_(standing), target_(target) {
  // Every candidate segment ends in o's band, and most are cut near that end (by o itself or a
  // neighbour), while the graph's test walks the R-tree along the whole segment (tens of metres
  // from a far vertex). So the polygons standing near the band are tried first: one that the
  // segment enters proves it not free, which is the graph's answer too; otherwise the graph's
  // test decides. The answer is segmentFree's in every case.
  const Vec2& c = target.rect().center();
  const Vec2 around = Vec2::Constant(target.rect().halfDiagonal() + target.outer() + kNearBand);
  graph.polygonsNear(c - around, c + around, near_);
  std::erase_if(near_, [&](int j) { return !standing.test(j); });
  // Nearest the band first (o itself, whose far side hides half its band, leads).
  const auto centreDistance = [&](int j) { return (graph.polygon(j).boundingCenter() - c).squaredNorm(); };
  std::sort(near_.begin(), near_.end(), [&](int a, int b) { return centreDistance(a) < centreDistance(b); });
  memo_.reserve(1024);
}

double ApproachTree::Band::leastOffer(int u, double below) {
  const auto found = memo_.find(u);
  // A memo made with a bound at least `below` holds every candidate shorter than `below`.
  if (found != memo_.end() && found->second.below >= below)
    return found->second.least < below ? found->second.least : kUnreached;
  // Every candidate p lies in the disc of radius R (half-diagonal plus outer offset) about the
  // centre c, so every point of a segment u-p lies within R of the segment u-c: a near polygon
  // whose bounding circle is farther from u-c than R plus its radius (and a micrometre, far
  // above the rounding) fails segmentEntersInterior's own circle test for all of u's segments.
  const Vec2& pu = graph_.vertex(u).position;
  const Vec2& c = target_.rect().center();
  const double reach = target_.rect().halfDiagonal() + target_.outer();
  cut_.clear();
  for (int j : near_) {
    const ConvexPolygon& polygon = graph_.polygon(j);
    if (distanceToSegment(polygon.boundingCenter(), pu, c) < reach + polygon.boundingRadius() + 1e-6) cut_.push_back(j);
  }
  const auto segmentFree = [&](const Vec2& a, const Vec2& b) {
    for (int j : cut_)
      if (graph_.polygon(j).segmentEntersInterior(a, b, VisibilityGraph::kTolerance)) return false;
    return graph_.segmentFree(a, b, standing_);
  };
  // pointFree is asked of points on the outer curve, inside the box near_ was gathered from:
  // every standing polygon that can strictly contain such a point (its bounding box holds it,
  // as the graph's index requires) is in near_.
  const auto pointFree = [&](const Vec2& p) {
    if (!graph_.inFreeBox(p)) return false;
    if ((p - c).cwiseAbs().maxCoeff() >= reach + 0.5 * kNearBand) return graph_.pointFree(p, standing_);
    for (int j : near_)
      if (graph_.polygon(j).containsStrictly(p, VisibilityGraph::kTolerance)) return false;
    return true;
  };
  // The candidates' lengths from a vertex at distance 0: 0 + |p - u| is |p - u| exactly.
  double least = below;
  const auto offer = [&](double l, const Vec2&) { least = std::min(least, l); };
  offerGraspCandidatesWith(graph_, target_, standing_, u, 0.0, least, pointFree, segmentFree, offer);
  if (least >= below) least = kUnreached;
  memo_[u] = {least, below};
  return least;
}

double ApproachTree::length(Band& band) const {
  const GraspTarget& target = band.target_;
  double best = kUnreached;
  if (!home_usable_) return best;
  // A lower bound of every key D(u) + h(u) in a cell: h(u) >= |u - c| - R (c the rectangle's
  // centre, R its half-diagonal plus the band's outer offset) >= dist(c, cell) - R, less a
  // margin far above the rounding of either side, so the bound never cuts a vertex the A* tests.
  const Vec2& c = target.rect().center();
  const double reach = target.rect().halfDiagonal() + target.outer();
  std::vector<std::pair<double, int>> bounds;
  bounds.reserve(cells_.size());
  for (std::size_t k = 0; k < cells_.size(); ++k) {
    const double h = std::max(0.0, boxDistance(c, cells_[k].lo, cells_[k].hi) - reach);
    bounds.emplace_back(cells_[k].least + h - 1e-9 * (1 + cells_[k].least + h), static_cast<int>(k));
  }
  // Vertices in increasing key, as the A* settles them, so that the best drops early and few
  // vertices beyond the A*'s are tested: a heap of cells by bound, and a heap of the vertices of
  // the cells opened so far by key; a vertex is taken when no unopened cell can hold a smaller key.
  std::make_heap(bounds.begin(), bounds.end(), std::greater<>{});
  std::vector<std::pair<double, int>> keyed;  // (key, vertex)
  while (true) {
    const double next_cell = bounds.empty() ? kUnreached : bounds.front().first;
    if (!keyed.empty() && keyed.front().first <= next_cell) {
      std::pop_heap(keyed.begin(), keyed.end(), std::greater<>{});
      const auto [key, u] = keyed.back();
      keyed.pop_back();
      if (key >= best) break;  // every later key is at least this one
      const double du = distance_[u];
      if (target.inBand(graph_.vertex(u).position)) {
        best = std::min(best, du);
        continue;
      }
      // The A*'s offers from u are du + |p - u| for the candidates with du + |p - u| < best; the
      // least of them is du + (the least |p - u|), rounding being monotone. Every such candidate
      // has |p - u| below best - du widened far beyond a rounding, so the band's least over
      // those is that least (or a longer one, which min() below leaves out as the A* does).
      const double below = (best - du) + 1e-9 * (1 + best);
      best = std::min(best, du + band.leastOffer(u, below));
      continue;
    }
    if (bounds.empty() || next_cell >= best) break;
    std::pop_heap(bounds.begin(), bounds.end(), std::greater<>{});
    const int k = bounds.back().second;
    bounds.pop_back();
    for (int u : cells_[k].vertices) {
      // A vertex whose interior angle (or its opposite) holds the whole disc around the band
      // offers no candidate: tangentAt fails for the closest point and every sample, and the rays
      // along its edges miss the band (VisibilityGraph::cannotBeTangentToDisc), so testing it
      // could not change `best`. Most vertices far from o are of this kind (all but those whose
      // narrow tangent wedges face o), and they were most of the vertices tested.
      if (graph_.cannotBeTangentToDisc(u, c, reach)) continue;
      const double key = distance_[u] + target.remainingLowerBound(graph_.vertex(u).position);  // the A*'s key
      if (key >= best) continue;
      keyed.emplace_back(key, u);
      std::push_heap(keyed.begin(), keyed.end(), std::greater<>{});
    }
  }
  return best;
}

}  // namespace mrcr
