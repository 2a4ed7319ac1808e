// The single-robot optimum T1 with several exits (MODEL.md "Reachable": the least makespan for
// k = 1 of plans whose trips go out by a shortest path from the exit the robot is at and come
// back by a shortest path, in the free space after the lift, to the exit of their choice).
// DP over (remaining set R, exit a the robot is at), as the CRP study the paper builds on
// (Tang & Yu) does over R alone, the exit being the one piece of history a trip depends on:
//   T(R, a) = min over o reachable from a in R, exits b reachable from o's grasp point in R \ {o}
//             of (d_a(o, R) + back_b(o, R \ {o})) / v + pick + drop + T(R \ {o}, b),
// T({}, a) = 0, T1 = T(all, 0) (robot 0 starts at exit 0). The costs are the motion cache's
// queries the timing model makes for such a trip (MotionCostCache::query and queryReturn), so a
// k = 1 plan of this order and these exits through TimingModel has makespan T1 (up to travel-time
// rounding). The pile rules of the one-exit DP (SingleRobotOptimum.hpp) do not carry over, so the
// states are up to 2^n E and instances above kMaxObjectsSeveralExits are refused.
#include <cmath>
#include <unordered_map>

#include "heuristics/SingleRobotOptimum.hpp"

namespace mrcr {
namespace {

struct ExitDpStop {
  T1Status status;
};

struct ExitDpState {
  ObjectSet remaining;
  int exit;
  bool operator==(const ExitDpState&) const = default;
};
struct ExitDpStateHash {
  std::size_t operator()(const ExitDpState& s) const {
    return ObjectSetHash{}(s.remaining) ^ (static_cast<std::size_t>(s.exit) * 0x9E3779B97F4A7C15ULL);
  }
};

class SeveralExitDp {
 public:
  SeveralExitDp(MotionCostCache& motion, const Termination& term) : motion_(motion), term_(term) {
    const Instance& in = motion.instance();
    fixed_ = in.robot.pick_time + in.robot.drop_time;
    speed_ = in.robot.max_speed;
    exits_ = in.exitCount();
  }

  double solve(const ObjectSet& r, int a) {
    if (r.empty()) return 0;
    if (polls_++ % 1024 == 0) {
      if (term_.expired()) throw ExitDpStop{T1Status::Timeout};
      if (!term_.memoryAllows(memo_.size() * kBytesPerState)) throw ExitDpStop{T1Status::OutOfMemory};
    }
    const ExitDpState key{r, a};
    if (auto it = memo_.find(key); it != memo_.end()) return it->second.cost;
    Entry e;
    r.forEach([&](int o) {
      const MotionResult& out = motion_.query(o, r, a);
      if (!out.reachable) return;
      const ObjectSet rest = r.without(o);
      for (int b = 0; b < exits_; ++b) {
        const MotionResult& back = motion_.queryReturn(out, o, rest, b);
        if (!back.reachable) continue;
        const double c = (out.length + back.length) / speed_ + fixed_ + solve(rest, b);
        if (c < e.cost) e = {c, o, b};
      }
    });
    memo_.emplace(key, e);  // +inf when nothing can be removed from here (the robot is shut in)
    return e.cost;
  }

  void recover(ObjectSet r, int a, SingleRobotSolution& s) const {
    while (!r.empty()) {
      const Entry& e = memo_.at({r, a});
      s.order.push_back(e.object);
      s.exits.push_back(e.exit);
      r.reset(e.object);
      a = e.exit;
    }
  }

  std::uint64_t states() const { return memo_.size(); }

 private:
  struct Entry {
    double cost = INFINITY;
    int object = -1, exit = -1;  // the first trip of an optimal completion
  };
  static constexpr std::size_t kBytesPerState = sizeof(ExitDpState) + sizeof(Entry) + 3 * sizeof(void*);

  MotionCostCache& motion_;
  const Termination& term_;
  double fixed_ = 0, speed_ = 1;
  int exits_ = 1;
  std::unordered_map<ExitDpState, Entry, ExitDpStateHash> memo_;
  std::uint64_t polls_ = 0;
};

}  // namespace

T1Outcome solveSingleRobotExits(MotionCostCache& motion, const Termination& termination) {
  T1Outcome out;
  const int n = motion.instance().size();
  if (n > kMaxObjectsSeveralExits) {
    out.status = T1Status::TooLarge;
    return out;
  }
  SeveralExitDp dp(motion, termination);
  const ObjectSet all = ObjectSet::firstN(n);
  try {
    const double t1 = dp.solve(all, 0);
    if (!std::isfinite(t1)) {
      out.status = T1Status::Infeasible;
      return out;
    }
    SingleRobotSolution s;
    s.t1 = t1;
    dp.recover(all, 0, s);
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
