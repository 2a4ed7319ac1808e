// ReturnSearch: A* from a home to one point over the visibility graph (see ReturnSearch.hpp).
// Written by hand for the reasons ApproachSearch.cpp gives (an implicit graph whose edges are
// tested lazily when popped); the goal is the grasp point, offered from every settled vertex that
// sees it (a shortest path among convex obstacles bends only at polygon vertices).
#include "engine/motion/ReturnSearch.hpp"

#include <algorithm>
#include <limits>
#include <queue>

namespace mrcr {

namespace {

struct ReturnOpen {
  double key;  // dist + straight-line distance to the goal
  double dist;
  int vertex;
  int parent;  // the edge parent -> vertex is tested when popped
  bool operator>(const ReturnOpen& o) const { return key > o.key; }
};

}  // namespace

ReturnPath searchReturn(const VisibilityGraph& graph, const Vec2& grasp, const ObjectSet& present, int home) {
  ReturnPath result;
  if (!graph.usable(home, present)) return result;
  thread_local std::vector<int> parent;
  thread_local std::vector<std::uint64_t> stamp;
  thread_local std::uint64_t query = 0;
  if (static_cast<int>(parent.size()) < graph.vertexCount()) {
    parent.resize(graph.vertexCount());
    stamp.resize(graph.vertexCount(), 0);
  }
  ++query;

  thread_local std::vector<int> settled;
  settled.clear();
  std::priority_queue<ReturnOpen, std::vector<ReturnOpen>, std::greater<>> open;
  double best = std::numeric_limits<double>::infinity();
  int best_from = -1;
  open.push({(grasp - graph.vertex(home).position).norm(), 0.0, home, -1});
  while (!open.empty()) {
    const ReturnOpen top = open.top();
    open.pop();
    if (top.key >= best) break;
    const int u = top.vertex;
    if (stamp[u] == query) continue;
    const Vec2& pu = graph.vertex(u).position;
    if (top.parent >= 0 && !graph.segmentFree(graph.vertex(top.parent).position, pu, present)) continue;
    stamp[u] = query;
    parent[u] = top.parent;
    settled.push_back(u);
    const double to_goal = (grasp - pu).norm();
    if (top.dist + to_goal < best && graph.tangentAt(u, grasp) && graph.segmentFree(pu, grasp, present)) {
      best = top.dist + to_goal;
      best_from = u;
    }
    for (const VisibilityGraph::Edge& e : graph.edgesFrom(u)) {
      if (stamp[e.to] == query || !graph.usable(e.to, present)) continue;
      const double dw = top.dist + e.length;
      const double key = dw + (grasp - graph.vertex(e.to).position).norm();
      if (key < best) open.push({key, dw, e.to, u});
    }
  }
  if (best_from < 0) {  // nothing pruned the search (best stayed infinite): `settled` is complete
    result.settled = settled;
    return result;
  }
  result.reachable = true;
  result.length = best;
  if (graph.vertex(best_from).position != grasp) result.path.push_back(grasp);
  for (int v = best_from; v >= 0; v = parent[v]) result.path.push_back(graph.vertex(v).position);
  if (result.path.size() == 1) result.path.push_back(result.path.front());  // grasp on the home itself
  return result;
}

}  // namespace mrcr
