// HomeComponent: a breadth-first component of each home and the A*'s candidate tests over it
// (HomeComponent.hpp for the exactness argument).
#include "engine/motion/HomeComponent.hpp"

#include <algorithm>
#include <limits>

#include "engine/motion/GraspCandidates.hpp"

namespace mrcr {

namespace {

// Whether some vertex of `component` is in o's band or offers a grasp candidate of it.
bool componentOffers(const VisibilityGraph& graph, const GraspTarget& target, const ObjectSet& standing,
                     const std::vector<int>& component) {
  const Vec2& c = target.rect().center();
  const double reach = target.rect().halfDiagonal() + target.outer();
  // Segment tests as in ApproachTree::length: polygons standing near the band first (one the
  // segment enters proves it not free, the graph's answer too), then the graph's test.
  std::vector<int> near;
  const Vec2 around = Vec2::Constant(reach + kNearBand);
  graph.polygonsNear(c - around, c + around, near);
  std::erase_if(near, [&](int j) { return !standing.test(j); });
  const auto centreDistance = [&](int j) { return (graph.polygon(j).boundingCenter() - c).squaredNorm(); };
  std::sort(near.begin(), near.end(), [&](int a, int b) { return centreDistance(a) < centreDistance(b); });
  const auto segmentFree = [&](const Vec2& a, const Vec2& b) {
    for (int j : near)
      if (graph.polygon(j).segmentEntersInterior(a, b, VisibilityGraph::kTolerance)) return false;
    return graph.segmentFree(a, b, standing);
  };
  // Nearest the object first: a reachable object is decided by one of them.
  std::vector<std::pair<double, int>> order;
  order.reserve(component.size());
  for (int u : component) order.emplace_back((graph.vertex(u).position - c).squaredNorm(), u);
  std::sort(order.begin(), order.end());
  double best = std::numeric_limits<double>::infinity();
  for (const auto& [d, u] : order) {
    if (target.inBand(graph.vertex(u).position)) return true;
    // After the first offer nothing is below -1: no further test runs (offersGraspCandidate).
    offerGraspCandidatesWith(
        graph, target, standing, u, 0.0, best, [&](const Vec2& p) { return graph.pointFree(p, standing); }, segmentFree,
        [&](double, const Vec2&) { best = -1; });
    if (best < 0) return true;
  }
  return false;
}

}  // namespace

std::vector<ObjectSet> unreachableFromHomes(const VisibilityGraph& graph, const std::vector<GraspTarget>& targets,
                                            const ObjectSet& standing, const std::vector<ObjectSet>& among) {
  const int exits = static_cast<int>(among.size());
  std::vector<ObjectSet> out(exits);
  // One search per asked home; a search that meets a vertex an earlier one found joins its
  // group (union-find over the searches) instead of walking that part again. No edge leads
  // into a home, so a group is its homes plus the other vertices its searches found.
  std::vector<int> label(graph.vertexCount(), -1);  // the search that found a vertex
  std::vector<int> parent;                          // union-find over searches
  const auto root = [&](int k) {
    while (parent[k] != k) k = parent[k] = parent[parent[k]];
    return k;
  };
  std::vector<int> search(exits, -1);  // per exit: its search; -1: not asked or home not usable
  for (int e = 0; e < exits; ++e) {
    if (among[e].empty()) continue;
    const int home = graph.homeVertex(e);
    if (!graph.usable(home, standing)) {
      out[e] = among[e];  // the A* returns at once: nothing is reachable
      continue;
    }
    const int id = static_cast<int>(parent.size());
    parent.push_back(id);
    search[e] = id;
    label[home] = id;
    std::vector<int> members{home};
    for (std::size_t next = 0; next < members.size(); ++next) {
      const int u = members[next];
      const Vec2& pu = graph.vertex(u).position;
      for (const VisibilityGraph::Edge& edge : graph.edgesFrom(u)) {
        const int v = edge.to;
        if (label[v] == id || !graph.usable(v, standing)) continue;
        if (label[v] >= 0 && root(label[v]) == root(id)) continue;
        if (!graph.segmentFree(pu, graph.vertex(v).position, standing)) continue;
        if (label[v] >= 0) {
          parent[root(label[v])] = root(id);  // v's search found everything v reaches
          continue;
        }
        label[v] = id;
        members.push_back(v);
      }
    }
  }
  // Per group: its vertices other than the homes, and the objects its exits ask.
  std::vector<std::vector<int>> vertices(parent.size());
  for (int v = 0; v < graph.vertexCount(); ++v)
    if (label[v] >= 0 && v < graph.homeVertex(0)) vertices[root(label[v])].push_back(v);  // homes come last
  std::vector<ObjectSet> asked(parent.size());
  for (int e = 0; e < exits; ++e)
    if (search[e] >= 0) asked[root(search[e])] |= among[e];
  for (std::size_t g = 0; g < parent.size(); ++g) {
    if (root(static_cast<int>(g)) != static_cast<int>(g)) continue;
    ObjectSet blocked;  // no vertex of the group but its homes offers a candidate
    asked[g].forEach([&](int o) {
      if (!componentOffers(graph, targets[o], standing, vertices[g])) blocked.set(o);
    });
    for (int e = 0; e < exits; ++e) {
      if (search[e] < 0 || root(search[e]) != static_cast<int>(g)) continue;
      const std::vector<int> home{graph.homeVertex(e)};
      (blocked & among[e]).forEach([&](int o) {
        if (!componentOffers(graph, targets[o], standing, home)) out[e].set(o);
      });
    }
  }
  return out;
}

}  // namespace mrcr
