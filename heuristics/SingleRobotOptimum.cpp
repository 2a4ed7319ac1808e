#include "heuristics/SingleRobotOptimum.hpp"

#include <cmath>
#include <unordered_map>

namespace mrcr {
namespace {

struct Stop {
  T1Status status;
};

class SingleRobotDp {
 public:
  SingleRobotDp(MotionCostCache& motion, const Termination& term) : motion_(motion), term_(term) {
    const Instance& in = motion.instance();
    fixed_ = in.robot.pick_time + in.robot.drop_time;
    speed_ = in.robot.max_speed;
    for (int o = 0; o < in.size(); ++o) minLength_.push_back(motion.oracle().minimalLength(o));
  }

  double cost(double length) const { return 2 * length / speed_ + fixed_; }

  // Rule 2: strips the objects whose cost is final; returns their cost, appends them to `order`.
  double stripForced(ObjectSet& r, std::vector<int>* order) {
    double total = 0;
    for (bool again = true; again;) {
      again = false;
      r.forEach([&](int o) {
        if (!r.test(o)) return;
        const MotionResult& m = motion_.query(o, r);
        if (m.reachable && m.length <= minLength_[o] * (1 + 1e-12)) {
          total += cost(m.length);
          r.reset(o);
          if (order) order->push_back(o);
          again = true;
        }
      });
    }
    return total;
  }

  // Rule 3: the dependency components of r (a single component if any object is unreachable).
  std::vector<ObjectSet> components(const ObjectSet& r) {
    std::vector<int> members;
    std::vector<ObjectSet> dep;
    bool blocked = false;
    r.forEach([&](int o) {
      const MotionResult& m = motion_.query(o, r);
      blocked |= !m.reachable;
      members.push_back(o);
      dep.push_back((m.care & r).with(o));
    });
    if (blocked) return {r};
    std::vector<ObjectSet> comps;
    std::vector<bool> used(members.size(), false);
    for (std::size_t i = 0; i < members.size(); ++i) {
      if (used[i]) continue;
      ObjectSet comp = dep[i];
      used[i] = true;
      for (bool grew = true; grew;) {  // close under "depends on" in both directions
        grew = false;
        for (std::size_t j = 0; j < members.size(); ++j) {
          if (used[j] || !(comp.test(members[j]) || dep[j].intersects(comp))) continue;
          comp |= dep[j];
          used[j] = grew = true;
        }
      }
      comps.push_back(comp);
    }
    return comps;
  }

  // Optimal cost of removing exactly the objects of r when only they stand.
  double solve(ObjectSet r) {
    if (polls_++ % 1024 == 0) {  // the first call polls too: a spent budget stops at once
      if (term_.expired()) throw Stop{T1Status::Timeout};
      if (!term_.memoryAllows(memo_.size() * kBytesPerState)) throw Stop{T1Status::OutOfMemory};
    }
    double total = stripForced(r, nullptr);
    if (r.empty()) return total;
    if (auto it = memo_.find(r); it != memo_.end()) return total + it->second.cost;
    Entry e;
    const auto comps = components(r);
    if (comps.size() > 1) {
      e.cost = 0;
      for (const auto& c : comps) e.cost += solve(c);
      e.choice = -1;
    } else {
      r.forEach([&](int o) {
        const MotionResult& m = motion_.query(o, r);
        if (!m.reachable) return;
        const double c = cost(m.length) + solve(r.without(o));
        if (c < e.cost) {
          e.cost = c;
          e.choice = o;
        }
      });
      if (!std::isfinite(e.cost)) throw Stop{T1Status::Infeasible};
    }
    memo_.emplace(r, e);
    return total + e.cost;
  }

  void recoverOrder(ObjectSet r, std::vector<int>& order) {
    stripForced(r, &order);
    if (r.empty()) return;
    const Entry& e = memo_.at(r);
    if (e.choice >= 0) {
      order.push_back(e.choice);
      recoverOrder(r.without(e.choice), order);
    } else {
      for (const auto& c : components(r)) recoverOrder(c, order);
    }
  }

  std::uint64_t states() const { return memo_.size(); }

 private:
  struct Entry {
    double cost = INFINITY;
    int choice = -1;  // the object removed first, or -1: split into independent piles
  };
  // A node of std::unordered_map<ObjectSet, Entry>: key, value, next pointer, hash, bucket slot.
  static constexpr std::size_t kBytesPerState = sizeof(ObjectSet) + sizeof(Entry) + 3 * sizeof(void*);

  MotionCostCache& motion_;
  const Termination& term_;
  double fixed_ = 0, speed_ = 1;
  std::vector<double> minLength_;
  std::unordered_map<ObjectSet, Entry, ObjectSetHash> memo_;
  std::uint64_t polls_ = 0;
};

}  // namespace

T1Outcome solveSingleRobot(MotionCostCache& motion, const Termination& termination) {
  if (motion.instance().exitCount() > 1) return solveSingleRobotExits(motion, termination);
  SingleRobotDp dp(motion, termination);
  const ObjectSet all = ObjectSet::firstN(motion.instance().size());
  T1Outcome out;
  try {
    SingleRobotSolution s;
    s.t1 = dp.solve(all);
    dp.recoverOrder(all, s.order);
    s.states = dp.states();
    out.solution = std::move(s);
  } catch (const Stop& stop) {
    out.status = stop.status;
  } catch (const std::bad_alloc&) {
    out.status = T1Status::OutOfMemory;
  }
  return out;
}

}  // namespace mrcr
