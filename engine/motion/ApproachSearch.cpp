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
#include <queue>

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

Approach searchApproach(const VisibilityGraph& graph, const GraspTarget& target, const ObjectSet& present, int home) {
  thread_local Scratch scratch;
  scratch.reset(graph.vertexCount());
  Approach result;
  if (!graph.usable(home, present)) return result;

  std::vector<Open> heap_storage;
  heap_storage.reserve(64);
  std::priority_queue<Open, std::vector<Open>, std::greater<>> open(std::greater<>{}, std::move(heap_storage));
  Candidate best;
  open.push({target.remainingLowerBound(graph.vertex(home).position), 0.0, home, -1});

  while (!open.empty()) {
    const Open top = open.top();
    open.pop();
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
    const Vec2 closest = target.closestOuterPoint(pu);
    const double to_closest = (closest - pu).norm();
    if (du + to_closest < best.length && graph.tangentAt(u, closest) && graph.pointFree(closest, present) &&
        graph.segmentFree(pu, closest, present))
      best.offer(du + to_closest, u, closest);
    if (graph.vertex(u).owner >= 0) {
      // The closest point may be hidden behind u's own polygon: then the best point u sees lies
      // on the continuation of one of u's edges (see GraspTarget.hpp).
      for (int side : {graph.vertex(u).prev, graph.vertex(u).next}) {
        const auto hit = target.rayHit(pu, pu - graph.vertex(side).position);
        if (!hit) continue;
        const double l = du + (*hit - pu).norm();
        if (l < best.length && graph.pointFree(*hit, present) && graph.segmentFree(pu, *hit, present))
          best.offer(l, u, *hit);
      }
    }
    for (const GraspTarget::Sample& s : target.samples()) {
      const double l = du + (s.position - pu).norm();
      if (l < best.length && GraspTarget::usable(s, present) && graph.tangentAt(u, s.position) &&
          graph.segmentFree(pu, s.position, present))
        best.offer(l, u, s.position);
    }
    for (const VisibilityGraph::Edge& e : graph.edgesFrom(u)) {
      if (scratch.settled(e.to) || !graph.usable(e.to, present)) continue;
      const double dw = du + e.length;
      const double key = dw + target.remainingLowerBound(graph.vertex(e.to).position);
      if (key >= best.length) continue;  // could never be popped
      open.push({key, dw, e.to, u});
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
