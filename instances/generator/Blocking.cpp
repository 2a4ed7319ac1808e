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

std::vector<bool> startReachable(const MotionOracle& oracle) {
  const int n = oracle.instance().size();
  const ObjectSet all = ObjectSet::firstN(n);
  ObjectSet proven;
  for (int e = 0; e < oracle.exitCount(); ++e) proven |= oracle.provablyReachable(all, e);
  std::vector<bool> reachable(n);
  for (int o = 0; o < n; ++o) {
    reachable[o] = proven.test(o);
    for (int e = 0; e < oracle.exitCount() && !reachable[o]; ++e) reachable[o] = oracle.compute(o, all, e).reachable;
  }
  return reachable;
}

double unreachableShare(const std::vector<bool>& reachable) {
  if (reachable.empty()) return 0.0;
  const auto blocked = std::count(reachable.begin(), reachable.end(), false);
  return static_cast<double>(blocked) / static_cast<double>(reachable.size());
}

bool clearableByGreedyRemoval(const MotionOracle& oracle, int exit) {
  ObjectSet present = ObjectSet::firstN(oracle.instance().size());
  // Each round removes at once everything its proofs reach (ReachabilityProof.hpp; rather than
  // one object per round): the same answer by monotonicity, as removing an object never makes
  // another unreachable. Where a round proves nothing, compute() decides, and the first object
  // it finds reachable goes; none left reachable is a dead end.
  while (!present.empty()) {
    ObjectSet reachable = oracle.provablyReachable(present, exit);
    if (reachable.empty()) {
      present.forEach([&](int o) {
        if (reachable.empty() && oracle.compute(o, present, exit).reachable) reachable.set(o);
      });
      if (reachable.empty()) return false;
    }
    present -= reachable;
  }
  return true;
}

bool reachableFromSomeHome(const MotionOracle& oracle, int o, const ObjectSet& present) {
  for (int e = 0; e < oracle.exitCount(); ++e)
    if (oracle.compute(o, present, e).reachable) return true;
  return false;
}

std::vector<int> blockedBy(const MotionOracle& oracle, int o, const ObjectSet& present) {
  ObjectSet kept = ObjectSet().with(o);
  if (reachableFromSomeHome(oracle, o, present) || !reachableFromSomeHome(oracle, o, kept)) return {};
  const std::vector<Object>& objects = oracle.instance().objects;
  std::vector<int> others;
  present.without(o).forEach([&](int i) { others.push_back(i); });
  const auto distance = [&](int i) { return (objects[i].center - objects[o].center).squaredNorm(); };
  std::stable_sort(others.begin(), others.end(), [&](int a, int b) { return distance(a) > distance(b); });
  // Put back in that order, a run at a time: a run that leaves o reachable all together is kept
  // all together, which is what putting its members back one by one keeps (each of those sets
  // lies inside the run's, and fewer objects never make o unreachable); a run that does not is
  // halved down to the one object that is a blocker. Runs double while they succeed, so the far
  // objects (nearly all of a large room) cost a few calls, not one each.
  std::vector<int> blockers;
  std::size_t run = 1;
  for (std::size_t i = 0; i < others.size();) {
    const std::size_t len = std::min(run, others.size() - i);
    ObjectSet trial = kept;
    for (std::size_t j = i; j < i + len; ++j) trial.set(others[j]);
    if (reachableFromSomeHome(oracle, o, trial)) {
      kept = std::move(trial);
      i += len;
      run *= 2;
    } else if (len == 1) {
      blockers.push_back(others[i++]);
      run = 1;
    } else {
      run = len / 2;
    }
  }
  std::sort(blockers.begin(), blockers.end());
  return blockers;
}

}  // namespace mrcr
