// A sweep over room sizes and static obstacles, end to end with the real generator and solver
// (docs/experiments.md "Config"; MODEL.md "Static obstacles"): each room is generated once into
// its own file, every result line names its room, and the report gives each room its own rows.
#include <catch2/catch.hpp>

#include <algorithm>
#include <set>

#include "tests/support/SweepHarness.hpp"

using nlohmann::json;

TEST_CASE("a sweep over size and obstacles generates, solves and reports each room apart", "[sweep]") {
  mrcr::test::SweepHarness h("sweep-rooms");
  h.writeJson("rooms.json", json::parse(R"({
    "families": [{"kind": "scattered", "objects": [5], "seeds": [1], "size": [10, 12], "obstacles": [0, 2]}],
    "robots": [2], "planners": ["greedy"], "time_limit_s": 60
  })"));
  const auto r = h.mrcr({"sweep", "rooms.json", "-o", "out", "--jobs", "2"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto lines = mrcr::test::resultLines(h.dir() / "out" / "results.jsonl");
  REQUIRE(lines.size() == 4);
  std::set<std::string> instances;
  std::set<std::pair<double, int>> rooms;
  for (const json& line : lines) {
    INFO(line.dump());
    CHECK(line["status"] == "solved");
    CHECK(line["exit_count"] == 1);
    rooms.emplace(line["size"].get<double>(), line["obstacles"].get<int>());
    instances.insert(line["instance"].get<std::string>());
    const std::filesystem::path file = line["instance"].get<std::string>();
    const json room = json::parse(mrcr::test::readWhole(file.is_absolute() ? file : h.dir() / file));
    CHECK(room.value("obstacles", json::array()).empty() == (line["obstacles"] == 0));
  }
  CHECK(rooms == std::set<std::pair<double, int>>{{10, 0}, {10, 2}, {12, 0}, {12, 2}});
  CHECK(instances.size() == 4);
  CHECK(std::any_of(instances.begin(), instances.end(),
                    [](const std::string& p) { return p.find("scattered-n5-s1-w12-m2.json") != std::string::npos; }));
  const auto report = h.mrcr({"report", "out/results.jsonl"});
  REQUIRE(report.exit_code == 0);
  for (const char* family : {"| scattered |", "| scattered m2 |", "| scattered w12 |", "| scattered w12 m2 |"})
    CHECK(report.out.find(family) != std::string::npos);
}
