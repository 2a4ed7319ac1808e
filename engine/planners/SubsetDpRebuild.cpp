#include "engine/planners/SubsetDpRebuild.hpp"

#include <algorithm>
#include <numeric>

#include "engine/planners/GreedyRule.hpp"
#include "engine/planners/SubPlanFront.hpp"

namespace mrcr {
namespace {

// The robot of each step as the DP's float timeline sees it (RobotChoice::DpRobot).
std::vector<int> dpRobots(MotionCostCache& motion, int robots, const std::vector<SubsetDpStep>& steps) {
  const Instance& in = motion.instance();
  const SubPlanModel model(robots, pooledExitCapacity(in), in.robot.max_speed, in.robot.pick_time, in.robot.drop_time);
  std::vector<SubPlanTime> v(model.stride(), 0), next(model.stride());
  std::vector<int> bySlot(robots);
  std::iota(bySlot.begin(), bySlot.end(), 0);
  ObjectSet present = ObjectSet::firstN(in.size());
  std::vector<int> out;
  for (const SubsetDpStep& s : steps) {
    const MotionResult& m = *motion.queryNearest(s.object, present).answer;
    if (!m.reachable) break;  // the replay stops here too
    const int robot = bySlot[s.slot];
    out.push_back(robot);
    const int pos = model.extend(v.data(), s.slot, model.tripTime(m.length), next.data());
    bySlot.erase(bySlot.begin() + s.slot);
    bySlot.insert(bySlot.begin() + pos, robot);
    v.swap(next);
    present.reset(s.object);
  }
  return out;
}

int robotOfRank(const DecisionState& state, int slot) {
  std::vector<int> order(state.robots());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return state.release[a] < state.release[b]; });
  return order[slot];
}

}  // namespace

RebuiltPlan rebuildSubPlan(const TimingModel& model, int robots, const std::vector<SubsetDpStep>& steps,
                           RobotChoice choice) {
  const std::vector<int> fixed =
      choice == RobotChoice::DpRobot ? dpRobots(model.motion(), robots, steps) : std::vector<int>{};
  RebuiltPlan plan{{}, model.initialState(robots), 0};
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (choice == RobotChoice::DpRobot && i >= fixed.size()) break;
    const int robot = choice == RobotChoice::DpRobot ? fixed[i] : robotOfRank(plan.state, steps[i].slot);
    const auto tp = model.plan(plan.state, robot, steps[i].object);
    if (!tp) break;
    plan.trips.push_back(model.materialize(*tp));
    model.apply(plan.state, *tp);
    plan.replayed = i + 1;
  }
  return plan;
}

bool completeGreedily(const TimingModel& model, RebuiltPlan& plan) {
  return completeGreedily(model, plan.state, plan.trips);
}

}  // namespace mrcr
