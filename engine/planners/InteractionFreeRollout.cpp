#include "engine/planners/InteractionFreeRollout.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace mrcr {

InteractionFreeRollout::InteractionFreeRollout(MotionCostCache& motion) : motion_(motion) {
  const Instance& in = motion.instance();
  speed_ = in.robot.max_speed;
  handling_ = in.robot.pick_time + in.robot.drop_time;
  exits_ = in.exitCount();
  for (int o = 0; o < in.size(); ++o) {
    double least = motion.oracle().minimalLength(o, 0);
    for (int e = 1; e < exits_; ++e) least = std::min(least, motion.oracle().minimalLength(o, e));
    minLength_.push_back(least);
  }
  const auto ascending = [&](const std::vector<double>& length) {
    std::vector<int> order(in.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return length[a] < length[b]; });
    return order;
  };
  byMinLength_ = ascending(minLength_);
  if (exits_ > 1) {
    for (int e = 0; e < exits_; ++e) {
      std::vector<double> from(in.size());
      for (int o = 0; o < in.size(); ++o) from[o] = motion.oracle().minimalLength(o, e);
      byMinLengthFrom_.push_back(ascending(from));
      minLengthFrom_.push_back(std::move(from));
    }
  }
}

double InteractionFreeRollout::makespan(const DecisionState& state, const Termination* stop) const {
  if (exits_ > 1) return makespanSeveralExits(state, stop);
  thread_local std::vector<double> release;
  release = state.release;
  ObjectSet remaining = state.unassigned;
  double makespan = state.makespan;
  while (!remaining.empty()) {
    if (stop != nullptr && stop->expired()) return std::numeric_limits<double>::quiet_NaN();
    // The closest object: scanning by d(o, {o}) ascending, nothing later can beat the best
    // found once its shortest conceivable approach is already as long.
    double best = std::numeric_limits<double>::infinity();
    int chosen = -1;
    for (int o : byMinLength_) {
      if (!remaining.test(o)) continue;
      if (minLength_[o] >= best) break;
      const MotionResult& m = motion_.query(o, remaining);
      if (m.reachable && m.length < best) {
        best = m.length;
        chosen = o;
      }
    }
    if (chosen < 0) return std::numeric_limits<double>::infinity();
    auto robot = std::min_element(release.begin(), release.end());
    *robot += 2 * best / speed_ + handling_;
    makespan = std::max(makespan, *robot);
    remaining.reset(chosen);
  }
  return makespan;
}

double InteractionFreeRollout::makespanSeveralExits(const DecisionState& state, const Termination* stop) const {
  thread_local std::vector<double> release;
  thread_local std::vector<int> at;
  release = state.release;
  at.resize(release.size());
  for (std::size_t i = 0; i < release.size(); ++i) at[i] = state.exitOf(static_cast<int>(i));
  ObjectSet remaining = state.unassigned;
  double makespan = state.makespan;
  while (!remaining.empty()) {
    if (stop != nullptr && stop->expired()) return std::numeric_limits<double>::quiet_NaN();
    const auto robot = std::min_element(release.begin(), release.end()) - release.begin();
    const int from = at[robot];
    double best = std::numeric_limits<double>::infinity();
    int chosen = -1;
    for (int o : byMinLengthFrom_[from]) {
      if (!remaining.test(o)) continue;
      if (minLengthFrom_[from][o] >= best) break;
      const MotionResult& m = motion_.query(o, remaining, from);
      if (m.reachable && m.length < best) {
        best = m.length;
        chosen = o;
      }
    }
    if (chosen < 0) return std::numeric_limits<double>::infinity();
    const auto nearest = motion_.queryNearest(chosen, remaining);
    release[robot] += (best + nearest.answer->length) / speed_ + handling_;
    at[robot] = nearest.exit;
    makespan = std::max(makespan, release[robot]);
    remaining.reset(chosen);
  }
  return makespan;
}

}  // namespace mrcr
