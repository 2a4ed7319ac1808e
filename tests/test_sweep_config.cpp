// Sweep configs: the grid a config expands to, stable run ids, shards
// that partition the grid, and config mistakes reported as one line naming the key.
#include <catch2/catch.hpp>

#include <algorithm>
#include <set>

#include "engine/model/InputError.hpp"
#include "experiments/RunGrid.hpp"
#include "experiments/RunId.hpp"
#include "experiments/RunOutcome.hpp"
#include "experiments/SweepConfig.hpp"
#include "tests/support/SweepHarness.hpp"

using namespace mrcr::runner;
using nlohmann::json;

namespace {

const PlannerCheck kPlanners = [](const std::string& name) {
  return name == "greedy" || name == "mcts" || name == "crp-dp";
};

json validConfig() {
  return json::parse(R"({
    "name": "t",
    "families": [{"kind": "cluttered", "objects": {"from": 5, "to": 7}, "seeds": [1, 2]},
                 {"kind": "scattered", "objects": [5], "seeds": [3], "exit": ["narrow", "wide"]}],
    "robots": [1, 2],
    "planners": ["greedy", {"name": "mcts", "lookahead": ["on", "off"]}],
    "time_limit_s": 2.5, "memory_limit_mb": 512, "repetitions": 2
  })");
}

SweepConfig parse(const json& j) { return parseSweepConfig(j, "t.json", ".", kPlanners); }

std::string errorOf(const json& j) {
  try {
    parse(j);
  } catch (const mrcr::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("a config expands to the full grid with distinct, stable run ids", "[sweep]") {
  const auto grid = expandGrid(parse(validConfig()));
  // (3 n x 2 seeds + 2 exits x 1 n x 1 seed) x 2 k x (1 + 2 planner settings) x 2 repetitions
  REQUIRE(grid.size() == (std::size_t{3} * 2 + 2) * 2 * 3 * 2);
  std::set<std::string> ids;
  for (const RunSpec& run : grid) ids.insert(run.id);
  CHECK(ids.size() == grid.size());
  CHECK(grid[0].kind == "cluttered");
  CHECK(grid[0].objects == 5);
  CHECK(grid[0].time_limit_s == 2.5);
  // The id hashes the parameters only: the same run in a differently named sweep has the same id.
  json renamed = validConfig();
  renamed["name"] = "other";
  CHECK(expandGrid(parse(renamed))[7].id == grid[7].id);
  CHECK(sweepId(expandGrid(parse(renamed))) == sweepId(grid));
  // ... and a change of any parameter changes the sweep.
  json changed = validConfig();
  changed["time_limit_s"] = 3;
  CHECK(sweepId(expandGrid(parse(changed))) != sweepId(grid));
  // FNV-1a of the canonical parameter text: fixed forever, or old results stop matching.
  CHECK(canonicalId(json{{"a", 1}}) == canonicalId(json::parse(R"({"a":1})")));
  CHECK(canonicalId(json::array()) == "09612b07b5ecb5a5");  // fnv1a64("[]")
}

TEST_CASE("shards partition the grid deterministically", "[sweep]") {
  const auto grid = expandGrid(parse(validConfig()));
  std::multiset<std::string> seen;
  for (int i = 0; i < 5; ++i) {
    const auto slice = shardSlice(grid, parseShard(std::to_string(i) + "/5"));
    CHECK(slice.size() >= grid.size() / 5);
    CHECK(slice.size() <= grid.size() / 5 + 1);
    for (const RunSpec& run : slice) seen.insert(run.id);
  }
  CHECK(seen.size() == grid.size());
  CHECK(std::set<std::string>(seen.begin(), seen.end()).size() == grid.size());
  for (const char* bad : {"5/5", "-1/5", "1", "a/b", "1/0", "1/5x"}) CHECK_THROWS_AS(parseShard(bad), mrcr::InputError);
}

TEST_CASE("config mistakes name the file and the key", "[sweep]") {
  json j = validConfig();
  j["planners"][1]["lookahead"] = 3;
  CHECK_THAT(errorOf(j), Catch::StartsWith("t.json: planners[1].lookahead: expected \"on\"|\"off\""));

  j = validConfig();
  j["families"][0]["seedz"] = j["families"][0]["seeds"];
  CHECK(
      errorOf(j) ==
      "t.json: families[0].seedz: unknown field (known here: kind, objects, seeds, exit, size, obstacles, exit_count)");

  j = validConfig();
  j.erase("robots");
  CHECK(errorOf(j) == "t.json: robots: missing required field");

  j = validConfig();
  j["robots"] = {1, 0};
  CHECK(errorOf(j) == "t.json: robots[1]: expected an integer in [1, 64], got 0");

  j = validConfig();
  j["planners"][0] = "dijkstra";
  CHECK(errorOf(j) == "t.json: planners[0]: unknown planner \"dijkstra\"");

  j = validConfig();
  j["families"][1]["kind"] = "messy";
  CHECK_THAT(errorOf(j), Catch::StartsWith("t.json: families[1].kind: expected \"cluttered\"|\"scattered\""));

  j = validConfig();
  j["time_limit_s"] = -1;
  CHECK(errorOf(j) == "t.json: time_limit_s: expected a number in (0, 3.2e+07], got -1");

  j = validConfig();
  j["planners"].push_back("greedy");
  CHECK_THAT(errorOf(j), Catch::StartsWith("t.json: planners[2]: planner label \"greedy\" is also planners[0]"));

  j = validConfig();
  j["families"].push_back(j["families"][0]);
  CHECK_NOTHROW(parse(j));  // each family is fine on its own; expanding finds the duplicate
  CHECK_THROWS_WITH(expandGrid(parse(j)), Catch::Contains("the same run twice"));
}

TEST_CASE("mrcr sweep with a bad config prints one line naming the key and exits 2", "[sweep]") {
  mrcr::test::SweepHarness h("sweep-config");
  json j = validConfig();
  j["families"][0]["objects"] = {5, "ten"};
  h.writeJson("bad.json", j);
  const auto r = h.mrcr({"sweep", "bad.json", "-o", "out"});
  CHECK(r.exit_code == 2);
  REQUIRE(r.errLines().size() == 1);
  CHECK(r.errLines()[0] == "mrcr: error: bad.json: families[0].objects[1]: expected an integer >= 1, got \"ten\"");
  CHECK(r.out.empty());
  CHECK_FALSE(std::filesystem::exists(h.dir() / "out"));  // nothing half-written

  h.write("broken.json", "{\n  \"name\": \"x\",\n  \"robots\": [1,, 2]\n}\n");
  const auto broken = h.mrcr({"sweep", "broken.json"});
  CHECK(broken.exit_code == 2);
  REQUIRE(broken.errLines().size() == 1);
  CHECK_THAT(broken.errLines()[0], Catch::Contains("broken.json: line 3, column"));
}

TEST_CASE("planner options and labels make distinct settings of one planner", "[sweep]") {
  json j = validConfig();
  j["planners"] = json::parse(R"(["mcts", {"name": "mcts", "label": "mcts-64", "options": {"iterations": 64}}])");
  const auto grid = expandGrid(parse(j));
  std::set<std::string> labels;
  for (const RunSpec& run : grid) labels.insert(run.label);
  CHECK(labels == std::set<std::string>{"mcts", "mcts-64"});
  const auto tuned = std::find_if(grid.begin(), grid.end(), [](const RunSpec& r) { return r.label == "mcts-64"; });
  REQUIRE(tuned != grid.end());
  CHECK(runParameters(*tuned)["options"] == json{{"iterations", 64}});
  const auto argv = solveCommand("mrcr", *tuned, "i.json", runFiles("runs", *tuned));
  CHECK(std::find(argv.begin(), argv.end(), "iterations=64") != argv.end());
  // A plain run's parameters carry no options or label key (its id predates them).
  CHECK_FALSE(runParameters(grid.front()).contains("options"));
  CHECK_FALSE(runParameters(grid.front()).contains("label"));

  j["planners"][1].erase("label");
  CHECK_THAT(errorOf(j), Catch::StartsWith("t.json: planners[1]: planner label \"mcts\" is also planners[0]"));
  j["planners"][1]["label"] = "x";
  j["planners"][1]["options"]["iterations"] = json::array({1});
  CHECK(errorOf(j) == "t.json: planners[1].options.iterations: expected a number, string or boolean, got [1]");
}

TEST_CASE("the paper's sweep configs parse and expand", "[sweep]") {
  const std::map<std::string, std::size_t> runs = {
      {"fig8", 2 * 11 * 10 * 6}, {"fig9", 4 * 10 * 5 * 2}, {"fig10", 11 * 10 * 4 * 2}};
  for (const auto& [name, count] : runs) {
    INFO(name);
    // Any planner name: dp, dp-pareto and astar register in their own files.
    const SweepConfig config =
        loadSweepConfig(std::string(MRCR_SOURCE_DIR) + "/experiments/paper/" + name + ".json", nullptr);
    CHECK(config.name == name);
    CHECK(expandGrid(config).size() == count);
  }
}

TEST_CASE("separation and execute are grid axes; runs at their defaults keep their old ids", "[sweep]") {
  const json plain = json::parse(R"({"name": "t", "families": [{"kind": "cluttered", "objects": [5], "seeds": [1]}],
                                     "robots": [2], "planners": ["greedy"], "time_limit_s": 2.5})");
  const auto grid = expandGrid(parse(plain));
  REQUIRE(grid.size() == 1);
  // The id this run had before the two axes existed (mrcr sweep --list of that build).
  CHECK(grid[0].id == "d05339c0349e56dc");
  CHECK_FALSE(grid[0].separation);
  CHECK(grid[0].execute == "none");
  CHECK_FALSE(runParameters(grid[0]).contains("separation"));
  CHECK_FALSE(runParameters(grid[0]).contains("execute"));

  json defaults = plain;
  defaults["separation"] = "off";
  defaults["execute"] = "none";
  CHECK(expandGrid(parse(defaults))[0].id == grid[0].id);

  json both = plain;
  both["separation"] = json::array({"off", "on"});
  both["execute"] = json::array({"none", "orca"});
  const auto four = expandGrid(parse(both));
  REQUIRE(four.size() == 4);
  std::set<std::string> ids;
  for (const RunSpec& run : four) ids.insert(run.id);
  CHECK(ids.size() == 4);
  CHECK(four[0].id == grid[0].id);  // separation off, execute none: the old run
  CHECK(four[1].execute == "orca");
  CHECK(four[2].separation);
  CHECK(runParameters(four[3])["separation"] == "on");
  CHECK(runParameters(four[3])["execute"] == "orca");

  // The solve command asks for separation only when on; an executed run runs `mrcr execute`.
  const RunFiles files = runFiles("runs", four[3]);
  const auto solve = solveCommand("mrcr", four[3], "i.json", files);
  CHECK(std::find(solve.begin(), solve.end(), "--separation") != solve.end());
  const auto plainSolve = solveCommand("mrcr", four[0], "i.json", runFiles("runs", four[0]));
  CHECK(std::find(plainSolve.begin(), plainSolve.end(), "--separation") == plainSolve.end());
  CHECK(executeCommand("mrcr", four[3], "i.json", files) ==
        std::vector<std::string>{"mrcr", "execute", "i.json", files.plan.string(), "-o", files.executed.string(),
                                 "--method", "orca"});

  json bad = plain;
  bad["separation"] = "maybe";
  CHECK_THAT(errorOf(bad), Catch::Contains("separation"));
  bad = plain;
  bad["execute"] = json::array({"orca", "rvo"});
  CHECK_THAT(errorOf(bad), Catch::Contains("execute"));
}
