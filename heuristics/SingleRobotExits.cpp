// solveSingleRobotExits: the several-exit T1 (SingleRobotOptimum.hpp) by the DP over (remaining
// set, exit) of SeveralExitDp.hpp, within the size its dense table allows.
#include <cmath>
#include <new>
#include <utility>

#include "heuristics/SeveralExitDp.hpp"
#include "heuristics/SingleRobotOptimum.hpp"

namespace mrcr {

int maxObjectsSeveralExits(int exits) {
  int n = 0;
  while (n < kMaxObjectsSeveralExitsAtAll &&
         (std::uint64_t{1} << (n + 1)) * std::uint64_t(exits) <= kMaxSeveralExitStates)
    ++n;
  return n;
}

T1Outcome solveSingleRobotExits(MotionCostCache& motion, const Termination& termination) {
  T1Outcome out;
  const int n = motion.instance().size();
  const int exits = motion.instance().exitCount();
  if (n > maxObjectsSeveralExits(exits) || exits > kMaxExitsInDp) {
    out.status = T1Status::TooLarge;
    return out;
  }
  try {
    SeveralExitDp dp(motion, termination);
    const double t1 = dp.solve();
    if (!std::isfinite(t1)) {
      out.status = T1Status::Infeasible;
      return out;
    }
    SingleRobotSolution s;
    s.t1 = t1;
    dp.recover(s);
    s.states = dp.states();
    out.solution = std::move(s);
  } catch (const ExitDpStop& stop) {
    out.status = stop.status;
  } catch (const std::bad_alloc&) {
    out.status = T1Status::OutOfMemory;
  }
  return out;
}

}  // namespace mrcr
