// Room statistics (instances/generator/RoomStats.hpp) and `mrcr stats`: blocked share, longest
// blocking chain along the oracle's minimal blockers, single-trip cost 2 d(o, S) / v + pick + drop
// at the start (MODEL.md "Reachable"), and their spread over rooms.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "engine/motion/MotionOracle.hpp"
#include "instances/generator/Blocking.hpp"
#include "instances/generator/InstanceGenerator.hpp"
#include "instances/generator/RoomStats.hpp"
#include "instances/io/InstanceIO.hpp"
#include "tests/support/Rooms.hpp"
#include "tests/support/RunCli.hpp"
#include "tests/support/SampleSize.hpp"

using namespace mrcr;

namespace {

// Longest chain by plain depth-first search over every path (no memo), for comparison.
int longestChain(const std::vector<std::vector<int>>& blockers, int o, std::vector<char>& on) {
  if (blockers[o].empty()) return 0;
  on[o] = 1;
  int best = 0;
  for (int b : blockers[o])
    if (!on[b]) best = std::max(best, longestChain(blockers, b, on));
  on[o] = 0;
  return best + 1;
}

}  // namespace

TEST_CASE("the pocket room: one blocked object, a chain of one, trips from the oracle", "[stats]") {
  const Instance in = test::pocketRoom();
  const RoomStats s = measureRoom(in);
  CHECK(s.objects == 5);
  CHECK(s.blocked_share == Approx(0.2));
  CHECK(s.chain_depth == 1);
  const MotionOracle oracle(in);
  std::vector<double> trips;
  for (const MotionResult& m : startReachability(oracle))
    if (m.reachable) trips.push_back(2 * m.length / in.robot.max_speed + in.robot.pick_time + in.robot.drop_time);
  REQUIRE(trips.size() == 4);
  CHECK(s.trip_mean == Approx(spreadOf(trips).mean));
  CHECK(s.trip_sd == Approx(spreadOf(trips).sd));
  CHECK(s.trip_sd > 0);
}

TEST_CASE("chain depth is the longest chain of minimal blockers", "[stats]") {
  // Seeds 1..6 (under sanitizers 1..3: tests/support/SampleSize.hpp).
  const auto seeds = static_cast<std::uint64_t>(test::sampleSize(6, 3));
  int deepest = 0;
  for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
    const Instance in = generateInstance({LayoutKind::Cluttered, 15, seed, ExitWidth::Narrow}).instance;
    const MotionOracle oracle(in);
    const ObjectSet all = ObjectSet::firstN(in.size());
    std::vector<std::vector<int>> blockers(in.size());
    for (int o = 0; o < in.size(); ++o) blockers[o] = blockedBy(oracle, o, all);
    std::vector<char> on(in.size(), 0);
    int expected = 0;
    for (int o = 0; o < in.size(); ++o) expected = std::max(expected, longestChain(blockers, o, on));
    INFO(in.name);
    CHECK(measureRoom(in).chain_depth == expected);
    deepest = std::max(deepest, expected);
  }
  CHECK(deepest >= 2);
  // Nothing blocked, no chain.
  CHECK(measureRoom(generateInstance({LayoutKind::Scattered, 10, 1, ExitWidth::Narrow}).instance).chain_depth == 0);
}

TEST_CASE("spread: mean, sample sd and coefficient of variation", "[stats]") {
  const Spread s = spreadOf({2, 4, 6});
  CHECK(s.mean == Approx(4));
  CHECK(s.sd == Approx(2));
  CHECK(s.cv == Approx(0.5));
  CHECK(spreadOf({3}).sd == 0);
  CHECK(spreadOf({}).mean == 0);
  CHECK(spreadOf({0, 0}).cv == 0);
}

TEST_CASE("mrcr stats: files and folders, text and --json, bad input", "[stats][cli]") {
  test::TempDir dir;
  for (std::uint64_t seed : {1, 2, 3})
    saveInstance(generateInstance({LayoutKind::Cluttered, 8, seed, ExitWidth::Narrow}).instance,
                 dir / ("c" + std::to_string(seed) + ".json"));
  const test::CliResult json = test::runCli({"stats", "--json", dir.path.string()});
  REQUIRE(json.exit_code == 0);
  CHECK(test::lineCount(json.out) == 1);
  const nlohmann::json j = nlohmann::json::parse(json.out);
  REQUIRE(j["rooms"].size() == 3);
  CHECK(j["rooms"][0]["name"] == "cluttered-n8-s1");  // folder files in name order
  CHECK(j["rooms"][0]["objects"] == 8);
  const RoomStats first = measureRoom(loadInstance(dir / "c1.json"));
  CHECK(j["rooms"][0]["trip_mean"].get<double>() == Approx(first.trip_mean));
  CHECK(j["rooms"][0]["chain_depth"] == first.chain_depth);
  std::vector<double> trips;
  for (const auto& r : j["rooms"]) trips.push_back(r["trip_mean"].get<double>());
  CHECK(j["summary"]["trip_mean"]["cv"].get<double>() == Approx(spreadOf(trips).cv));
  CHECK(j["summary"]["objects"]["sd"].get<double>() == 0);

  const test::CliResult text = test::runCli({"stats", dir / "c1.json", dir / "c2.json"});
  REQUIRE(text.exit_code == 0);
  CHECK_THAT(text.out, Catch::Contains("cluttered-n8-s2"));
  CHECK_THAT(text.out, Catch::Contains("cv (sd / mean)"));

  const test::CliResult missing = test::runCli({"stats", dir / "c1.json", dir / "nope.json"});
  CHECK(missing.exit_code == 2);
  CHECK(test::lineCount(missing.err) == 1);
  CHECK_THAT(missing.err, Catch::Contains("nope.json"));
  CHECK(missing.out.empty());
}
