// Room statistics from the motion oracle (RoomStats.hpp; MODEL.md "Reachable").
#include "instances/generator/RoomStats.hpp"

#include <algorithm>
#include <cmath>

#include "engine/motion/MotionOracle.hpp"
#include "instances/generator/Blocking.hpp"

namespace mrcr {

namespace {

// Longest chain from `o` through `blockers`, memoised. `onChain` marks the chain being followed
// so that a link back along it is skipped: the graph of minimal blockers need not be acyclic.
// (With a cycle the memo may then undercount a chain through it; every value is the length of a
// real chain.)
int chainFrom(int o, const std::vector<std::vector<int>>& blockers, std::vector<int>& depth,
              std::vector<char>& onChain) {
  if (depth[o] >= 0) return depth[o];
  if (blockers[o].empty()) return depth[o] = 0;
  onChain[o] = 1;
  int best = 0;
  for (int b : blockers[o])
    if (!onChain[b]) best = std::max(best, chainFrom(b, blockers, depth, onChain));
  onChain[o] = 0;
  return depth[o] = best + 1;
}

}  // namespace

RoomStats measureRoom(const Instance& instance) {
  const MotionOracle oracle(instance);
  const std::vector<MotionResult> start = startReachability(oracle);
  const int n = instance.size();
  const ObjectSet all = ObjectSet::firstN(n);
  RoomStats s;
  s.name = instance.name;
  s.objects = n;
  s.blocked_share = unreachableShare(start);

  std::vector<std::vector<int>> blockers(n);
  for (int o = 0; o < n; ++o)
    if (!start[o].reachable) blockers[o] = blockedBy(oracle, o, all);
  std::vector<int> depth(n, -1);
  std::vector<char> onChain(n, 0);
  for (int o = 0; o < n; ++o) s.chain_depth = std::max(s.chain_depth, chainFrom(o, blockers, depth, onChain));

  std::vector<double> trips;
  const RobotSpec& robot = instance.robot;
  for (const MotionResult& m : start)
    if (m.reachable) trips.push_back(2 * m.length / robot.max_speed + robot.pick_time + robot.drop_time);
  const Spread trip = spreadOf(trips);
  s.trip_mean = trip.mean;
  s.trip_sd = trip.sd;
  return s;
}

Spread spreadOf(const std::vector<double>& values) {
  Spread s;
  if (values.empty()) return s;
  double sum = 0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(values.size());
  double squares = 0;
  for (double v : values) squares += (v - s.mean) * (v - s.mean);
  s.sd = values.size() > 1 ? std::sqrt(squares / static_cast<double>(values.size() - 1)) : 0;
  s.cv = s.mean != 0 ? s.sd / std::abs(s.mean) : 0;
  return s;
}

}  // namespace mrcr
