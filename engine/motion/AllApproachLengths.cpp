// AllApproachLengths: one ApproachTree per exit, then the objects in a TBB loop
// (AllApproachLengths.hpp; MODEL.md "Reachable").
#include "engine/motion/AllApproachLengths.hpp"

#include <limits>
#include <memory>

#include "engine/motion/ApproachTree.hpp"
#include "engine/motion/GraspTarget.hpp"
#include "engine/motion/ParallelRanges.hpp"
#include "engine/motion/VisibilityGraph.hpp"

namespace mrcr {

std::vector<std::vector<double>> allApproachLengths(const Instance& instance, const ObjectSet& present,
                                                    const OracleOptions& options) {
  const int n = instance.size(), exits = instance.exitCount();
  // As MotionOracle's Impl builds them (MotionOracle.cpp), so every test below is the oracle's.
  const VisibilityGraph graph(instance, instance.robot.radius + options.clearance_margin, options.arc_segments,
                              !options.spatial_index);
  const double inner = instance.robot.radius + options.clearance_margin;
  const double outer = instance.robot.radius + instance.robot.reach - options.clearance_margin;
  std::vector<GraspTarget> targets;
  targets.reserve(n);
  for (int o = 0; o < n; ++o)
    targets.emplace_back(instance.objects[o], o, inner, outer, options.grasp_samples_per_side, graph);
  ObjectSet standing = present & ObjectSet::firstN(n);
  for (int j = n; j < graph.polygonCount(); ++j) standing.set(j);  // the static obstacles
  std::vector<int> objects;
  (present & ObjectSet::firstN(n)).forEach([&](int o) { objects.push_back(o); });

  std::vector<std::unique_ptr<ApproachTree>> trees(exits);
  std::vector<std::vector<double>> lengths(exits, std::vector<double>(n, std::numeric_limits<double>::quiet_NaN()));
  // Every tree settles nearly every usable vertex, and the first to settle one builds its edge
  // list (VisibilityGraph::edgesFrom, most of a tree's cost): built here for all of them, in even
  // slices over the cores, rather than by the trees, which are few (one per exit) and unequal.
  parallelRanges(graph.vertexCount(), 64, [&](std::size_t begin, std::size_t end) {
    for (auto v = static_cast<int>(begin); v != static_cast<int>(end); ++v)
      if (graph.usable(v, standing)) (void)graph.edgesFrom(v);
  });
  parallelRanges(exits, 1, [&](std::size_t begin, std::size_t end) {
    for (std::size_t e = begin; e != end; ++e)
      trees[e] = std::make_unique<ApproachTree>(graph, standing, graph.homeVertex(static_cast<int>(e)));
  });
  parallelRanges(objects.size(), 1, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i != end; ++i) {
      // One band per object, shared by its reads from every home.
      ApproachTree::Band band(graph, standing, targets[objects[i]]);
      for (int e = 0; e < exits; ++e) lengths[e][objects[i]] = trees[e]->length(band);
    }
  });
  return lengths;
}

}  // namespace mrcr
