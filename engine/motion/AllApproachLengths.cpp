// AllApproachLengths: one ApproachTree per exit, then the objects in a TBB loop
// (AllApproachLengths.hpp; MODEL.md "Reachable").
#include "engine/motion/AllApproachLengths.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <limits>
#include <memory>
#include <mutex>

#include "engine/motion/ApproachTree.hpp"
#include "engine/motion/GraspTarget.hpp"
#include "engine/motion/VisibilityGraph.hpp"

namespace mrcr {
namespace {

struct Shared {
  const VisibilityGraph& graph;
  const ObjectSet& standing;
  const std::vector<GraspTarget>& targets;
  const std::vector<int>& objects;
  std::vector<std::unique_ptr<ApproachTree>>& trees;
  std::vector<std::vector<double>>& lengths;
};

std::mutex callMutex;
std::atomic<const Shared*> current{nullptr};
// Bumped (release) at the end of every body and read (acquire) after each loop: the bodies'
// writes happen before the caller's reads in TSan's eyes too (a release sequence).
std::atomic<int> doneCount{0};

}  // namespace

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
  // The bodies capture nothing: they reach the loops' data through `current`, an atomic of our
  // own code, and report their end through `doneCount`, so ThreadSanitizer sees both hand-offs. A
  // capturing body is copied into oneTBB's tasks by whichever thread splits the range, and a
  // thief's read of that copy is ordered only inside libtbb.so, which TSan cannot see (the
  // TsanHandOff guard of the other loops is itself reached through such a copy). One call at a
  // time (callMutex): each already uses every core.
  const std::lock_guard lock(callMutex);
  const Shared shared{graph, standing, targets, objects, trees, lengths};
  current.store(&shared, std::memory_order_release);
  // Every tree settles nearly every usable vertex, and the first to settle one builds its edge
  // list (VisibilityGraph::edgesFrom, most of a tree's cost): built here for all of them, in even
  // slices over the cores, rather than by the trees, which are few (one per exit) and unequal.
  tbb::parallel_for(tbb::blocked_range<int>(0, graph.vertexCount(), 64), [](const tbb::blocked_range<int>& range) {
    const Shared& s = *current.load(std::memory_order_acquire);
    for (int v = range.begin(); v != range.end(); ++v)
      if (s.graph.usable(v, s.standing)) (void)s.graph.edgesFrom(v);
    doneCount.fetch_add(1, std::memory_order_release);
  });
  (void)doneCount.load(std::memory_order_acquire);
  tbb::parallel_for(tbb::blocked_range<int>(0, exits, 1), [](const tbb::blocked_range<int>& range) {
    const Shared& s = *current.load(std::memory_order_acquire);
    for (int e = range.begin(); e != range.end(); ++e)
      s.trees[e] = std::make_unique<ApproachTree>(s.graph, s.standing, s.graph.homeVertex(e));
    doneCount.fetch_add(1, std::memory_order_release);
  });
  (void)doneCount.load(std::memory_order_acquire);
  current.store(&shared, std::memory_order_release);  // again: the trees are part of it now
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, objects.size()),
                    [](const tbb::blocked_range<std::size_t>& range) {
                      const Shared& s = *current.load(std::memory_order_acquire);
                      for (std::size_t i = range.begin(); i != range.end(); ++i) {
                        // One band per object, shared by its reads from every home.
                        ApproachTree::Band band(s.graph, s.standing, s.targets[s.objects[i]]);
                        for (int e = 0; e < static_cast<int>(s.trees.size()); ++e)
                          s.lengths[e][s.objects[i]] = s.trees[e]->length(band);
                      }
                      doneCount.fetch_add(1, std::memory_order_release);
                    });
  (void)doneCount.load(std::memory_order_acquire);
  current.store(nullptr, std::memory_order_relaxed);
  return lengths;
}

}  // namespace mrcr
