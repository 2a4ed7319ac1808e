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
  for (int o = 0; o < in.size(); ++o) minLength_.push_back(motion.oracle().minimalLength(o));
  byMinLength_.resize(in.size());
  std::iota(byMinLength_.begin(), byMinLength_.end(), 0);
  std::stable_sort(byMinLength_.begin(), byMinLength_.end(),
                   [&](int a, int b) { return minLength_[a] < minLength_[b]; });
}

double InteractionFreeRollout::makespan(const DecisionState& state) const {
  thread_local std::vector<double> release;
  release = state.release;
  ObjectSet remaining = state.unassigned;
  double makespan = state.makespan;
  while (!remaining.empty()) {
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

}  // namespace mrcr
