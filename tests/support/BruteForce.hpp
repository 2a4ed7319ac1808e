// The least makespan over every removal order with every robot assignment (k^n per order),
// replayed through the timing model: what any dispatcher over the model's decision epochs could
// reach. For tiny instances only (n! k^n replays).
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
  int assignments = 1;
  for (int i = 0; i < n; ++i) assignments *= robots;
  double best = INFINITY;
  do {
    for (int a = 0; a < assignments; ++a) {
      std::vector<Assignment> seq;
      for (int i = 0, code = a; i < n; ++i, code /= robots) seq.push_back({order[i], code % robots});
      if (const auto s = replay(model, robots, seq)) best = std::min(best, s->makespan);
    }
  } while (std::next_permutation(order.begin(), order.end()));
  return best;
}

}  // namespace mrcr::test
