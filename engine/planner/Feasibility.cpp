#include "engine/planner/Feasibility.hpp"

namespace mrcr {

std::vector<int> neverReachable(MotionCostCache& motion) {
  const int n = motion.instance().size();
  ObjectSet present = ObjectSet::firstN(n);
  for (bool progress = true; progress && !present.empty();) {
    progress = false;
    present.forEach([&](int o) {
      if (motion.queryNearest(o, present).answer->reachable) {  // from any home (MODEL.md "Reachable")
        present.reset(o);
        progress = true;
      }
    });
  }
  std::vector<int> stuck;
  present.forEach([&](int o) { stuck.push_back(o); });
  return stuck;
}

std::vector<HomeCover> objectsCoveringHomes(const Instance& in) {
  std::vector<HomeCover> covers;
  for (int e = 0; e < static_cast<int>(in.exits.size()); ++e)
    for (int o = 0; o < in.size(); ++o)
      if (in.objects[o].distanceTo(in.home(e)) < in.robot.radius) covers.push_back({o, e});
  return covers;
}

std::string describeHomeCovers(const Instance& in) {
  std::string text;
  for (const HomeCover& c : objectsCoveringHomes(in))
    text += (text.empty() ? " (" : "; ") + std::string("object id ") + std::to_string(in.objects[c.object].id) +
            " covers the home of exits[" + std::to_string(c.exit) + "]";
  return text.empty() ? text : text + ")";
}

}  // namespace mrcr
