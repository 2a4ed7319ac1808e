// Hash-distributed A* (parallel/HdaStar): the same makespan as serial A* for 1,
// 2 and 3 worker threads (with seeds before the search or beside it), valid plans, and the
// anytime stops under several threads. Run under
// TSan in CI (tag [parallel]).
#include <catch2/catch.hpp>

#include "instances/generator/InstanceGenerator.hpp"
#include "tests/support/RandomRooms.hpp"
#include "tests/support/SolveHelpers.hpp"

using namespace mrcr;

TEST_CASE("hda*: the makespan of serial A* for 1, 2 and 3 threads", "[parallel][astar]") {
  const std::vector<Instance> instances = {
      generateInstance({LayoutKind::Pile, 6, 2, ExitWidth::Narrow}).instance,
      generateInstance({LayoutKind::Scattered, 6, 5, ExitWidth::Wide}).instance,
      test::randomRoom(5, 11),
  };
  for (const auto& in : instances) {
    for (const bool lookahead : {true, false}) {
      // Without an incumbent the workers race to find goals, which is what the stopping rule
      // must survive; with the greedy one most states are pruned; under several threads dp,
      // which uses them all, runs before the search, and crp-dp, which uses one, beside it: its
      // plan may lower the incumbent while the workers search.
      for (const char* incumbent : {"none", "greedy", "greedy,dp", "greedy,crp-dp"}) {
        // warmup 0: parallel from the root; 25: serial first, then the threads take over.
        const int warmup = incumbent[0] == 'n' ? 0 : 25;
        INFO(in.name << " lookahead " << lookahead << " incumbent " << incumbent << " warmup " << warmup);
        const nlohmann::json options = {{"incumbent", incumbent}, {"batch", 4}, {"warmup", warmup}};
        const Plan serial =
            test::solveValidated(in, {.planner = "astar", .lookahead = lookahead, .threads = 1, .options = options});
        REQUIRE(serial.status == PlanStatus::Solved);
        for (const int threads : {2, 3}) {
          const Plan parallel = test::solveValidated(
              in, {.planner = "astar", .lookahead = lookahead, .threads = threads, .options = options});
          INFO("threads " << threads);
          REQUIRE(parallel.status == PlanStatus::Solved);
          CHECK(parallel.makespan == serial.makespan);
          CHECK(parallel.stats.at("search_threads") == threads);
          // Every seed ran, beside the search or before it, unless the probe proved the optimum
          // first (engine/planners/AStar.cpp, option `probe`): it runs only between seeds before
          // the search, so never with crp-dp under several threads.
          const auto skipped = [](const Plan& p) {
            return p.stats.contains("probe")
                       ? p.stats.at("probe").value("skipped_seeds", nlohmann::json::array()).size()
                       : 0;
          };
          const std::size_t seeds = std::string(incumbent) == "none" ? 0 : std::string(incumbent) == "greedy" ? 1 : 2;
          CHECK(serial.stats.at("seeds").size() + skipped(serial) == seeds);
          CHECK(parallel.stats.at("seeds").size() + skipped(parallel) == seeds);
          if (std::string(incumbent) == "greedy,crp-dp") CHECK(parallel.stats.at("seeds").size() == 2);
        }
      }
    }
  }
}

TEST_CASE("hda*: a memory stop under two threads says out_of_memory and keeps its bounds", "[parallel][astar]") {
  const Instance in = generateInstance({LayoutKind::Pile, 9, 6, ExitWidth::Narrow}).instance;
  const Plan p =
      test::solveValidated(in, {.planner = "astar", .threads = 2, .memory_mb = 0.05, .options = {{"warmup", 0}}});
  CHECK(p.status == PlanStatus::OutOfMemory);
  CHECK(p.stats.at("stopped_by") == "memory");
  CHECK(p.trips.empty());
  CHECK(p.lower_bound <= p.stats.at("best_makespan").get<double>());
}
