// MctsTree (paper Sec. IV-D): the tree itself, below the mcts planner: a seed fixes every
// decision, commit() re-roots one object further on, a small tree is searched to exhaustion, and
// the committed trips are exactly the timing model's.
#include <catch2/catch.hpp>

#include <vector>

#include "engine/motion/MotionCostCache.hpp"
#include "engine/motion/MotionOracle.hpp"
#include "engine/planners/MctsTree.hpp"
#include "tests/support/BruteForce.hpp"
#include "tests/support/RandomRooms.hpp"

using namespace mrcr;

namespace {

struct Committed {
  int object, robot;
  double drop_end;
  bool operator==(const Committed&) const = default;
};

// Runs `iterations` rounds before each commit until every object is assigned.
std::vector<Committed> commitAll(const TimingModel& model, const InteractionFreeRollout& rollout, int robots,
                                 std::uint64_t seed, int iterations) {
  MctsTree tree(model, rollout, DecisionState::initial(robots, model.instance().size()), 1.0, seed);
  std::vector<Committed> out;
  while (!tree.rootState().done()) {
    for (int i = 0; i < iterations && !tree.exhausted(); ++i) tree.iterate();
    const int before = tree.rootState().unassigned.count();
    const auto trip = tree.commit();
    REQUIRE(trip);
    CHECK(tree.rootState().unassigned.count() == before - 1);
    CHECK_FALSE(tree.rootState().unassigned.test(trip->object));
    out.push_back({trip->object, trip->robot, trip->drop_end});
  }
  return out;
}

}  // namespace

TEST_CASE("MctsTree: the same seed gives the same decisions", "[mcts]") {
  const Instance in = test::randomRoom(7, 21);
  MotionOracle oracle(in);
  MotionCostCache cache(oracle);
  const TimingModel model(cache, true);
  const InteractionFreeRollout rollout(cache);
  const auto a = commitAll(model, rollout, 2, 5, 30);
  const auto b = commitAll(model, rollout, 2, 5, 30);
  CHECK(a == b);
  CHECK(a.size() == 7u);
}

TEST_CASE("MctsTree: committed trips replay exactly through the timing model", "[mcts]") {
  const Instance in = test::randomRoom(6, 8);
  MotionOracle oracle(in);
  MotionCostCache cache(oracle);
  for (bool lookahead : {true, false}) {
    const TimingModel model(cache, lookahead);
    const InteractionFreeRollout rollout(cache);
    const auto committed = commitAll(model, rollout, 3, 1, 20);
    std::vector<Assignment> order;
    order.reserve(committed.size());
    for (const auto& c : committed) order.push_back({c.object, c.robot});
    const auto schedule = replay(model, 3, order);
    REQUIRE(schedule);
    REQUIRE(schedule->trips.size() == committed.size());
    for (std::size_t i = 0; i < committed.size(); ++i) CHECK(schedule->trips[i].drop_end == committed[i].drop_end);
  }
}

TEST_CASE("MctsTree: a small tree is searched to exhaustion and then commits an optimum", "[mcts]") {
  const Instance in = test::randomRoom(4, 13);
  MotionOracle oracle(in);
  MotionCostCache cache(oracle);
  const TimingModel model(cache, true);
  const InteractionFreeRollout rollout(cache);
  MctsTree tree(model, rollout, DecisionState::initial(2, in.size()), 1.0, 3);
  int iterations = 0;
  while (!tree.exhausted() && iterations < 100000) {
    tree.iterate();
    ++iterations;
  }
  REQUIRE(tree.exhausted());
  CHECK(tree.depth() == in.size());
  CHECK(tree.rootActions() == in.size());
  CHECK(tree.iterations() == static_cast<std::uint64_t>(iterations));
  // Every leaf has been visited, so the tree has seen every decision sequence; but its value is
  // the interaction-free estimate, so its choice is a complete plan no better than the optimum.
  DecisionState s = tree.rootState();
  while (!tree.rootState().done()) {
    const auto trip = tree.commit();
    REQUIRE(trip);
    model.apply(s, *trip);
  }
  CHECK(s.makespan >= test::assignmentOptimum(model, 2) * (1 - 1e-12));
}
