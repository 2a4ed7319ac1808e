// The visibility graph's edge lists (engine/motion/VisibilityGraph.hpp; paper Sec. V) against
// their definition, pair by pair: an edge v -> w for every polygon vertex w other than v, both in
// the free box, not two vertices of one polygon unless neighbours, the segment tangent at both
// ends (tangentAt), entering neither end's own polygon nor any static obstacle; in increasing w,
// with length |w - v|. buildEdges skips whole polygons and obstacles by their bounding circles
// and tests in a cheaper order; this checks that it keeps exactly these edges, bit for bit.
#include <catch2/catch.hpp>

#include "engine/motion/VisibilityGraph.hpp"
#include "tests/support/GeneratedRooms.hpp"
#include "tests/support/SampleSize.hpp"

using namespace mrcr;

namespace {

std::vector<VisibilityGraph::Edge> definedEdges(const VisibilityGraph& graph, int v) {
  std::vector<VisibilityGraph::Edge> edges;
  const VisibilityGraph::Vertex& from = graph.vertex(v);
  if (!from.in_free_box) return edges;
  const double tol = VisibilityGraph::kTolerance;
  for (int w = 0; w < graph.homeVertex(0); ++w) {
    const VisibilityGraph::Vertex& to = graph.vertex(w);
    if (w == v || !to.in_free_box) continue;
    if (to.owner == from.owner && w != from.prev && w != from.next) continue;
    if (!graph.tangentAt(v, to.position) || !graph.tangentAt(w, from.position)) continue;
    if (graph.polygon(to.owner).segmentEntersInterior(from.position, to.position, tol)) continue;
    if (from.owner >= 0 && graph.polygon(from.owner).segmentEntersInterior(from.position, to.position, tol)) continue;
    bool cut = false;
    for (int j = graph.objectCount(); j < graph.polygonCount() && !cut; ++j)
      cut = graph.polygon(j).segmentEntersInterior(from.position, to.position, tol);
    if (!cut) edges.push_back({w, (to.position - from.position).norm()});
  }
  return edges;
}

}  // namespace

TEST_CASE("edge lists are the bitangent pairs of their definition", "[motion][visibility]") {
  std::vector<Instance> rooms = {
      test::generatedRoomWith(LayoutKind::Cluttered, 30, 2, 2, 3),
      test::generatedRoomWith(LayoutKind::Pile, 25, 3, 1, 0),
      test::generatedRoomWith(LayoutKind::Scattered, 40, 4, 4, 6, 14),
  };
  if (!test::smallSamples()) rooms.push_back(test::generatedRoomWith(LayoutKind::Scattered, 100, 1, 4, 10, 20));
  for (const Instance& in : rooms) {
    const VisibilityGraph graph(in, in.robot.radius + 1e-5, 6);
    std::size_t total = 0;
    for (int v = 0; v < graph.vertexCount(); ++v) {
      INFO(in.name << " vertex " << v);
      const std::vector<VisibilityGraph::Edge> expected = definedEdges(graph, v);
      const std::vector<VisibilityGraph::Edge>& actual = graph.edgesFrom(v);
      REQUIRE(actual.size() == expected.size());
      for (std::size_t k = 0; k < expected.size(); ++k) {
        REQUIRE(actual[k].to == expected[k].to);
        REQUIRE(actual[k].length == expected[k].length);  // bit for bit
      }
      total += expected.size();
    }
    CHECK(total > static_cast<std::size_t>(graph.vertexCount()));
  }
}
