// AllApproachLengths: one ApproachTree per exit, then the objects in a TBB loop
// (AllApproachLengths.hpp; MODEL.md "Reachable").
#include "engine/motion/AllApproachLengths.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <limits>
#include <memory>

#include "engine/motion/ApproachTree.hpp"
#include "engine/motion/GraspTarget.hpp"
#include "engine/motion/TsanHandOff.hpp"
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

  // The blocked_range form with a Body guard in each body, bracketed by publish() and join()
  // (TsanHandOff.hpp), as the engine's other TBB loops.
  std::vector<std::unique_ptr<ApproachTree>> trees(exits);
  TsanHandOff treesHandOff;
  treesHandOff.publish();
  tbb::parallel_for(tbb::blocked_range<int>(0, exits, 1), [&](const tbb::blocked_range<int>& range) {
    const TsanHandOff::Body body(treesHandOff);
    for (int e = range.begin(); e != range.end(); ++e)
      trees[e] = std::make_unique<ApproachTree>(graph, standing, graph.homeVertex(e));
  });
  treesHandOff.join();

  std::vector<std::vector<double>> lengths(exits, std::vector<double>(n, std::numeric_limits<double>::quiet_NaN()));
  TsanHandOff objectsHandOff;
  objectsHandOff.publish();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, objects.size()),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      const TsanHandOff::Body body(objectsHandOff);
                      for (std::size_t i = range.begin(); i != range.end(); ++i)
                        for (int e = 0; e < exits; ++e) lengths[e][objects[i]] = trees[e]->length(targets[objects[i]]);
                    });
  objectsHandOff.join();
  return lengths;
}

}  // namespace mrcr
