// ApproachSearch: lazy A* over the visibility graph towards the grasp band (paper Sec. V).
// Written by hand rather than with Boost.Graph because the graph of a query is implicit: vertices
// and edges exist only if their masks miss the present set, neighbours are generated only for the
// few vertices actually settled, the goal is a region whose candidates are produced while settling
// (not a vertex), and the search stops as soon as no open vertex can beat the best candidate.
// Edges are evaluated lazily: an edge enters the open list untested and its segment is tested
// only when it is popped (with n in the thousands most relaxed edges are never popped, and the
// segment test is the one costly step). So a vertex may sit in the open list several times; the
// first entry popped whose edge is free settles it with its shortest distance (the key is a
// consistent lower bound, so a shorter free route would have been popped first).
#include "engine/motion/ApproachSearch.hpp"

#include <algorithm>
#include <limits>

#include "engine/motion/GraspCandidates.hpp"

namespace mrcr {

namespace {

// Per-thread buffers reused across queries; `stamp` marks the vertices this query settled.
struct Scratch {
  std::vector<int> parent;
  std::vector<std::uint64_t> stamp;
  std::uint64_t query = 0;
  void reset(int n) {
    if (static_cast<int>(parent.size()) < n) {
      parent.resize(n);
      stamp.resize(n, 0);
    }
    ++query;
  }
  bool settled(int v) const { return stamp[v] == query; }
  void settle(int v, int p) {
    parent[v] = p;
    stamp[v] = query;
  }
};

struct Open {
  double key;  // dist + lower bound of the rest
  double dist;
  int vertex;
  int parent;  // the edge parent -> vertex is tested when popped
  bool operator>(const Open& o) const { return key > o.key; }
};

struct Candidate {
  double length = std::numeric_limits<double>::infinity();
  int from = -1;  // last vertex of the path
  Vec2 grasp{0, 0};
  void offer(double l, int v, const Vec2& p) {
    if (l < length) {
      length = l;
      from = v;
      grasp = p;
    }
  }
};

}  // namespace

bool offersGraspCandidate(const VisibilityGraph& graph, const GraspTarget& target, const ObjectSet& present, int u) {
  double best = std::numeric_limits<double>::infinity();
  // After the first offer nothing is below -1: no further test runs.
  offerGraspCandidates(graph, target, present, u, 0.0, best, [&](double, const Vec2&) { best = -1; });
  return best < std::numeric_limits<double>::infinity();
}

Approach searchApproach(const VisibilityGraph& graph, const GraspTarget& target, const ObjectSet& present, int home) {
  thread_local Scratch scratch;
  scratch.reset(graph.vertexCount());
  Approach result;
  if (!graph.usable(home, present)) return result;

  // A binary heap in a per-thread buffer (std::push_heap / pop_heap, the operations of
  // std::priority_queue, so the pop order is the same): a search at n = 1000 pushes hundreds of
  // thousands of edges, and a fresh buffer per query was paid in page faults and reallocations.
  thread_local std::vector<Open> open;
  open.clear();
  const auto push = [](const Open& entry) {
    open.push_back(entry);
    std::push_heap(open.begin(), open.end(), std::greater<>{});
  };
  Candidate best;
  push({target.remainingLowerBound(graph.vertex(home).position), 0.0, home, -1});

  while (!open.empty()) {
    std::pop_heap(open.begin(), open.end(), std::greater<>{});
    const Open top = open.back();
    open.pop_back();
    if (top.key >= best.length) break;  // every later candidate is at least top.key long
    const int u = top.vertex;
    const double du = top.dist;
    if (scratch.settled(u)) continue;  // settled by a shorter route
    if (top.parent >= 0 && !graph.segmentFree(graph.vertex(top.parent).position, graph.vertex(u).position, present))
      continue;
    scratch.settle(u, top.parent);
    result.settled.push_back(u);
    const Vec2& pu = graph.vertex(u).position;

    if (target.inBand(pu)) {  // a usable vertex in the band is itself a grasp point
      best.offer(du, u, pu);
      continue;  // going on from here can only be longer
    }
    offerGraspCandidates(graph, target, present, u, du, best.length,
                         [&](double l, const Vec2& p) { best.offer(l, u, p); });
    for (const VisibilityGraph::Edge& e : graph.edgesFrom(u)) {
      if (scratch.settled(e.to) || !graph.usable(e.to, present)) continue;
      const double dw = du + e.length;
      const double key = dw + target.remainingLowerBound(graph.vertex(e.to).position);
      if (key >= best.length) continue;  // could never be popped
      push({key, dw, e.to, u});
    }
  }

  if (best.from < 0) return result;
  result.reachable = true;
  result.length = best.length;
  result.grasp = best.grasp;
  for (int v = best.from; v >= 0; v = scratch.parent[v]) result.path.push_back(graph.vertex(v).position);
  std::reverse(result.path.begin(), result.path.end());
  if (result.path.back() != best.grasp) result.path.push_back(best.grasp);
  return result;
}

}  // namespace mrcr
