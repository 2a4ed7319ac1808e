// MotionOracle: d(o, S) from the shared visibility graph, the grasp targets and the care masks
// (paper Sec. II-B and V; MODEL.md "Reachable").
#include "engine/motion/MotionOracle.hpp"

#include <atomic>
#include <cmath>
#include <limits>

#include "engine/motion/ApproachSearch.hpp"
#include "engine/motion/CareMask.hpp"
#include "engine/motion/GraspTarget.hpp"
#include "engine/motion/VisibilityGraph.hpp"

namespace mrcr {

struct MotionOracle::Impl {
  Impl(const Instance& inst, const OracleOptions& opts)
      : instance(inst),
        options(opts),
        graph(inst, inst.robot.radius + opts.clearance_margin, opts.arc_segments, !opts.spatial_index),
        care(inst, graph, inst.robot.radius + inst.robot.reach),
        minimal_length(std::make_unique<std::atomic<double>[]>(inst.size())),
        objects(ObjectSet::firstN(inst.size())) {
    for (int j = inst.size(); j < graph.polygonCount(); ++j) obstacles.set(j);
    const double inner = inst.robot.radius + opts.clearance_margin;
    const double outer = inst.robot.radius + inst.robot.reach - opts.clearance_margin;
    for (int o = 0; o < inst.size(); ++o)
      targets.emplace_back(inst.objects[o], o, inner, outer, opts.grasp_samples_per_side, graph);
    for (int o = 0; o < inst.size(); ++o) minimal_length[o].store(std::numeric_limits<double>::quiet_NaN());
  }

  const Instance& instance;
  OracleOptions options;
  VisibilityGraph graph;
  ReachableCare care;
  std::vector<GraspTarget> targets;
  std::unique_ptr<std::atomic<double>[]> minimal_length;  // NaN until first asked
  ObjectSet objects;    // bits 0..n-1
  ObjectSet obstacles;  // bits n..n+m-1: the graph's polygons of the static obstacles, always present
};

MotionOracle::MotionOracle(const Instance& instance, OracleOptions options)
    : impl_(std::make_unique<Impl>(instance, options)) {}

MotionOracle::~MotionOracle() = default;

const Instance& MotionOracle::instance() const { return impl_->instance; }
const OracleOptions& MotionOracle::options() const { return impl_->options; }

MotionResult MotionOracle::compute(int o, const ObjectSet& present) const {
  ObjectSet standing = present.with(o);
  standing |= impl_->obstacles;
  Approach approach = searchApproach(impl_->graph, impl_->targets[o], standing);
  MotionResult result;
  result.reachable = approach.reachable;
  if (approach.reachable) {
    result.length = approach.length;
    result.grasp = approach.grasp;
    result.path = std::move(approach.path);
    result.care = impl_->care.careFor(o, approach.length);
  } else {
    // The certificate may name obstacles (their walls bound home's component too); they stand in
    // every set, and the cache tests `present contains certificate` on object sets.
    result.care = unreachableCertificate(impl_->graph, standing, approach.settled, o) & impl_->objects;
  }
  return result;
}

double MotionOracle::minimalLength(int o) const {
  double cached = impl_->minimal_length[o].load(std::memory_order_relaxed);
  if (std::isnan(cached)) {
    cached = compute(o, ObjectSet().with(o)).length;
    impl_->minimal_length[o].store(cached, std::memory_order_relaxed);
  }
  return cached;
}

const std::vector<Vec2>& MotionOracle::inflatedPolygon(int o) const { return impl_->graph.polygon(o).vertices(); }

}  // namespace mrcr
