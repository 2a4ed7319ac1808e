#include "engine/planner/Feasibility.hpp"

namespace mrcr {

std::vector<int> neverReachable(MotionCostCache& motion) {
  const int n = motion.instance().size();
  const MotionOracle& oracle = motion.oracle();
  ObjectSet present = ObjectSet::firstN(n);
  // Rounds of "remove whatever is reachable from some home" (MODEL.md "Reachable"), each through
  // the oracle's reachability proofs, which settle a room of n = 1000 in about one local search
  // per object (ReachabilityProof.hpp) where d(o, S) for every object was an A* across the room
  // each. Objects the proofs leave open are decided by the cache's exact answers, but only when
  // a round proves nothing: the closure is the same whatever the order of removal.
  while (!present.empty()) {
    ObjectSet reachable;
    for (int e = 0; e < oracle.exitCount(); ++e) reachable |= oracle.provablyReachable(present, e);
    if (reachable.empty())
      present.forEach([&](int o) {
        if (reachable.empty() && motion.queryNearest(o, present).answer->reachable) reachable.set(o);
      });
    if (reachable.empty()) break;
    present -= reachable;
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
