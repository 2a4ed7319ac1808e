// The least makespan over every removal order with every robot assignment (k^n per order) and,
// with several exits, every sequence of return exits (E^n more), replayed through the timing
// model: what any dispatcher over the model's decision epochs could reach. For tiny instances
// only (n! k^n E^n replays).
#pragma once
#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "engine/timing/TimingModel.hpp"

namespace mrcr::test {

inline double assignmentOptimum(const TimingModel& model, int robots) {
  const int n = model.instance().size();
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  const int exits = model.instance().exitCount();
  int assignments = 1, exitSequences = 1;
  for (int i = 0; i < n; ++i) assignments *= robots;
  if (exits > 1)
    for (int i = 0; i < n; ++i) exitSequences *= exits;
  double best = INFINITY;
  do {
    for (int a = 0; a < assignments; ++a)
      for (int x = 0; x < exitSequences; ++x) {
        std::vector<Assignment> seq;
        for (int i = 0, code = a, exit = x; i < n; ++i, code /= robots, exit /= exits)
          seq.push_back({order[i], code % robots, exits > 1 ? exit % exits : kBestExit});
        if (const auto s = replay(model, robots, seq)) best = std::min(best, s->makespan);
      }
  } while (std::next_permutation(order.begin(), order.end()));
  return best;
}

}  // namespace mrcr::test
