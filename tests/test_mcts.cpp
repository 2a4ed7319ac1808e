// mcts (paper Sec. IV-D): valid plans, reproducible for a seed whatever the
// thread count, never worse than its greedy incumbent, and honest about which plan it returned.
#include <catch2/catch.hpp>

#include "engine/plan/PlanJson.hpp"
#include "engine/planner/Solve.hpp"
#include "instances/generator/InstanceGenerator.hpp"
#include "tools/validate/Validator.hpp"

using namespace mrcr;

namespace {

Plan runMcts(const Instance& in, int k, bool lookahead, int threads, std::uint64_t seed,
             nlohmann::json options = nlohmann::json::object()) {
  SolveSettings settings;
  settings.planner = "mcts";
  settings.request.robots = k;
  settings.request.lookahead = lookahead;
  settings.request.seed = seed;
  settings.request.limits.time_s = 120;  // far above need: no decision may be cut by the clock
  settings.request.limits.threads = threads;
  settings.request.options = std::move(options);
  settings.t1_time_share = 0;
  Plan p = solveInstance(in, settings).plan;  // not const: returned by move
  const ValidationReport report = validatePlan(in, p);
  for (const Violation& v : report.violations) UNSCOPED_INFO(describe(v));
  REQUIRE(report.valid());
  REQUIRE(p.status == PlanStatus::Solved);
  REQUIRE(p.stats.value("time_limited_decisions", 1) == 0);
  return p;
}

}  // namespace

TEST_CASE("mcts plans are valid and the same for a seed on 1 and 2 threads", "[mcts][parallel]") {
  const Instance in = generateInstance({LayoutKind::Pile, 10, 4, ExitWidth::Narrow}).instance;
  for (bool lookahead : {true, false}) {
    INFO("lookahead " << lookahead);
    const nlohmann::json pure = {{"incumbent", false}};
    const Plan one = runMcts(in, 3, lookahead, 1, 7, pure);
    const Plan two = runMcts(in, 3, lookahead, 2, 7, pure);
    CHECK(planToJson(one)["trips"] == planToJson(two)["trips"]);
    CHECK(one.makespan == two.makespan);
    CHECK(one.stats["returned"] == "mcts");
  }
}

TEST_CASE("mcts with its incumbent is never worse than greedy", "[mcts]") {
  for (LayoutKind kind : {LayoutKind::Pile, LayoutKind::Scattered}) {
    const Instance in = generateInstance({kind, 12, 2, ExitWidth::Wide}).instance;
    for (int k : {2, 4}) {
      INFO(in.name << " k=" << k);
      SolveSettings g;
      g.planner = "greedy";
      g.request.robots = k;
      g.t1_time_share = 0;
      const Plan greedy = solveInstance(in, g).plan;
      const Plan mcts = runMcts(in, k, true, 1, 1);
      CHECK(mcts.makespan <= greedy.makespan * (1 + 1e-12));
      CHECK(mcts.stats["mcts_makespan"].get<double>() >= mcts.makespan);
    }
  }
}

TEST_CASE("mcts rejects unknown and ill-typed options", "[mcts]") {
  const Instance in = generateInstance({LayoutKind::Scattered, 5, 1, ExitWidth::Narrow}).instance;
  SolveSettings s;
  s.planner = "mcts";
  s.request.options = {{"iterationz", 3}};
  CHECK_THROWS_WITH(solveInstance(in, s), Catch::Contains("iterationz"));
  s.request.options = {{"incumbent", 3}};
  CHECK_THROWS_WITH(solveInstance(in, s), Catch::Contains("incumbent"));
}
