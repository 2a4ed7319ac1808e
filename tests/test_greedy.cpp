// Greedy best-first (paper Sec. IV-C) with and without lookahead (paper Fig. 3).
// Every plan is checked by the independent validator.
#include <catch2/catch.hpp>

#include "engine/planner/Solve.hpp"
#include "instances/generator/InstanceGenerator.hpp"
#include "tests/support/Rooms.hpp"
#include "tools/validate/Validator.hpp"

using namespace mrcr;

namespace {

Plan solveValid(const Instance& in, const std::string& planner, int k, bool lookahead) {
  SolveSettings settings;
  settings.planner = planner;
  settings.request.robots = k;
  settings.request.lookahead = lookahead;
  settings.request.limits.time_s = 60;
  const SolveOutcome out = solveInstance(in, settings);
  const ValidationReport report = validatePlan(in, out.plan);
  for (const Violation& v : report.violations) UNSCOPED_INFO(describe(v));
  REQUIRE(report.valid());
  return out.plan;
}

}  // namespace

TEST_CASE("greedy on the paper's Fig. 3: lookahead goes straight through a bar being lifted", "[greedy]") {
  // A long bar across the room (x 1..9 at y = 3) and a box behind it. Robot 0 takes the bar
  // (closest); robot 1 gets the box. Without lookahead it detours around the bar's end (about
  // 10 m); with lookahead it drives straight, waits before the bar's footprint until the lift
  // and arrives earlier (about 9 m of driving and waiting), as in the paper's Fig. 3.
  Instance in = test::emptyRoom();
  in.name = "fig3";
  const int bar = test::addBox(in, 5.0, 3.0, 8.0, 0.2);
  const int box = test::addBox(in, 5.0, 4.5, 0.4, 0.2);
  const Plan on = solveValid(in, "greedy", 2, true);
  const Plan off = solveValid(in, "greedy", 2, false);
  REQUIRE(on.status == PlanStatus::Solved);
  REQUIRE(off.status == PlanStatus::Solved);
  const auto tripOf = [](const Plan& p, int id) {
    for (const Trip& t : p.trips)
      if (t.object == id) return t;
    FAIL("no trip for object " << id);
    return Trip{};
  };
  const Trip onBar = tripOf(on, bar), onBox = tripOf(on, box), offBox = tripOf(off, box);
  CHECK(onBar.robot != onBox.robot);
  CHECK(onBox.path.front().t < onBar.lift);  // left before the bar was gone
  CHECK(onBox.path.back().t > onBar.lift);   // and reached the box after the lift
  CHECK(onBox.path.back().t < offBox.path.back().t);
  CHECK(on.makespan < off.makespan);
}

TEST_CASE("greedy plans are valid on generated instances for k = 1..4, both lookahead settings", "[greedy]") {
  for (LayoutKind kind : {LayoutKind::Cluttered, LayoutKind::Pile, LayoutKind::Scattered})
    for (std::uint64_t seed : {1u, 2u}) {
      const Instance in = generateInstance({kind, 12, seed, ExitWidth::Narrow}).instance;
      for (int k = 1; k <= 4; ++k)
        for (bool lookahead : {true, false}) {
          INFO(in.name << " k=" << k << " lookahead=" << lookahead);
          const Plan p = solveValid(in, "greedy", k, lookahead);
          CHECK(p.status == PlanStatus::Solved);
          CHECK(p.trips.size() == in.objects.size());
          CHECK(p.makespan >= p.lower_bound * (1 - 1e-9));
          // One robot cannot beat the single-robot optimum.
          if (k == 1 && p.single_robot_optimum) CHECK(p.makespan >= *p.single_robot_optimum * (1 - 1e-9));
        }
    }
}

TEST_CASE("crp-dp deals the optimal single-robot order, with one robot it is T1", "[greedy]") {
  const Instance in = generateInstance({LayoutKind::Pile, 10, 3, ExitWidth::Narrow}).instance;
  const Plan one = solveValid(in, "crp-dp", 1, true);
  REQUIRE(one.single_robot_optimum);
  CHECK(one.makespan == Approx(*one.single_robot_optimum).epsilon(1e-9));
  const Plan two = solveValid(in, "crp-dp", 2, true);
  CHECK(two.makespan <= one.makespan * (1 + 1e-9));
}
