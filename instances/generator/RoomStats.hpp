// RoomStats: what makes one benchmark room differ from another, measured with the motion oracle
// at the start (every object present; MODEL.md "Reachable"): the blocked share, the depth of the
// longest blocking chain and the mean and spread of the single-trip cost 2 d(o, S) / v + pick +
// drop (the summand of T1, MODEL.md "Reachable"). Over a set of rooms, each column's mean, sd and
// coefficient of variation tell whether the rooms of a benchmark are alike (then every planner
// scores alike, paper Sec. VI) or varied. Used by `mrcr stats` and by the generator's tests.
#pragma once
#include <string>
#include <vector>

#include "engine/model/Instance.hpp"

namespace mrcr {

struct RoomStats {
  std::string name;
  int objects = 0;
  double blocked_share = 0;  // unreachable at the start / objects
  // Longest chain o1 blocked by o2 blocked by ... along blockedBy(o, all objects) (Blocking.hpp):
  // 0 when nothing is blocked, 1 when every blocked object is blocked by reachable ones only.
  // blockedBy's minimal sets could in principle point back along a chain; such a link is not
  // followed (a chain never visits an object twice).
  int chain_depth = 0;
  // Single-trip cost (s) over the objects reachable at the start: mean and sample sd (n - 1;
  // 0 with fewer than two reachable objects).
  double trip_mean = 0;
  double trip_sd = 0;
};

RoomStats measureRoom(const Instance& instance);

// Mean, sample sd (n - 1; 0 for one value) and coefficient of variation sd / |mean| (0 when the
// mean is 0) of one column over several rooms.
struct Spread {
  double mean = 0, sd = 0, cv = 0;
};
Spread spreadOf(const std::vector<double>& values);

}  // namespace mrcr
