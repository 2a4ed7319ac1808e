// MotionOracle: d(o, S) from the shared visibility graph, the grasp targets and the care masks
// (paper Sec. II-B and V; MODEL.md "Reachable").
#include "engine/motion/MotionOracle.hpp"

#include <atomic>
#include <cmath>
#include <limits>

#include "engine/motion/ApproachSearch.hpp"
#include "engine/motion/CareMask.hpp"
#include "engine/motion/GraspTarget.hpp"
#include "engine/motion/HomeComponent.hpp"
#include "engine/motion/ReachabilityProof.hpp"
#include "engine/motion/ReturnSearch.hpp"
#include "engine/motion/VisibilityGraph.hpp"

namespace mrcr {

struct MotionOracle::Impl {
  Impl(const Instance& inst, const OracleOptions& opts)
      : instance(inst),
        options(opts),
        graph(inst, inst.robot.radius + opts.clearance_margin, opts.arc_segments, !opts.spatial_index),
        minimal_length(std::make_unique<std::atomic<double>[]>(std::size_t(inst.size()) * inst.exitCount())),
        objects(ObjectSet::firstN(inst.size())) {
    for (int j = inst.size(); j < graph.polygonCount(); ++j) obstacles.set(j);
    for (int e = 0; e < inst.exitCount(); ++e)
      care.push_back(std::make_unique<ReachableCare>(inst, graph, inst.robot.radius + inst.robot.reach, inst.home(e)));
    const double inner = inst.robot.radius + opts.clearance_margin;
    const double outer = inst.robot.radius + inst.robot.reach - opts.clearance_margin;
    for (int o = 0; o < inst.size(); ++o)
      targets.emplace_back(inst.objects[o], o, inner, outer, opts.grasp_samples_per_side, graph);
    for (int i = 0; i < inst.size() * inst.exitCount(); ++i)
      minimal_length[i].store(std::numeric_limits<double>::quiet_NaN());
  }

  const Instance& instance;
  OracleOptions options;
  VisibilityGraph graph;
  std::vector<std::unique_ptr<ReachableCare>> care;  // per exit (the ellipses' focus is the home)
  std::vector<GraspTarget> targets;
  std::unique_ptr<std::atomic<double>[]> minimal_length;  // per (object, exit); NaN until first asked
  ObjectSet objects;                                      // bits 0..n-1
  ObjectSet obstacles;  // bits n..n+m-1: the graph's polygons of the static obstacles, always present
};

MotionOracle::MotionOracle(const Instance& instance, OracleOptions options)
    : impl_(std::make_unique<Impl>(instance, options)) {}

MotionOracle::~MotionOracle() = default;

const Instance& MotionOracle::instance() const { return impl_->instance; }
const OracleOptions& MotionOracle::options() const { return impl_->options; }

int MotionOracle::exitCount() const { return impl_->instance.exitCount(); }

MotionResult MotionOracle::compute(int o, const ObjectSet& present, int exit) const {
  ObjectSet standing = present.with(o);
  standing |= impl_->obstacles;
  const int home = impl_->graph.homeVertex(exit);
  Approach approach = searchApproach(impl_->graph, impl_->targets[o], standing, home);
  MotionResult result;
  result.reachable = approach.reachable;
  if (approach.reachable) {
    result.length = approach.length;
    result.grasp = approach.grasp;
    result.path = std::move(approach.path);
    measureLegs(result);
    result.care = impl_->care[exit]->careFor(o, approach.length);
  } else {
    // The certificate may name obstacles (their walls bound home's component too); they stand in
    // every set, and the cache tests `present contains certificate` on object sets.
    result.care = unreachableCertificate(impl_->graph, standing, approach.settled, o, home) & impl_->objects;
  }
  return result;
}

MotionResult MotionOracle::computeReturn(int o, const Vec2& grasp, const ObjectSet& present, int exit) const {
  ObjectSet after = present.without(o);
  after |= impl_->obstacles;  // static obstacles stand on the way back too
  ReturnPath back = searchReturn(impl_->graph, grasp, after, impl_->graph.homeVertex(exit));
  MotionResult result;
  result.reachable = back.reachable;
  result.grasp = grasp;
  if (back.reachable) {
    result.length = back.length;
    result.path = std::move(back.path);
    measureLegs(result);
    result.care = pathCare(impl_->graph, grasp, impl_->instance.home(exit), back.length, o);
  } else {
    // The approach's certificate (CareMask.hpp) for the home's component, the grasp point taking
    // the place of the grasp band: every set containing it keeps the grasp point out of it.
    result.care =
        unreachableCertificate(impl_->graph, after, back.settled, o, impl_->graph.homeVertex(exit)) & impl_->objects;
  }
  return result;
}

std::vector<ObjectSet> MotionOracle::unreachableAmong(const ObjectSet& present,
                                                      const std::vector<ObjectSet>& among) const {
  return unreachableFromHomes(impl_->graph, impl_->targets, present | impl_->obstacles, among);
}

ObjectSet MotionOracle::provablyReachable(const ObjectSet& present, int exit) const {
  const ObjectSet candidates = present & impl_->objects;
  return proveReachable(impl_->graph, impl_->targets, candidates | impl_->obstacles, candidates,
                        impl_->graph.homeVertex(exit));
}

double MotionOracle::minimalLength(int o, int exit) const {
  std::atomic<double>& slot = impl_->minimal_length[std::size_t(o) * impl_->instance.exitCount() + exit];
  double cached = slot.load(std::memory_order_relaxed);
  if (std::isnan(cached)) {
    cached = compute(o, ObjectSet().with(o), exit).length;
    slot.store(cached, std::memory_order_relaxed);
  }
  return cached;
}

const std::vector<Vec2>& MotionOracle::inflatedPolygon(int o) const { return impl_->graph.polygon(o).vertices(); }

}  // namespace mrcr
