// Blocking relations between objects from the motion oracle (Blocking.hpp; MODEL.md "Reachable").
#include "instances/generator/Blocking.hpp"

#include <algorithm>

namespace mrcr {

std::vector<MotionResult> startReachability(const MotionOracle& oracle) {
  const int n = oracle.instance().size();
  const ObjectSet all = ObjectSet::firstN(n);
  std::vector<MotionResult> start;
  start.reserve(n);
  for (int o = 0; o < n; ++o) {
    MotionResult nearest = oracle.compute(o, all, 0);
    for (int e = 1; e < oracle.exitCount(); ++e) {
      MotionResult m = oracle.compute(o, all, e);
      if (m.reachable && (!nearest.reachable || m.length < nearest.length)) nearest = std::move(m);
    }
    start.push_back(std::move(nearest));
  }
  return start;
}

double unreachableShare(const std::vector<MotionResult>& start) {
  if (start.empty()) return 0.0;
  const auto blocked = std::count_if(start.begin(), start.end(), [](const MotionResult& m) { return !m.reachable; });
  return static_cast<double>(blocked) / static_cast<double>(start.size());
}

bool clearableByGreedyRemoval(const MotionOracle& oracle, int exit) {
  ObjectSet present = ObjectSet::firstN(oracle.instance().size());
  // Each round removes everything reachable at once (rather than one object per round): the
  // same answer by monotonicity, with n oracle calls per round instead of per removal.
  while (!present.empty()) {
    ObjectSet reachable;
    present.forEach([&](int o) {
      if (oracle.compute(o, present, exit).reachable) reachable.set(o);
    });
    if (reachable.empty()) return false;
    present -= reachable;
  }
  return true;
}

std::vector<int> blockedBy(const MotionOracle& oracle, int o, const ObjectSet& present) {
  ObjectSet kept = ObjectSet().with(o);
  if (oracle.compute(o, present).reachable || !oracle.compute(o, kept).reachable) return {};
  const std::vector<Object>& objects = oracle.instance().objects;
  std::vector<int> others;
  present.without(o).forEach([&](int i) { others.push_back(i); });
  const auto distance = [&](int i) { return (objects[i].center - objects[o].center).squaredNorm(); };
  std::stable_sort(others.begin(), others.end(), [&](int a, int b) { return distance(a) > distance(b); });
  std::vector<int> blockers;
  for (int i : others) {
    if (oracle.compute(o, kept.with(i)).reachable)
      kept.set(i);
    else
      blockers.push_back(i);
  }
  std::sort(blockers.begin(), blockers.end());
  return blockers;
}

}  // namespace mrcr
