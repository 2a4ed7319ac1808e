#include "engine/planner/Feasibility.hpp"

namespace mrcr {

std::vector<int> neverReachable(MotionCostCache& motion) {
  const int n = motion.instance().size();
  ObjectSet present = ObjectSet::firstN(n);
  for (bool progress = true; progress && !present.empty();) {
    progress = false;
    present.forEach([&](int o) {
      if (motion.query(o, present).reachable) {
        present.reset(o);
        progress = true;
      }
    });
  }
  std::vector<int> stuck;
  present.forEach([&](int o) { stuck.push_back(o); });
  return stuck;
}

}  // namespace mrcr
