// The subset DP planners dp and dp-pareto (engine/planners/SubsetDp*; paper Sec. IV-B, Alg. 1):
// the combinatorial numbering, the DP against brute force over its own
// cost model, validity of the rebuilt plans, k = 1 against T1, dp-pareto against dp, the memory
// refusal and the timeout fallback. Every plan made here goes through the validator.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <random>

#include "engine/planner/Solve.hpp"
#include "engine/planners/SubPlanFront.hpp"
#include "engine/planners/SubsetDp.hpp"
#include "engine/planners/SubsetDpRebuild.hpp"
#include "engine/planners/SubsetNumbering.hpp"
#include "heuristics/SingleRobotOptimum.hpp"
#include "instances/generator/InstanceGenerator.hpp"
#include "tests/support/GeneratedRooms.hpp"
#include "tests/support/RandomRooms.hpp"
#include "tools/validate/Validator.hpp"

using namespace mrcr;

namespace {

std::string violations(const ValidationReport& r) {
  std::string out;
  for (const Violation& v : r.violations) out += describe(v) + "\n";
  return out;
}

void requireValid(const Instance& in, const Plan& plan) {
  const ValidationReport r = validatePlan(in, plan);
  INFO(violations(r));
  REQUIRE(r.trips_checked);
  REQUIRE(r.valid());
  REQUIRE(plan.trips.size() == static_cast<std::size_t>(in.size()));
  CHECK(plan.makespan == Approx(r.makespan).epsilon(1e-12));
}

SolveOutcome solveWith(const Instance& in, const std::string& planner, int robots, bool lookahead, int threads = 1,
                       double memoryMb = 0, nlohmann::json options = nlohmann::json::object()) {
  SolveSettings st;
  st.planner = planner;
  st.request.robots = robots;
  st.request.lookahead = lookahead;
  st.request.limits.threads = threads;
  st.request.limits.memory_mb = memoryMb;
  st.request.options = std::move(options);
  st.t1_time_share = 0;  // the tests that need T1 compute it themselves
  return solveInstance(in, st);
}

// The least makespan of SubPlanModel over every valid removal order and every robot slot
// sequence: what the DP approximates, and what an uncapped dp-pareto must find exactly.
double bruteForceModelOptimum(MotionCostCache& cache, int robots) {
  const Instance& in = cache.instance();
  const SubPlanModel model(robots, in.exits[0].capacity, in.robot.max_speed, in.robot.pick_time, in.robot.drop_time);
  double best = INFINITY;
  std::function<void(const ObjectSet&, const std::vector<SubPlanTime>&)> go = [&](const ObjectSet& left,
                                                                                  const std::vector<SubPlanTime>& v) {
    if (left.empty()) {
      best = std::min<double>(best, model.makespan(v.data()));
      return;
    }
    left.forEach([&](int o) {
      const MotionResult& m = cache.query(o, left);
      if (!m.reachable) return;
      for (int s = 0; s < robots; ++s) {
        std::vector<SubPlanTime> next(v.size());
        model.extend(v.data(), s, model.tripTime(m.length), next.data());
        go(left.without(o), next);
      }
    });
  };
  go(ObjectSet::firstN(in.size()), std::vector<SubPlanTime>(model.stride(), 0));
  return best;
}

}  // namespace

TEST_CASE("SubsetNumbering: rank and unrank are inverse, colex order is numeric order", "[subset_dp]") {
  for (int n : {1, 5, 12}) {
    const SubsetNumbering num(n);
    for (int m = 1; m <= n; ++m) {
      INFO("n " << n << " m " << m);
      std::uint64_t mask = (1ULL << m) - 1;  // the first m-subset
      for (std::uint64_t r = 0; r < num.layerSize(m); ++r) {
        REQUIRE(num.rank(mask) == r);
        REQUIRE(num.unrank(r, m) == mask);
        int bits[64];
        std::uint64_t preds[64];
        REQUIRE(num.predecessorRanks(mask, bits, preds) == m);
        for (int i = 0; i < m; ++i) REQUIRE(preds[i] == num.rank(mask & ~(1ULL << bits[i])));
        const std::uint64_t next = SubsetNumbering::next(mask);
        if (r + 1 < num.layerSize(m)) {
          REQUIRE(next > mask);
          // The incremental walk equals predecessorRanks of the next mask.
          int bits2[64];
          std::uint64_t preds2[64];
          REQUIRE(num.nextPredecessorRanks(mask, m, bits, preds) == next);
          REQUIRE(num.predecessorRanks(next, bits2, preds2) == m);
          for (int i = 0; i < m; ++i) REQUIRE((bits[i] == bits2[i] && preds[i] == preds2[i]));
        }
        mask = next;
      }
    }
  }
  const SubsetNumbering big(62);
  const std::uint64_t mask = (1ULL << 61) | (1ULL << 40) | 0xFFFF;
  CHECK(big.unrank(big.rank(mask), 18) == mask);
}

TEST_CASE("SubPlanFront keeps dp's entry and only non-dominated extras", "[subset_dp]") {
  const SubPlanModel model(2, 2, 1.0, 0, 0);
  SubPlanFront front(model, 3);
  const SubPlanTime a[] = {5, 9}, b[] = {6, 8}, c[] = {5.5, 8.5}, d[] = {6, 9}, e[] = {3, 11};
  front.offerChain(a, {0, 0, 0});
  front.offerExtra(a, {0, 0, 0});
  front.offerExtra(b, {1, 0, 0});
  front.offerExtra(d, {2, 0, 0});  // dominated by b
  front.offerExtra(c, {3, 0, 0});  // cap: replaces the worst extra by makespan (a: 9)
  front.offerExtra(e, {4, 0, 0});  // worse than both extras by makespan: rejected
  front.finish();
  REQUIRE(front.size() == 3);
  CHECK(front.back(0).object == 0);  // entry 0 survives, though it is not among the best extras
  std::vector<int> extras{front.back(1).object, front.back(2).object};
  std::sort(extras.begin(), extras.end());
  CHECK(extras == std::vector<int>{1, 3});
  CHECK(front.capped());
  CHECK(front.best() == 2 - (front.back(1).object == 1));  // b has the least makespan
}

TEST_CASE("dp's pair kernel for k = 2 and one exit slot chooses as SubPlanModel does, bit for bit", "[subset_dp]") {
  const SubPlanModel model(2, 1, 0.7, 3.5, 2.25);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> time(0, 50), tripTime(0, 20);
  for (int round = 0; round < 2000; ++round) {
    PairOneDropBest pair(model.dropTime());
    SubPlanTime bufA[2], bufB[2];
    SubPlanTime* best = bufA;
    SubPlanTime* cand = bufB;
    SubPlanBack back{kNoSubPlan, 0, 0};
    for (int o = 0; o < 6; ++o) {
      SubPlanTime v[2] = {time(rng), round % 3 == 0 ? 0 : time(rng)};
      if (round % 3 == 0) v[1] = v[0];  // equal releases: slot 1 is not distinct
      if (v[1] < v[0]) std::swap(v[0], v[1]);
      const SubPlanTime t = o % 2 ? tripTime(rng) : std::floor(tripTime(rng));  // ties too
      pair.offer(v[0], v[1], t, o);
      for (int s = 0; s < 2; ++s) {
        if (!model.distinctSlot(v, s)) continue;
        model.extend<2>(v, s, t, cand);
        if (back.object == kNoSubPlan || model.better<2>(cand, best)) {
          std::swap(best, cand);
          back = {static_cast<std::uint8_t>(o), static_cast<std::uint8_t>(s), 0};
        }
      }
    }
    CHECK(pair.back.object == back.object);
    CHECK(pair.back.slot == back.slot);
    CHECK(pair.a == best[0]);
    CHECK(pair.b == best[1]);
  }
}

TEST_CASE("dp-pareto uncapped finds the optimum of the DP's cost model; dp never beats it", "[subset_dp]") {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    for (ExitWidth exit : {ExitWidth::Narrow, ExitWidth::Wide}) {
      const Instance in = test::randomRoom(6, seed, 0.02, 3.0, 1.0, 7.0, 4.5);
      Instance inst = in;
      if (exit == ExitWidth::Wide) inst.exits[0] = Exit{Side::South, 5.0, 2.0, 2};
      for (int robots : {2, 3}) {
        INFO("seed " << seed << " capacity " << inst.exits[0].capacity << " k " << robots);
        MotionOracle oracle(inst);
        MotionCostCache cache(oracle);
        const Termination term{Limits{}};
        const SubsetDpRun pareto = runSubsetDp(cache, {robots, 255}, term);
        const SubsetDpRun dp = runSubsetDp(cache, {robots, 1}, term);
        REQUIRE(pareto.status == SubsetDpStatus::Solved);
        REQUIRE(dp.status == SubsetDpStatus::Solved);
        CHECK(pareto.stats.capped_fronts == 0);
        double paretoBest = INFINITY;
        for (const auto& c : pareto.candidates) paretoBest = std::min(paretoBest, c.estimate);
        CHECK(paretoBest == Approx(bruteForceModelOptimum(cache, robots)).epsilon(1e-6));
        CHECK(dp.candidates.front().estimate >= paretoBest - 1e-4);
        CHECK(pareto.candidates.front().estimate == dp.candidates.front().estimate);  // entry 0 is dp's
      }
    }
  }
}

TEST_CASE("dp and dp-pareto plans validate on generated instances", "[subset_dp][parallel]") {
  for (LayoutKind kind : {LayoutKind::Cluttered, LayoutKind::Pile, LayoutKind::Scattered}) {
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      const Instance in = test::generatedRoom(kind, 9, seed, seed == 2 ? ExitWidth::Wide : ExitWidth::Narrow);
      for (bool lookahead : {true, false}) {
        double dpMakespan = 0;
        for (const std::string planner : {"dp", "dp-pareto"}) {
          INFO(in.name << " " << planner << " lookahead " << lookahead);
          const SolveOutcome out = solveWith(in, planner, 2, lookahead, 2);
          REQUIRE(out.plan.status == PlanStatus::Solved);
          requireValid(in, out.plan);
          CHECK(out.plan.stats.at("layers") == 9);
          if (planner == "dp")
            dpMakespan = out.plan.makespan;
          else
            CHECK(out.plan.makespan <= dpMakespan * (1 + 1e-12));  // never worse than dp
        }
      }
    }
  }
}

TEST_CASE("dp's result does not depend on the thread count", "[subset_dp][parallel]") {
  const Instance in = test::generatedRoom(LayoutKind::Pile, 12, 3);
  for (const std::string planner : {"dp", "dp-pareto"}) {
    const SolveOutcome one = solveWith(in, planner, 2, true, 1);
    const SolveOutcome two = solveWith(in, planner, 2, true, 2);
    requireValid(in, two.plan);
    CHECK(one.plan.makespan == two.plan.makespan);
    CHECK(one.plan.stats.at("dp_estimate") == two.plan.stats.at("dp_estimate"));
    CHECK(one.plan.stats.at("sub_plans") == two.plan.stats.at("sub_plans"));
  }
}

TEST_CASE("dp with one robot equals the single-robot optimum T1", "[subset_dp]") {
  // With k = 1 the DP's recursion is T1's (each trip costs 2 d / v + pick + drop, the drop never
  // waits) and the timing model adds only its 1e-9 relative rounding of travel times; the DP
  // sums in float, so the tolerance is float's, relative to the makespan. That holds with the
  // oracle's own d (motion=exact). The default blocker trees use d(o, T) for a subset T of S
  // where the oracle is not quite monotone (SubsetDpMotion.hpp), so there the DP may pick a
  // slightly worse order: T1 stays a lower bound, and the gap is small.
  for (LayoutKind kind : {LayoutKind::Pile, LayoutKind::Scattered}) {
    const Instance in = test::generatedRoom(kind, 9, 4);
    MotionOracle oracle(in);
    MotionCostCache cache(oracle);
    const T1Outcome t1 = solveSingleRobot(cache, Termination(Limits{}));
    REQUIRE(t1.solution);
    for (bool lookahead : {true, false}) {
      INFO(in.name << " lookahead " << lookahead);
      const SolveOutcome exact = solveWith(in, "dp", 1, lookahead, 1, 0, {{"motion", "exact"}});
      requireValid(in, exact.plan);
      CHECK(exact.plan.makespan == Approx(t1.solution->t1).epsilon(1e-5));
      CHECK(exact.plan.makespan >= t1.solution->t1 * (1 - 1e-12));  // T1 is the optimum
      const SolveOutcome tree = solveWith(in, "dp", 1, lookahead);
      requireValid(in, tree.plan);
      CHECK(tree.plan.makespan >= t1.solution->t1 * (1 - 1e-12));
      CHECK(tree.plan.makespan == Approx(t1.solution->t1).epsilon(0.01));
    }
  }
}

TEST_CASE("dp refuses with out_of_memory when the budget is too small", "[subset_dp]") {
  const Instance in = test::generatedRoom(LayoutKind::Scattered, 10, 1);
  const std::size_t need = subsetDpMemoryNeed(10, 2, in.exits[0].capacity, 1);
  CHECK(need >= (1u << 10) * sizeof(SubPlanBack));
  for (const std::string planner : {"dp", "dp-pareto"}) {
    const SolveOutcome out = solveWith(in, planner, 2, true, 1, 0.001);  // 1 kB
    CHECK(out.plan.status == PlanStatus::OutOfMemory);
    CHECK(out.plan.trips.empty());
    CHECK_THAT(out.message, Catch::Contains("memory budget"));
    CHECK(validatePlan(in, out.plan).valid());
  }
  // Far too many objects for any machine: refused before allocating, not crashed.
  CHECK(subsetDpMemoryNeed(45, 2, 1, 1) > (std::size_t(1) << 45));
}

TEST_CASE("dp on timeout returns a valid plan", "[subset_dp]") {
  const Instance in = test::generatedRoom(LayoutKind::Pile, 10, 2);
  MotionOracle oracle(in);
  MotionCostCache cache(oracle);
  const Problem problem{in, cache};
  for (const std::string planner : {"dp", "dp-pareto"}) {
    SolveRequest req;
    req.robots = 2;
    Limits l;
    l.time_s = 0;  // expired before the first layer: the greedy fallback
    const SolveResult r = runPlanner(planner, problem, req, Termination(l));
    REQUIRE(r.status == PlanStatus::Timeout);
    Plan plan;
    plan.instance = in.name;
    plan.robots = 2;
    plan.planner = planner;
    plan.status = r.status;
    plan.makespan = r.makespan;
    plan.trips = r.trips;
    requireValid(in, plan);
  }
}

TEST_CASE("a DP prefix completed greedily is a valid plan", "[subset_dp]") {
  // The timeout path from a finished layer: the best sub-plan of layer m, replayed and completed.
  const Instance in = test::generatedRoom(LayoutKind::Pile, 10, 5);
  MotionOracle oracle(in);
  MotionCostCache cache(oracle);
  const SubsetDpRun run = runSubsetDp(cache, {2, 1}, Termination(Limits{}));
  REQUIRE(run.status == SubsetDpStatus::Solved);
  for (bool lookahead : {true, false}) {
    const TimingModel model(cache, lookahead);
    for (RobotChoice choice : {RobotChoice::SlotRank, RobotChoice::DpRobot}) {
      std::vector<SubsetDpStep> prefix(run.candidates[0].steps.begin(), run.candidates[0].steps.begin() + 4);
      RebuiltPlan rebuilt = rebuildSubPlan(model, 2, prefix, choice);
      REQUIRE(rebuilt.replayed == prefix.size());
      REQUIRE(completeGreedily(model, rebuilt));
      Plan plan;
      plan.instance = in.name;
      plan.robots = 2;
      plan.makespan = rebuilt.state.makespan;
      plan.trips = rebuilt.trips;
      requireValid(in, plan);
    }
  }
}
